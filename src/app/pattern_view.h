// The 2D pattern editor widget: paints the document (PatternPainter) and hands pointer gestures, mapped
// to millimetres and snapped, to the active tool, which turns them into edits. Wheel zooms about the
// cursor, the middle button (or Space + drag) pans. It holds no document state of its own beyond the
// selection and the view transform.
#pragma once

#include <QWidget>
#include <array>
#include <map>
#include <memory>

#include "document_session.h"
#include "pattern_tool.h"
#include "selection.h"
#include "snapping.h"
#include "view_transform.h"

namespace seamster::app {

enum class ToolKind { Select, DrawPanel, Seam, Dart, InternalLine };

class PatternView : public QWidget {
  Q_OBJECT

 public:
  explicit PatternView(DocumentSession& session, QWidget* parent = nullptr);
  ~PatternView() override;

  void setTool(ToolKind kind);
  ToolKind toolKind() const { return toolKind_; }
  PatternTool& tool(ToolKind kind) { return *tools_.at(kind); }
  const Selection& selection() const { return selection_; }
  void setSelection(const Selection& selection);
  SnapSettings& snapping() { return snap_; }
  const ViewTransform& transform() const { return view_; }
  /// Extra points to draw beneath the panels and snap to (the basic-block overlay's key points).
  void setGuide(std::vector<std::vector<Vec2>> outlines, std::vector<Vec2> keyPoints);
  const std::vector<Vec2>& guidePoints() const { return guidePoints_; }
  /// Triangles to draw over the panels (the mesh preview), empty to hide.
  void setMeshOverlay(std::vector<std::array<Vec2, 3>> triangles);

  /// Screen position (widget pixels) of a pattern point, for tests that click on known geometry.
  QPointF screenPoint(const Vec2& mm) const { return view_.toScreen(mm); }

 public slots:
  void zoomIn();
  void zoomOut();
  void zoomToFit();

 signals:
  void selectionChanged();
  void statusMessage(const QString& text);
  void cursorMoved(double x_mm, double y_mm);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void keyReleaseEvent(QKeyEvent* e) override;

 private:
  ToolEvent toolEvent(const QPointF& pos, Qt::KeyboardModifiers modifiers) const;
  void documentChanged();

  DocumentSession& session_;
  ViewTransform view_;
  Selection selection_;
  SnapSettings snap_;
  ToolContext context_;
  std::map<ToolKind, std::unique_ptr<PatternTool>> tools_;
  ToolKind toolKind_ = ToolKind::Select;
  std::vector<std::vector<Vec2>> guideOutlines_;
  std::vector<Vec2> guidePoints_;
  std::vector<std::array<Vec2, 3>> mesh_;
  // Gesture state kept here, not read from event->buttons(), so synthetic events behave like real ones.
  bool toolDragging_ = false;
  bool panning_ = false;
  bool spaceHeld_ = false;
  QPointF lastPan_;
};

}  // namespace seamster::app
