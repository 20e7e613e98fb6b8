#include "seamster/mesh/edge_flips.h"

#include <array>
#include <cstdint>
#include <unordered_map>

#include "seamster/geometry/polygon.h"

namespace seamster {
namespace {

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// > 0 when d lies inside the circumcircle of the counter-clockwise triangle (a, b, c).
double inCircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const Vec2 ad = a - d, bd = b - d, cd = c - d;
  return ad.squaredNorm() * (bd.x() * cd.y() - cd.x() * bd.y()) - bd.squaredNorm() * (ad.x() * cd.y() - cd.x() * ad.y()) +
         cd.squaredNorm() * (ad.x() * bd.y() - bd.x() * ad.y());
}

// The vertex of t that is neither a nor b.
int opposite(const Triangle& t, int a, int b) {
  for (int v : t)
    if (v != a && v != b) return v;
  return -1;
}

// True when t holds the directed edge a→b.
bool runs(const Triangle& t, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (t[static_cast<std::size_t>(k)] == a && t[static_cast<std::size_t>((k + 1) % 3)] == b) return true;
  return false;
}

}  // namespace

int flipToDelaunay(const std::vector<Vec2>& points, std::vector<Triangle>& triangles, const std::vector<bool>& fixed) {
  std::unordered_map<std::uint64_t, std::array<int, 2>> sides;  // edge → its (up to) two triangles
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = sides.try_emplace(edgeKey(triangles[t][static_cast<std::size_t>(k)],
                                                   triangles[t][static_cast<std::size_t>((k + 1) % 3)]),
                                           std::array<int, 2>{static_cast<int>(t), -1});
      if (!fresh) it->second[1] = static_cast<int>(t);
    }
  const auto at = [&](int v) -> const Vec2& { return points[static_cast<std::size_t>(v)]; };
  const auto isFixed = [&](int v) { return static_cast<std::size_t>(v) < fixed.size() && fixed[static_cast<std::size_t>(v)]; };
  std::vector<std::pair<int, int>> stack;
  for (const auto& [key, tris] : sides)
    if (tris[1] >= 0) stack.push_back({static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu)});
  int flips = 0;
  while (!stack.empty()) {
    auto [a, b] = stack.back();
    stack.pop_back();
    const auto it = sides.find(edgeKey(a, b));
    if (it == sides.end() || it->second[1] < 0 || (isFixed(a) && isFixed(b))) continue;
    int t1 = it->second[0], t2 = it->second[1];
    if (!runs(triangles[static_cast<std::size_t>(t1)], a, b)) std::swap(t1, t2);
    if (!runs(triangles[static_cast<std::size_t>(t1)], a, b)) std::swap(a, b);  // orient a→b along t1
    const int c = opposite(triangles[static_cast<std::size_t>(t1)], a, b);
    const int d = opposite(triangles[static_cast<std::size_t>(t2)], a, b);
    // Relative tolerance: cocircular quads (a regular grid) are left alone instead of flipped back and forth.
    const double scale = (at(a) - at(b)).squaredNorm();
    if (inCircle(at(a), at(b), at(c), at(d)) <= 1e-9 * scale * scale) continue;
    if (orient2d(at(a), at(d), at(c)) <= 0.0 || orient2d(at(d), at(b), at(c)) <= 0.0) continue;
    triangles[static_cast<std::size_t>(t1)] = {a, d, c};
    triangles[static_cast<std::size_t>(t2)] = {d, b, c};
    sides.erase(it);
    sides[edgeKey(c, d)] = {t1, t2};
    // (c,a) stays with t1 and (d,b) with t2; (b,c) moves from t1 to t2 and (a,d) from t2 to t1.
    for (int& tri : sides[edgeKey(b, c)])
      if (tri == t1) tri = t2;
    for (int& tri : sides[edgeKey(a, d)])
      if (tri == t2) tri = t1;
    stack.insert(stack.end(), {{a, d}, {d, b}, {b, c}, {c, a}});
    ++flips;
  }
  return flips;
}

int flipToDelaunay(GarmentMesh& mesh) {
  std::vector<bool> fixed(mesh.points.size(), false);
  for (const PanelMeshInfo& info : mesh.panels) {
    for (const BoundaryVertex& b : info.boundary) fixed[static_cast<std::size_t>(b.vertex)] = true;
    for (const std::vector<int>& line : info.internalLines)
      for (int v : line) fixed[static_cast<std::size_t>(v)] = true;
  }
  // Panels share no vertex, so flips never mix them and each panel's triangles stay in its own range.
  return flipToDelaunay(mesh.points, mesh.triangles, fixed);
}

}  // namespace seamster
