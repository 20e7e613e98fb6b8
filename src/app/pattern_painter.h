// Draws a pattern document the way a pattern maker reads it: a centimetre grid, panels filled in soft
// distinct colours with name, area and grain line, internal lines by kind, seams as coloured bands on
// both sides with direction arrows and lengths, and the handles of the panel being edited.
#pragma once

#include <QPainter>
#include <QRectF>

#include "selection.h"
#include "seamster/pattern/document.h"
#include "view_transform.h"

namespace seamster::app {

class PatternPainter {
 public:
  PatternPainter(QPainter& painter, const ViewTransform& view, const QRectF& viewport);

  void grid();
  void panels(const PatternDocument& doc, const Selection& selection);
  /// Names and areas, drawn after anything that may cover the fills (the mesh preview).
  void panelLabels(const PatternDocument& doc);
  void seams(const PatternDocument& doc, const Selection& selection);
  void handles(const PatternDocument& doc, const Selection& selection);

  /// A polyline in pattern space, in the current pen.
  void polyline(const std::vector<Vec2>& pts);
  /// A seam side in sewing order: a band, a dot at the sewing start, two arrows along the sewing direction
  /// and a label outside the panel at `labelAt` (fraction of its length). `forward`: the side runs along
  /// the outline (counter-clockwise), so outside is to its right.
  void seamSide(const std::vector<Vec2>& pts, const QColor& colour, const QString& label, bool emphasised, bool forward,
                double labelAt = 0.5);
  /// A text with a light halo so it stays legible over fills and lines.
  void label(const QPointF& at, const QString& text, const QColor& colour, int pointSize = 9, bool bold = false);

 private:
  QPainterPath outlinePath(const Panel& panel) const;
  void arrow(const QPointF& tip, const QPointF& direction, double size, const QColor& colour);
  void internalLine(const InternalLine& line);
  void grainLine(const GrainLine& grain);

  QPainter& p_;
  const ViewTransform& view_;
  QRectF viewport_;
};

/// "12.3 cm" from millimetres.
QString formatLength(double mm);

}  // namespace seamster::app
