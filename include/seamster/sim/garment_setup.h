// The one boundary between pattern space and simulation (ARCHITECTURE.md "Units"): a meshed pattern
// (mm, 2D panels, placements) becomes a SimSetup in metres, with each panel's fabric and grain, the seams as
// vertex pairs, the document's obstacles as colliders and the self-collision pairs of panels that can touch.
#pragma once

#include <vector>

#include "seamster/core/diagnostics.h"
#include "seamster/mesh/garment_mesh.h"
#include "seamster/pattern/document.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::sim {

/// Positions from each panel's placement, rest shape from the flat panels, fabrics by name (a panel whose
/// fabric the document does not define gets the default preset, with a warning), grain from the panel's
/// grain line (else the panel's y axis). Settings are left at their defaults for the caller to adjust;
/// colliders hold the document's obstacles only (the caller adds the body).
SimSetup makeGarmentSetup(const PatternDocument& doc, const GarmentMesh& mesh, Diagnostics* diagnostics = nullptr);

/// The scene's obstacles (cylinder, torus, table) as colliders, converted to metres. A table is a capped
/// cylinder whose top face is at the obstacle's centre height and whose thickness is height_mm (20 mm if 0).
std::vector<ColliderPtr> sceneColliders(const Scene& scene);

/// Panel pairs worth testing for cloth–cloth contact: every panel with itself, panels joined by a seam and
/// panels whose start bounding boxes come within `margin` (m) of each other.
std::vector<std::pair<int, int>> touchingPanelPairs(const SimSetup& setup, double margin = 0.05);

}  // namespace seamster::sim
