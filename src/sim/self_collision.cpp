#include "self_collision.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <tuple>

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

// Squared distance between segments p1q1 and p2q2, ends included: the closest points of Ericson §5.1.9,
// with his cases for an edge of zero length (it can grow an interior before the list is built again).
double segmentGapSquared(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  const Vec3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm();
  double s = 0.0, t = 0.0;
  if (a > 0.0 && e > 0.0)
    std::tie(s, t) = closestSegmentParameters(p1, q1, p2, q2);
  else if (e > 0.0)
    t = std::clamp(d2.dot(r) / e, 0.0, 1.0);
  else if (a > 0.0)
    s = std::clamp(-d1.dot(r) / a, 0.0, 1.0);
  return ((p1 + s * d1) - (p2 + t * d2)).squaredNorm();
}

// An edge as one grid slot lists it, copied next to the others so the pair loop reads them from the cache:
// its box, and that box grown by the reach and widened by the rounding margin of the pass (see apartBothWays).
struct ListedEdge {
  Vec3 lo, hi, wideLo, wideHi;
  std::int64_t cell;
  int edge;
  std::array<int, 2> ends;
};

// Edges i and j surely apart: i's box misses j's box grown by the reach and widened by a margin several times
// any rounding error of that test, so their segments are farther apart than the reach. The test is the same
// whichever comes first, so it needs no edge order. No branch: most pairs are apart.
bool apartBothWays(const ListedEdge& i, const ListedEdge& j) {
  return (i.lo.x() > j.wideHi.x()) | (i.lo.y() > j.wideHi.y()) | (i.lo.z() > j.wideHi.z()) |
         (j.wideLo.x() > i.hi.x()) | (j.wideLo.y() > i.hi.y()) | (j.wideLo.z() > i.hi.z());
}

bool shareAnEnd(const ListedEdge& a, const ListedEdge& b) {
  return (a.ends[0] == b.ends[0]) | (a.ends[0] == b.ends[1]) | (a.ends[1] == b.ends[0]) | (a.ends[1] == b.ends[1]);
}

}  // namespace

SelfCollision::SelfCollision(const SimSetup& setup, const ClothModel& model, double skin)
    : triangles_(setup.triangles),
      vertexPanel_(setup.panelOf),
      thickness_(setup.collision.clothThickness),
      triangleSkin_(skin),
      edgeSkin_(skin) {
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
  nearTriangles_.assign(static_cast<size_t>(model.vertexCount()), {});
  weldRoot_.resize(static_cast<size_t>(model.vertexCount()));
  partners_.assign(static_cast<size_t>(model.vertexCount()), {});
  for (const SeamPair& p : model.seamPairs) {
    partners_[p.a].push_back(p.b);
    partners_[p.b].push_back(p.a);
  }
  for (int i = 0; i < model.springs.structuralEnd; ++i) edges_.push_back({model.springs.a[i], model.springs.b[i]});
  inverseMass_.resize(static_cast<size_t>(model.vertexCount()));
  for (int v = 0; v < model.vertexCount(); ++v) inverseMass_[v] = 1.0 / model.mass[v];
  for (int v : setup.pinned) inverseMass_[v] = 0.0;
}

bool SelfCollision::joined(int a, int b) const {
  if (weldRoot_[a] == weldRoot_[b]) return true;
  const auto& partners = partners_[a];
  return std::find(partners.begin(), partners.end(), b) != partners.end();
}

int SelfCollision::cellOf(double x) const { return static_cast<int>(std::floor(x / cell_)); }

CellBox SelfCollision::cellsCovered(const Vec3& lo, const Vec3& hi) const {
  return {{cellOf(lo.x()), cellOf(lo.y()), cellOf(lo.z())}, {cellOf(hi.x()), cellOf(hi.y()), cellOf(hi.z())}};
}

int SelfCollision::resolve(ClothState& state, const SeamWelds& welds, WorkerPool& pool) {
  for (int v = 0; v < static_cast<int>(weldRoot_.size()); ++v) weldRoot_[v] = welds.root(v);
  ++counts_.passes;
  const int pushed = resolveVertexTriangle(state, pool);
  return pushed + resolveEdgeEdge(state, pool);
}

bool SelfCollision::trianglesWellShaped(const std::vector<Vec3>& x) const {
  // closestOnTriangle's weights inside a triangle are products of dot products over the squared doubled area
  // (edge × altitude)², so they err by about ε ((edge + distance) / altitude)². For an altitude above 10⁻⁴
  // of the longest edge and a vertex a few edges away at most, its point is within 10⁻⁷ edge of the true
  // closest point, far inside the margin of CandidateSkin::holds. A needle could put it anywhere, so a pass
  // that meets one builds the lists as the plain search would meet them, and does not keep them.
  for (const Triangle& t : triangles_) {
    const Vec3 ab = x[t[1]] - x[t[0]], ac = x[t[2]] - x[t[0]], bc = x[t[2]] - x[t[1]];
    const double longest = std::max({ab.squaredNorm(), ac.squaredNorm(), bc.squaredNorm()});
    if (!(ab.cross(ac).squaredNorm() >= 1e-8 * longest * longest)) return false;
  }
  return true;
}

void SelfCollision::findNearTriangles(const ClothState& state, WorkerPool& pool) {
  // Each triangle is listed in the cells its box grown by the reach covers; a vertex looks only in its own
  // cell: a triangle within the reach covers it.
  const double reach = thickness_ + triangleSkin_.skin();
  cellBoxes_.resize(triangles_.size());
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    const Triangle& tri = triangles_[t];
    Vec3 lo = state.x[tri[0]].cwiseMin(state.x[tri[1]]).cwiseMin(state.x[tri[2]]).array() - reach;
    Vec3 hi = state.x[tri[0]].cwiseMax(state.x[tri[1]]).cwiseMax(state.x[tri[2]]).array() + reach;
    cellBoxes_[t] = cellsCovered(lo, hi);
  }
  triangleGrid_.build(cellBoxes_);
  pool.parallelFor(static_cast<int>(state.x.size()), [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      std::vector<int>& near = nearTriangles_[v];
      near.clear();
      const Vec3& p = state.x[v];
      const std::int64_t key = SpatialHash::key(cellOf(p.x()), cellOf(p.y()), cellOf(p.z()));
      for (const SpatialHash::Entry& entry : triangleGrid_.slot(triangleGrid_.slotOf(key))) {
        if (entry.cell != key) continue;
        const int t = entry.item;
        const Triangle& tri = triangles_[t];
        if (!mayTouch_[vertexPanel_[v] * panelCount_ + trianglePanel_[t]]) continue;
        if (joined(v, tri[0]) || joined(v, tri[1]) || joined(v, tri[2])) continue;
        const Vec3 q = closestOnTriangle(p, state.x[tri[0]], state.x[tri[1]], state.x[tri[2]]);
        if ((p - q).norm() < reach) near.push_back(t);
      }
      std::sort(near.begin(), near.end());  // the response meets the triangles in ascending order
    }
  });
}

bool SelfCollision::vertexTooClose(int v, int t, const std::vector<Vec3>& x) const {
  const Triangle& tri = triangles_[t];
  if (joined(v, tri[0]) || joined(v, tri[1]) || joined(v, tri[2])) return false;
  const Vec3& p = x[v];
  const Vec3& a = x[tri[0]];
  const Vec3& b = x[tri[1]];
  const Vec3& c = x[tri[2]];
  if (!((p - closestOnTriangle(p, a, b, c)).norm() < thickness_)) return false;
  // The plain search met the pair only where the triangle's box grown by the thickness covers the
  // vertex's cell: the same test, so a pair at a rounding's distance from a cell face is decided alike.
  const CellBox box = cellsCovered(Vec3(a.cwiseMin(b).cwiseMin(c).array() - thickness_),
                                   Vec3(a.cwiseMax(b).cwiseMax(c).array() + thickness_));
  const std::array<int, 3> cell = {cellOf(p.x()), cellOf(p.y()), cellOf(p.z())};
  for (int k = 0; k < 3; ++k)
    if (cell[k] < box.lo[k] || cell[k] > box.hi[k]) return false;
  return true;
}

int SelfCollision::resolveVertexTriangle(ClothState& state, WorkerPool& pool) {
  const bool wellShaped = trianglesWellShaped(state.x);
  if (!wellShaped || !triangleSkin_.holds(state.x)) {
    findNearTriangles(state, pool);
    triangleSkin_.built(state.x, wellShaped);
    ++counts_.vertexTriangleBuilds;
  }
  const int nv = static_cast<int>(state.x.size());
  // Detection in parallel, one contact list per vertex; the response after, in vertex order, so it is
  // deterministic and every push on a vertex has its reaction on the triangle (momentum is conserved).
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      contacts_[v].clear();
      for (int t : nearTriangles_[v])
        if (vertexTooClose(v, t, state.x)) contacts_[v].push_back(t);
    }
  });
  for (const auto& near : nearTriangles_) counts_.vertexTriangleCandidates += static_cast<long>(near.size());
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

bool SelfCollision::edgeBoxesApart(int e, int f, const std::vector<Vec3>& x) const {
  const Vec3 &p = x[edges_[e][0]], &q = x[edges_[e][1]], &r = x[edges_[f][0]], &u = x[edges_[f][1]];
  const Vec3 lo = p.cwiseMin(q), hi = p.cwiseMax(q);
  const Vec3 grownLo = r.cwiseMin(u).array() - thickness_, grownHi = r.cwiseMax(u).array() + thickness_;
  return (lo.array() > grownHi.array()).any() || (grownLo.array() > hi.array()).any();
}

bool SelfCollision::edgesTooClose(int e, int f, const std::vector<Vec3>& x) const {
  const auto [a0, a1] = edges_[e];
  const auto [b0, b1] = edges_[f];
  if (!mayTouch_[vertexPanel_[a0] * panelCount_ + vertexPanel_[b0]]) return false;
  if (joined(a0, b0) || joined(a0, b1) || joined(a1, b0) || joined(a1, b1)) return false;
  const Vec3 &p = x[a0], &q = x[a1];
  const auto [s, t] = closestSegmentParameters(p, q, x[b0], x[b1]);
  if (s <= 0.0 || s >= 1.0 || t <= 0.0 || t >= 1.0) return false;  // an end: vertex–triangle's case
  const Vec3 gap = (p + s * (q - p)) - (x[b0] + t * (x[b1] - x[b0]));
  return gap.squaredNorm() < thickness_ * thickness_;
}

void SelfCollision::findNearEdges(const ClothState& state, WorkerPool& pool) {
  const int ne = static_cast<int>(edges_.size());
  const double reach = thickness_ + edgeSkin_.skin();
  // The margin of apartBothWays: each rounding in the box test errs by at most 2⁻⁵² of the largest coordinate
  // M (plus the reach); 10⁻¹² M + 1 nm exceeds three of them for any M.
  double largest = reach;
  for (const Vec3& p : state.x) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  const double margin = 1e-9 + 1e-12 * largest;
  // Each edge is listed in the cells its box grown by half the reach (and the margin) covers: two edges
  // within the reach share a cell.
  cellBoxes_.resize(edges_.size());
  edgeLo_.resize(edges_.size());
  edgeHi_.resize(edges_.size());
  for (int e = 0; e < ne; ++e) {
    const Vec3& p = state.x[edges_[e][0]];
    const Vec3& q = state.x[edges_[e][1]];
    edgeLo_[e] = p.cwiseMin(q);
    edgeHi_[e] = p.cwiseMax(q);
    cellBoxes_[e] = cellsCovered(Vec3(edgeLo_[e].array() - (0.5 * reach + margin)),
                                 Vec3(edgeHi_[e].array() + (0.5 * reach + margin)));
  }
  edgeGrid_.build(cellBoxes_);
  // In parallel over the grid's slots, each chunk of slots listing its pairs; they are sorted after. A pair
  // sharing several cells is met only in the first, the low corner of where their grown boxes meet: along
  // every axis the lowest cell of one of the two boxes, so the union of their groups' axes is all three.
  const int slots = edgeGrid_.slotCount();
  chunkContacts_.resize(static_cast<size_t>((slots + WorkerPool::kChunk - 1) / WorkerPool::kChunk));
  pool.parallelFor(slots, [&](int begin, int end) {
    std::vector<std::array<int, 2>>& found = chunkContacts_[static_cast<size_t>(begin / WorkerPool::kChunk)];
    found.clear();
    std::vector<ListedEdge> listed;
    std::vector<size_t> near;
    for (int s = begin; s < end; ++s) {
      const std::span<const SpatialHash::Entry> slot = edgeGrid_.slot(static_cast<size_t>(s));
      if (slot.size() < 2) continue;
      listed.clear();
      for (const SpatialHash::Entry& entry : slot) {
        const int e = entry.item;
        listed.push_back({edgeLo_[e], edgeHi_[e], edgeLo_[e].array() - (reach + margin),
                          edgeHi_[e].array() + (reach + margin), entry.cell, e, edges_[e]});
      }
      near.resize(listed.size());
      std::array<size_t, 9> group;  // group g of the slot is listed[group[g], group[g + 1])
      for (int g = 0; g < 8; ++g)
        group[g] = static_cast<size_t>(edgeGrid_.group(static_cast<size_t>(s), g).data() - slot.data());
      group[8] = slot.size();
      for (int g = 0; g < 8; ++g)
        for (int h = 7 ^ g; h < 8; h = (h + 1) | (7 ^ g)) {  // every group holding the axes g lacks
          if (h < g) continue;                                // that pair of groups was met the other way round
          for (size_t i = group[g]; i < group[g + 1]; ++i) {
            // First, without branching, the pairs that may be near (most are not), then the exact tests.
            size_t n = 0;
            for (size_t j = g == h ? i + 1 : group[h]; j < group[h + 1]; ++j) {
              near[n] = j;
              n += (apartBothWays(listed[i], listed[j]) | shareAnEnd(listed[i], listed[j])) ? 0 : 1;
            }
            for (size_t k = 0; k < n; ++k) {
              const size_t j = near[k];
              if (listed[i].cell != listed[j].cell) continue;
              const auto [a0, a1] = listed[i].ends;
              const auto [b0, b1] = listed[j].ends;
              if (!mayTouch_[vertexPanel_[a0] * panelCount_ + vertexPanel_[b0]]) continue;
              if (joined(a0, b0) || joined(a0, b1) || joined(a1, b0) || joined(a1, b1)) continue;
              const auto& x = state.x;
              if (segmentGapSquared(x[a0], x[a1], x[b0], x[b1]) < reach * reach)
                found.push_back({std::min(listed[i].edge, listed[j].edge), std::max(listed[i].edge, listed[j].edge)});
            }
          }
        }
    }
  });
  nearEdges_.clear();
  for (const auto& found : chunkContacts_) nearEdges_.insert(nearEdges_.end(), found.begin(), found.end());
  std::sort(nearEdges_.begin(), nearEdges_.end());  // the response meets the pairs in ascending order
}

int SelfCollision::resolveEdgeEdge(ClothState& state, WorkerPool& pool) {
  if (!edgeSkin_.holds(state.x)) {
    findNearEdges(state, pool);
    edgeSkin_.built(state.x, true);
    ++counts_.edgeEdgeBuilds;
  }
  // Detection in parallel over the listed pairs, each chunk keeping its contacts in the list's order, so
  // they come out ascending and the result does not depend on the thread count.
  const int listed = static_cast<int>(nearEdges_.size());
  chunkContacts_.resize(static_cast<size_t>((listed + WorkerPool::kChunk - 1) / WorkerPool::kChunk));
  pool.parallelFor(listed, [&](int begin, int end) {
    std::vector<std::array<int, 2>>& found = chunkContacts_[static_cast<size_t>(begin / WorkerPool::kChunk)];
    found.clear();
    for (int i = begin; i < end; ++i) {
      const auto [e, f] = nearEdges_[i];
      if (!edgeBoxesApart(e, f, state.x) && edgesTooClose(e, f, state.x)) found.push_back({e, f});
    }
  });
  counts_.edgeEdgeCandidates += listed;
  edgeContacts_.clear();
  for (const auto& found : chunkContacts_) edgeContacts_.insert(edgeContacts_.end(), found.begin(), found.end());
  int pushed = 0;
  for (const auto [e, f] : edgeContacts_) {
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
  return pushed;
}

}  // namespace seamster::sim
