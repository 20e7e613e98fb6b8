// Migrations of older pattern files to the current format version, one step per version, applied in
// order to the raw JSON before it is read. Version 1 is the first format, so the chain is empty today;
// the hook exists so that version 2 arrives with a tested step from 1, never as a breaking change.
#pragma once

#include <nlohmann/json.hpp>

#include "seamster/core/diagnostics.h"

namespace seamster::detail {

/// Brings `j` (at `fromVersion`) up to kPatternFormatVersion in place. Reports an error for versions it
/// does not know: newer files (written by a newer Seamster) are refused, never guessed at.
bool migratePattern(nlohmann::json& j, int fromVersion, Diagnostics& out);

}  // namespace seamster::detail
