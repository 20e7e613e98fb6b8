// The parametric mannequin (issue #4 item 3): a smooth, closed, A-pose female body (head, neck, torso,
// arms at 45°, legs) built from the thesis's eight control sizes (§3.2) and the size chart's graded
// proportions, in METRES, Y up, facing +Z, feet at y = 0. Method and measured accuracy: docs/mannequin.md.
#pragma once

#include <functional>
#include <optional>

#include "seamster/body/measurements.h"
#include "seamster/core/diagnostics.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// Measures a body (metres) the way the rest of Seamster does; nullopt when it cannot.
using BodyMeasurer = std::function<std::optional<Measurements>(const TriMesh& body)>;

struct MannequinOptions {
  double facet_size_mm = 16.0;     ///< upper bound on the surface Delaunay ball radius of a triangle
  double facet_distance_mm = 1.5;  ///< upper bound on a triangle's distance from the smooth surface
  int max_corrections = 6;         ///< generate → measure → correct rounds, when a measurer is given
  double tolerance = 0.005;        ///< stop correcting once every measure is within this fraction
  BodyMeasurer measure;            ///< empty: build once from the requested sizes, no correction
};

struct Mannequin {
  TriMesh mesh;               ///< metres, closed, outward-facing triangles
  Measurements design;        ///< the sizes the last shape was built for (after corrections)
  std::optional<Measurements> measured;  ///< the last measurement of `mesh`, when a measurer was given
  int corrections = 0;        ///< rounds of correction behind the returned body
};

/// Rejects measurements no standing adult body has (each must be positive and in proportion to the
/// height), with a location naming the measurement.
Diagnostics checkMannequinMeasurements(const Measurements& m);

/// Builds the mannequin. Girths are set by scaling the torso's bust, waist and hip sections (and the
/// neck) to the exact perimeter wanted; lengths by placing the landmarks at the wanted heights. When
/// `options.measure` is set, the body is measured and the design corrected by the damped ratio (girths)
/// or difference (lengths) of wanted to measured, until within `tolerance` or `max_corrections`; the
/// round with the smallest worst relative error is returned.
Mannequin generateMannequin(const Measurements& m, const MannequinOptions& options = {});

}  // namespace seamster
