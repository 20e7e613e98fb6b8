#include "proximity_grid.h"

namespace seamster::sim {

std::int64_t SpatialHash::key(int i, int j, int k) {
  // 21 bits per axis: ±1 million cells, far beyond any garment at centimetre cells.
  const auto pack = [](int c) { return static_cast<std::int64_t>(c + (1 << 20)) & ((1 << 21) - 1); };
  return (pack(i) << 42) | (pack(j) << 21) | pack(k);
}

std::size_t SpatialHash::slotOf(std::int64_t key) const {
  // Fibonacci hashing (Knuth, TAOCP vol. 3 §6.4): the top bits of the key times 2⁶⁴/φ.
  return static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ULL) >> (64 - bits_));
}

void SpatialHash::build(const std::vector<CellBox>& boxes) {
  const auto forEachCell = [](const CellBox& b, const auto& visit) {
    for (int i = b.lo[0]; i <= b.hi[0]; ++i)
      for (int j = b.lo[1]; j <= b.hi[1]; ++j)
        for (int k = b.lo[2]; k <= b.hi[2]; ++k)
          visit(key(i, j, k), (i == b.lo[0] ? 1 : 0) | (j == b.lo[1] ? 2 : 0) | (k == b.lo[2] ? 4 : 0));
  };
  std::size_t total = 0;
  for (const CellBox& b : boxes)
    total += static_cast<std::size_t>(b.hi[0] - b.lo[0] + 1) * static_cast<std::size_t>(b.hi[1] - b.lo[1] + 1) *
             static_cast<std::size_t>(b.hi[2] - b.lo[2] + 1);
  // A slot per four entries: a cell lists a dozen items, so few cells share a slot.
  bits_ = 1;
  while ((std::size_t{4} << bits_) < total) ++bits_;
  const std::size_t groups = std::size_t{8} << bits_;
  start_.assign(groups + 1, 0);
  for (const CellBox& b : boxes)
    forEachCell(b, [&](std::int64_t cell, int lowest) { ++start_[8 * slotOf(cell) + lowest + 1]; });
  for (std::size_t g = 0; g < groups; ++g) start_[g + 1] += start_[g];
  fill_.assign(start_.begin(), start_.end() - 1);
  entries_.resize(total);
  for (int item = 0; item < static_cast<int>(boxes.size()); ++item)
    forEachCell(boxes[item], [&](std::int64_t cell, int lowest) {
      entries_[static_cast<std::size_t>(fill_[8 * slotOf(cell) + lowest]++)] = {cell, item};
    });
}

std::span<const SpatialHash::Entry> SpatialHash::slot(std::size_t s) const {
  return {entries_.data() + start_[8 * s], entries_.data() + start_[8 * s + 8]};
}

std::span<const SpatialHash::Entry> SpatialHash::group(std::size_t s, int lowest) const {
  const std::size_t g = 8 * s + static_cast<std::size_t>(lowest);
  return {entries_.data() + start_[g], entries_.data() + start_[g + 1]};
}

}  // namespace seamster::sim
