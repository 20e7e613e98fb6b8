#include "seamster/mesh/triangulate_panel.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "seamster/geometry/polygon.h"
#include "seamster/mesh/smoothing.h"

namespace seamster {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// Each vertex carries its index in the output (-1 until it gets one), instead of a handle → index map.
struct OutputIndex {
  int value = -1;
};
using VertexBase =
    CGAL::Delaunay_mesh_vertex_base_2<Kernel, CGAL::Triangulation_vertex_base_with_info_2<OutputIndex, Kernel>>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
// The mesher that refines faces only: a Steiner point that would encroach a constrained edge is dropped
// instead of splitting the edge, so the boundary sampling decided by the seams survives refinement.
using Mesher = CGAL::Delaunay_mesher_no_edge_refinement_2<Cdt, Criteria>;
using VertexHandle = Cdt::Vertex_handle;

Cdt::Point toCgal(const Vec2& p) { return {p.x(), p.y()}; }
Vec2 fromCgal(const Cdt::Point& p) { return {p.x(), p.y()}; }

void fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
}

}  // namespace

std::optional<PlanarMesh> triangulatePanel(const std::vector<Vec2>& boundary,
                                           const std::vector<std::vector<Vec2>>& lines,
                                           const TriangulationOptions& options, std::string* error) {
  if (boundary.size() < 3) {
    fail(error, "a region needs at least three boundary points");
    return std::nullopt;
  }
  Cdt cdt;
  PlanarMesh out;
  std::vector<VertexHandle> boundaryHandles;
  try {
    for (const Vec2& p : boundary) {
      VertexHandle v = cdt.insert(toCgal(p));
      if (v->info().value >= 0) {
        fail(error, "two boundary points coincide");
        return std::nullopt;
      }
      v->info().value = static_cast<int>(out.points.size());
      out.points.push_back(p);
      boundaryHandles.push_back(v);
    }
    for (std::size_t i = 0; i < boundaryHandles.size(); ++i)
      cdt.insert_constraint(boundaryHandles[i], boundaryHandles[(i + 1) % boundaryHandles.size()]);
    for (const std::vector<Vec2>& line : lines) {
      std::vector<VertexHandle> handles;
      for (const Vec2& p : line) {
        Cdt::Locate_type type;
        int li = 0;
        Cdt::Face_handle f = cdt.locate(toCgal(p), type, li);
        if (!pointInPolygon(p, boundary)) {
          fail(error, "an internal line leaves the panel");
          return std::nullopt;
        }
        if (type == Cdt::EDGE && f->is_constrained(li)) {
          fail(error, "an internal line touches the outline between two boundary vertices");
          return std::nullopt;
        }
        handles.push_back(cdt.insert(toCgal(p), f));
      }
      for (std::size_t i = 0; i + 1 < handles.size(); ++i) cdt.insert_constraint(handles[i], handles[i + 1]);
      out.lines.emplace_back();
      for (VertexHandle v : handles) {
        if (v->info().value < 0) {
          v->info().value = static_cast<int>(out.points.size());
          out.points.push_back(fromCgal(v->point()));
        }
        out.lines.back().push_back(v->info().value);
      }
    }
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    fail(error, "an internal line crosses the outline or another internal line");
    return std::nullopt;
  }
  if (cdt.number_of_vertices() != out.points.size()) {
    fail(error, "an internal line point coincides with another point");
    return std::nullopt;
  }

  // Shape bound B = sin²(min angle) (CGAL's convention); size bound = the longest edge allowed. A bound of
  // 1.45 h gives a mean interior edge close to h after relaxation (measured in docs/meshing.md).
  const double angle = std::clamp(options.minAngle_deg, 1.0, 30.0) * std::numbers::pi / 180.0;
  Mesher mesher(cdt, Criteria(std::sin(angle) * std::sin(angle), 1.45 * options.edgeLength));
  mesher.refine_mesh();

  const std::size_t constrainedCount = out.points.size();
  // Boundary edges must have survived unsplit: every constrained vertex is one we inserted.
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    if (v->info().value >= 0) continue;
    if (cdt.are_there_incident_constraints(v)) {
      fail(error, "refinement split a constrained edge");
      return std::nullopt;
    }
    v->info().value = static_cast<int>(out.points.size());
    out.points.push_back(fromCgal(v->point()));
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    out.triangles.push_back({f->vertex(0)->info().value, f->vertex(1)->info().value, f->vertex(2)->info().value});
  }
  std::vector<bool> fixed(out.points.size(), false);
  std::fill(fixed.begin(), fixed.begin() + static_cast<std::ptrdiff_t>(constrainedCount), true);
  // Relaxation of the Steiner points: refinement leaves Q ≈ 0.91; five guarded Laplacian passes give ≈ 0.96 in
  // a tenth of the refinement's time (CGAL's Lloyd optimiser reached 0.95 after ten passes at ~30× the cost;
  // docs/meshing.md).
  smoothLaplacian(out.points, out.triangles, fixed, 0.5, options.relaxIterations);
  return out;
}

}  // namespace seamster
