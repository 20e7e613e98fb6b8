// The select tool: click a panel to select it and drag to move it; drag a vertex or (on the selected
// panel) a control point to reshape; click an edge of the selected panel to select that segment;
// double-click an edge to insert a point there; click a seam to select it. A drag is one undo step.
#pragma once

#include "pattern_tool.h"

namespace seamster::app {

class SelectTool : public PatternTool {
 public:
  using PatternTool::PatternTool;

  void press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void release(const ToolEvent& e) override;
  void doubleClick(const ToolEvent& e) override;
  void cancel() override { drag_ = Drag::None; }
  QString hint() const override;

 private:
  void startGesture();

  enum class Drag { None, Handle, Panel };
  Drag drag_ = Drag::None;
  int gesture_ = 0;
  Vec2 grabbed_ = Vec2::Zero();  ///< snapped press point of a panel drag
  Vec2 moved_ = Vec2::Zero();    ///< translation applied so far in this drag
};

}  // namespace seamster::app
