#include "select_tool.h"

#include "hit_test.h"

namespace seamster::app {

void SelectTool::press(const ToolEvent& e) {
  Selection& sel = ctx_.selection;
  drag_ = Drag::None;
  if (const auto handle = handleNear(doc(), e.raw, e.pickRadius_mm, sel.panel)) {
    sel = Selection{handle->panel, handle->segment, handle->control, -1};
    drag_ = Drag::Handle;
    return startGesture();
  }
  const auto edge = edgeNear(doc(), e.raw, e.pickRadius_mm);
  // A click on an edge counts as on its panel, so a panel can be picked by its outline too.
  const int panel = edge ? edge->panel : panelContaining(doc(), e.raw);
  if (edge && edge->panel == sel.panel) {
    const int n = static_cast<int>(doc().panels[static_cast<std::size_t>(edge->panel)].outline.size());
    sel = Selection{edge->panel, std::min(static_cast<int>(edge->at), n - 1), -1, -1};
  } else if (const int seam = seamNear(doc(), e.raw, e.pickRadius_mm); seam >= 0) {
    sel = Selection{-1, -1, -1, seam};
  } else if (panel >= 0) {
    sel = Selection{panel, -1, -1, -1};
    drag_ = Drag::Panel;
    grabbed_ = e.snapped;
    moved_ = Vec2::Zero();
  } else {
    sel = Selection{};
  }
  startGesture();
}

void SelectTool::startGesture() {
  if (drag_ != Drag::None) gesture_ = ctx_.session.beginGesture();
  ctx_.selectionChanged();
}

void SelectTool::move(const ToolEvent& e) {
  const Selection& sel = ctx_.selection;
  if (drag_ == Drag::Handle) {
    ctx_.session.applyEdit(MoveControlPoint{sel.panel, sel.segment, sel.control, e.snapped}, gesture_);
  } else if (drag_ == Drag::Panel) {
    const Vec2 step = (e.snapped - grabbed_) - moved_;
    if (step.norm() > 0 && ctx_.session.applyEdit(MovePanel{sel.panel, step}, gesture_)) moved_ += step;
  }
}

void SelectTool::release(const ToolEvent& e) {
  move(e);
  drag_ = Drag::None;
}

void SelectTool::doubleClick(const ToolEvent& e) {
  const auto edge = edgeNear(doc(), e.raw, e.pickRadius_mm);
  if (!edge) return;
  const int n = static_cast<int>(doc().panels[static_cast<std::size_t>(edge->panel)].outline.size());
  const int segment = std::min(static_cast<int>(edge->at), n - 1);
  const double u = edge->at - segment;
  if (u > 0.02 && u < 0.98 && ctx_.session.applyEdit(InsertPoint{edge->panel, segment, u}))
    ctx_.selection = Selection{edge->panel, segment + 1, 0, -1};
  ctx_.selectionChanged();
}

QString SelectTool::hint() const {
  return QObject::tr("Click a panel to select, drag to move; drag points to reshape; double-click an edge to add a point");
}

}  // namespace seamster::app
