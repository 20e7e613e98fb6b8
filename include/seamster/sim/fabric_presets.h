// Named fabric presets (cotton shirting, denim, silk, wool suiting, jersey) with the values and sources
// given in docs/fabrics.md. A pattern document names its own fabrics; these fill in when it names none.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "seamster/pattern/fabric.h"

namespace seamster::sim {

/// Every preset, in the order docs/fabrics.md lists them.
const std::vector<Fabric>& fabricPresets();
/// The preset of that name ("cotton-shirting", "denim", "silk", "wool-suiting", "jersey"), if any.
std::optional<Fabric> fabricPreset(const std::string& name);
/// The fabric a panel gets when its document names none: cotton shirting.
const Fabric& defaultFabric();

}  // namespace seamster::sim
