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

// Barycentric coordinates of q (a point of triangle a, b, c); equal thirds for a degenerate triangle.
Vec3 barycentric(const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 v0 = b - a, v1 = c - a, v2 = q - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double denom = d00 * d11 - d01 * d01;
  if (!(std::abs(denom) > 1e-30)) return Vec3::Constant(1.0 / 3.0);
  const double y = (d11 * d20 - d01 * d21) / denom, z = (d00 * d21 - d01 * d20) / denom;
  return Vec3(1.0 - y - z, y, z);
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
  contacts_.assign(static_cast<size_t>(model.vertexCount()), {});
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
  // Detection in parallel, one contact list per vertex; the response after, in vertex order, so it is
  // deterministic and every push on a vertex has its reaction on the triangle (momentum is conserved).
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      contacts_[v].clear();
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
        const double d = (p - q).norm();
        if (d < thickness_) contacts_[v].push_back(it->second);
      }
    }
  });
  int pushed = 0;
  for (int v = 0; v < nv; ++v) {
    for (int t : contacts_[v]) {
      const Triangle& tri = triangles_[t];
      const Vec3& a = state.x[tri[0]];
      const Vec3& b = state.x[tri[1]];
      const Vec3& c = state.x[tri[2]];
      const Vec3 q = closestOnTriangle(state.x[v], a, b, c);
      const Vec3 away = state.x[v] - q;
      const double d = away.norm();
      if (d >= thickness_) continue;  // an earlier push this pass already separated them
      const Vec3 normal = (b - a).cross(c - a);
      const Vec3 dir = d > 1e-9 ? Vec3(away / d) : Vec3(normal.normalized());
      if (!dir.allFinite()) continue;
      const Vec3 w = barycentric(q, a, b, c);
      const double push = 0.5 * (thickness_ - d);
      state.x[v] += push * dir;
      for (int k = 0; k < 3; ++k) state.x[tri[k]] -= push * w[k] * dir;
      const Vec3 relative = state.v[v] - (w[0] * state.v[tri[0]] + w[1] * state.v[tri[1]] + w[2] * state.v[tri[2]]);
      const double approach = relative.dot(dir);
      if (approach < 0.0) {
        state.v[v] -= 0.5 * approach * dir;
        for (int k = 0; k < 3; ++k) state.v[tri[k]] += 0.5 * approach * w[k] * dir;
      }
      ++pushed;
    }
  }
  return pushed;
}

}  // namespace seamster::sim
