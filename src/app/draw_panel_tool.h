// Drawing a new panel: each click adds a vertex (snapped), each side a straight segment; clicking the
// first vertex again or pressing Enter closes the panel, Backspace takes back the last vertex and
// Escape drops the drawing. A panel drawn clockwise is turned round, since outlines run counter-clockwise.
#pragma once

#include <vector>

#include "pattern_tool.h"

namespace seamster::app {

class DrawPanelTool : public PatternTool {
 public:
  using PatternTool::PatternTool;

  void press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  bool key(int key) override;
  void cancel() override;
  void paintOverlay(QPainter& painter, const ViewTransform& view) const override;
  QString hint() const override;

 private:
  void close();

  std::vector<Vec2> vertices_;
  Vec2 cursor_ = Vec2::Zero();
};

}  // namespace seamster::app
