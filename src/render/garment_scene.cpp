#include "seamster/render/garment_scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>

namespace seamster {

void setGarment(RenderScene& scene, const GarmentMesh& garment, const std::vector<Vec3>& positions_m) {
  scene.garment.vertices = positions_m;
  scene.garment.triangles = garment.triangles;
  scene.garmentPanel = garment.panelOf;
  scene.seamLines.clear();
  const auto polyline = [&](const std::vector<int>& side) {
    std::vector<Vec3> line;
    for (int v : side)
      if (v >= 0 && static_cast<std::size_t>(v) < positions_m.size())
        line.push_back(positions_m[static_cast<std::size_t>(v)]);
    return line;
  };
  for (const SeamMatch& seam : garment.seams) {
    scene.seamLines.push_back(polyline(seam.sideA));
    scene.seamLines.push_back(polyline(seam.sideB));
  }
}

namespace {

struct BoundaryEdge {
  int a, b, panel;
};

/// Edges used by exactly one triangle.
std::vector<BoundaryEdge> boundaryEdges(const TriMesh& mesh, const std::vector<int>& panelOf) {
  std::map<std::pair<int, int>, int> uses;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  std::vector<BoundaryEdge> edges;
  for (const auto& [edge, count] : uses)
    if (count == 1) {
      const int panel =
          static_cast<std::size_t>(edge.first) < panelOf.size() ? panelOf[static_cast<std::size_t>(edge.first)] : 0;
      edges.push_back({edge.first, edge.second, panel});
    }
  return edges;
}

}  // namespace

std::vector<std::vector<Vec3>> sewnEdges(const TriMesh& garment, const std::vector<int>& panelOf, double tolerance_m) {
  const auto valid = [&](const Triangle& t) {
    return std::all_of(t.begin(), t.end(), [&](int v) { return v >= 0 && v < garment.vertexCount(); });
  };
  if (!(tolerance_m > 0.0) || !std::all_of(garment.triangles.begin(), garment.triangles.end(), valid)) return {};
  const std::vector<BoundaryEdge> edges = boundaryEdges(garment, panelOf);
  // Midpoints hashed on a grid of tolerance-sized cells: a sewn partner's midpoint is within the tolerance,
  // so in this cell or a neighbouring one.
  const auto cellOf = [&](const Vec3& p) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p.x() / tolerance_m)),
                                    static_cast<long long>(std::floor(p.y() / tolerance_m)),
                                    static_cast<long long>(std::floor(p.z() / tolerance_m))};
  };
  const auto key = [](long long x, long long y, long long z) {
    return static_cast<std::uint64_t>(x * 73856093LL) ^ static_cast<std::uint64_t>(y * 19349663LL) ^
           static_cast<std::uint64_t>(z * 83492791LL);
  };
  const auto midpoint = [&](const BoundaryEdge& e) { return 0.5 * (garment.vertices[e.a] + garment.vertices[e.b]); };
  std::unordered_multimap<std::uint64_t, std::size_t> grid;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const auto c = cellOf(midpoint(edges[i]));
    grid.emplace(key(c[0], c[1], c[2]), i);
  }
  const auto near = [&](int u, int v) { return (garment.vertices[u] - garment.vertices[v]).norm() <= tolerance_m; };
  std::vector<std::vector<Vec3>> lines;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const BoundaryEdge& e = edges[i];
    const auto c = cellOf(midpoint(e));
    bool sewn = false;
    for (long long dx = -1; dx <= 1 && !sewn; ++dx)
      for (long long dy = -1; dy <= 1 && !sewn; ++dy)
        for (long long dz = -1; dz <= 1 && !sewn; ++dz) {
          const auto [from, to] = grid.equal_range(key(c[0] + dx, c[1] + dy, c[2] + dz));
          for (auto it = from; it != to && !sewn; ++it) {
            const BoundaryEdge& f = edges[it->second];
            // Each pair once: from its lower-numbered edge.
            sewn = it->second > i && f.panel != e.panel &&
                   ((near(e.a, f.a) && near(e.b, f.b)) || (near(e.a, f.b) && near(e.b, f.a)));
          }
        }
    if (sewn) lines.push_back({garment.vertices[e.a], garment.vertices[e.b]});
  }
  return lines;
}

}  // namespace seamster
