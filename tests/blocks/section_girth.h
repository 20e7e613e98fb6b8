// A reference girth for the mannequin tests: the perimeter of the closed loop in which the plane
// y = h cuts a body mesh round its vertical axis (the thesis §3.2 transverse section). Independent of
// the measuring code under test, so it checks the generator by a second route.
#pragma once

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "seamster/mesh/tri_mesh.h"

namespace seamster::test {

/// Perimeter (same unit as the mesh) of the section loop at height h whose points have the smallest
/// mean |x| (the torso's loop, not an arm's); 0 when the plane misses the body.
inline double sectionGirth(const TriMesh& mesh, double h) {
  using EdgeKey = std::pair<int, int>;
  std::map<EdgeKey, std::vector<EdgeKey>> next;  // section points live on mesh edges
  std::map<EdgeKey, Vec3> point;
  for (const Triangle& t : mesh.triangles) {
    std::vector<EdgeKey> cut;
    for (int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      const double da = mesh.vertices[a].y() - h, db = mesh.vertices[b].y() - h;
      if ((da < 0.0) == (db < 0.0)) continue;
      const EdgeKey k{std::min(a, b), std::max(a, b)};
      point[k] = mesh.vertices[a] + da / (da - db) * (mesh.vertices[b] - mesh.vertices[a]);
      cut.push_back(k);
    }
    if (cut.size() == 2) {
      next[cut[0]].push_back(cut[1]);
      next[cut[1]].push_back(cut[0]);
    }
  }
  std::map<EdgeKey, bool> seen;
  double best = 0.0, bestMeanX = 1e300;
  for (const auto& [start, _] : next) {
    if (seen[start]) continue;
    double length = 0.0, sumX = 0.0;
    int count = 0;
    EdgeKey prev = start, cur = start;
    seen[start] = true;
    for (;;) {
      EdgeKey step = next[cur][0] == prev && next[cur].size() > 1 ? next[cur][1] : next[cur][0];
      if (cur == start && prev != start) break;
      length += (point[step] - point[cur]).norm();
      sumX += std::abs(point[cur].x());
      ++count;
      prev = cur;
      cur = step;
      if (seen[cur] && cur != start) break;
      seen[cur] = true;
      if (cur == start) break;
    }
    if (count > 2 && sumX / count < bestMeanX) {
      bestMeanX = sumX / count;
      best = length;
    }
  }
  return best;
}

}  // namespace seamster::test
