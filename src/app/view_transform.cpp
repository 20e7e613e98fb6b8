#include "view_transform.h"

#include <algorithm>

namespace seamster::app {

void ViewTransform::zoomAt(const QPointF& anchor, double factor) {
  const Vec2 fixed = toPattern(anchor);
  scale_ = std::clamp(scale_ * factor, 0.05, 50.0);
  origin_ = QPointF(anchor.x() - fixed.x() * scale_, anchor.y() + fixed.y() * scale_);
}

void ViewTransform::fit(const Vec2& lo, const Vec2& hi, const QRectF& viewport) {
  const double margin = 0.08;
  const Vec2 size = (hi - lo).cwiseMax(Vec2(50, 50));
  scale_ = std::clamp(std::min(viewport.width() / size.x(), viewport.height() / size.y()) * (1.0 - 2 * margin), 0.05, 50.0);
  const Vec2 centre = 0.5 * (lo + hi);
  origin_ = QPointF(viewport.center().x() - centre.x() * scale_, viewport.center().y() + centre.y() * scale_);
}

std::pair<Vec2, Vec2> ViewTransform::visibleBox(const QRectF& viewport) const {
  const Vec2 a = toPattern(viewport.bottomLeft()), b = toPattern(viewport.topRight());
  return {a.cwiseMin(b), a.cwiseMax(b)};
}

}  // namespace seamster::app
