#include "seamster/mesh/shortest_path.h"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>
#include <utility>

namespace seamster {
namespace {

// Undirected edge graph; an edge seen by one triangle only is a boundary edge.
std::vector<std::vector<std::pair<int, double>>> edgeGraph(const TriMesh& mesh, PathEdges which) {
  std::map<std::pair<int, int>, int> uses;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::vector<std::vector<std::pair<int, double>>> graph(mesh.vertices.size());
  for (const auto& [edge, count] : uses) {
    if (which == PathEdges::Boundary && count != 1) continue;
    const auto [a, b] = edge;
    const double w = (mesh.vertices[static_cast<std::size_t>(a)] - mesh.vertices[static_cast<std::size_t>(b)]).norm();
    graph[static_cast<std::size_t>(a)].push_back({b, w});
    graph[static_cast<std::size_t>(b)].push_back({a, w});
  }
  return graph;
}

std::vector<int> dijkstra(const std::vector<std::vector<std::pair<int, double>>>& graph, int from, int to) {
  const int n = static_cast<int>(graph.size());
  if (from < 0 || to < 0 || from >= n || to >= n) return {};
  std::vector<double> dist(graph.size(), std::numeric_limits<double>::infinity());
  std::vector<int> previous(graph.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  dist[static_cast<std::size_t>(from)] = 0.0;
  open.push({0.0, from});
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(v)]) continue;
    if (v == to) break;
    for (const auto& [w, length] : graph[static_cast<std::size_t>(v)])
      if (d + length < dist[static_cast<std::size_t>(w)]) {
        dist[static_cast<std::size_t>(w)] = d + length;
        previous[static_cast<std::size_t>(w)] = v;
        open.push({d + length, w});
      }
  }
  if (from != to && previous[static_cast<std::size_t>(to)] < 0) return {};
  std::vector<int> path{to};
  while (path.back() != from) path.push_back(previous[static_cast<std::size_t>(path.back())]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

TriMesh planarTriMesh(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles) {
  TriMesh mesh;
  mesh.vertices.reserve(points.size());
  for (const Vec2& p : points) mesh.vertices.emplace_back(p.x(), p.y(), 0.0);
  mesh.triangles = triangles;
  return mesh;
}

std::vector<int> shortestPath(const TriMesh& mesh, int from, int to, PathEdges edges) {
  return dijkstra(edgeGraph(mesh, edges), from, to);
}

std::vector<int> shortestPath(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles, int from,
                              int to, PathEdges edges) {
  return shortestPath(planarTriMesh(points, triangles), from, to, edges);
}

std::vector<int> shortestPathThrough(const TriMesh& mesh, const std::vector<int>& picks, PathEdges edges) {
  if (picks.empty()) return {};
  const auto graph = edgeGraph(mesh, edges);
  std::vector<int> path{picks.front()};
  if (picks.front() < 0 || picks.front() >= mesh.vertexCount()) return {};
  for (std::size_t i = 1; i < picks.size(); ++i) {
    const std::vector<int> leg = dijkstra(graph, picks[i - 1], picks[i]);
    if (leg.empty()) return {};
    path.insert(path.end(), leg.begin() + 1, leg.end());
  }
  return path;
}

std::vector<int> shortestPathThrough(const std::vector<Vec2>& points, const std::vector<Triangle>& triangles,
                                     const std::vector<int>& picks, PathEdges edges) {
  return shortestPathThrough(planarTriMesh(points, triangles), picks, edges);
}

double pathLength(const TriMesh& mesh, const std::vector<int>& path) {
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    sum += (mesh.vertices[static_cast<std::size_t>(path[i])] - mesh.vertices[static_cast<std::size_t>(path[i - 1])]).norm();
  return sum;
}

double pathLength(const std::vector<Vec2>& points, const std::vector<int>& path) {
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    sum += (points[static_cast<std::size_t>(path[i])] - points[static_cast<std::size_t>(path[i - 1])]).norm();
  return sum;
}

}  // namespace seamster
