// Small scenes built in code for the solver's unit tests: a regular grid panel, and pattern documents
// meshed by meshPattern and turned into SimSetups.
#pragma once

#include <string>

#include "seamster/io/pattern_json.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/sim/fabric_presets.h"
#include "seamster/sim/garment_setup.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::sim::testing {

/// One flat nx × ny grid of squares split into triangles, `spacing` m apart, in the plane y = height
/// (panel x → world x, panel y → world −z), cotton shirting, no seams.
inline SimSetup gridSetup(int nx, int ny, double spacing, double height) {
  SimSetup s;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      s.flat.emplace_back(i * spacing, j * spacing);
      s.positions.emplace_back(i * spacing, height, -j * spacing);
      s.panelOf.push_back(0);
    }
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // Alternate the diagonal so the grid has no preferred shear direction.
      if ((i + j) % 2 == 0) {
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        s.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        s.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  s.panelFabrics.push_back(defaultFabric());
  s.panelGrain.emplace_back(0.0, 1.0);
  return s;
}

/// Two such grids side by side in one plane, `gap` m apart, sewn along their facing sides: the thesis's
/// pieces sewn in a plane (§4.5), built without the mesher so its numbers depend on the solver alone.
inline SimSetup twoPanelSetup(int nx, int ny, double spacing, double gap) {
  SimSetup left = gridSetup(nx, ny, spacing, 0.0);
  const SimSetup right = gridSetup(nx, ny, spacing, 0.0);
  const int offset = left.vertexCount();
  const double shift = nx * spacing + gap;
  for (int v = 0; v < right.vertexCount(); ++v) {
    left.flat.push_back(right.flat[v]);
    left.positions.push_back(right.positions[v] + Vec3(shift, 0.0, 0.0));
    left.panelOf.push_back(1);
  }
  for (const Triangle& t : right.triangles) left.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  left.panelFabrics.push_back(defaultFabric());
  left.panelGrain.emplace_back(0.0, 1.0);
  SeamPairing seam;
  seam.name = "middle";
  for (int j = 0; j <= ny; ++j) {
    seam.sideA.push_back(j * (nx + 1) + nx);
    seam.sideB.push_back(offset + j * (nx + 1));
  }
  left.seams.push_back(seam);
  return left;
}

/// A pattern file from patterns/ (or patterns/scenes/) meshed at `edge_mm` and set up for sewing.
inline SimSetup patternSetup(const std::string& relativePath, double edge_mm, PatternDocument* docOut = nullptr,
                             GarmentMesh* meshOut = nullptr) {
  const PatternLoad load = loadPattern(std::string(SEAMSTER_PATTERNS) + "/" + relativePath);
  if (!load.document) return {};
  MeshOptions options;
  options.edgeLength_mm = edge_mm;
  const GarmentMesh mesh = meshPattern(*load.document, options);
  if (docOut) *docOut = *load.document;
  if (meshOut) *meshOut = mesh;
  return makeGarmentSetup(*load.document, mesh);
}

}  // namespace seamster::sim::testing
