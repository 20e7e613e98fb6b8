#include "seam_welds.h"

#include <algorithm>
#include <numeric>

namespace seamster::sim {

SeamWelds::SeamWelds(int vertexCount) : parent_(static_cast<size_t>(vertexCount)) {
  std::iota(parent_.begin(), parent_.end(), 0);
}

int SeamWelds::root(int v) const {
  while (parent_[v] != v) v = parent_[v];
  return v;
}

int SeamWelds::snap(const std::vector<SeamPair>& pairs, const std::vector<Vec3>& x, double snapDistance) {
  int added = 0;
  for (const SeamPair& p : pairs) {
    if (!p.weld) continue;
    const int ra = root(p.a), rb = root(p.b);
    if (ra == rb || (x[p.a] - x[p.b]).norm() >= snapDistance) continue;
    parent_[std::max(ra, rb)] = std::min(ra, rb);  // the smaller index roots the group: deterministic
    ++added;
  }
  if (added == 0) return 0;
  std::vector<std::vector<int>> byRoot(parent_.size());
  for (int v = 0; v < static_cast<int>(parent_.size()); ++v) byRoot[root(v)].push_back(v);
  groups_.clear();
  for (auto& g : byRoot)
    if (g.size() > 1) groups_.push_back(std::move(g));
  return added;
}

void SeamWelds::enforce(ClothState& state, const std::vector<double>& mass, const std::vector<char>& pinned) const {
  for (const std::vector<int>& g : groups_) {
    const auto pin = std::find_if(g.begin(), g.end(), [&](int v) { return pinned[v] != 0; });
    Vec3 x = Vec3::Zero(), v = Vec3::Zero();
    if (pin != g.end()) {
      x = state.x[*pin];
    } else {
      double total = 0.0;
      for (int i : g) {
        x += mass[i] * state.x[i];
        v += mass[i] * state.v[i];
        total += mass[i];
      }
      x /= total;
      v /= total;
    }
    for (int i : g) {
      state.x[i] = x;
      state.v[i] = v;
    }
  }
}

}  // namespace seamster::sim
