#include "self_collision.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace seamster::sim {
namespace {

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection §5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

SelfCollision::SelfCollision(const SimSetup& setup, const ClothModel& model)
    : triangles_(setup.triangles), vertexPanel_(setup.panelOf), thickness_(setup.collision.clothThickness) {
  panelCount_ = static_cast<int>(setup.panelFabrics.size());
  mayTouch_.assign(static_cast<size_t>(panelCount_ * panelCount_), setup.touchingPanels.empty() ? 1 : 0);
  for (const auto& [p, q] : setup.touchingPanels) {
    mayTouch_[p * panelCount_ + q] = 1;
    mayTouch_[q * panelCount_ + p] = 1;
  }
  for (const Triangle& t : triangles_) trianglePanel_.push_back(setup.panelOf[t[0]]);
  double edge = 0.0;
  for (int i = 0; i < model.springs.structuralEnd; ++i) edge += model.springs.params[i].rest;
  edge = model.springs.structuralEnd > 0 ? edge / model.springs.structuralEnd : thickness_;
  cell_ = std::max(edge, 2.0 * thickness_);
  correction_.assign(static_cast<size_t>(model.vertexCount()), Vec3::Zero());
  partners_.assign(static_cast<size_t>(model.vertexCount()), {});
  for (const SeamPair& p : model.seamPairs) {
    partners_[p.a].push_back(p.b);
    partners_[p.b].push_back(p.a);
  }
}

std::int64_t SelfCollision::cellKey(int i, int j, int k) const {
  // 21 bits per axis: ±1 million cells, far beyond any garment at centimetre cells.
  const auto pack = [](int c) { return static_cast<std::int64_t>(c + (1 << 20)) & ((1 << 21) - 1); };
  return (pack(i) << 42) | (pack(j) << 21) | pack(k);
}

int SelfCollision::resolve(ClothState& state, const SeamWelds& welds, WorkerPool& pool) {
  const auto cellOf = [&](double x) { return static_cast<int>(std::floor(x / cell_)); };
  entries_.clear();
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const Triangle& tri = triangles_[t];
    Vec3 lo = state.x[tri[0]].cwiseMin(state.x[tri[1]]).cwiseMin(state.x[tri[2]]).array() - thickness_;
    Vec3 hi = state.x[tri[0]].cwiseMax(state.x[tri[1]]).cwiseMax(state.x[tri[2]]).array() + thickness_;
    for (int i = cellOf(lo.x()); i <= cellOf(hi.x()); ++i)
      for (int j = cellOf(lo.y()); j <= cellOf(hi.y()); ++j)
        for (int k = cellOf(lo.z()); k <= cellOf(hi.z()); ++k) entries_.emplace_back(cellKey(i, j, k), t);
  }
  std::sort(entries_.begin(), entries_.end());
  const int nv = static_cast<int>(state.x.size());
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      correction_[v].setZero();
      const Vec3& p = state.x[v];
      const std::int64_t key = cellKey(cellOf(p.x()), cellOf(p.y()), cellOf(p.z()));
      auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(key, -1));
      const int rootV = welds.root(v);
      for (; it != entries_.end() && it->first == key; ++it) {
        const Triangle& tri = triangles_[it->second];
        if (!mayTouch_[vertexPanel_[v] * panelCount_ + trianglePanel_[it->second]]) continue;
        if (welds.root(tri[0]) == rootV || welds.root(tri[1]) == rootV || welds.root(tri[2]) == rootV) continue;
        const auto& partners = partners_[v];
        if (std::any_of(partners.begin(), partners.end(),
                        [&](int q) { return q == tri[0] || q == tri[1] || q == tri[2]; }))
          continue;
        const Vec3& a = state.x[tri[0]];
        const Vec3& b = state.x[tri[1]];
        const Vec3& c = state.x[tri[2]];
        const Vec3 q = closestOnTriangle(p, a, b, c);
        const Vec3 away = p - q;
        const double d = away.norm();
        if (d >= thickness_) continue;
        Vec3 dir = d > 1e-9 ? Vec3(away / d) : Vec3((b - a).cross(c - a).normalized());
        if (!dir.allFinite()) continue;
        correction_[v] += 0.5 * (thickness_ - d) * dir;
      }
    }
  });
  int pushed = 0;
  for (int v = 0; v < nv; ++v) {
    const double len = correction_[v].norm();
    if (len <= 0.0) continue;
    ++pushed;
    const Vec3 dir = correction_[v] / len;
    state.x[v] += correction_[v];
    const double approach = state.v[v].dot(dir);
    if (approach < 0.0) state.v[v] -= approach * dir;
  }
  return pushed;
}

}  // namespace seamster::sim
