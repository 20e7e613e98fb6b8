#include "seamster/mesh/smoothing.h"

#include <algorithm>

#include "seamster/geometry/polygon.h"
#include "seamster/mesh/mesh_quality.h"

namespace seamster {
namespace {

Vec3 lift(const Vec2& p) { return {p.x(), p.y(), 0.0}; }
Vec3 lift(const Vec3& p) { return p; }

// Sequential (Gauss–Seidel) Laplacian: each vertex moves towards the mean of its neighbours, and the move is
// kept only when the summed quality q of its incident triangles does not fall (and, in 2D, none of them turns
// clockwise). Only incident triangles change with a move, so the mesh quality Q = mean q never falls.
template <typename Point>
void smoothMesh(std::vector<Point>& points, const std::vector<Triangle>& triangles, const std::vector<bool>& fixed,
                double lambda, int iterations) {
  const std::size_t nv = points.size();
  std::vector<std::vector<int>> neighbours(nv), incident(nv);
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto v = static_cast<std::size_t>(triangles[t][static_cast<std::size_t>(k)]);
      incident[v].push_back(static_cast<int>(t));
      for (int j = 1; j < 3; ++j) neighbours[v].push_back(triangles[t][static_cast<std::size_t>((k + j) % 3)]);
    }
  for (std::vector<int>& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  const auto incidentQuality = [&](std::size_t v, bool& folded) {
    double sum = 0.0;
    for (int t : incident[v]) {
      const Triangle& tri = triangles[static_cast<std::size_t>(t)];
      const Point& a = points[static_cast<std::size_t>(tri[0])];
      const Point& b = points[static_cast<std::size_t>(tri[1])];
      const Point& c = points[static_cast<std::size_t>(tri[2])];
      if constexpr (Point::RowsAtCompileTime == 2)
        if (orient2d(a, b, c) <= 0.0) folded = true;
      sum += triangleQuality(lift(a), lift(b), lift(c));
    }
    return sum;
  };
  for (int it = 0; it < iterations; ++it)
    for (std::size_t v = 0; v < nv; ++v) {
      if ((v < fixed.size() && fixed[v]) || neighbours[v].empty()) continue;
      Point mean = Point::Zero();
      for (int n : neighbours[v]) mean += points[static_cast<std::size_t>(n)];
      mean /= static_cast<double>(neighbours[v].size());
      const Point old = points[v];
      bool folded = false;
      const double before = incidentQuality(v, folded);
      points[v] = old + lambda * (mean - old);
      folded = false;
      const double after = incidentQuality(v, folded);
      if (folded || after < before) points[v] = old;
    }
}

template <typename Point>
void smoothPolyline(std::vector<Point>& points, double lambda, int iterations) {
  if (points.size() < 3) return;
  std::vector<Point> next = points;
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t i = 1; i + 1 < points.size(); ++i)
      next[i] = points[i] + lambda * (0.5 * (points[i - 1] + points[i + 1]) - points[i]);
    points.swap(next);
  }
}

}  // namespace

void smoothLaplacian(std::vector<Vec2>& points, const std::vector<Triangle>& triangles,
                     const std::vector<bool>& fixed, double lambda, int iterations) {
  smoothMesh(points, triangles, fixed, lambda, iterations);
}

void smoothLaplacian(TriMesh& mesh, const std::vector<bool>& fixed, double lambda, int iterations) {
  smoothMesh(mesh.vertices, mesh.triangles, fixed, lambda, iterations);
}

void smoothGarment(GarmentMesh& mesh, double lambda, int iterations) {
  std::vector<bool> fixed(mesh.points.size(), false);
  for (const PanelMeshInfo& info : mesh.panels) {
    for (const BoundaryVertex& b : info.boundary) fixed[static_cast<std::size_t>(b.vertex)] = true;
    for (const std::vector<int>& line : info.internalLines)
      for (int v : line) fixed[static_cast<std::size_t>(v)] = true;
  }
  smoothMesh(mesh.points, mesh.triangles, fixed, lambda, iterations);
}

void smoothCurve(std::vector<Vec3>& points, double lambda, int iterations) {
  smoothPolyline(points, lambda, iterations);
}
void smoothCurve(std::vector<Vec2>& points, double lambda, int iterations) {
  smoothPolyline(points, lambda, iterations);
}

}  // namespace seamster
