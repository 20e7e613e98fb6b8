// Import of GarmentCode sewing patterns (MIT; the format as described in shared/data/README.md):
// panels with straight, quadratic, cubic and circular-arc edges, 3D placement, and stitches, converted to
// a Seamster pattern document in millimetres. Arcs become cubic Bezier pieces within 0.01 mm.
#pragma once

#include <filesystem>
#include <string>

#include "seamster/io/pattern_json.h"

namespace seamster {

/// Converts GarmentCode specification JSON text. Problems name the panel, edge or stitch they concern
/// (e.g. "/pattern/panels/left_ftorso/edges/3"). The result is validated like any Seamster document.
PatternLoad importGarmentCode(const std::string& text);
PatternLoad importGarmentCodeFile(const std::filesystem::path& path);

/// True when the JSON text looks like a GarmentCode specification (has pattern.panels as an object).
bool looksLikeGarmentCode(const std::string& text);

/// Loads either format: Seamster's own, or GarmentCode (imported on the fly).
PatternLoad loadAnyPattern(const std::filesystem::path& path);

}  // namespace seamster
