#include "mannequin_mesher.h"

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>

#include <map>

#include "seamster/body/body_topology.h"
#include "seamster/core/units.h"

namespace seamster::mannequin {
namespace {

using Tr = CGAL::Surface_mesh_default_triangulation_3;
using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
using GT = Tr::Geom_traits;
using Point = GT::Point_3;
using FT = GT::FT;

// The shape seen in metres, as CGAL's implicit-surface oracle wants it.
struct ShapeInMetres {
  const BodyShape* shape;
  FT operator()(const Point& p) const {
    return shape->value(Vec3(p.x(), p.y(), p.z()) * units::kMillimetresPerMetre) * units::kMetresPerMillimetre;
  }
};

}  // namespace

TriMesh polygonise(const BodyShape& shape, const Vec3& inside_mm, double facetSize_mm, double facetDistance_mm) {
  Tr tr;
  C2t3 c2t3(tr);
  const Vec3 c = inside_mm * units::kMetresPerMillimetre;
  // The bounding sphere must contain the whole body: 1.3 m round a point at mid-height does for any
  // adult standing under 2.5 m with arms at 45°.
  const double radius = 0.55 * std::max(1.0, 2.0 * c.y()) + 0.3;
  CGAL::Implicit_surface_3<GT, ShapeInMetres> surface(ShapeInMetres{&shape}, GT::Sphere_3(Point(c.x(), c.y(), c.z()), radius * radius),
                                                       1e-6);
  CGAL::Surface_mesh_default_criteria_3<Tr> criteria(30.0, facetSize_mm * units::kMetresPerMillimetre,
                                                     facetDistance_mm * units::kMetresPerMillimetre);
  // The mesher seeds its refinement with random rays drawn from CGAL's thread-local default generator;
  // a fixed seed (restored afterwards) makes a fresh process give the same file for the same sizes.
  // (Within one process a second run may differ by a few vertices: the refinement queue breaks ties
  // by cell address.)
  const CGAL::Random previous = CGAL::get_default_random();
  CGAL::get_default_random() = CGAL::Random(2006);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag());
  CGAL::get_default_random() = previous;

  TriMesh mesh;
  std::map<Tr::Vertex_handle, int> index;
  for (auto v = c2t3.vertices_begin(); v != c2t3.vertices_end(); ++v) {
    index[v] = mesh.vertexCount();
    mesh.vertices.emplace_back(v->point().x(), v->point().y(), v->point().z());
  }
  for (auto f = c2t3.facets_begin(); f != c2t3.facets_end(); ++f) {
    const Tr::Cell_handle cell = f->first;
    const int opposite = f->second;
    Triangle t{};
    int k = 0;
    for (int i = 0; i < 4; ++i)
      if (i != opposite) t[k++] = index.at(cell->vertex(i));
    mesh.triangles.push_back(t);
  }
  // The complex's facets carry no consistent winding: orient them across edges, then outward.
  orientOutward(mesh);
  return mesh;
}

}  // namespace seamster::mannequin
