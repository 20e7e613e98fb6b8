// A body as every module sees it: a closed triangle mesh in METRES, Y up, facing +Z, feet at y = 0,
// x to the body's left. prepareBody() turns any welded mesh (from a file or a generator) into one,
// checking what cross-sections and the collision field rely on.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "seamster/core/diagnostics.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// Length units a body file may use.
enum class LengthUnit { Millimetre, Centimetre, Decimetre, Metre, Inch };

double metresPerUnit(LengthUnit unit);
std::string_view unitSymbol(LengthUnit unit);  ///< "mm", "cm", "dm", "m", "in"
std::optional<LengthUnit> parseLengthUnit(std::string_view symbol);

/// The unit in which a standing body `height` units tall is between 1.4 m and 2.1 m; these ranges
/// do not overlap for mm, cm, dm, m and inches, so the answer is unique when it exists.
std::optional<LengthUnit> detectLengthUnit(double height);

struct BodyPreparationOptions {
  std::optional<LengthUnit> unit;  ///< nullopt: detect from the height
  bool normaliseAxes = true;       ///< find up and front from the shape (false: trust the file's axes)
};

struct PreparedBody {
  TriMesh mesh;  ///< metres, Y up, facing +Z, feet at y = 0
  LengthUnit unit = LengthUnit::Metre;
  bool unitDetected = false;
};

/// Checks and normalises a body mesh whose coincident vertices are already welded: keeps the largest
/// component (warning), rejects empty, non-manifold or open meshes (error), fixes flipped triangles
/// (warning), scales to metres, turns it upright facing +Z and puts the feet at y = 0 (x and z are
/// not moved, so a body already in the convention keeps its coordinates). Returns nullopt when `diag`
/// got an error.
std::optional<PreparedBody> prepareBody(TriMesh mesh, const BodyPreparationOptions& options, Diagnostics& diag);

}  // namespace seamster
