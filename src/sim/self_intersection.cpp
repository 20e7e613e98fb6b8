// Exact self-intersection count of a triangle mesh: CGAL's box intersection for the broad phase and
// do_intersect on Triangle_3 with exact predicates for the narrow phase. CGAL stays inside this file.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include "seamster/sim/garment_measures.h"

namespace seamster::sim {

int countSelfIntersections(const TriMesh& mesh) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Box = CGAL::Box_intersection_d::Box_with_handle_d<double, 3, int, CGAL::Box_intersection_d::ID_EXPLICIT>;
  std::vector<Kernel::Triangle_3> triangles;
  std::vector<Box> boxes;
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    const auto point = [&](int k) {
      const Vec3& p = mesh.vertices[tri[k]];
      return Kernel::Point_3(p.x(), p.y(), p.z());
    };
    triangles.emplace_back(point(0), point(1), point(2));
    boxes.emplace_back(triangles.back().bbox(), t);
  }
  int count = 0;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) {
    const Triangle &ta = mesh.triangles[a.handle()], &tb = mesh.triangles[b.handle()];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (ta[i] == tb[j]) return;  // neighbours touch by construction
    const auto& x = triangles[a.handle()];
    const auto& y = triangles[b.handle()];
    if (!x.is_degenerate() && !y.is_degenerate() && CGAL::do_intersect(x, y)) ++count;
  });
  return count;
}

}  // namespace seamster::sim
