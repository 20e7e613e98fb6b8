#include "seamster/mesh/subdivision.h"

#include <cstdint>
#include <unordered_map>

#include "seamster/pattern/panel_geometry.h"

namespace seamster {
namespace {

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

bool splitsEdges(SubdivisionScheme s) { return s != SubdivisionScheme::VertexInsertion1to3; }
bool insertsCentroids(SubdivisionScheme s) { return s != SubdivisionScheme::EdgeSplit1to4; }

// Subdivides one connected piece given in local indices. New points are appended to `points`; the edge
// midpoints are remembered so seams and lines can look them up.
template <typename Point>
struct Refinement {
  std::vector<Point> points;
  std::vector<Triangle> triangles;
  std::unordered_map<std::uint64_t, int> midpoint;

  int midpointOf(int a, int b) const { return midpoint.at(edgeKey(a, b)); }
};

template <typename Point>
Refinement<Point> refine(std::vector<Point> points, const std::vector<Triangle>& triangles, SubdivisionScheme scheme) {
  Refinement<Point> r;
  r.points = std::move(points);
  const auto at = [&](int v) -> const Point& { return r.points[static_cast<std::size_t>(v)]; };
  if (splitsEdges(scheme))
    for (const Triangle& t : triangles)
      for (int k = 0; k < 3; ++k) {
        const int a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
        if (r.midpoint.emplace(edgeKey(a, b), static_cast<int>(r.points.size())).second)
          r.points.push_back(0.5 * (at(a) + at(b)));
      }
  for (const Triangle& t : triangles) {
    const int a = t[0], b = t[1], c = t[2];
    int g = -1;
    if (insertsCentroids(scheme)) {
      g = static_cast<int>(r.points.size());
      r.points.push_back((at(a) + at(b) + at(c)) / 3.0);
    }
    switch (scheme) {
      case SubdivisionScheme::EdgeSplit1to4: {
        const int ab = r.midpointOf(a, b), bc = r.midpointOf(b, c), ca = r.midpointOf(c, a);
        r.triangles.insert(r.triangles.end(), {{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}});
        break;
      }
      case SubdivisionScheme::VertexInsertion1to3:
        r.triangles.insert(r.triangles.end(), {{a, b, g}, {b, c, g}, {c, a, g}});
        break;
      case SubdivisionScheme::Hybrid1to6: {
        const int ab = r.midpointOf(a, b), bc = r.midpointOf(b, c), ca = r.midpointOf(c, a);
        r.triangles.insert(r.triangles.end(), {{a, ab, g}, {ab, b, g}, {b, bc, g}, {bc, c, g}, {c, ca, g}, {ca, a, g}});
        break;
      }
    }
  }
  return r;
}

// Inserts the edge midpoint between consecutive vertices of an open chain (local indices).
template <typename Point>
std::vector<int> refineChain(const std::vector<int>& chain, const Refinement<Point>& r) {
  std::vector<int> out;
  for (std::size_t i = 0; i < chain.size(); ++i) {
    out.push_back(chain[i]);
    if (i + 1 < chain.size()) out.push_back(r.midpointOf(chain[i], chain[i + 1]));
  }
  return out;
}

}  // namespace

const char* toString(SubdivisionScheme scheme) {
  switch (scheme) {
    case SubdivisionScheme::EdgeSplit1to4: return "1to4";
    case SubdivisionScheme::VertexInsertion1to3: return "1to3";
    case SubdivisionScheme::Hybrid1to6: return "1to6";
  }
  return "?";
}

std::optional<SubdivisionScheme> subdivisionSchemeFromString(const std::string& s) {
  for (SubdivisionScheme k : {SubdivisionScheme::EdgeSplit1to4, SubdivisionScheme::VertexInsertion1to3,
                              SubdivisionScheme::Hybrid1to6})
    if (s == toString(k)) return k;
  return std::nullopt;
}

TriMesh subdivide(const TriMesh& mesh, SubdivisionScheme scheme) {
  Refinement<Vec3> r = refine(mesh.vertices, mesh.triangles, scheme);
  return {std::move(r.points), std::move(r.triangles)};
}

GarmentMesh subdivide(const GarmentMesh& mesh, SubdivisionScheme scheme, const PatternDocument* doc) {
  GarmentMesh out;
  out.seams = mesh.seams;
  // Old global index → new global index, and per panel the refinement (to find edge midpoints).
  std::vector<int> renumber(mesh.points.size(), -1);
  std::vector<Refinement<Vec2>> pieces;
  std::vector<int> newFirst;
  for (const PanelMeshInfo& info : mesh.panels) {
    const auto first = static_cast<std::ptrdiff_t>(info.firstVertex);
    std::vector<Vec2> local(mesh.points.begin() + first, mesh.points.begin() + first + info.vertexCount);
    std::vector<Triangle> tris;
    for (int t = info.firstTriangle; t < info.firstTriangle + info.triangleCount; ++t) {
      const Triangle& g = mesh.triangles[static_cast<std::size_t>(t)];
      tris.push_back({g[0] - info.firstVertex, g[1] - info.firstVertex, g[2] - info.firstVertex});
    }
    Refinement<Vec2> r = refine(std::move(local), tris, scheme);
    const int base = out.vertexCount();
    for (int v = 0; v < info.vertexCount; ++v) renumber[static_cast<std::size_t>(info.firstVertex + v)] = base + v;

    PanelMeshInfo fine;
    fine.name = info.name;
    fine.outlineSegments = info.outlineSegments;
    fine.firstVertex = base;
    fine.vertexCount = static_cast<int>(r.points.size());
    fine.firstTriangle = out.triangleCount();
    fine.triangleCount = static_cast<int>(r.triangles.size());
    const auto toLocal = [&](int v) { return v - info.firstVertex; };
    for (std::size_t i = 0; i < info.boundary.size(); ++i) {
      const BoundaryVertex& b = info.boundary[i];
      fine.boundary.push_back({base + toLocal(b.vertex), b.at});
      if (!splitsEdges(scheme)) continue;
      const BoundaryVertex& next = info.boundary[(i + 1) % info.boundary.size()];
      // Mean position along the outline, unwrapping across the loop's start.
      double to = next.at;
      if (to <= b.at) to += info.outlineSegments;
      double mid = 0.5 * (b.at + to);
      if (mid >= info.outlineSegments) mid -= info.outlineSegments;
      const int m = r.midpointOf(toLocal(b.vertex), toLocal(next.vertex));
      if (const Panel* panel = doc ? doc->findPanel(info.name) : nullptr) r.points[static_cast<std::size_t>(m)] = boundaryPoint(*panel, mid);
      fine.boundary.push_back({base + m, mid});
    }
    for (const std::vector<int>& line : info.internalLines) {
      std::vector<int> chain;
      for (int v : line) chain.push_back(toLocal(v));
      if (splitsEdges(scheme)) chain = refineChain(chain, r);
      fine.internalLines.emplace_back();
      for (int v : chain) fine.internalLines.back().push_back(base + v);
    }
    for (const Vec2& p : r.points) {
      out.points.push_back(p);
      out.panelOf.push_back(static_cast<int>(out.panels.size()));
    }
    for (const Triangle& t : r.triangles) out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    out.panels.push_back(std::move(fine));
    pieces.push_back(std::move(r));
    newFirst.push_back(base);
  }
  // Seam sides are chains of boundary edges of one panel each: split them like the outline.
  for (std::size_t s = 0; s < mesh.seams.size(); ++s)
    for (auto [coarse, fine] : {std::pair{&mesh.seams[s].sideA, &out.seams[s].sideA},
                                std::pair{&mesh.seams[s].sideB, &out.seams[s].sideB}}) {
      fine->clear();
      if (coarse->empty()) continue;
      const int p = mesh.panelOf[static_cast<std::size_t>(coarse->front())];
      const int first = mesh.panels[static_cast<std::size_t>(p)].firstVertex;
      std::vector<int> local;
      for (int v : *coarse) local.push_back(v - first);
      if (splitsEdges(scheme)) local = refineChain(local, pieces[static_cast<std::size_t>(p)]);
      for (int v : local) fine->push_back(newFirst[static_cast<std::size_t>(p)] + v);
    }
  for (const std::vector<int>& group : mesh.junctions) {
    out.junctions.emplace_back();
    for (int v : group) out.junctions.back().push_back(renumber[static_cast<std::size_t>(v)]);
  }
  return out;
}

}  // namespace seamster
