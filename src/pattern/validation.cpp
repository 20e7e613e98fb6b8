#include "seamster/pattern/validation.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "seamster/pattern/panel_geometry.h"

namespace seamster {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

struct Checker {
  const PatternDocument& doc;
  const ValidationLimits& lim;
  Diagnostics out;

  void checkFabrics() {
    std::set<std::string> names;
    for (std::size_t i = 0; i < doc.fabrics.size(); ++i) {
      const Fabric& f = doc.fabrics[i];
      const std::string at = "/fabrics/" + std::to_string(i);
      if (f.name.empty()) out.error(at + "/name", "fabric has no name");
      if (!names.insert(f.name).second) out.error(at + "/name", "fabric name '" + f.name + "' is used twice");
      range(at + "/density_gsm", f.density_gsm, 5.0, 2000.0, "areal density (g/m²)");
      range(at + "/stretch_stiffness", f.stretch_stiffness, 1.0, 1e7, "stretch stiffness (N/m)");
      range(at + "/shear_stiffness", f.shear_stiffness, 0.0, 1e7, "shear stiffness (N/m)");
      range(at + "/bend_stiffness", f.bend_stiffness, 0.0, 1.0, "bending stiffness (N·m)");
      range(at + "/damping", f.damping, 0.0, 10.0, "damping");
      range(at + "/thickness_mm", f.thickness_mm, 0.01, 50.0, "thickness (mm)");
      range(at + "/friction", f.friction, 0.0, 5.0, "friction coefficient");
    }
  }

  void range(const std::string& at, double v, double lo, double hi, const char* what) {
    if (!std::isfinite(v))
      out.error(at, std::string(what) + " is not a finite number");
    else if (v < lo || v > hi)
      out.error(at, std::string(what) + " " + fmt(v) + " is outside the plausible range [" + fmt(lo) + ", " +
                        fmt(hi) + "]");
  }

  void checkControls(const std::string& at, const Bezier& b) {
    if (b.controls.size() < 2 || b.controls.size() > kMaxBezierDegree + 1) {
      out.error(at, "a segment needs 2 to 6 control points (degree 1 to 5), this one has " +
                        std::to_string(b.controls.size()));
      return;
    }
    for (std::size_t k = 0; k < b.controls.size(); ++k) {
      const Vec2& p = b.controls[k];
      if (!finite(p))
        out.error(at + "/controls/" + std::to_string(k), "control point is not a finite number");
      else if (p.cwiseAbs().maxCoeff() > lim.maxCoordinate_mm) {
        out.error(at + "/controls/" + std::to_string(k),
                  "control point (" + fmt(p.x()) + ", " + fmt(p.y()) + ") mm is absurdly far away (> " +
                      fmt(lim.maxCoordinate_mm / 1000) + " m): wrong units?");
        return;  // one message per segment is enough
      }
    }
  }

  // Returns true when the outline is well-formed enough for area and intersection tests.
  bool checkOutline(const std::string& at, const Panel& p) {
    const std::size_t before = out.items().size();
    if (p.outline.empty()) {
      out.error(at + "/segments", "panel has no boundary segments");
      return false;
    }
    for (std::size_t s = 0; s < p.outline.size(); ++s) checkControls(at + "/segments/" + std::to_string(s), p.outline[s]);
    if (out.items().size() != before) return false;

    bool ok = true;
    const std::size_t n = p.outline.size();
    for (std::size_t s = 0; s < n; ++s) {
      const std::string seg = at + "/segments/" + std::to_string(s);
      const Bezier& b = p.outline[s];
      if (arcLength(b) < lim.minSegmentLength_mm) {
        out.error(seg, "segment has zero length (degenerate)");
        ok = false;
      }
      const Bezier& next = p.outline[(s + 1) % n];
      const double gap = (b.end() - next.start()).norm();
      if (gap > lim.joinTolerance_mm) {
        ok = false;
        if (s + 1 == n)
          out.error(seg, "open loop: the last segment ends " + fmt(gap) + " mm away from where the first begins");
        else
          out.error(seg, "segment does not meet the next one: its end is " + fmt(gap) + " mm from segment " +
                             std::to_string(s + 1) + "'s start");
      }
    }
    if (!ok) return false;

    // Self-intersection on a fine flattening; map polygon edges back to segments for the message.
    Polygon poly;
    std::vector<int> edgeSegment;
    for (std::size_t s = 0; s < n; ++s) {
      std::vector<Vec2> pts = flatten(p.outline[s], 0.01);
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        poly.push_back(pts[k]);
        edgeSegment.push_back(static_cast<int>(s));
      }
    }
    const auto hits = selfIntersections(poly, 4);
    for (auto [i, j] : hits) {
      const int si = edgeSegment[static_cast<std::size_t>(i)], sj = edgeSegment[static_cast<std::size_t>(j)];
      out.error(at + "/segments/" + std::to_string(si),
                si == sj ? "outline intersects itself within this segment"
                         : "outline intersects itself: segment " + std::to_string(si) + " crosses segment " +
                               std::to_string(sj));
    }
    if (!hits.empty()) return false;

    const double area = panelArea(p);
    if (std::abs(area) < lim.minPanelArea_mm2) {
      out.error(at + "/segments", "panel encloses no area (" + fmt(area) + " mm²)");
      return false;
    }
    if (area < 0.0)
      out.error(at + "/segments",
                "outline runs clockwise; panel outlines run counter-clockwise seen from the fabric's right side");
    Vec2 lo = poly.front(), hi = poly.front();
    for (const Vec2& q : poly) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    const double extent = (hi - lo).maxCoeff();
    if (extent > lim.maxPanelExtent_mm)
      out.error(at + "/segments", "panel is " + fmt(extent / 1000) + " m across: absurd for a garment (wrong units?)");
    return area > 0.0;
  }

  void checkInternalLines(const std::string& at, const Panel& p, bool outlineOk) {
    const Polygon poly = outlineOk ? outlinePolygon(p, 0.05) : Polygon{};
    for (std::size_t i = 0; i < p.internalLines.size(); ++i) {
      const std::string line = at + "/internal_lines/" + std::to_string(i);
      const std::size_t before = out.items().size();
      checkControls(line, p.internalLines[i].curve);
      if (out.items().size() != before || !outlineOk) continue;
      for (const Vec2& q : flatten(p.internalLines[i].curve, 0.05))
        if (!pointInPolygon(q, poly)) {
          out.error(line, "internal line leaves the panel at (" + fmt(q.x()) + ", " + fmt(q.y()) + ")");
          break;
        }
    }
    if (p.grain && (!finite(p.grain->from) || !finite(p.grain->to) || (p.grain->to - p.grain->from).norm() < 1e-6))
      out.error(at + "/grain", "grain line needs two distinct, finite points");
    const Vec3& r = p.placement.rotation_deg;
    const Vec3& t = p.placement.translation_mm;
    if (!r.allFinite()) out.error(at + "/placement/rotation_deg", "rotation is not a finite number");
    if (!t.allFinite())
      out.error(at + "/placement/translation_mm", "translation is not a finite number");
    else if (t.cwiseAbs().maxCoeff() > lim.maxCoordinate_mm)
      out.error(at + "/placement/translation_mm", "panel placed absurdly far away (> 100 m): wrong units?");
  }

  void checkPanels(std::vector<bool>& outlineOk) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < doc.panels.size(); ++i) {
      const Panel& p = doc.panels[i];
      const std::string at = "/panels/" + std::to_string(i);
      if (p.name.empty()) out.error(at + "/name", "panel has no name");
      if (!names.insert(p.name).second) out.error(at + "/name", "panel name '" + p.name + "' is used twice");
      if (!p.fabric.empty() && !doc.findFabric(p.fabric))
        out.error(at + "/fabric", "fabric '" + p.fabric + "' is not defined in /fabrics");
      outlineOk[i] = checkOutline(at, p);
      checkInternalLines(at, p, outlineOk[i]);
    }
  }

  // A side is usable when its panel exists, is well-formed, and its positions lie on the loop.
  const Panel* checkSide(const std::string& at, const SeamSide& side, const std::vector<bool>& outlineOk) {
    const int idx = doc.panelIndex(side.panel);
    if (idx < 0) {
      out.error(at + "/panel", "seam refers to missing panel '" + side.panel + "'");
      return nullptr;
    }
    const Panel& p = doc.panels[static_cast<std::size_t>(idx)];
    const double n = static_cast<double>(p.outline.size());
    bool ok = true;
    for (auto [key, v] : {std::pair{"/from", side.from}, std::pair{"/to", side.to}})
      if (!std::isfinite(v) || v < 0.0 || v > n) {
        out.error(at + key, "boundary position " + fmt(v) + " is not on panel '" + p.name + "', which has segments 0.." +
                                std::to_string(p.outline.size() - 1) + " (positions 0 to " + fmt(n) + ")");
        ok = false;
      }
    if (ok && wrapPosition(side.from, static_cast<int>(n)) == wrapPosition(side.to, static_cast<int>(n))) {
      out.error(at, "seam side is empty: it starts and ends at the same point");
      ok = false;
    }
    return ok && outlineOk[static_cast<std::size_t>(idx)] ? &p : nullptr;
  }

  struct Range {
    std::string owner;    // "seam 'side' side a", for messages
    std::string pointer;  // "/seams/3/a"
    int panel;
    double from, to;    // normalised to [0, n), to > from after unwrapping (to may exceed n)
  };

  void checkSeams(const std::vector<bool>& outlineOk) {
    std::vector<Range> ranges;
    std::set<std::string> names;
    for (std::size_t i = 0; i < doc.seams.size(); ++i) {
      const Seam& s = doc.seams[i];
      const std::string at = "/seams/" + std::to_string(i);
      if (!s.name.empty() && !names.insert(s.name).second)
        out.error(at + "/name", "seam name '" + s.name + "' is used twice");
      const Panel* pa = checkSide(at + "/a", s.a, outlineOk);
      const Panel* pb = checkSide(at + "/b", s.b, outlineOk);
      if (s.kind == SeamKind::Dart && s.a.panel != s.b.panel)
        out.error(at + "/kind", "a dart seam joins two edges of one panel, but this one joins '" + s.a.panel +
                                    "' and '" + s.b.panel + "'");
      if (!pa || !pb) continue;
      for (auto [side, panel, key] : {std::tuple{&s.a, pa, "a"}, std::tuple{&s.b, pb, "b"}}) {
        const int n = static_cast<int>(panel->outline.size());
        double from = wrapPosition(side->from, n), to = wrapPosition(side->to, n);
        if (to <= from) to += n;
        ranges.push_back({"seam '" + s.name + "' side " + key, at + "/" + key, doc.panelIndex(side->panel), from, to});
      }
      const double la = boundaryLength(*pa, s.a), lb = boundaryLength(*pb, s.b);
      const double mismatch = std::abs(la - lb) / std::max(la, lb);
      if (mismatch > lim.seamMismatchWarning)
        out.warning(at, "sides differ in length by " + fmt(100 * mismatch) + " % (" + fmt(la) + " mm vs " + fmt(lb) +
                            " mm); fine if the ease is intended");
    }
    // Overlap: two ranges on one panel sharing a piece of boundary of positive length.
    for (std::size_t i = 0; i < ranges.size(); ++i)
      for (std::size_t j = i + 1; j < ranges.size(); ++j) {
        const Range& r = ranges[i];
        const Range& q = ranges[j];
        if (r.panel != q.panel) continue;
        const double n = static_cast<double>(doc.panels[static_cast<std::size_t>(r.panel)].outline.size());
        bool overlap = false;
        for (double shift : {-n, 0.0, n})
          if (std::min(r.to, q.to + shift) - std::max(r.from, q.from + shift) > 1e-9) overlap = true;
        if (overlap) {
          out.error(q.pointer, q.owner + " overlaps " + r.owner + " on the same edge of panel '" +
                            doc.panels[static_cast<std::size_t>(r.panel)].name + "'");
        }
      }
  }

  void checkJunctions() {
    for (std::size_t i = 0; i < doc.junctions.size(); ++i) {
      const Junction& jn = doc.junctions[i];
      const std::string at = "/junctions/" + std::to_string(i);
      if (jn.points.size() < 3)
        out.error(at + "/points", "a junction joins three or more panel points; this one has " +
                                      std::to_string(jn.points.size()) + " (use a seam for two)");
      for (std::size_t k = 0; k < jn.points.size(); ++k) {
        const JunctionPoint& jp = jn.points[k];
        const Panel* p = doc.findPanel(jp.panel);
        const std::string pt = at + "/points/" + std::to_string(k);
        if (!p)
          out.error(pt + "/panel", "junction refers to missing panel '" + jp.panel + "'");
        else if (!std::isfinite(jp.at) || jp.at < 0.0 || jp.at > static_cast<double>(p->outline.size()))
          out.error(pt + "/at", "boundary position " + fmt(jp.at) + " is not on panel '" + jp.panel + "'");
      }
    }
  }

  void checkScene() {
    for (std::size_t i = 0; i < doc.scene.obstacles.size(); ++i) {
      const Obstacle& o = doc.scene.obstacles[i];
      const std::string at = "/scene/obstacles/" + std::to_string(i);
      if (!o.centre_mm.allFinite()) out.error(at + "/centre_mm", "centre is not a finite point");
      if (!o.axis.allFinite() || o.axis.norm() < 1e-9) out.error(at + "/axis", "axis must be a non-zero vector");
      range(at + "/radius_mm", o.radius_mm, 1.0, 1e4, "radius (mm)");
      if (o.kind == ObstacleKind::Torus) range(at + "/minor_radius_mm", o.minor_radius_mm, 1.0, o.radius_mm, "tube radius (mm)");
      if (o.kind != ObstacleKind::Torus) range(at + "/height_mm", o.height_mm, 0.0, 1e4, "height (mm)");
    }
  }
};

}  // namespace

double seamMismatch(const PatternDocument& doc, const Seam& seam) {
  const Panel* pa = doc.findPanel(seam.a.panel);
  const Panel* pb = doc.findPanel(seam.b.panel);
  if (!pa || !pb) return 0.0;
  const double la = boundaryLength(*pa, seam.a), lb = boundaryLength(*pb, seam.b);
  const double longest = std::max(la, lb);
  return longest > 0.0 ? std::abs(la - lb) / longest : 0.0;
}

Diagnostics validateDocument(const PatternDocument& doc, const ValidationLimits& limits) {
  Checker c{doc, limits, {}};
  std::vector<bool> outlineOk(doc.panels.size(), false);
  c.checkFabrics();
  c.checkPanels(outlineOk);
  c.checkSeams(outlineOk);
  c.checkJunctions();
  c.checkScene();
  return c.out;
}

}  // namespace seamster
