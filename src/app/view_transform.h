// The map between pattern space (millimetres, y up) and the widget (pixels, y down): a scale and the
// pixel position of the pattern's origin. Zooming keeps the point under the cursor still.
#pragma once

#include <QPointF>
#include <QRectF>

#include "seamster/core/types.h"

namespace seamster::app {

class ViewTransform {
 public:
  QPointF toScreen(const Vec2& p) const { return {origin_.x() + p.x() * scale_, origin_.y() - p.y() * scale_}; }
  Vec2 toPattern(const QPointF& s) const { return {(s.x() - origin_.x()) / scale_, (origin_.y() - s.y()) / scale_}; }
  double pixelsPerMm() const { return scale_; }
  double mmPerPixel() const { return 1.0 / scale_; }

  /// Scales by `factor` about the screen point `anchor`, within 0.05 … 50 px/mm.
  void zoomAt(const QPointF& anchor, double factor);
  void pan(const QPointF& pixels) { origin_ += pixels; }
  /// Shows the pattern box [lo, hi] (mm) centred in `viewport` with a margin.
  void fit(const Vec2& lo, const Vec2& hi, const QRectF& viewport);
  /// The pattern-space box seen in `viewport`.
  std::pair<Vec2, Vec2> visibleBox(const QRectF& viewport) const;

 private:
  double scale_ = 1.0;       ///< pixels per millimetre
  QPointF origin_{40, 400};  ///< where pattern (0, 0) is drawn
};

}  // namespace seamster::app
