#include "seamster/body/distance_field.h"

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include "seamster/body/body_topology.h"

namespace seamster {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;
using InsideTest = CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel>;
using Tree = InsideTest::AABB_tree;

// Nodes closer than this many cells to a triangle's bounding box get an exact query. Two cells
// (> √3) makes the eight corners of every cell the surface passes through exact.
constexpr double kExactBandCells = 2.0;
// Empty margin of the grid around the body, so cloth a few centimetres off the skin is inside it.
constexpr double kMarginMetres = 0.03;
constexpr double kDefaultCellsPerHeight = 340.0;
// 2·10⁸ nodes take 2.8 GB while building (14 bytes a node): a 1 mm cell on a whole body.
constexpr double kMaxNodes = 2e8;

Point3 toCgal(const Vec3& p) { return {p.x(), p.y(), p.z()}; }

/// Where on a triangle the closest point lies, which decides the pseudo-normal that gives the sign.
enum class Feature { Face, EdgeAB, EdgeBC, EdgeCA, VertexA, VertexB, VertexC };

/// Closest point on triangle abc to p, with its feature (Ericson, Real-Time Collision Detection §5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, Feature& feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return feature = Feature::VertexA, a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return feature = Feature::VertexB, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return feature = Feature::EdgeAB, Vec3(a + d1 / (d1 - d3) * ab);
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return feature = Feature::VertexC, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return feature = Feature::EdgeCA, Vec3(a + d2 / (d2 - d6) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return feature = Feature::EdgeBC, Vec3(b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
  const double denom = 1.0 / (va + vb + vc);
  feature = Feature::Face;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint64_t>(std::max(a, b));
}

}  // namespace

/// The mesh in CGAL form with its AABB tree, and the angle-weighted pseudo-normals of every face,
/// edge and vertex: (p - c)·n of the closest feature's pseudo-normal has the sign of p's side for a
/// closed manifold mesh (Baerentzen & Aanaes, IEEE TVCG 11(3), 2005).
struct DistanceField::ExactQuery {
  TriMesh mesh;
  SurfaceMesh surface;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<InsideTest> inside;
  std::vector<Vec3> faceNormals;
  std::vector<std::array<Vec3, 3>> edgeNormals;  ///< per triangle: edges ab, bc, ca
  std::vector<Vec3> vertexNormals;

  explicit ExactQuery(const TriMesh& body) : mesh(body) {
    splitPinchedVertices(mesh);  // Surface_mesh accepts 2-manifolds only
    for (const Vec3& p : mesh.vertices) surface.add_vertex(toCgal(p));
    for (const Triangle& t : mesh.triangles) {
      const auto f = surface.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]),
                                      SurfaceMesh::Vertex_index(t[2]));
      if (f == SurfaceMesh::null_face())
        throw std::invalid_argument("distance field: the mesh is not a consistently oriented manifold");
    }
    tree = std::make_unique<Tree>(faces(surface).first, faces(surface).second, surface);
    tree->build();
    tree->accelerate_distance_queries();
    inside = std::make_unique<InsideTest>(*tree);
    computePseudoNormals();
  }

  void computePseudoNormals() {
    const std::size_t nt = mesh.triangles.size();
    faceNormals.resize(nt);
    vertexNormals.assign(mesh.vertices.size(), Vec3::Zero());
    std::unordered_map<std::uint64_t, Vec3> edgeSum;
    edgeSum.reserve(nt * 2);
    for (std::size_t t = 0; t < nt; ++t) {
      const Triangle& tri = mesh.triangles[t];
      const Vec3 n = (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                         .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                         .normalized();
      faceNormals[t] = n;
      for (int c = 0; c < 3; ++c) {
        const Vec3 e1 = (mesh.vertices[tri[(c + 1) % 3]] - mesh.vertices[tri[c]]).normalized();
        const Vec3 e2 = (mesh.vertices[tri[(c + 2) % 3]] - mesh.vertices[tri[c]]).normalized();
        vertexNormals[tri[c]] += std::acos(std::clamp(e1.dot(e2), -1.0, 1.0)) * n;
        // try_emplace with an explicit zero: a default-constructed Eigen vector is uninitialised.
        edgeSum.try_emplace(edgeKey(tri[c], tri[(c + 1) % 3]), Vec3::Zero()).first->second += n;
      }
    }
    edgeNormals.resize(nt);
    for (std::size_t t = 0; t < nt; ++t)
      for (int c = 0; c < 3; ++c)
        edgeNormals[t][c] = edgeSum.at(edgeKey(mesh.triangles[t][c], mesh.triangles[t][(c + 1) % 3]));
  }

  double distanceToTriangle(const Vec3& p, int t) const {
    const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
    Feature feature = Feature::Face;
    return (p - closestOnTriangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]], feature))
        .norm();
  }

  /// Closest point on triangle t, and whether p is inside by the pseudo-normal of that point's
  /// feature (valid when t is a closest triangle of p).
  Vec3 closestOn(const Vec3& p, int t, bool& isInside) const {
    const auto ut = static_cast<std::size_t>(t);
    const Triangle& tri = mesh.triangles[ut];
    Feature feature = Feature::Face;
    const Vec3 c = closestOnTriangle(p, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]], feature);
    const Vec3* normal = &faceNormals[ut];
    switch (feature) {
      case Feature::Face: break;
      case Feature::EdgeAB: normal = &edgeNormals[ut][0]; break;
      case Feature::EdgeBC: normal = &edgeNormals[ut][1]; break;
      case Feature::EdgeCA: normal = &edgeNormals[ut][2]; break;
      case Feature::VertexA: normal = &vertexNormals[tri[0]]; break;
      case Feature::VertexB: normal = &vertexNormals[tri[1]]; break;
      case Feature::VertexC: normal = &vertexNormals[tri[2]]; break;
    }
    isInside = (p - c).dot(*normal) < 0.0;
    return c;
  }

  /// Exact closest point by the AABB tree, with its triangle and side.
  Vec3 closest(const Vec3& p, bool& isInside, int* triangle = nullptr) const {
    const auto [point, face] = tree->closest_point_and_primitive(toCgal(p));
    (void)point;
    const int t = static_cast<int>(face.idx());
    if (triangle) *triangle = t;
    return closestOn(p, t, isInside);
  }
};

double DistanceField::defaultCellSize(const TriMesh& body) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (const Vec3& p : body.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).maxCoeff() / kDefaultCellsPerHeight;
}

DistanceField DistanceField::build(const TriMesh& body, double cellSize) {
  if (body.triangles.empty()) throw std::invalid_argument("distance field: the mesh has no triangles");
  if (!(cellSize >= 0.0)) throw std::invalid_argument("distance field: the cell size must be positive");
  DistanceField field;
  field.cell_ = cellSize > 0.0 ? cellSize : defaultCellSize(body);
  field.exact_ = std::make_shared<const ExactQuery>(body);
  const double h = field.cell_;

  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (const Vec3& p : body.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double margin = std::max(kMarginMetres, (kExactBandCells + 1.0) * h);
  field.origin_ = lo - Vec3::Constant(margin);
  double nodes = 1.0;
  for (int a = 0; a < 3; ++a) nodes *= std::ceil((hi[a] - lo[a] + 2 * margin) / h) + 1;
  if (!(nodes <= kMaxNodes))
    throw std::invalid_argument("distance field: a cell of " + std::to_string(h) + " m needs " +
                                std::to_string(nodes) + " grid nodes (at most " + std::to_string(kMaxNodes) +
                                "); use a larger cell");
  for (int a = 0; a < 3; ++a)
    field.counts_[a] = static_cast<int>(std::ceil((hi[a] - lo[a] + 2 * margin) / h)) + 1;
  const Eigen::Vector3i n = field.counts_;
  const std::size_t total = static_cast<std::size_t>(n.x()) * n.y() * n.z();

  // Per node during the build: the closest triangle found so far, its unsigned distance, the side
  // and whether it is exact (10 bytes a node, freed after the build; the field keeps 4).
  enum Side : std::uint8_t { kUnknown, kOutside, kInside };
  std::vector<int> nearest(total, -1);
  std::vector<float> unsignedDistance(total, std::numeric_limits<float>::max());
  std::vector<std::uint8_t> side(total, kUnknown);
  std::vector<std::uint8_t> exactNode(total, 0);
  const auto node = [&](int i, int j, int k) -> Vec3 { return field.origin_ + h * Vec3(i, j, k); };
  const ExactQuery& exact = *field.exact_;

  // 1. Each triangle offers itself to the nodes of its bounding box grown by the band. A node within
  // the band of the surface lies in the grown box of its closest triangle, so its minimum is exact;
  // this costs a few hundred point-triangle distances per triangle, far less than one AABB tree query
  // per node (bench_body: BM_DistanceFieldBuild).
  const double band = kExactBandCells * h;
  for (int t = 0; t < exact.mesh.triangleCount(); ++t) {
    const Triangle& tri = exact.mesh.triangles[static_cast<std::size_t>(t)];
    const Vec3& a = exact.mesh.vertices[tri[0]];
    const Vec3& b = exact.mesh.vertices[tri[1]];
    const Vec3& c = exact.mesh.vertices[tri[2]];
    const Vec3 tlo = a.cwiseMin(b).cwiseMin(c);
    const Vec3 thi = a.cwiseMax(b).cwiseMax(c);
    Eigen::Vector3i from, to;
    for (int ax = 0; ax < 3; ++ax) {
      from[ax] = std::max(0, static_cast<int>(std::ceil((tlo[ax] - band - field.origin_[ax]) / h)));
      to[ax] = std::min(n[ax] - 1, static_cast<int>(std::floor((thi[ax] + band - field.origin_[ax]) / h)));
    }
    for (int k = from.z(); k <= to.z(); ++k)
      for (int j = from.y(); j <= to.y(); ++j)
        for (int i = from.x(); i <= to.x(); ++i) {
          const std::size_t id = field.index(i, j, k);
          Feature feature = Feature::Face;
          const Vec3 p = node(i, j, k);
          const float d = static_cast<float>((p - closestOnTriangle(p, a, b, c, feature)).norm());
          if (d < unsignedDistance[id]) {
            unsignedDistance[id] = d;
            nearest[id] = t;
          }
        }
  }
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        const std::size_t id = field.index(i, j, k);
        if (nearest[id] < 0 || unsignedDistance[id] > band) continue;
        bool isInside = false;
        exact.closestOn(node(i, j, k), nearest[id], isInside);
        side[id] = isInside ? kInside : kOutside;
        exactNode[id] = 1;
        ++field.exactNodes_;
      }

  // 2. The other nodes try the closest triangles of their neighbours: a forward sweep over the 13
  // neighbours already visited, then a backward sweep over the other 13 (a vector distance transform,
  // Danielsson 1980, carrying triangles rather than points so the distance stays exact to that
  // triangle). These nodes are over two cells (> one cell diagonal) from the surface, so every
  // neighbour is on the same side and passes its side on.
  struct Offset {
    int di, dj, dk;
    std::ptrdiff_t step;  ///< index difference
  };
  std::vector<Offset> earlier;  // the 13 neighbours before a node in raster order
  for (int dk = -1; dk <= 1; ++dk)
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (dk * 9 + dj * 3 + di < 0)
          earlier.push_back({di, dj, dk, (static_cast<std::ptrdiff_t>(dk) * n.y() + dj) * n.x() + di});
  const auto relax = [&](int i, int j, int k, int dir) {
    const std::size_t id = field.index(i, j, k);
    if (exactNode[id]) return;
    const bool interior = i > 0 && j > 0 && k > 0 && i < n.x() - 1 && j < n.y() - 1 && k < n.z() - 1;
    const Vec3 p = node(i, j, k);
    int tried[13];
    int triedCount = 0;
    for (const Offset& o : earlier) {
      if (!interior) {
        const int ni = i + dir * o.di, nj = j + dir * o.dj, nk = k + dir * o.dk;
        if (ni < 0 || nj < 0 || nk < 0 || ni >= n.x() || nj >= n.y() || nk >= n.z()) continue;
      }
      const std::size_t nid = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(id) + dir * o.step);
      if (side[id] == kUnknown) side[id] = side[nid];
      const int t = nearest[nid];
      if (t < 0 || t == nearest[id] || std::find(tried, tried + triedCount, t) != tried + triedCount) continue;
      tried[triedCount++] = t;
      const float d = static_cast<float>(exact.distanceToTriangle(p, t));
      if (d < unsignedDistance[id]) {
        unsignedDistance[id] = d;
        nearest[id] = t;
      }
    }
  };
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) relax(i, j, k, +1);
  for (int k = n.z() - 1; k >= 0; --k)
    for (int j = n.y() - 1; j >= 0; --j)
      for (int i = n.x() - 1; i >= 0; --i) relax(i, j, k, -1);
  // The two sweeps reach every node from the band; a node they missed gets an exact query.
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        const std::size_t id = field.index(i, j, k);
        if (nearest[id] >= 0 && side[id] != kUnknown) continue;
        bool isInside = false;
        unsignedDistance[id] = static_cast<float>((node(i, j, k) - exact.closest(node(i, j, k), isInside)).norm());
        side[id] = isInside ? kInside : kOutside;
      }

  field.values_.resize(total);
  for (std::size_t id = 0; id < total; ++id)
    field.values_[id] = side[id] == kInside ? -unsignedDistance[id] : unsignedDistance[id];
  return field;
}

double DistanceField::interpolate(const Vec3& p, Vec3* grad) const {
  const Vec3 q = (p - origin_) / cell_;
  int base[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    base[a] = std::clamp(static_cast<int>(std::floor(q[a])), 0, counts_[a] - 2);
    f[a] = q[a] - base[a];
  }
  const auto v = [&](int di, int dj, int dk) { return nodeValue(base[0] + di, base[1] + dj, base[2] + dk); };
  const double c00 = v(0, 0, 0) * (1 - f[0]) + v(1, 0, 0) * f[0];
  const double c10 = v(0, 1, 0) * (1 - f[0]) + v(1, 1, 0) * f[0];
  const double c01 = v(0, 0, 1) * (1 - f[0]) + v(1, 0, 1) * f[0];
  const double c11 = v(0, 1, 1) * (1 - f[0]) + v(1, 1, 1) * f[0];
  const double c0 = c00 * (1 - f[1]) + c10 * f[1];
  const double c1 = c01 * (1 - f[1]) + c11 * f[1];
  if (grad) {
    const double dx0 = (v(1, 0, 0) - v(0, 0, 0)) * (1 - f[1]) + (v(1, 1, 0) - v(0, 1, 0)) * f[1];
    const double dx1 = (v(1, 0, 1) - v(0, 0, 1)) * (1 - f[1]) + (v(1, 1, 1) - v(0, 1, 1)) * f[1];
    (*grad)[0] = (dx0 * (1 - f[2]) + dx1 * f[2]) / cell_;
    (*grad)[1] = ((c10 - c00) * (1 - f[2]) + (c11 - c01) * f[2]) / cell_;
    (*grad)[2] = (c1 - c0) / cell_;
  }
  return c0 * (1 - f[2]) + c1 * f[2];
}

double DistanceField::distance(const Vec3& p) const {
  if (!p.allFinite()) return std::numeric_limits<double>::quiet_NaN();  // a diverged particle stays visible
  const Vec3 far = origin_ + cell_ * (counts_ - Eigen::Vector3i::Ones()).cast<double>();
  const Vec3 q = p.cwiseMax(origin_).cwiseMin(far);
  return interpolate(q, nullptr) + (p - q).norm();
}

Vec3 DistanceField::gradient(const Vec3& p) const {
  if (!p.allFinite()) return Vec3::UnitY();
  const Vec3 far = origin_ + cell_ * (counts_ - Eigen::Vector3i::Ones()).cast<double>();
  const Vec3 q = p.cwiseMax(origin_).cwiseMin(far);
  Vec3 g;
  interpolate(q, &g);
  // Outside the box the field is |p - q| + d(q): the clamped components follow the box's normal.
  const Vec3 away = p - q;
  if (away.squaredNorm() > 0.0) {
    for (int a = 0; a < 3; ++a)
      if (away[a] != 0.0) g[a] = 0.0;
    g += away.normalized();
  }
  const double norm = g.norm();
  // On a ridge of the field (the medial axis, far inside) the interpolated gradient can vanish.
  return norm > 1e-12 ? Vec3(g / norm) : Vec3::UnitY();
}

Vec3 DistanceField::closestPoint(const Vec3& p) const { return p - distance(p) * gradient(p); }

double DistanceField::exactDistance(const Vec3& p) const {
  const double d = std::sqrt(exact_->tree->squared_distance(toCgal(p)));
  const CGAL::Bounded_side side = (*exact_->inside)(toCgal(p));
  return side == CGAL::ON_BOUNDED_SIDE ? -d : side == CGAL::ON_BOUNDARY ? 0.0 : d;
}

Vec3 DistanceField::exactClosestPoint(const Vec3& p) const {
  bool isInside = false;
  return exact_->closest(p, isInside);
}

}  // namespace seamster
