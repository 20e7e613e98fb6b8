#include "pattern_painter.h"

#include <QPainterPath>
#include <cmath>

#include "pattern_style.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/seam_pick.h"
#include "seamster/pattern/validation.h"

namespace seamster::app {

QString formatLength(double mm) { return QString::number(mm / 10.0, 'f', 1) + " cm"; }

namespace {

QPointF unit(const QPointF& v) {
  const double n = std::hypot(v.x(), v.y());
  return n > 0 ? v / n : QPointF(1, 0);
}

// Point and direction at a fraction of a polyline's length.
std::pair<QPointF, QPointF> along(const std::vector<QPointF>& pts, double fraction) {
  double total = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) total += std::hypot(pts[i + 1].x() - pts[i].x(), pts[i + 1].y() - pts[i].y());
  double goal = fraction * total;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const QPointF d = pts[i + 1] - pts[i];
    const double len = std::hypot(d.x(), d.y());
    if (goal <= len && len > 0) return {pts[i] + d * (goal / len), d / len};
    goal -= len;
  }
  return {pts.back(), pts.size() > 1 ? unit(pts.back() - pts[pts.size() - 2]) : QPointF(1, 0)};
}

}  // namespace

PatternPainter::PatternPainter(QPainter& painter, const ViewTransform& view, const QRectF& viewport)
    : p_(painter), view_(view), viewport_(viewport) {
  p_.setRenderHint(QPainter::Antialiasing);
  p_.setRenderHint(QPainter::TextAntialiasing);
}

void PatternPainter::grid() {
  p_.fillRect(viewport_, style::kBackground);
  const auto [lo, hi] = view_.visibleBox(viewport_);
  const double px = view_.pixelsPerMm();
  // 1 cm lines when they are at least 6 px apart, 10 cm lines always (labelled), 50 cm when zoomed far out.
  const double minor = px * 10 >= 6 ? 10.0 : 50.0;
  const double major = px * 100 >= 40 ? 100.0 : 500.0;
  for (double step : {minor, major}) {
    const bool isMajor = step == major;
    p_.setPen(QPen(isMajor ? style::kGridMajor : style::kGridMinor, 1.0));
    for (double x = std::floor(lo.x() / step) * step; x <= hi.x(); x += step) {
      const double sx = view_.toScreen(Vec2(x, 0)).x();
      p_.drawLine(QPointF(sx, viewport_.top()), QPointF(sx, viewport_.bottom()));
    }
    for (double y = std::floor(lo.y() / step) * step; y <= hi.y(); y += step) {
      const double sy = view_.toScreen(Vec2(0, y)).y();
      p_.drawLine(QPointF(viewport_.left(), sy), QPointF(viewport_.right(), sy));
    }
  }
  p_.setPen(QPen(style::kGridMajor.darker(115), 1.4));
  const QPointF o = view_.toScreen(Vec2::Zero());
  p_.drawLine(QPointF(o.x(), viewport_.top()), QPointF(o.x(), viewport_.bottom()));
  p_.drawLine(QPointF(viewport_.left(), o.y()), QPointF(viewport_.right(), o.y()));
  QFont f = p_.font();
  f.setPointSize(8);
  p_.setFont(f);
  p_.setPen(style::kGridLabel);
  for (double x = std::ceil(lo.x() / major) * major; x <= hi.x(); x += major)
    p_.drawText(QPointF(view_.toScreen(Vec2(x, 0)).x() + 3, viewport_.top() + 12), QString::number(x / 10) + " cm");
  for (double y = std::ceil(lo.y() / major) * major; y <= hi.y(); y += major)
    if (y != 0) p_.drawText(QPointF(viewport_.left() + 4, view_.toScreen(Vec2(0, y)).y() - 3), QString::number(y / 10) + " cm");
}

QPainterPath PatternPainter::outlinePath(const Panel& panel) const {
  QPainterPath path;
  const double tol = 0.3 * view_.mmPerPixel();
  bool first = true;
  for (const Bezier& b : panel.outline)
    for (const Vec2& q : flatten(b, tol)) {
      if (first) path.moveTo(view_.toScreen(q));
      else path.lineTo(view_.toScreen(q));
      first = false;
    }
  path.closeSubpath();
  return path;
}

void PatternPainter::panels(const PatternDocument& doc, const Selection& selection) {
  for (int i = 0; i < static_cast<int>(doc.panels.size()); ++i) {
    const Panel& panel = doc.panels[static_cast<std::size_t>(i)];
    if (panel.outline.empty()) continue;
    const bool selected = i == selection.panel;
    const QPainterPath path = outlinePath(panel);
    QColor fill = style::panelFill(i);
    fill.setAlpha(225);
    p_.setBrush(fill);
    p_.setPen(QPen(selected ? style::kSelection : style::panelOutline(i), selected ? 2.2 : 1.4));
    p_.drawPath(path);
    p_.setBrush(Qt::NoBrush);
    for (const InternalLine& line : panel.internalLines) internalLine(line);
    if (panel.grain) grainLine(*panel.grain);
    if (selected && selection.segment >= 0 && selection.segment < static_cast<int>(panel.outline.size())) {
      p_.setPen(QPen(style::kSelection, 4.0, Qt::SolidLine, Qt::RoundCap));
      polyline(flatten(panel.outline[static_cast<std::size_t>(selection.segment)], 0.3 * view_.mmPerPixel()));
    }
  }
}

void PatternPainter::panelLabels(const PatternDocument& doc) {
  for (const Panel& panel : doc.panels) {
    if (panel.outline.empty()) continue;
    // Name and area where the panel's bulk is (the polygon centroid).
    const Polygon poly = outlinePolygon(panel, 1.0);
    Vec2 c = Vec2::Zero();
    double a2 = 0;
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const Vec2& u = poly[k];
      const Vec2& v = poly[(k + 1) % poly.size()];
      const double cross = u.x() * v.y() - v.x() * u.y();
      a2 += cross;
      c += (u + v) * cross;
    }
    if (std::abs(a2) > 1e-9) c /= 3.0 * a2;
    const QPointF at = view_.toScreen(c);
    label(at + QPointF(0, -8), QString::fromStdString(panel.name), style::kText, 11, true);
    label(at + QPointF(0, 10), QString::number(panelArea(panel) / 100.0, 'f', 0) + " cm²", style::kGridLabel, 9);
  }
}

void PatternPainter::internalLine(const InternalLine& line) {
  const Qt::PenStyle dash = line.kind == InternalLineKind::Fold ? Qt::DashDotLine
                            : line.kind == InternalLineKind::Dart ? Qt::DashLine
                                                                  : Qt::DotLine;
  p_.setPen(QPen(style::kText, 1.3, dash));
  polyline(flatten(line.curve, 0.3 * view_.mmPerPixel()));
}

void PatternPainter::grainLine(const GrainLine& grain) {
  const QPointF a = view_.toScreen(grain.from), b = view_.toScreen(grain.to);
  const QColor c(0x55, 0x55, 0x55);
  p_.setPen(QPen(c, 1.2));
  p_.drawLine(a, b);
  arrow(b, unit(b - a), 9, c);
  arrow(a, unit(a - b), 9, c);
}

void PatternPainter::seams(const PatternDocument& doc, const Selection& selection) {
  for (int i = 0; i < static_cast<int>(doc.seams.size()); ++i) {
    const Seam& seam = doc.seams[static_cast<std::size_t>(i)];
    const Panel* pa = doc.findPanel(seam.a.panel);
    const Panel* pb = doc.findPanel(seam.b.panel);
    if (!pa || !pb || pa->outline.empty() || pb->outline.empty()) continue;
    const double la = boundaryLength(*pa, seam.a), lb = boundaryLength(*pb, seam.b);
    const QColor colour = style::seamColour(i);
    const bool emphasised = i == selection.seam;
    const QString name = QString::fromStdString(seam.name);
    const QString mismatch = QString::number(100.0 * seamMismatch(doc, seam), 'f', 1) + " %";
    // Side A names the seam, side B tells the mismatch; staggered so facing sides' labels do not collide.
    seamSide(sidePolyline(*pa, seam.a), colour, name + " · " + formatLength(la), emphasised,
             seam.a.direction == SeamDirection::Forward, 0.4);
    seamSide(sidePolyline(*pb, seam.b), colour, formatLength(lb) + " · Δ " + mismatch, emphasised,
             seam.b.direction == SeamDirection::Forward, 0.6);
  }
}

void PatternPainter::seamSide(const std::vector<Vec2>& pts, const QColor& colour, const QString& text, bool emphasised,
                              bool forward, double labelAt) {
  if (pts.size() < 2) return;
  std::vector<QPointF> s;
  for (const Vec2& q : pts) s.push_back(view_.toScreen(q));
  if (emphasised) {
    QColor halo = colour;
    halo.setAlpha(70);
    p_.setPen(QPen(halo, 12.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p_.drawPolyline(s.data(), static_cast<int>(s.size()));
  }
  p_.setPen(QPen(colour, emphasised ? 4.5 : 3.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p_.drawPolyline(s.data(), static_cast<int>(s.size()));
  // The sewing start as a dot, the direction as arrows a third and two thirds along.
  p_.setBrush(colour);
  p_.setPen(QPen(Qt::white, 1.2));
  p_.drawEllipse(s.front(), 4.5, 4.5);
  for (double f : {0.3, 0.7}) {
    const auto [at, dir] = along(s, f);
    arrow(at + dir * 6, dir, 11, colour);
  }
  const auto [at, dir] = along(s, labelAt);
  // Right of the direction in pattern space (y up) is (−d.y, d.x) on the y-down screen. The label runs
  // along the band, kept upright, so it fits in the narrow gaps between panels.
  const QPointF outside = forward ? QPointF(-dir.y(), dir.x()) : QPointF(dir.y(), -dir.x());
  double angle = std::atan2(dir.y(), dir.x()) * 180.0 / M_PI;
  if (angle > 90.0) angle -= 180.0;
  if (angle < -90.0) angle += 180.0;
  p_.save();
  p_.translate(at + outside * 15.0);
  p_.rotate(angle);
  label(QPointF(0, 0), text, colour.darker(130), 9, true);
  p_.restore();
}

void PatternPainter::arrow(const QPointF& tip, const QPointF& direction, double size, const QColor& colour) {
  const QPointF d = unit(direction), n(-d.y(), d.x());
  const QPointF pts[3] = {tip, tip - d * size + n * size * 0.45, tip - d * size - n * size * 0.45};
  p_.setPen(Qt::NoPen);
  p_.setBrush(colour);
  p_.drawPolygon(pts, 3);
  p_.setBrush(Qt::NoBrush);
}

void PatternPainter::handles(const PatternDocument& doc, const Selection& selection) {
  for (int i = 0; i < static_cast<int>(doc.panels.size()); ++i) {
    const Panel& panel = doc.panels[static_cast<std::size_t>(i)];
    const bool open = i == selection.panel;
    for (int s = 0; s < static_cast<int>(panel.outline.size()); ++s) {
      const Bezier& b = panel.outline[static_cast<std::size_t>(s)];
      if (open && b.degree() > 1) {
        // The control polygon, then the inner control points as round handles.
        p_.setPen(QPen(style::kHandle, 0.8, Qt::DashLine));
        std::vector<QPointF> poly;
        for (const Vec2& c : b.controls) poly.push_back(view_.toScreen(c));
        p_.drawPolyline(poly.data(), static_cast<int>(poly.size()));
        for (int k = 1; k < b.degree(); ++k) {
          const bool hot = selection.segment == s && selection.control == k;
          p_.setPen(QPen(style::kHandle, 1.2));
          p_.setBrush(hot ? style::kSelection : QColor(Qt::white));
          p_.drawEllipse(poly[static_cast<std::size_t>(k)], style::kHandleRadiusPx, style::kHandleRadiusPx);
        }
      }
      const QPointF v = view_.toScreen(b.start());
      const bool hot = open && selection.control == 0 && selection.segment == s;
      const double r = open ? style::kHandleRadiusPx : 2.5;
      p_.setPen(QPen(open ? style::kHandle : style::panelOutline(i), 1.2));
      p_.setBrush(hot ? style::kSelection : QColor(Qt::white));
      p_.drawRect(QRectF(v.x() - r, v.y() - r, 2 * r, 2 * r));
      if (open) {
        // Segment lengths just inside the outline (left of a counter-clockwise edge); seam labels go outside.
        const Vec2 m = evaluate(b, 0.5);
        const Vec2 t = derivative(b, 0.5).normalized();
        const QPointF at = view_.toScreen(m + Vec2(-t.y(), t.x()) * (34 * view_.mmPerPixel()));
        label(at, formatLength(arcLength(b)), style::kText, 8);
      }
    }
  }
  p_.setBrush(Qt::NoBrush);
}

void PatternPainter::polyline(const std::vector<Vec2>& pts) {
  std::vector<QPointF> s;
  for (const Vec2& q : pts) s.push_back(view_.toScreen(q));
  p_.drawPolyline(s.data(), static_cast<int>(s.size()));
}

void PatternPainter::label(const QPointF& at, const QString& text, const QColor& colour, int pointSize, bool bold) {
  QFont f = p_.font();
  f.setPointSize(pointSize);
  f.setBold(bold);
  p_.setFont(f);
  const QFontMetricsF fm(f);
  const QRectF box(at.x() - fm.horizontalAdvance(text) / 2 - 3, at.y() - fm.height() / 2, fm.horizontalAdvance(text) + 6,
                   fm.height());
  p_.setPen(Qt::NoPen);
  p_.setBrush(QColor(255, 255, 255, 190));
  p_.drawRoundedRect(box, 3, 3);
  p_.setBrush(Qt::NoBrush);
  p_.setPen(colour);
  p_.drawText(box, Qt::AlignCenter, text);
}

}  // namespace seamster::app
