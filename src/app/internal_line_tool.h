// The internal-line tool: click two points inside a panel to draw a straight fold, dart or placement
// line there (the kind is chosen in the toolbar). The mesher keeps such lines as mesh edges.
#pragma once

#include <optional>

#include "pattern_tool.h"

namespace seamster::app {

class InternalLineTool : public PatternTool {
 public:
  using PatternTool::PatternTool;

  void setKind(InternalLineKind kind) { kind_ = kind; }
  void press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  bool key(int key) override;
  void cancel() override;
  void paintOverlay(QPainter& painter, const ViewTransform& view) const override;
  QString hint() const override;

 private:
  InternalLineKind kind_ = InternalLineKind::Fold;
  int panel_ = -1;
  std::optional<Vec2> start_;
  Vec2 cursor_ = Vec2::Zero();
};

}  // namespace seamster::app
