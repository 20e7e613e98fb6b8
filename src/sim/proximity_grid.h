// The broad phase's grid for cloth–cloth proximity (self_collision.h): a uniform grid of cubic cells stored
// as a spatial hash, built afresh whenever a candidate list is.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace seamster::sim {

/// The cells of a uniform grid a box covers: integer coordinates lo ≤ (i, j, k) ≤ hi.
struct CellBox {
  std::array<int, 3> lo, hi;
};

/// The broad phase's uniform grid, stored as a spatial hash (Teschner et al. 2003, "Optimized spatial hashing
/// for collision detection of deformable objects"): every item is listed in each cell its box covers. The
/// lists are built by counting sort in time linear in the entries, with no comparison sort. Within a cell the
/// entries are grouped by the axes along which the cell is the lowest the item's box covers (bit a of the
/// group for axis a), and ascending by item within a group; a pair query then visits only the groups that
/// can hold the pair's first shared cell, so no pair is met twice. Cells that hash alike share a slot;
/// every entry records its cell, so a query skips the others.
class SpatialHash {
 public:
  struct Entry {
    std::int64_t cell;  ///< the packed cell coordinates (key)
    int item;
  };
  static std::int64_t key(int i, int j, int k);
  void build(const std::vector<CellBox>& boxes);
  int slotCount() const { return 1 << bits_; }
  std::size_t slotOf(std::int64_t key) const;
  /// Every entry of a slot; entries of several cells may share it.
  std::span<const Entry> slot(std::size_t s) const;
  /// The entries of one group of a slot, items ascending.
  std::span<const Entry> group(std::size_t s, int lowest) const;

 private:
  int bits_ = 0;
  std::vector<int> start_;  ///< #slots × 8 + 1: group g of slot s is [start_[8s + g], start_[8s + g + 1])
  std::vector<int> fill_;   ///< #slots × 8, the next free entry of each group while building
  std::vector<Entry> entries_;
};

}  // namespace seamster::sim
