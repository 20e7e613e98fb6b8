#include "seamster/sim/garment_measures.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

namespace seamster::sim {

TriMesh mergedGarmentMesh(const Solver& solver, const SimFrame& frame, std::vector<int>* vertexMap) {
  const std::vector<int> roots = solver.weldRoot();
  std::vector<int> map(roots.size(), -1);
  TriMesh mesh;
  for (size_t v = 0; v < roots.size(); ++v)
    if (roots[v] == static_cast<int>(v)) {
      map[v] = mesh.vertexCount();
      mesh.vertices.push_back(frame.positions[v]);
    }
  for (size_t v = 0; v < roots.size(); ++v) map[v] = map[roots[v]];
  for (const Triangle& t : solver.setup().triangles) {
    const Triangle m{map[t[0]], map[t[1]], map[t[2]]};
    if (m[0] != m[1] && m[1] != m[2] && m[0] != m[2]) mesh.triangles.push_back(m);
  }
  if (vertexMap) *vertexMap = std::move(map);
  return mesh;
}

GarmentMeasures measureGarment(const Solver& solver, const SimFrame& frame) {
  GarmentMeasures m;
  const SimSetup& s = solver.setup();
  m.seamGapMax = frame.measures.seamGapMax;
  m.seamGapMean = frame.measures.seamGapMean;
  m.openSeamPairs = frame.measures.openSeamPairs;
  for (const SeamPairing& seam : s.seams) {
    OpenSeam open{seam.name, 0, 0.0, Vec3::Zero()};
    for (size_t i = 0; i < seam.sideA.size() && i < seam.sideB.size(); ++i) {
      const Vec3& a = frame.positions[seam.sideA[i]];
      const Vec3& b = frame.positions[seam.sideB[i]];
      const double gap = (a - b).norm();
      if (gap <= s.stop.openGap) continue;
      ++open.openPairs;
      if (gap > open.gapMax) {
        open.gapMax = gap;
        open.widestAt = 0.5 * (a + b);
      }
    }
    if (open.openPairs > 0) m.openSeams.push_back(open);
  }
  for (const Vec3& p : frame.positions) {
    double deepest = 0.0;
    for (const ColliderPtr& c : s.colliders) deepest = std::max(deepest, -c->sample(p).distance);
    if (deepest > 0.0) {
      ++m.penetratingVertices;
      m.penetrationMax = std::max(m.penetrationMax, deepest);
    }
  }
  m.selfIntersections = countSelfIntersections(mergedGarmentMesh(solver, frame));
  std::vector<double> strain;
  for (const Solver::EdgeRest& e : solver.structuralEdges())
    strain.push_back((frame.positions[e.a] - frame.positions[e.b]).norm() / e.rest - 1.0);
  if (!strain.empty()) {
    double sum = 0.0;
    for (double x : strain) sum += x;
    m.strainMean = sum / static_cast<double>(strain.size());
    std::sort(strain.begin(), strain.end());
    m.strainP95 = strain[static_cast<size_t>(std::floor(0.95 * static_cast<double>(strain.size() - 1)))];
    m.strainMax = strain.back();
  }
  return m;
}

double meanSeamDihedral(const Solver& solver, const SimFrame& frame, const SeamPairing& seam) {
  std::vector<int> map;
  const TriMesh mesh = mergedGarmentMesh(solver, frame, &map);
  // Triangles around each merged edge, with their third vertex.
  std::map<std::pair<int, int>, std::vector<int>> opposite;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      opposite[{std::min(a, b), std::max(a, b)}].push_back(t[(k + 2) % 3]);
    }
  double sum = 0.0;
  int count = 0;
  for (size_t i = 0; i + 1 < seam.sideA.size(); ++i) {
    const int a = map[seam.sideA[i]], b = map[seam.sideA[i + 1]];
    const auto it = opposite.find({std::min(a, b), std::max(a, b)});
    if (it == opposite.end() || it->second.size() != 2) continue;
    const Vec3 &pa = mesh.vertices[a], &pb = mesh.vertices[b];
    const Vec3 axis = (pb - pa).normalized();
    auto across = [&](int v) {
      const Vec3 d = mesh.vertices[v] - pa;
      return Vec3(d - d.dot(axis) * axis).normalized();
    };
    sum += std::acos(std::clamp(across(it->second[0]).dot(across(it->second[1])), -1.0, 1.0));
    ++count;
  }
  return count > 0 ? sum / count : M_PI;
}

}  // namespace seamster::sim
