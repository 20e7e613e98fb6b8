#include "seamster/mesh/mesh_pattern.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "boundary_sampling.h"
#include "seamster/mesh/smoothing.h"
#include "seamster/mesh/triangulate_panel.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

namespace seamster {
namespace {

using mesh_detail::Anchor;
using mesh_detail::FixedRange;

// Internal-line end points closer than this to the outline are taken to lie on it (mm).
constexpr double kOnOutline_mm = 0.01;
// More vertices than this in one pattern is an edge length given in the wrong unit.
constexpr double kMaxVertices = 5e6;

struct SideRange {
  int panel = -1, range = -1;
};

std::string panelPointer(int p) { return "/panels/" + std::to_string(p); }

// Union–find over vertices, for the points that sewing merges.
struct MergeSets {
  std::vector<int> parent;
  explicit MergeSets(int n) : parent(static_cast<std::size_t>(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int v) {
    while (parent[static_cast<std::size_t>(v)] != v)
      v = parent[static_cast<std::size_t>(v)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(v)])];
    return v;
  }
  void join(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

bool checkOptions(const PatternDocument& doc, const MeshOptions& o, Diagnostics& diag) {
  if (!(o.edgeLength_mm > 0.0) || !std::isfinite(o.edgeLength_mm)) {
    diag.error("", "edge length must be a positive number of millimetres");
    return false;
  }
  if (!(o.smoothLambda > 0.0 && o.smoothLambda < 1.0) || o.smoothIterations < 0 || o.relaxIterations < 0) {
    diag.error("", "smoothing needs 0 < lambda < 1 and a non-negative iteration count");
    return false;
  }
  double area = 0.0;
  for (const Panel& p : doc.panels) area += std::abs(panelArea(p));
  if (area / (0.433 * o.edgeLength_mm * o.edgeLength_mm) > kMaxVertices) {
    diag.error("", "edge length " + std::to_string(o.edgeLength_mm) +
                       " mm would make more than 5 million vertices; lengths are in millimetres");
    return false;
  }
  return true;
}

}  // namespace

GarmentMesh meshPattern(const PatternDocument& doc, const MeshOptions& options, Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& diag = diagnostics ? *diagnostics : local;
  Diagnostics validation = validateDocument(doc);
  diag.append(validation);
  if (validation.hasErrors() || !checkOptions(doc, options, diag)) return {};
  const double h = options.edgeLength_mm;
  const int panelCount = static_cast<int>(doc.panels.size());

  // 1. Every seam's common edge count, from its longer side (§3.4: paired curves carry equal counts).
  std::vector<std::vector<FixedRange>> ranges(static_cast<std::size_t>(panelCount));
  std::vector<std::vector<Anchor>> anchors(static_cast<std::size_t>(panelCount));
  std::vector<std::pair<SideRange, SideRange>> seamRanges;
  for (const Seam& seam : doc.seams) {
    const double la = boundaryLength(*doc.findPanel(seam.a.panel), seam.a);
    const double lb = boundaryLength(*doc.findPanel(seam.b.panel), seam.b);
    const int edges = std::max(1, static_cast<int>(std::lround(std::max(la, lb) / h)));
    std::pair<SideRange, SideRange> pr;
    for (auto [side, out] : {std::pair{&seam.a, &pr.first}, std::pair{&seam.b, &pr.second}}) {
      out->panel = doc.panelIndex(side->panel);
      auto& list = ranges[static_cast<std::size_t>(out->panel)];
      out->range = static_cast<int>(list.size());
      list.push_back({side->from, side->to, edges});
    }
    seamRanges.push_back(pr);
  }
  for (const Junction& j : doc.junctions)
    for (const JunctionPoint& jp : j.points)
      anchors[static_cast<std::size_t>(doc.panelIndex(jp.panel))].push_back({jp.at, true});
  // Internal-line ends on the outline: their boundary positions, per panel and line (first, last).
  std::vector<std::vector<std::array<std::optional<BoundaryPosition>, 2>>> lineEnds(static_cast<std::size_t>(panelCount));
  for (int p = 0; p < panelCount; ++p) {
    const Panel& panel = doc.panels[static_cast<std::size_t>(p)];
    for (const InternalLine& line : panel.internalLines) {
      std::array<std::optional<BoundaryPosition>, 2> ends{
          mesh_detail::boundaryPositionOf(panel, line.curve.start(), kOnOutline_mm),
          mesh_detail::boundaryPositionOf(panel, line.curve.end(), kOnOutline_mm)};
      for (const auto& e : ends)
        if (e) anchors[static_cast<std::size_t>(p)].push_back({*e, true});
      lineEnds[static_cast<std::size_t>(p)].push_back(ends);
    }
  }

  // 2. Each panel: boundary samples first, then the triangulation that keeps them.
  GarmentMesh mesh;
  std::vector<std::vector<int>> rangeStarts(static_cast<std::size_t>(panelCount));
  std::vector<int> loopSizes(static_cast<std::size_t>(panelCount));
  TriangulationOptions triOptions{h, options.minAngle_deg, options.relaxIterations};
  std::vector<bool> onOutline;  // per vertex: an outline vertex (the only ones seams merge)
  for (int p = 0; p < panelCount; ++p) {
    const Panel& panel = doc.panels[static_cast<std::size_t>(p)];
    const std::string where = panelPointer(p);
    mesh_detail::BoundarySamples samples =
        mesh_detail::sampleBoundary(panel, ranges[static_cast<std::size_t>(p)], anchors[static_cast<std::size_t>(p)], h);
    for (const std::string& w : samples.warnings) diag.warning(where, w);
    if (samples.points.size() < 3 || !selfIntersections(samples.points, 1).empty() ||
        signedArea(samples.points) <= 0.0) {
      diag.error(where, "outline of panel '" + panel.name + "' sampled every " + std::to_string(h) +
                            " mm crosses itself; use a smaller edge length");
      continue;
    }
    std::vector<std::vector<Vec2>> lines;
    for (std::size_t l = 0; l < panel.internalLines.size(); ++l) {
      const Bezier& curve = panel.internalLines[l].curve;
      const int pieces = std::max(1, static_cast<int>(std::lround(arcLength(curve) / h)));
      std::vector<Vec2> pts;
      for (double u : parametersByArcLength(curve, pieces)) pts.push_back(evaluate(curve, u));
      // An end on the outline becomes exactly the boundary vertex placed there.
      for (int e = 0; e < 2; ++e) {
        const auto& at = lineEnds[static_cast<std::size_t>(p)][l][static_cast<std::size_t>(e)];
        if (!at) continue;
        const auto it = std::min_element(samples.positions.begin(), samples.positions.end(),
                                         [&](double a, double b) { return std::abs(a - *at) < std::abs(b - *at); });
        (e == 0 ? pts.front() : pts.back()) = samples.points[static_cast<std::size_t>(it - samples.positions.begin())];
      }
      lines.push_back(std::move(pts));
    }
    std::string error;
    std::optional<PlanarMesh> planar = triangulatePanel(samples.points, lines, triOptions, &error);
    if (!planar) {
      diag.error(where, "panel '" + panel.name + "': " + error);
      continue;
    }
    PanelMeshInfo info;
    info.name = panel.name;
    info.outlineSegments = static_cast<int>(panel.outline.size());
    info.firstVertex = mesh.vertexCount();
    info.vertexCount = static_cast<int>(planar->points.size());
    info.firstTriangle = mesh.triangleCount();
    info.triangleCount = static_cast<int>(planar->triangles.size());
    for (std::size_t i = 0; i < samples.positions.size(); ++i)
      info.boundary.push_back({info.firstVertex + static_cast<int>(i), samples.positions[i]});
    for (const std::vector<int>& line : planar->lines) {
      info.internalLines.emplace_back();
      for (int v : line) info.internalLines.back().push_back(info.firstVertex + v);
    }
    for (std::size_t v = 0; v < planar->points.size(); ++v) {
      mesh.points.push_back(planar->points[v]);
      mesh.panelOf.push_back(p);
      onOutline.push_back(v < samples.positions.size());
    }
    for (const Triangle& t : planar->triangles)
      mesh.triangles.push_back({t[0] + info.firstVertex, t[1] + info.firstVertex, t[2] + info.firstVertex});
    rangeStarts[static_cast<std::size_t>(p)] = samples.rangeStart;
    loopSizes[static_cast<std::size_t>(p)] = static_cast<int>(samples.positions.size());
    mesh.panels.push_back(std::move(info));
  }
  if (diag.hasErrors()) return {};

  // 3. Seams: the runs of boundary vertices, in each side's sewing direction.
  for (std::size_t s = 0; s < doc.seams.size(); ++s) {
    const Seam& seam = doc.seams[s];
    SeamMatch match;
    match.name = seam.name;
    match.kind = seam.kind;
    for (auto [side, range, out] : {std::tuple{&seam.a, seamRanges[s].first, &match.sideA},
                                    std::tuple{&seam.b, seamRanges[s].second, &match.sideB}}) {
      const PanelMeshInfo& info = mesh.panels[static_cast<std::size_t>(range.panel)];
      const int edges = ranges[static_cast<std::size_t>(range.panel)][static_cast<std::size_t>(range.range)].edges;
      const int start = rangeStarts[static_cast<std::size_t>(range.panel)][static_cast<std::size_t>(range.range)];
      const int loop = loopSizes[static_cast<std::size_t>(range.panel)];
      for (int k = 0; k <= edges; ++k) out->push_back(info.firstVertex + (start + k) % loop);
      if (side->direction == SeamDirection::Reverse) std::reverse(out->begin(), out->end());
    }
    match.lengthA_mm = boundaryLength(*doc.findPanel(seam.a.panel), seam.a);
    match.lengthB_mm = boundaryLength(*doc.findPanel(seam.b.panel), seam.b);
    mesh.seams.push_back(std::move(match));
  }

  // 4. Junctions: points that sewing merges into one, three or more at a time (§3.4 multi-panel points).
  MergeSets merge(mesh.vertexCount());
  for (const SeamMatch& m : mesh.seams)
    if (m.kind != SeamKind::Attaching)
      for (std::size_t i = 0; i < m.sideA.size(); ++i) merge.join(m.sideA[i], m.sideB[i]);
  for (const Junction& j : doc.junctions) {
    int first = -1;
    for (const JunctionPoint& jp : j.points) {
      const PanelMeshInfo& info = mesh.panels[static_cast<std::size_t>(doc.panelIndex(jp.panel))];
      const Panel& panel = *doc.findPanel(jp.panel);
      const BoundaryPosition at = wrapPosition(jp.at, static_cast<int>(panel.outline.size()));
      const auto nearest = std::min_element(info.boundary.begin(), info.boundary.end(),
                                            [&](const BoundaryVertex& a, const BoundaryVertex& b) {
                                              return std::abs(a.at - at) < std::abs(b.at - at);
                                            });
      if (first < 0) first = nearest->vertex; else merge.join(first, nearest->vertex);
    }
  }
  std::map<int, std::vector<int>> groups;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (onOutline[static_cast<std::size_t>(v)]) groups[merge.find(v)].push_back(v);
  for (auto& [root, members] : groups)
    if (members.size() >= 3) mesh.junctions.push_back(members);

  smoothGarment(mesh, options.smoothLambda, options.smoothIterations);
  return mesh;
}

}  // namespace seamster
