#include "seam_welds.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

void SeamWelds::tighten(const std::vector<SeamPair>& pairs, const std::vector<Vec3>& x, double rate, double reach) {
  gapLimit_.resize(pairs.size(), std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < pairs.size(); ++i) {
    const SeamPair& p = pairs[i];
    if (!p.weld || welded(p.a, p.b)) continue;
    if (std::isfinite(gapLimit_[i])) {
      gapLimit_[i] = std::max(0.0, gapLimit_[i] - rate);
    } else {
      const double gap = (x[p.a] - x[p.b]).norm();
      if (gap < reach) gapLimit_[i] = gap;
    }
  }
}

void SeamWelds::holdZipped(const std::vector<SeamPair>& pairs, ClothState& state, const std::vector<double>& mass,
                           const std::vector<char>& pinned) const {
  for (size_t i = 0; i < gapLimit_.size(); ++i) {
    const SeamPair& p = pairs[i];
    if (!std::isfinite(gapLimit_[i]) || welded(p.a, p.b)) continue;
    const Vec3 d = state.x[p.b] - state.x[p.a];
    const double gap = d.norm();
    if (gap <= gapLimit_[i]) continue;
    const double wa = pinned[p.a] ? 0.0 : 1.0 / mass[p.a], wb = pinned[p.b] ? 0.0 : 1.0 / mass[p.b];
    if (wa + wb <= 0.0) continue;
    const Vec3 n = d / gap;
    const double close = gap - gapLimit_[i];
    state.x[p.a] += wa / (wa + wb) * close * n;
    state.x[p.b] -= wb / (wa + wb) * close * n;
    const double opening = (state.v[p.b] - state.v[p.a]).dot(n);
    if (opening > 0.0) {
      state.v[p.a] += wa / (wa + wb) * opening * n;
      state.v[p.b] -= wb / (wa + wb) * opening * n;
    }
  }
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
