#include "seamster/mesh/cut_mesh.h"

#include <map>
#include <numeric>
#include <set>

#include "seamster/mesh/smoothing.h"

namespace seamster {
namespace {

using Edge = std::pair<int, int>;
Edge undirected(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

int findRoot(std::vector<int>& parent, int t) {
  while (parent[static_cast<std::size_t>(t)] != t)
    t = parent[static_cast<std::size_t>(t)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(t)])];
  return t;
}

// The submesh made of the triangles with `keep`, its vertices renumbered in first-use order.
void extract(const TriMesh& mesh, const std::vector<bool>& keep, const std::vector<int>& path, TriMesh& out,
             std::vector<int>& cut, std::vector<int>& origin) {
  std::vector<int> local(mesh.vertices.size(), -1);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!keep[t]) continue;
    Triangle tri = mesh.triangles[t];
    for (int& v : tri) {
      int& l = local[static_cast<std::size_t>(v)];
      if (l < 0) {
        l = static_cast<int>(out.vertices.size());
        out.vertices.push_back(mesh.vertices[static_cast<std::size_t>(v)]);
        origin.push_back(v);
      }
      v = l;
    }
    out.triangles.push_back(tri);
  }
  for (int v : path) cut.push_back(local[static_cast<std::size_t>(v)]);
}

void smoothInside(TriMesh& mesh, int iterations, double lambda) {
  if (iterations <= 0) return;
  std::map<Edge, int> uses;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++uses[undirected(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)])];
  std::vector<bool> fixed(mesh.vertices.size(), false);
  for (const auto& [e, n] : uses)
    if (n == 1) fixed[static_cast<std::size_t>(e.first)] = fixed[static_cast<std::size_t>(e.second)] = true;
  smoothLaplacian(mesh, fixed, lambda, iterations);
}

}  // namespace

std::optional<MeshCut> cutAlongPath(const TriMesh& mesh, const std::vector<int>& path, int smoothIterations,
                                    double lambda, std::string* error) {
  const auto fail = [&](const char* why) -> std::optional<MeshCut> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (path.size() < 2) return fail("a cut needs a path of at least one edge");
  // Which triangle lies left (holds the directed edge a→b, counter-clockwise) and right of each path edge.
  std::map<Edge, int> leftOf, rightOf;
  std::set<Edge> cutEdges;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) cutEdges.insert(undirected(path[i], path[i + 1]));
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][static_cast<std::size_t>(k)], b = mesh.triangles[t][static_cast<std::size_t>((k + 1) % 3)];
      for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        if (a == path[i] && b == path[i + 1]) leftOf[{a, b}] = static_cast<int>(t);
        if (b == path[i] && a == path[i + 1]) rightOf[{b, a}] = static_cast<int>(t);
      }
    }
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (!leftOf.count({path[i], path[i + 1]}) && !rightOf.count({path[i], path[i + 1]}))
      return fail("consecutive path vertices are not joined by a mesh edge");

  // Triangles joined across every edge that is not on the path: the connected pieces after cutting.
  std::vector<int> parent(mesh.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::map<Edge, int> firstUse;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Edge e = undirected(mesh.triangles[t][static_cast<std::size_t>(k)], mesh.triangles[t][static_cast<std::size_t>((k + 1) % 3)]);
      if (cutEdges.count(e)) continue;
      auto [it, inserted] = firstUse.emplace(e, static_cast<int>(t));
      if (!inserted) parent[static_cast<std::size_t>(findRoot(parent, static_cast<int>(t)))] = findRoot(parent, it->second);
    }
  int leftRoot = -1, rightRoot = -1;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Edge e{path[i], path[i + 1]};
    if (leftOf.count(e)) {
      const int r = findRoot(parent, leftOf[e]);
      if (leftRoot >= 0 && r != leftRoot) return fail("the path's left side falls apart into several pieces");
      leftRoot = r;
    }
    if (rightOf.count(e)) {
      const int r = findRoot(parent, rightOf[e]);
      if (rightRoot >= 0 && r != rightRoot) return fail("the path's right side falls apart into several pieces");
      rightRoot = r;
    }
  }
  if (leftRoot < 0 || rightRoot < 0 || leftRoot == rightRoot)
    return fail("the path does not cut the mesh in two (it must run from boundary to boundary)");

  MeshCut cut;
  std::vector<bool> keepLeft(mesh.triangles.size()), keepRight(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const int r = findRoot(parent, static_cast<int>(t));
    keepLeft[t] = r == leftRoot;
    keepRight[t] = r == rightRoot;
  }
  extract(mesh, keepLeft, path, cut.left, cut.leftCut, cut.leftOrigin);
  extract(mesh, keepRight, path, cut.right, cut.rightCut, cut.rightOrigin);
  smoothInside(cut.left, smoothIterations, lambda);
  smoothInside(cut.right, smoothIterations, lambda);
  return cut;
}

}  // namespace seamster
