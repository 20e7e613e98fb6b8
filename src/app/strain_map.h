// The strain colour map of the 3D view: how far each piece of cloth is stretched or compressed against
// its flat pattern. Edge strain ε = |xᵢ − xⱼ| / |Xᵢ − Xⱼ| − 1 over the mesh edges (X the flat rest
// shape), averaged to the vertices, shown on a diverging ramp centred on zero strain (Moreland 2009,
// "Diverging Color Maps for Scientific Visualization": blue compressed, grey at rest, red stretched),
// with a legend in percent whose range is a round number just above the largest strains shown.
#pragma once

#include <QColor>
#include <QPainter>
#include <QRect>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster::app {

class StrainMap {
 public:
  StrainMap() = default;
  /// The edges of `triangles` (each once) with their rest lengths in the flat shape.
  StrainMap(const std::vector<Triangle>& triangles, const std::vector<Vec2>& flat);

  /// Per vertex the mean strain of its edges (0 for a vertex on no edge).
  std::vector<double> vertexStrain(const std::vector<Vec3>& positions) const;
  int edgeCount() const { return static_cast<int>(edges_.size()); }

 private:
  struct Edge {
    int a, b;
    double rest;
  };
  std::vector<Edge> edges_;
  std::size_t vertexCount_ = 0;
};

/// The legend's half range: the 98th percentile of |strain| rounded up to 1, 2 or 5 × 10ᵏ, at least 0.5 %.
double strainRange(const std::vector<double>& strain);
/// The ramp at `strain` for a legend of ±range (clamped at the ends).
QColor strainColour(double strain, double range);
/// A vertical colour bar with ticks in percent, drawn inside `area` (its right edge) with the title "strain".
void paintStrainLegend(QPainter& p, const QRect& area, double range);

}  // namespace seamster::app
