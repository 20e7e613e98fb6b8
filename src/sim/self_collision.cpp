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

// Parameters (s, t) of the closest points p1 + s(q1 − p1) and p2 + t(q2 − p2) of two segments (Ericson,
// Real-Time Collision Detection §5.1.9). Parallel segments get s = 0, an end: their proximity is a vertex's.
std::pair<double, double> closestSegmentParameters(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (!(a > 0.0) || !(e > 0.0)) return {0.0, 0.0};  // a degenerate edge has no interior
  const double c = d1.dot(r), b = d1.dot(d2);
  const double denom = a * e - b * b;
  double s = denom > 1e-12 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  return {s, t};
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
  for (int i = 0; i < model.springs.structuralEnd; ++i) edges_.push_back({model.springs.a[i], model.springs.b[i]});
  edgeContacts_.assign(edges_.size(), {});
  inverseMass_.resize(static_cast<size_t>(model.vertexCount()));
  for (int v = 0; v < model.vertexCount(); ++v) inverseMass_[v] = 1.0 / model.mass[v];
  for (int v : setup.pinned) inverseMass_[v] = 0.0;
}

bool SelfCollision::joined(int a, int b, const SeamWelds& welds) const {
  if (welds.root(a) == welds.root(b)) return true;
  const auto& partners = partners_[a];
  return std::find(partners.begin(), partners.end(), b) != partners.end();
}

std::int64_t SelfCollision::cellKey(int i, int j, int k) const {
  // 21 bits per axis: ±1 million cells, far beyond any garment at centimetre cells.
  const auto pack = [](int c) { return static_cast<std::int64_t>(c + (1 << 20)) & ((1 << 21) - 1); };
  return (pack(i) << 42) | (pack(j) << 21) | pack(k);
}

int SelfCollision::resolve(ClothState& state, const SeamWelds& welds, WorkerPool& pool) {
  const int pushed = resolveVertexTriangle(state, welds, pool);
  return pushed + resolveEdgeEdge(state, welds, pool);
}

int SelfCollision::resolveVertexTriangle(ClothState& state, const SeamWelds& welds, WorkerPool& pool) {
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
      for (; it != entries_.end() && it->first == key; ++it) {
        const Triangle& tri = triangles_[it->second];
        if (!mayTouch_[vertexPanel_[v] * panelCount_ + trianglePanel_[it->second]]) continue;
        if (joined(v, tri[0], welds) || joined(v, tri[1], welds) || joined(v, tri[2], welds)) continue;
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

int SelfCollision::resolveEdgeEdge(ClothState& state, const SeamWelds& welds, WorkerPool& pool) {
  const auto cellOf = [&](double x) { return static_cast<int>(std::floor(x / cell_)); };
  const int ne = static_cast<int>(edges_.size());
  // Each edge is hashed into the cells its box grown by the thickness covers; an edge then looks only in
  // the cells its own box covers: a closest point within the thickness lies in one of them.
  edgeEntries_.clear();
  edgeLo_.resize(edges_.size());
  edgeHi_.resize(edges_.size());
  for (int e = 0; e < ne; ++e) {
    const Vec3& p = state.x[edges_[e][0]];
    const Vec3& q = state.x[edges_[e][1]];
    edgeLo_[e] = p.cwiseMin(q);
    edgeHi_[e] = p.cwiseMax(q);
    const Vec3 lo = edgeLo_[e].array() - thickness_, hi = edgeHi_[e].array() + thickness_;
    for (int i = cellOf(lo.x()); i <= cellOf(hi.x()); ++i)
      for (int j = cellOf(lo.y()); j <= cellOf(hi.y()); ++j)
        for (int k = cellOf(lo.z()); k <= cellOf(hi.z()); ++k) edgeEntries_.emplace_back(cellKey(i, j, k), e);
  }
  std::sort(edgeEntries_.begin(), edgeEntries_.end());
  const double thickness2 = thickness_ * thickness_;
  // Detection in parallel, each edge listing the later edges it is too close to; the response after, in edge
  // order, so the result does not depend on the thread count.
  pool.parallelFor(ne, [&](int begin, int end) {
    for (int e = begin; e < end; ++e) {
      std::vector<int>& found = edgeContacts_[e];
      found.clear();
      const auto [a0, a1] = edges_[e];
      const Vec3 &p = state.x[a0], &q = state.x[a1];
      const Vec3 &lo = edgeLo_[e], &hi = edgeHi_[e];
      for (int i = cellOf(lo.x()); i <= cellOf(hi.x()); ++i)
        for (int j = cellOf(lo.y()); j <= cellOf(hi.y()); ++j)
          for (int k = cellOf(lo.z()); k <= cellOf(hi.z()); ++k) {
            const std::int64_t key = cellKey(i, j, k);
            auto it = std::lower_bound(edgeEntries_.begin(), edgeEntries_.end(), std::make_pair(key, e));
            for (; it != edgeEntries_.end() && it->first == key; ++it) {
              const int f = it->second;
              if (f == e) continue;
              // Boxes apart by more than the thickness: too far. A pair sharing several cells is tested only
              // in the cell holding the low corner of where their boxes meet.
              const Vec3 fLo = edgeLo_[f].array() - thickness_, fHi = edgeHi_[f].array() + thickness_;
              if ((lo.array() > fHi.array()).any() || (fLo.array() > hi.array()).any()) continue;
              const Vec3 meet = lo.cwiseMax(fLo);
              if (cellOf(meet.x()) != i || cellOf(meet.y()) != j || cellOf(meet.z()) != k) continue;
              const auto [b0, b1] = edges_[f];
              if (!mayTouch_[vertexPanel_[a0] * panelCount_ + vertexPanel_[b0]]) continue;
              if (joined(a0, b0, welds) || joined(a0, b1, welds) || joined(a1, b0, welds) || joined(a1, b1, welds))
                continue;
              const auto [s, t] = closestSegmentParameters(p, q, state.x[b0], state.x[b1]);
              if (s <= 0.0 || s >= 1.0 || t <= 0.0 || t >= 1.0) continue;  // an end: vertex–triangle's case
              const Vec3 gap = (p + s * (q - p)) - (state.x[b0] + t * (state.x[b1] - state.x[b0]));
              if (gap.squaredNorm() < thickness2) found.push_back(f);
            }
          }
      std::sort(found.begin(), found.end());  // the search starts at edge e in every cell: later edges only
    }
  });
  int pushed = 0;
  for (int e = 0; e < ne; ++e) {
    for (int f : edgeContacts_[e]) {
      const std::array<int, 4> v = {edges_[e][0], edges_[e][1], edges_[f][0], edges_[f][1]};
      const auto [s, t] = closestSegmentParameters(state.x[v[0]], state.x[v[1]], state.x[v[2]], state.x[v[3]]);
      if (s <= 0.0 || s >= 1.0 || t <= 0.0 || t >= 1.0) continue;  // an earlier push moved them apart
      // Closest-point weights: the gap is Σ w_i x_i.
      const std::array<double, 4> w = {1.0 - s, s, -(1.0 - t), -t};
      Vec3 gap = Vec3::Zero();
      for (int i = 0; i < 4; ++i) gap += w[i] * state.x[v[i]];
      const double d = gap.norm();
      if (d >= thickness_) continue;
      // Touching edges have no gap direction: push along their common normal instead.
      Vec3 dir = d > 1e-9 ? gap : Vec3((state.x[v[1]] - state.x[v[0]]).cross(state.x[v[3]] - state.x[v[2]]));
      const double length = dir.norm();
      double weight = 0.0;  // Σ w_i² / m_i: a push λ along dir moves the gap by exactly λ
      for (int i = 0; i < 4; ++i) weight += w[i] * w[i] * inverseMass_[v[i]];
      if (!(length > 0.0) || !std::isfinite(length) || !(weight > 0.0)) continue;
      dir /= length;
      const double push = (thickness_ - d) / weight;
      for (int i = 0; i < 4; ++i) state.x[v[i]] += push * w[i] * inverseMass_[v[i]] * dir;
      Vec3 relative = Vec3::Zero();
      for (int i = 0; i < 4; ++i) relative += w[i] * state.v[v[i]];
      const double approach = relative.dot(dir);
      if (approach < 0.0)
        for (int i = 0; i < 4; ++i) state.v[v[i]] -= approach / weight * w[i] * inverseMass_[v[i]] * dir;
      ++pushed;
    }
  }
  return pushed;
}

}  // namespace seamster::sim
