#include "seamster/body/body_topology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <vector>

namespace seamster {
namespace {

struct HalfEdge {
  std::uint64_t key;  ///< unordered vertex pair
  int triangle;
  bool forward;  ///< runs from the smaller vertex index to the larger
};

std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

/// All half-edges sorted by edge, so the triangles sharing an edge are adjacent in the list.
std::vector<HalfEdge> sortedHalfEdges(const TriMesh& mesh) {
  std::vector<HalfEdge> halfEdges;
  halfEdges.reserve(mesh.triangles.size() * 3);
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.triangles[t][c];
      const int b = mesh.triangles[t][(c + 1) % 3];
      halfEdges.push_back({edgeKey(a, b), t, a < b});
    }
  std::sort(halfEdges.begin(), halfEdges.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });
  return halfEdges;
}

Vec3 edgeMidpoint(const TriMesh& mesh, std::uint64_t key) {
  const auto a = static_cast<std::size_t>(key >> 32);
  const auto b = static_cast<std::size_t>(key & 0xffffffffu);
  return 0.5 * (mesh.vertices[a] + mesh.vertices[b]);
}

int findRoot(std::vector<int>& parent, int v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

Vec3 triangleNormalTimesTwo(const TriMesh& mesh, const Triangle& t) {
  const Vec3& a = mesh.vertices[t[0]];
  return (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
}

/// Drops unreferenced vertices and renumbers the triangles.
void compactVertices(TriMesh& mesh) {
  std::vector<int> newIndex(mesh.vertices.size(), -1);
  std::vector<Vec3> kept;
  for (Triangle& t : mesh.triangles)
    for (int& v : t) {
      if (newIndex[v] < 0) {
        newIndex[v] = static_cast<int>(kept.size());
        kept.push_back(mesh.vertices[v]);
      }
      v = newIndex[v];
    }
  mesh.vertices = std::move(kept);
}

}  // namespace

EdgeTopology edgeTopology(const TriMesh& mesh) {
  EdgeTopology topo;
  const std::vector<HalfEdge> halfEdges = sortedHalfEdges(mesh);
  // Boundary vertices and their boundary neighbours, to count the loops (holes).
  std::unordered_map<int, std::vector<int>> boundaryNeighbours;
  for (std::size_t i = 0; i < halfEdges.size();) {
    std::size_t j = i;
    while (j < halfEdges.size() && halfEdges[j].key == halfEdges[i].key) ++j;
    const std::size_t uses = j - i;
    if (uses == 1) {
      if (topo.boundaryEdges++ == 0) topo.firstBoundaryPoint = edgeMidpoint(mesh, halfEdges[i].key);
      const int a = static_cast<int>(halfEdges[i].key >> 32);
      const int b = static_cast<int>(halfEdges[i].key & 0xffffffffu);
      boundaryNeighbours[a].push_back(b);
      boundaryNeighbours[b].push_back(a);
    } else if (uses > 2) {
      if (topo.nonManifoldEdges++ == 0) topo.firstNonManifoldPoint = edgeMidpoint(mesh, halfEdges[i].key);
    }
    i = j;
  }
  // Each connected set of boundary edges is one hole.
  std::unordered_map<int, bool> visited;
  for (const auto& [start, unused] : boundaryNeighbours) {
    if (visited[start]) continue;
    ++topo.holes;
    std::vector<int> stack{start};
    visited[start] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : boundaryNeighbours[v])
        if (!visited[w]) {
          visited[w] = true;
          stack.push_back(w);
        }
    }
  }
  return topo;
}

int removeDegenerateTriangles(TriMesh& mesh) {
  const std::size_t before = mesh.triangles.size();
  std::erase_if(mesh.triangles, [&](const Triangle& t) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || triangleNormalTimesTwo(mesh, t).squaredNorm() == 0.0;
  });
  compactVertices(mesh);
  return static_cast<int>(before - mesh.triangles.size());
}

int keepLargestComponent(TriMesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const Triangle& t : mesh.triangles)
    for (int c = 1; c < 3; ++c) {
      const int ra = findRoot(parent, t[0]);
      const int rb = findRoot(parent, t[c]);
      if (ra != rb) parent[rb] = ra;
    }
  std::unordered_map<int, double> areaByRoot;
  for (const Triangle& t : mesh.triangles)
    areaByRoot[findRoot(parent, t[0])] += 0.5 * triangleNormalTimesTwo(mesh, t).norm();
  if (areaByRoot.size() <= 1) return static_cast<int>(areaByRoot.size());
  const auto largest = std::max_element(areaByRoot.begin(), areaByRoot.end(),
                                        [](const auto& x, const auto& y) { return x.second < y.second; });
  const int keep = largest->first;
  std::erase_if(mesh.triangles, [&](const Triangle& t) { return findRoot(parent, t[0]) != keep; });
  compactVertices(mesh);
  return static_cast<int>(areaByRoot.size());
}

int splitPinchedVertices(TriMesh& mesh) {
  std::vector<std::vector<int>> incident(mesh.vertices.size());
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int v : mesh.triangles[t]) incident[v].push_back(t);
  int added = 0;
  for (std::size_t v = 0; v < incident.size(); ++v) {
    const std::vector<int>& fan = incident[v];
    if (fan.size() < 2) continue;
    // Triangles around v are in one fan when linked by edges (v, w): union them by the shared w.
    std::vector<int> parent(fan.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::unordered_map<int, int> firstByOther;
    for (std::size_t f = 0; f < fan.size(); ++f)
      for (int w : mesh.triangles[fan[f]]) {
        if (w == static_cast<int>(v)) continue;
        const auto [it, inserted] = firstByOther.try_emplace(w, static_cast<int>(f));
        if (!inserted) parent[findRoot(parent, static_cast<int>(f))] = findRoot(parent, it->second);
      }
    std::unordered_map<int, int> copyByRoot;
    const int firstRoot = findRoot(parent, 0);
    for (std::size_t f = 0; f < fan.size(); ++f) {
      const int root = findRoot(parent, static_cast<int>(f));
      if (root == firstRoot) continue;
      auto [it, inserted] = copyByRoot.try_emplace(root, mesh.vertexCount());
      if (inserted) {
        mesh.vertices.push_back(mesh.vertices[v]);
        ++added;
      }
      for (int& corner : mesh.triangles[fan[f]])
        if (corner == static_cast<int>(v)) corner = it->second;
    }
  }
  return added;
}

double signedVolume(const TriMesh& mesh) {
  // Divergence theorem: the sum of signed tetrahedra from the origin to each triangle.
  double sixV = 0.0;
  for (const Triangle& t : mesh.triangles)
    sixV += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return sixV / 6.0;
}

double surfaceArea(const TriMesh& mesh) {
  double area = 0.0;
  for (const Triangle& t : mesh.triangles) area += 0.5 * triangleNormalTimesTwo(mesh, t).norm();
  return area;
}

int orientOutward(TriMesh& mesh) {
  const std::vector<HalfEdge> halfEdges = sortedHalfEdges(mesh);
  // Neighbours across manifold edges, with whether the two triangles traverse the edge the same way
  // (which means one of them is flipped relative to the other).
  std::vector<std::vector<std::pair<int, bool>>> neighbours(mesh.triangles.size());
  for (std::size_t i = 0; i + 1 < halfEdges.size(); ++i) {
    const HalfEdge& x = halfEdges[i];
    const HalfEdge& y = halfEdges[i + 1];
    if (x.key != y.key || (i + 2 < halfEdges.size() && halfEdges[i + 2].key == x.key) ||
        (i > 0 && halfEdges[i - 1].key == x.key))
      continue;
    const bool sameDirection = x.forward == y.forward;
    neighbours[x.triangle].push_back({y.triangle, sameDirection});
    neighbours[y.triangle].push_back({x.triangle, sameDirection});
  }
  std::vector<int> flip(mesh.triangles.size(), -1);  // -1 unvisited, 0 keep, 1 flip
  int flipped = 0;
  for (std::size_t seed = 0; seed < mesh.triangles.size(); ++seed) {
    if (flip[seed] >= 0) continue;
    // Orient one component relative to its seed, then make it outward as a whole.
    std::vector<int> component;
    std::queue<int> queue;
    flip[seed] = 0;
    queue.push(static_cast<int>(seed));
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop();
      component.push_back(t);
      for (const auto& [n, sameDirection] : neighbours[t]) {
        const int wanted = sameDirection ? 1 - flip[t] : flip[t];
        if (flip[n] < 0) {
          flip[n] = wanted;
          queue.push(n);
        } else if (flip[n] != wanted) {
          return -1;
        }
      }
    }
    double sixV = 0.0;
    for (int t : component) {
      const Triangle& tri = mesh.triangles[t];
      const double v = mesh.vertices[tri[0]].dot(mesh.vertices[tri[1]].cross(mesh.vertices[tri[2]]));
      sixV += flip[t] ? -v : v;
    }
    if (sixV < 0.0)
      for (int t : component) flip[t] = 1 - flip[t];
    for (int t : component)
      if (flip[t]) {
        std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
        ++flipped;
      }
  }
  return flipped;
}

}  // namespace seamster
