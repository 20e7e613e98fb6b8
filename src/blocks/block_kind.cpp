#include "seamster/blocks/block_kind.h"

#include "seamster/blocks/bodice_block.h"
#include "seamster/blocks/skirt_block.h"
#include "seamster/blocks/sleeve_block.h"
#include "seamster/blocks/trousers_block.h"

namespace seamster {

namespace {
constexpr struct {
  BlockKind kind;
  const char* name;
} kNames[] = {{BlockKind::Skirt, "skirt"},
              {BlockKind::Bodice, "bodice"},
              {BlockKind::Sleeve, "sleeve"},
              {BlockKind::Dress, "dress"},
              {BlockKind::Trousers, "trousers"}};
}  // namespace

std::optional<BlockKind> blockKindFromString(const std::string& name) {
  for (const auto& n : kNames)
    if (name == n.name) return n.kind;
  return std::nullopt;
}

const char* toString(BlockKind kind) {
  for (const auto& n : kNames)
    if (kind == n.kind) return n.name;
  return "?";
}

PatternDocument draftBlock(BlockKind kind, const Measurements& m) {
  switch (kind) {
    case BlockKind::Skirt: return draftSkirtBlock(m);
    case BlockKind::Bodice: return draftBodiceBlock(m);
    case BlockKind::Sleeve: return draftSleeveBlock(m);
    case BlockKind::Dress: return draftDressBlock(m);
    case BlockKind::Trousers: return draftTrousersBlock(m);
  }
  return {};
}

}  // namespace seamster
