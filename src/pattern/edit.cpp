#include "seamster/pattern/edit.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Geometry>

#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/seam_pick.h"
#include "seamster/pattern/validation.h"

namespace seamster {

namespace {

// A boundary position as (segment, parameter). An end position that sits on a vertex k is read as the end
// of segment k−1 (parameter 1), so a range that ends at a vertex stays on the segment before it.
struct Located {
  int segment;
  double t;
};

Located locate(double pos, int n, bool isEnd) {
  double w = wrapPosition(pos, n);
  if (isEnd && w == std::floor(w)) {
    if (w == 0.0) w = n;
    return {static_cast<int>(w) - 1, 1.0};
  }
  const int s = std::min(n - 1, static_cast<int>(std::floor(w)));
  return {s, w - s};
}

using PositionMap = std::function<double(Located)>;

// Carries every seam side and junction point on `panelName` from the old outline (n segments) to the new
// one (m segments). Starts are wrapped to [0, m); an end that was the loop's end n stays the loop's end m.
void remapPositions(PatternDocument& doc, const std::string& panelName, int n, int m, const PositionMap& map) {
  const auto mapStart = [&](double pos) { return wrapPosition(map(locate(pos, n, false)), m); };
  const auto mapEnd = [&](double pos) {
    const double mapped = map(locate(pos, n, true));
    return pos == static_cast<double>(n) ? mapped : wrapPosition(mapped, m);
  };
  for (Seam& s : doc.seams)
    for (SeamSide* side : {&s.a, &s.b})
      if (side->panel == panelName) {
        side->from = mapStart(side->from);
        side->to = mapEnd(side->to);
      }
  for (Junction& j : doc.junctions)
    for (JunctionPoint& p : j.points)
      if (p.panel == panelName) p.at = mapStart(p.at);
}

Panel& panelAt(PatternDocument& doc, int index) {
  if (index < 0 || index >= static_cast<int>(doc.panels.size()))
    throw EditRefused("there is no panel " + std::to_string(index) + " (the document has " +
                      std::to_string(doc.panels.size()) + ")");
  return doc.panels[static_cast<std::size_t>(index)];
}

Bezier& segmentAt(Panel& panel, int segment) {
  if (segment < 0 || segment >= static_cast<int>(panel.outline.size()))
    throw EditRefused("panel '" + panel.name + "' has no segment " + std::to_string(segment));
  return panel.outline[static_cast<std::size_t>(segment)];
}

Seam& seamAt(PatternDocument& doc, int index) {
  if (index < 0 || index >= static_cast<int>(doc.seams.size()))
    throw EditRefused("there is no seam " + std::to_string(index));
  return doc.seams[static_cast<std::size_t>(index)];
}

// Applies a point map to everything drawn on a panel: outline, internal lines, grain line.
void transformPanel(Panel& panel, const std::function<Vec2(const Vec2&)>& f) {
  for (Bezier& b : panel.outline)
    for (Vec2& c : b.controls) c = f(c);
  for (InternalLine& line : panel.internalLines)
    for (Vec2& c : line.curve.controls) c = f(c);
  if (panel.grain) panel.grain = GrainLine{f(panel.grain->from), f(panel.grain->to)};
}

std::string uniqueSeamName(const PatternDocument& doc, const std::string& stem) {
  for (int k = 1;; ++k) {
    const std::string name = stem + " " + std::to_string(k);
    if (std::none_of(doc.seams.begin(), doc.seams.end(), [&](const Seam& s) { return s.name == name; })) return name;
  }
}

std::string joinMessages(const Diagnostics& d) {
  std::string all;
  for (const Diagnostic& item : d.items()) all += (all.empty() ? "" : "; ") + item.message;
  return all;
}

Seam checkedSeam(const PatternDocument& doc, Seam seam) {
  if (seam.name.empty()) seam.name = uniqueSeamName(doc, seam.kind == SeamKind::Dart ? "dart" : "seam");
  const Diagnostics problems = checkNewSeam(doc, seam);
  if (problems.hasErrors()) throw EditRefused("cannot add seam '" + seam.name + "': " + joinMessages(problems));
  return seam;
}

struct Applier {
  const PatternDocument& in;

  PatternDocument operator()(const AddPanel& e) const {
    PatternDocument doc = in;
    if (e.panel.name.empty()) throw EditRefused("a new panel needs a name");
    if (doc.findPanel(e.panel.name)) throw EditRefused("there is already a panel named '" + e.panel.name + "'");
    const int count = static_cast<int>(doc.panels.size());
    const int at = e.index < 0 || e.index > count ? count : e.index;
    doc.panels.insert(doc.panels.begin() + at, e.panel);
    return doc;
  }

  PatternDocument operator()(const RemovePanel& e) const {
    PatternDocument doc = in;
    const std::string name = panelAt(doc, e.panel).name;
    doc.panels.erase(doc.panels.begin() + e.panel);
    std::erase_if(doc.seams, [&](const Seam& s) { return s.a.panel == name || s.b.panel == name; });
    for (Junction& j : doc.junctions) std::erase_if(j.points, [&](const JunctionPoint& p) { return p.panel == name; });
    std::erase_if(doc.junctions, [](const Junction& j) { return j.points.size() < 3; });
    return doc;
  }

  PatternDocument operator()(const MovePanel& e) const {
    PatternDocument doc = in;
    transformPanel(panelAt(doc, e.panel), [&](const Vec2& p) -> Vec2 { return p + e.delta; });
    return doc;
  }

  PatternDocument operator()(const RotatePanel& e) const {
    PatternDocument doc = in;
    const Eigen::Rotation2Dd r(e.angle_deg * M_PI / 180.0);
    transformPanel(panelAt(doc, e.panel), [&](const Vec2& p) -> Vec2 { return e.pivot + r * (p - e.pivot); });
    return doc;
  }

  PatternDocument operator()(const MirrorPanel& e) const {
    PatternDocument doc = in;
    if (e.axisDirection.norm() < 1e-12) throw EditRefused("the mirror axis needs a direction");
    const Vec2 d = e.axisDirection.normalized();
    Panel& panel = panelAt(doc, e.panel);
    transformPanel(panel, [&](const Vec2& p) -> Vec2 {
      const Vec2 r = p - e.axisPoint;
      return e.axisPoint + 2.0 * r.dot(d) * d - r;
    });
    // Mirroring turns the loop clockwise; trace it backwards. Position x becomes n − x, so a side
    // [from, to] becomes [n − to, n − from] and its sewing order flips relative to the outline.
    std::reverse(panel.outline.begin(), panel.outline.end());
    for (Bezier& b : panel.outline) b = reversed(b);
    const int n = static_cast<int>(panel.outline.size());
    for (Seam& s : doc.seams)
      for (SeamSide* side : {&s.a, &s.b})
        if (side->panel == panel.name) {
          const double from = side->from, to = side->to;
          side->from = wrapPosition(n - to, n);
          side->to = from == 0.0 ? n : n - wrapPosition(from, n);
          side->direction = side->direction == SeamDirection::Forward ? SeamDirection::Reverse : SeamDirection::Forward;
        }
    for (Junction& j : doc.junctions)
      for (JunctionPoint& p : j.points)
        if (p.panel == panel.name) p.at = wrapPosition(n - p.at, n);
    return doc;
  }

  PatternDocument operator()(const MoveControlPoint& e) const {
    PatternDocument doc = in;
    Panel& panel = panelAt(doc, e.panel);
    Bezier& b = segmentAt(panel, e.segment);
    if (e.control < 0 || e.control > b.degree())
      throw EditRefused("segment " + std::to_string(e.segment) + " has no control point " + std::to_string(e.control));
    if (!e.to.allFinite()) throw EditRefused("a control point needs finite coordinates");
    const int n = static_cast<int>(panel.outline.size());
    b.controls[static_cast<std::size_t>(e.control)] = e.to;
    if (e.control == 0) panel.outline[static_cast<std::size_t>((e.segment + n - 1) % n)].controls.back() = e.to;
    if (e.control == b.degree()) panel.outline[static_cast<std::size_t>((e.segment + 1) % n)].controls.front() = e.to;
    return doc;
  }

  PatternDocument operator()(const InsertPoint& e) const {
    PatternDocument doc = in;
    Panel& panel = panelAt(doc, e.panel);
    const Bezier b = segmentAt(panel, e.segment);
    if (!(e.u > 1e-6 && e.u < 1.0 - 1e-6)) throw EditRefused("a new point must lie strictly inside its segment");
    const int n = static_cast<int>(panel.outline.size());
    auto [first, second] = split(b, e.u);
    panel.outline[static_cast<std::size_t>(e.segment)] = first;
    panel.outline.insert(panel.outline.begin() + e.segment + 1, second);
    const int s = e.segment;
    const double u = e.u;
    // de Casteljau keeps the parameterisation: t ≤ u on the old segment is t/u on the first half.
    remapPositions(doc, panel.name, n, n + 1, [s, u](Located p) {
      if (p.segment < s) return p.segment + p.t;
      if (p.segment > s) return p.segment + 1 + p.t;
      return p.t <= u ? s + p.t / u : s + 1 + (p.t - u) / (1.0 - u);
    });
    return doc;
  }

  PatternDocument operator()(const DeletePoint& e) const {
    PatternDocument doc = in;
    Panel& panel = panelAt(doc, e.panel);
    const int n = static_cast<int>(panel.outline.size());
    if (e.vertex < 0 || e.vertex >= n) throw EditRefused("panel '" + panel.name + "' has no point " + std::to_string(e.vertex));
    if (n <= 3) throw EditRefused("panel '" + panel.name + "' needs at least three sides");
    const int prev = (e.vertex + n - 1) % n, next = e.vertex;
    const Bezier& a = panel.outline[static_cast<std::size_t>(prev)];
    const Bezier& c = panel.outline[static_cast<std::size_t>(next)];
    Bezier merged;
    const bool straight = a.degree() == 1 && c.degree() == 1;
    if (straight) {
      merged.controls = {a.start(), c.end()};
    } else {
      // A cubic that leaves and arrives along the old outer tangents, handles a third of the chord long.
      const double h = (c.end() - a.start()).norm() / 3.0;
      merged.controls = {a.start(), a.start() + derivative(a, 0.0).normalized() * h,
                         c.end() - derivative(c, 1.0).normalized() * h, c.end()};
    }
    // The merged segment takes prev's index (index 0 when the deleted vertex is 0); positions on the two
    // old segments share its parameter range half and half.
    const int at = next == 0 ? 0 : prev;
    panel.outline[static_cast<std::size_t>(prev)] = merged;
    panel.outline.erase(panel.outline.begin() + next);
    if (next == 0) std::rotate(panel.outline.rbegin(), panel.outline.rbegin() + 1, panel.outline.rend());
    remapPositions(doc, panel.name, n, n - 1, [=](Located p) -> double {
      if (p.segment == prev) return at + 0.5 * p.t;
      if (p.segment == next) return at + 0.5 + 0.5 * p.t;
      if (next == 0) return p.segment + p.t;
      return p.segment < prev ? p.segment + p.t : p.segment - 1 + p.t;
    });
    return doc;
  }

  PatternDocument operator()(const SetSegmentDegree& e) const {
    PatternDocument doc = in;
    Bezier& b = segmentAt(panelAt(doc, e.panel), e.segment);
    if (e.degree < 1 || e.degree > kMaxBezierDegree)
      throw EditRefused("a segment's degree is 1 (straight) to " + std::to_string(kMaxBezierDegree));
    if (e.degree == 1) {
      b.controls = {b.start(), b.end()};
    } else if (e.degree < b.degree()) {
      throw EditRefused("a segment's degree can be raised or the segment made straight, not lowered to " +
                        std::to_string(e.degree));
    } else {
      while (b.degree() < e.degree) b = elevateDegree(b);
    }
    return doc;
  }

  PatternDocument operator()(const AddSeam& e) const {
    PatternDocument doc = in;
    doc.seams.push_back(checkedSeam(in, e.seam));
    return doc;
  }

  PatternDocument operator()(const RemoveSeam& e) const {
    PatternDocument doc = in;
    seamAt(doc, e.seam);
    doc.seams.erase(doc.seams.begin() + e.seam);
    return doc;
  }

  PatternDocument operator()(const FlipSeam& e) const {
    PatternDocument doc = in;
    SeamSide& b = seamAt(doc, e.seam).b;
    b.direction = b.direction == SeamDirection::Forward ? SeamDirection::Reverse : SeamDirection::Forward;
    return doc;
  }

  PatternDocument operator()(const SetSeamKind& e) const {
    PatternDocument doc = in;
    Seam& s = seamAt(doc, e.seam);
    if (e.kind == SeamKind::Dart && s.a.panel != s.b.panel)
      throw EditRefused("a dart seam joins two edges of one panel; seam '" + s.name + "' joins two panels");
    s.kind = e.kind;
    return doc;
  }

  PatternDocument operator()(const SetPanelProperties& e) const {
    PatternDocument doc = in;
    Panel& panel = panelAt(doc, e.panel);
    if (e.name.empty()) throw EditRefused("a panel needs a name");
    const Panel* other = in.findPanel(e.name);
    if (other && other != &in.panels[static_cast<std::size_t>(e.panel)])
      throw EditRefused("there is already a panel named '" + e.name + "'");
    if (!e.fabric.empty() && !in.findFabric(e.fabric)) throw EditRefused("there is no fabric named '" + e.fabric + "'");
    if (e.grain && (e.grain->to - e.grain->from).norm() < 1e-6) throw EditRefused("a grain line needs two distinct points");
    const std::string old = panel.name;
    panel.name = e.name;
    panel.fabric = e.fabric;
    panel.grain = e.grain;
    for (Seam& s : doc.seams)
      for (SeamSide* side : {&s.a, &s.b})
        if (side->panel == old) side->panel = e.name;
    for (Junction& j : doc.junctions)
      for (JunctionPoint& p : j.points)
        if (p.panel == old) p.panel = e.name;
    return doc;
  }

  PatternDocument operator()(const AddInternalLine& e) const {
    PatternDocument doc = in;
    Panel& panel = panelAt(doc, e.panel);
    panel.internalLines.push_back(e.line);
    const std::string at =
        "/panels/" + std::to_string(e.panel) + "/internal_lines/" + std::to_string(panel.internalLines.size() - 1);
    const Diagnostics problems = validateDocument(doc);
    for (const Diagnostic& d : problems.items())
      if (d.severity == Severity::Error && d.location.rfind(at, 0) == 0)
        throw EditRefused("cannot add line '" + e.line.name + "': " + d.message);
    return doc;
  }

  PatternDocument operator()(const RemoveInternalLine& e) const {
    PatternDocument doc = in;
    Panel& panel = panelAt(doc, e.panel);
    if (e.line < 0 || e.line >= static_cast<int>(panel.internalLines.size()))
      throw EditRefused("panel '" + panel.name + "' has no internal line " + std::to_string(e.line));
    panel.internalLines.erase(panel.internalLines.begin() + e.line);
    return doc;
  }

  PatternDocument operator()(const AddDart& e) const {
    PatternDocument doc = in;
    Panel& panel = panelAt(doc, e.panel);
    const Bezier b = segmentAt(panel, e.segment);
    if (!(e.width_mm > 0.0 && e.depth_mm > 0.0)) throw EditRefused("a dart needs a positive width and depth");
    const double length = arcLength(b);
    const double centre = arcLength(b, 0.0, std::clamp(e.u, 0.0, 1.0));
    const double margin = 1.0;  // mm of edge left either side, so no leg starts on a corner
    if (centre - 0.5 * e.width_mm < margin || centre + 0.5 * e.width_mm > length - margin)
      throw EditRefused("a dart " + std::to_string(static_cast<int>(e.width_mm)) + " mm wide does not fit on this edge there");
    const double uA = parameterAtLength(b, centre - 0.5 * e.width_mm, length);
    const double uB = parameterAtLength(b, centre + 0.5 * e.width_mm, length);
    const Vec2 mid = evaluate(b, e.u);
    const Vec2 tangent = derivative(b, e.u).normalized();
    const Vec2 inward(-tangent.y(), tangent.x());  // left of a counter-clockwise outline is inside
    const Vec2 tip = mid + e.depth_mm * inward;
    if (!pointInPolygon(tip, outlinePolygon(panel, 0.05)))
      throw EditRefused("the dart's tip would lie outside panel '" + panel.name + "'");
    const Vec2 a = evaluate(b, uA), c = evaluate(b, uB);
    const int s = e.segment, n = static_cast<int>(panel.outline.size());
    panel.outline[static_cast<std::size_t>(s)] = subCurve(b, 0.0, uA);
    const Bezier legs[] = {Bezier{{a, tip}}, Bezier{{tip, c}}, subCurve(b, uB, 1.0)};
    panel.outline.insert(panel.outline.begin() + s + 1, std::begin(legs), std::end(legs));
    // Seam ends inside the opening move to its nearer edge; a seam spanning it is caught below as an overlap.
    remapPositions(doc, panel.name, n, n + 3, [=](Located p) -> double {
      if (p.segment < s) return p.segment + p.t;
      if (p.segment > s) return p.segment + 3 + p.t;
      if (p.t <= uA) return s + p.t / uA;
      if (p.t >= uB) return s + 3 + (p.t - uB) / (1.0 - uB);
      return p.t - uA < uB - p.t ? s + 1.0 : s + 3.0;
    });
    const Diagnostics before = validateDocument(doc);
    for (const Diagnostic& d : before.items())
      if (d.severity == Severity::Error && d.location.rfind("/seams/", 0) == 0)
        throw EditRefused("a seam runs along the edge where the dart would open: " + d.message);
    const std::string name = panel.name;
    Seam dart{uniqueSeamName(doc, "dart"), SeamKind::Dart, SeamSide{name, s + 1.0, s + 2.0, SeamDirection::Forward},
              SeamSide{name, s + 2.0, s + 3.0, SeamDirection::Reverse}};
    doc.seams.push_back(checkedSeam(doc, dart));
    return doc;
  }
};

struct Describer {
  std::string operator()(const AddPanel& e) const { return "Add panel '" + e.panel.name + "'"; }
  std::string operator()(const RemovePanel&) const { return "Delete panel"; }
  std::string operator()(const MovePanel&) const { return "Move panel"; }
  std::string operator()(const RotatePanel&) const { return "Rotate panel"; }
  std::string operator()(const MirrorPanel&) const { return "Mirror panel"; }
  std::string operator()(const MoveControlPoint&) const { return "Move point"; }
  std::string operator()(const InsertPoint&) const { return "Insert point"; }
  std::string operator()(const DeletePoint&) const { return "Delete point"; }
  std::string operator()(const SetSegmentDegree& e) const {
    return e.degree == 1 ? "Make segment straight" : "Raise segment to degree " + std::to_string(e.degree);
  }
  std::string operator()(const AddSeam& e) const { return "Add seam '" + e.seam.name + "'"; }
  std::string operator()(const RemoveSeam&) const { return "Delete seam"; }
  std::string operator()(const FlipSeam&) const { return "Flip seam"; }
  std::string operator()(const SetSeamKind& e) const { return std::string("Make seam ") + toString(e.kind); }
  std::string operator()(const SetPanelProperties&) const { return "Panel properties"; }
  std::string operator()(const AddInternalLine& e) const { return std::string("Add ") + toString(e.line.kind) + " line"; }
  std::string operator()(const RemoveInternalLine&) const { return "Delete internal line"; }
  std::string operator()(const AddDart&) const { return "Add dart"; }
};

}  // namespace

PatternDocument apply(const PatternDocument& doc, const Edit& edit) { return std::visit(Applier{doc}, edit); }

std::string describe(const Edit& edit) { return std::visit(Describer{}, edit); }

}  // namespace seamster
