#include "view_transform.h"

#include <algorithm>

namespace seamster::app {

void ViewTransform::zoomAt(const QPointF& anchor, double factor) {
  const Vec2 fixed = toPattern(anchor);
  scale_ = std::clamp(scale_ * factor, 0.05, 50.0);
  origin_ = QPointF(anchor.x() - fixed.x() * scale_, anchor.y() + fixed.y() * scale_);
}

void ViewTransform::fit(const Vec2& lo, const Vec2& hi, const QRectF& viewport) {
  // Room at the sides for the seam labels that sit outside the panels, less above and below.
  const double side = std::min(150.0, 0.2 * viewport.width()), top = std::min(50.0, 0.1 * viewport.height());
  const QRectF inner = viewport.adjusted(side, top, -side, -top);
  const Vec2 size = (hi - lo).cwiseMax(Vec2(50, 50));
  scale_ = std::clamp(std::min(inner.width() / size.x(), inner.height() / size.y()), 0.05, 50.0);
  const Vec2 centre = 0.5 * (lo + hi);
  origin_ = QPointF(inner.center().x() - centre.x() * scale_, inner.center().y() + centre.y() * scale_);
}

std::pair<Vec2, Vec2> ViewTransform::visibleBox(const QRectF& viewport) const {
  const Vec2 a = toPattern(viewport.bottomLeft()), b = toPattern(viewport.topRight());
  return {a.cwiseMin(b), a.cwiseMax(b)};
}

}  // namespace seamster::app
