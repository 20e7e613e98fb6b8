// A tool of the pattern view turns pointer gestures into document edits. The view forwards its mouse
// and key events (already mapped to millimetres and snapped) and paints the tool's overlay last.
#pragma once

#include <QPainter>
#include <QString>
#include <functional>

#include "document_session.h"
#include "selection.h"
#include "snapping.h"
#include "view_transform.h"

namespace seamster::app {

struct ToolEvent {
  Vec2 raw = Vec2::Zero();      ///< pointer position, mm
  Vec2 snapped = Vec2::Zero();  ///< the same after snapping
  Qt::KeyboardModifiers modifiers;
  double pickRadius_mm = 3.0;   ///< how far a click may be from what it picks
};

/// What tools share: the document session, the view's selection and a way to ask for a repaint.
struct ToolContext {
  DocumentSession& session;
  Selection& selection;
  std::function<void()> selectionChanged;
  std::function<void()> repaint;
  std::function<void(const QString&)> status;
};

class PatternTool {
 public:
  explicit PatternTool(ToolContext& context) : ctx_(context) {}
  virtual ~PatternTool() = default;
  PatternTool(const PatternTool&) = delete;
  PatternTool& operator=(const PatternTool&) = delete;

  virtual void press(const ToolEvent&) {}
  virtual void move(const ToolEvent&) {}
  virtual void release(const ToolEvent&) {}
  virtual void doubleClick(const ToolEvent&) {}
  /// Enter, Escape, Backspace…; returns true when the tool used the key.
  virtual bool key(int) { return false; }
  /// Drops a half-made gesture (tool switch, document change).
  virtual void cancel() {}
  virtual void paintOverlay(QPainter&, const ViewTransform&) const {}
  /// One line for the status bar: what a click does now.
  virtual QString hint() const = 0;

 protected:
  const PatternDocument& doc() const { return ctx_.session.document(); }
  ToolContext& ctx_;
};

}  // namespace seamster::app
