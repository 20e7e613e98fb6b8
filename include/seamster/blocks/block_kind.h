// The basic blocks by name, as the CLI and the app offer them.
#pragma once

#include <optional>
#include <string>

#include "seamster/body/measurements.h"
#include "seamster/pattern/document.h"

namespace seamster {

enum class BlockKind { Skirt, Bodice, Sleeve, Dress, Trousers };

std::optional<BlockKind> blockKindFromString(const std::string& name);
const char* toString(BlockKind kind);
/// The block of that kind with the default ease of its method.
PatternDocument draftBlock(BlockKind kind, const Measurements& m);

}  // namespace seamster
