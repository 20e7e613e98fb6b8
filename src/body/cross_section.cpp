#include "seamster/body/cross_section.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace seamster {
namespace {

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint64_t>(std::max(a, b));
}

double cross2(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

}  // namespace

std::vector<SectionLoop> planeSection(const TriMesh& mesh, const Vec3& point, const Vec3& normal) {
  std::vector<double> side(mesh.vertices.size());
  for (std::size_t v = 0; v < side.size(); ++v) side[v] = (mesh.vertices[v] - point).dot(normal);
  const auto front = [&](int v) { return side[v] >= 0.0; };

  // Each cut triangle joins the crossing points of its two cut edges; an edge is cut by two triangles
  // of a manifold mesh, so following the links walks each loop.
  struct Crossing {
    Vec3 position;
    int links[2] = {-1, -1};
  };
  std::unordered_map<std::uint64_t, int> crossingOfEdge;
  std::vector<Crossing> crossings;
  const auto crossingAt = [&](int a, int b) {
    const auto [it, inserted] = crossingOfEdge.try_emplace(edgeKey(a, b), static_cast<int>(crossings.size()));
    if (inserted) {
      const double t = side[a] / (side[a] - side[b]);
      crossings.push_back({mesh.vertices[a] + t * (mesh.vertices[b] - mesh.vertices[a])});
    }
    return it->second;
  };
  const auto link = [&](int from, int to) {
    Crossing& c = crossings[from];
    (c.links[0] < 0 ? c.links[0] : c.links[1]) = to;
  };
  for (const Triangle& t : mesh.triangles) {
    int cut[2];
    int count = 0;
    for (int c = 0; c < 3 && count < 2; ++c) {
      const int a = t[c], b = t[(c + 1) % 3];
      if (front(a) != front(b)) cut[count++] = crossingAt(a, b);
    }
    if (count == 2) {
      link(cut[0], cut[1]);
      link(cut[1], cut[0]);
    }
  }
  std::vector<SectionLoop> loops;
  std::vector<char> visited(crossings.size(), 0);
  for (std::size_t start = 0; start < crossings.size(); ++start) {
    if (visited[start]) continue;
    SectionLoop loop;
    int previous = -1;
    int current = static_cast<int>(start);
    while (current >= 0 && !visited[current]) {
      visited[current] = 1;
      loop.push_back(crossings[current].position);
      const Crossing& c = crossings[current];
      const int next = c.links[0] != previous ? c.links[0] : c.links[1];
      previous = current;
      current = next;
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<SectionLoop> transverseSection(const TriMesh& mesh, double height) {
  return planeSection(mesh, Vec3(0, height, 0), Vec3::UnitY());
}

double loopLength(const SectionLoop& loop) {
  double length = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) length += (loop[(i + 1) % loop.size()] - loop[i]).norm();
  return length;
}

double convexHullPerimeter(const SectionLoop& loop, const Vec3& normal) {
  // In-plane coordinates, then Andrew's monotone chain.
  const Vec3 n = normal.normalized();
  const Vec3 u = n.unitOrthogonal();
  const Vec3 w = n.cross(u);
  std::vector<Vec2> points;
  points.reserve(loop.size());
  for (const Vec3& p : loop) points.emplace_back(p.dot(u), p.dot(w));
  std::sort(points.begin(), points.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (points.size() < 3) return 0.0;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  double perimeter = 0.0;
  for (std::size_t i = 0; i + 1 < k; ++i) perimeter += (hull[i + 1] - hull[i]).norm();
  return perimeter;
}

Vec3 loopCentroid(const SectionLoop& loop) {
  Vec3 sum = Vec3::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec3& a = loop[i];
    const Vec3& b = loop[(i + 1) % loop.size()];
    const double length = (b - a).norm();
    sum += 0.5 * length * (a + b);
    total += length;
  }
  return total > 0.0 ? Vec3(sum / total) : (loop.empty() ? Vec3::Zero() : loop.front());
}

double loopMinX(const SectionLoop& loop) {
  double x = std::numeric_limits<double>::max();
  for (const Vec3& p : loop) x = std::min(x, p.x());
  return x;
}

double loopMaxX(const SectionLoop& loop) {
  double x = std::numeric_limits<double>::lowest();
  for (const Vec3& p : loop) x = std::max(x, p.x());
  return x;
}

}  // namespace seamster
