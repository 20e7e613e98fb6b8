#include "dart_tool.h"

#include "hit_test.h"
#include "pattern_style.h"

namespace seamster::app {

std::optional<AddDart> DartTool::dartAt(const ToolEvent& e) const {
  const auto edge = edgeNear(doc(), e.raw, e.pickRadius_mm);
  if (!edge) return std::nullopt;
  const int n = static_cast<int>(doc().panels[static_cast<std::size_t>(edge->panel)].outline.size());
  const int segment = std::min(static_cast<int>(edge->at), n - 1);
  return AddDart{edge->panel, segment, edge->at - segment, width_mm_, depth_mm_};
}

void DartTool::press(const ToolEvent& e) {
  if (const auto dart = dartAt(e)) {
    if (ctx_.session.applyEdit(*dart)) {
      ctx_.selection = Selection{dart->panel, -1, -1, static_cast<int>(doc().seams.size()) - 1};
      ctx_.selectionChanged();
    }
  } else {
    ctx_.status(QObject::tr("Click on a panel's edge where the dart's centre goes"));
  }
  hover_.reset();
  ctx_.repaint();
}

void DartTool::move(const ToolEvent& e) {
  hover_ = dartAt(e);
  ctx_.repaint();
}

void DartTool::paintOverlay(QPainter& painter, const ViewTransform& view) const {
  if (!hover_) return;
  const Bezier& b = doc().panels[static_cast<std::size_t>(hover_->panel)].outline[static_cast<std::size_t>(hover_->segment)];
  const Vec2 mid = evaluate(b, hover_->u);
  const Vec2 t = derivative(b, hover_->u).normalized();
  const Vec2 inward(-t.y(), t.x());
  const QPointF pts[3] = {view.toScreen(mid - 0.5 * width_mm_ * t), view.toScreen(mid + depth_mm_ * inward),
                          view.toScreen(mid + 0.5 * width_mm_ * t)};
  painter.setPen(QPen(style::kPreview, 1.6, Qt::DashLine));
  painter.drawPolyline(pts, 3);
}

QString DartTool::hint() const {
  return QObject::tr("Dart: click an edge where the dart's centre goes (%1 mm wide, %2 mm deep)")
      .arg(width_mm_)
      .arg(depth_mm_);
}

}  // namespace seamster::app
