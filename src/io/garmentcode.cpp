#include "seamster/io/garmentcode.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "json_reader.h"
#include "seamster/io/atomic_file.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

namespace seamster {

using nlohmann::json;

namespace {

// Largest radial deviation from the circle allowed for one cubic arc piece, mm.
constexpr double kArcTolerance_mm = 0.01;

Vec2 perp(const Vec2& e) { return Vec2(-e.y(), e.x()); }

// Cubic pieces of a circular arc: centre c, radius r, from angle a0 sweeping by `sweep` (signed, radians).
// Each piece uses the standard tangent-length k = 4/3 tan(θ/4); pieces are halved until the measured
// radial deviation is within tolerance (the error falls as θ⁶).
std::vector<Bezier> arcToCubics(const Vec2& c, double r, double a0, double sweep, const Vec2& start, const Vec2& end) {
  for (int n = 1;; n *= 2) {
    std::vector<Bezier> pieces;
    const double theta = sweep / n, k = 4.0 / 3.0 * std::tan(theta / 4.0) * r;
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t0 = a0 + i * theta, t1 = t0 + theta;
      const Vec2 u0(std::cos(t0), std::sin(t0)), u1(std::cos(t1), std::sin(t1));
      // Exact end points of the whole arc avoid a gap from rounding of the angles.
      const Vec2 p0 = i == 0 ? start : Vec2(c + r * u0), p3 = i == n - 1 ? end : Vec2(c + r * u1);
      Bezier b{{p0, c + r * u0 + k * perp(u0), c + r * u1 - k * perp(u1), p3}};
      for (int s = 1; s < 16; ++s) worst = std::max(worst, std::abs((evaluate(b, s / 16.0) - c).norm() - r));
      pieces.push_back(std::move(b));
    }
    if (worst <= kArcTolerance_mm || n >= 256) return pieces;
  }
}

struct Importer {
  Diagnostics& out;
  detail::JsonReader r{out};
  double scale = 10.0;  // mm per pattern unit (centimetres by default)

  // An edge of the source loop as Bezier segments (usually one; arcs may give several).
  std::vector<Bezier> edge(const json& e, const Vec2& s, const Vec2& t, const std::string& at) {
    const Vec2 d = t - s;
    const json* curvature = r.optional(e, "curvature");
    if (!curvature) return {Bezier{{s, t}}};
    const auto relative = [&](const json& uv, const std::string& where) -> std::optional<Vec2> {
      auto p = r.vec2(uv, where);
      if (!p) return std::nullopt;
      return Vec2(s + p->x() * d + p->y() * perp(d));
    };
    if (curvature->is_array()) {  // old form: [u, v], a quadratic
      auto c = relative(*curvature, at + "/curvature");
      if (!c) return {};
      return {Bezier{{s, *c, t}}};
    }
    if (!r.object(*curvature, at + "/curvature", {"type", "params"})) return {};
    const json* type = r.required(*curvature, "type", at + "/curvature");
    const json* params = r.required(*curvature, "params", at + "/curvature");
    if (!type || !params) return {};
    auto kind = r.string(*type, at + "/curvature/type");
    if (!kind || !r.array(*params, at + "/curvature/params")) return {};
    const std::string pa = at + "/curvature/params";
    if (*kind == "quadratic" || *kind == "cubic") {
      const std::size_t need = *kind == "quadratic" ? 1 : 2;
      if (params->size() != need) {
        out.error(pa, *kind + " curvature needs " + std::to_string(need) + " control point(s), found " +
                          std::to_string(params->size()));
        return {};
      }
      Bezier b{{s}};
      for (std::size_t i = 0; i < need; ++i) {
        auto c = relative((*params)[i], pa + "/" + std::to_string(i));
        if (!c) return {};
        b.controls.push_back(*c);
      }
      b.controls.push_back(t);
      return {b};
    }
    if (*kind == "circle") {
      if (params->size() != 3) {
        out.error(pa, "circle curvature needs [radius, large_arc, right]");
        return {};
      }
      auto radius = r.number((*params)[0], pa + "/0"), large = r.number((*params)[1], pa + "/1"),
           right = r.number((*params)[2], pa + "/2");
      if (!radius || !large || !right) return {};
      const double rad = *radius * scale, chord = d.norm();
      if (rad < 0.5 * chord * (1.0 - 1e-9)) {
        out.error(pa + "/0", "arc radius " + std::to_string(*radius) + " is smaller than half the edge's chord");
        return {};
      }
      // Centre on the chord's bisector; for a small arc it lies opposite the bulge, for a large one beside it.
      const bool bulgeRight = *right != 0.0, isLarge = *large != 0.0;
      const double h = std::sqrt(std::max(0.0, rad * rad - 0.25 * chord * chord));
      const Vec2 mid = 0.5 * (s + t), left = perp(d) / chord;
      const Vec2 c = mid + (bulgeRight != isLarge ? 1.0 : -1.0) * h * left;
      const double a0 = std::atan2(s.y() - c.y(), s.x() - c.x()), a1 = std::atan2(t.y() - c.y(), t.x() - c.x());
      // Bulging to the right of S→E means turning counter-clockwise about the centre.
      double sweep = a1 - a0;
      if (bulgeRight) {
        while (sweep <= 0.0) sweep += 2 * M_PI;
      } else {
        while (sweep >= 0.0) sweep -= 2 * M_PI;
      }
      return arcToCubics(c, rad, a0, sweep, s, t);
    }
    out.error(at + "/curvature/type", "unknown curvature type '" + *kind + "' (quadratic, cubic or circle)");
    return {};
  }

  struct PanelMap {
    std::vector<int> firstSegment, segmentCount;  // per source edge: the segments it became
  };

  // Reads one panel; back panels (clockwise in GarmentCode) are mirrored to run counter-clockwise, and their
  // placement gains a half turn about Y so every 3D point stays where it was.
  std::optional<Panel> panel(const std::string& name, const json& pj, PanelMap& map) {
    const std::string at = "/pattern/panels/" + name;
    if (!r.object(pj, at, {"translation", "rotation", "vertices", "edges", "label"})) return std::nullopt;
    Panel p;
    p.name = name;
    p.fabric = "cotton";
    if (const json* l = r.optional(pj, "label"))
      if (auto v = r.string(*l, at + "/label")) p.metadata["label"] = *v;
    std::vector<Vec2> verts;
    const json* vj = r.required(pj, "vertices", at);
    const json* ej = r.required(pj, "edges", at);
    if (!vj || !ej || !r.array(*vj, at + "/vertices") || !r.array(*ej, at + "/edges")) return std::nullopt;
    for (std::size_t i = 0; i < vj->size(); ++i)
      if (auto v = r.vec2((*vj)[i], at + "/vertices/" + std::to_string(i))) verts.push_back(*v * scale);
    if (verts.size() != vj->size()) return std::nullopt;

    std::vector<std::vector<Bezier>> edges;
    int previousEnd = -1, firstStart = -1;
    for (std::size_t i = 0; i < ej->size(); ++i) {
      const std::string ea = at + "/edges/" + std::to_string(i);
      const json& e = (*ej)[i];
      if (!r.object(e, ea, {"endpoints", "curvature", "label"})) return std::nullopt;
      const json* ends = r.required(e, "endpoints", ea);
      if (!ends || !ends->is_array() || ends->size() != 2) {
        out.error(ea + "/endpoints", "expected [start, end] vertex indices");
        return std::nullopt;
      }
      auto i0 = r.integer((*ends)[0], ea + "/endpoints/0"), i1 = r.integer((*ends)[1], ea + "/endpoints/1");
      if (!i0 || !i1) return std::nullopt;
      for (int k : {*i0, *i1})
        if (k < 0 || k >= static_cast<int>(verts.size())) {
          out.error(ea + "/endpoints", "vertex index " + std::to_string(k) + " does not exist (panel has " +
                                           std::to_string(verts.size()) + " vertices)");
          return std::nullopt;
        }
      if (previousEnd >= 0 && *i0 != previousEnd) {
        out.error(ea, "edge does not start where the previous edge ends: the edge loop is broken");
        return std::nullopt;
      }
      if (firstStart < 0) firstStart = *i0;
      previousEnd = *i1;
      if (const json* l = r.optional(e, "label"))
        if (auto v = r.string(*l, ea + "/label")) p.metadata["edge." + std::to_string(i) + ".label"] = *v;
      edges.push_back(edge(e, verts[static_cast<std::size_t>(*i0)], verts[static_cast<std::size_t>(*i1)], ea));
      if (edges.back().empty()) return std::nullopt;
    }
    if (edges.empty() || previousEnd != firstStart) {
      out.error(at + "/edges", "edges do not form a closed loop");
      return std::nullopt;
    }

    for (const auto& pieces : edges) p.outline.insert(p.outline.end(), pieces.begin(), pieces.end());
    int next = 0;
    for (const auto& pieces : edges) {
      map.firstSegment.push_back(next);
      map.segmentCount.push_back(static_cast<int>(pieces.size()));
      next += static_cast<int>(pieces.size());
    }

    Vec3 rotation = Vec3::Zero(), translation = Vec3::Zero();
    if (const json* rj = r.optional(pj, "rotation"))
      if (auto v = r.vec3(*rj, at + "/rotation")) rotation = *v;
    if (const json* tj = r.optional(pj, "translation"))
      if (auto v = r.vec3(*tj, at + "/translation")) translation = *v * scale;
    p.placement.rotation_deg = rotation;
    p.placement.translation_mm = translation;
    if (panelArea(p) < 0.0) mirror(p);  // back panels: clockwise, right side facing −z
    return p;
  }

  // x → −x turns a clockwise loop counter-clockwise, keeping segment order and parameters. For points with
  // z = 0, R·diag(−1, 1, 1) = R·Ry(180°), so with rotation R·Ry(180°) every 3D point stays where it was.
  static void mirror(Panel& p) {
    for (Bezier& b : p.outline)
      for (Vec2& c : b.controls) c.x() = -c.x();
    const Mat3 turned = rotationMatrix(p.placement) * Eigen::AngleAxisd(M_PI, Vec3::UnitY()).toRotationMatrix();
    p.placement.rotation_deg = eulerXYZDegrees(turned);
  }

  // Angles (degrees) with R = Rz·Ry·Rx.
  static Vec3 eulerXYZDegrees(const Mat3& R) {
    const double sy = -R(2, 0);
    double x, y, z;
    if (std::abs(sy) < 1.0 - 1e-12) {
      y = std::asin(sy);
      x = std::atan2(R(2, 1), R(2, 2));
      z = std::atan2(R(1, 0), R(0, 0));
    } else {  // gimbal lock: fold x into z
      y = sy > 0 ? M_PI / 2 : -M_PI / 2;
      x = 0.0;
      z = std::atan2(-R(0, 1), R(1, 1));
    }
    const auto deg = [](double a) {
      const double d = a * 180.0 / M_PI;
      return std::abs(d) < 1e-9 ? 0.0 : d;  // no "-0" in files
    };
    return Vec3(deg(x), deg(y), deg(z));
  }

  // A stitch side {panel, edge} as a seam side over the segments that edge became.
  std::optional<SeamSide> side(const json& sj, const std::string& at, const std::map<std::string, PanelMap>& maps,
                               bool forward) {
    if (!r.object(sj, at, {"panel", "edge"})) return std::nullopt;
    const json* pj = r.required(sj, "panel", at);
    const json* ej = r.required(sj, "edge", at);
    if (!pj || !ej) return std::nullopt;
    auto name = r.string(*pj, at + "/panel");
    auto edgeIndex = r.integer(*ej, at + "/edge");
    if (!name || !edgeIndex) return std::nullopt;
    auto it = maps.find(*name);
    if (it == maps.end()) {
      out.error(at + "/panel", "stitch refers to missing panel '" + *name + "'");
      return std::nullopt;
    }
    const PanelMap& m = it->second;
    if (*edgeIndex < 0 || *edgeIndex >= static_cast<int>(m.firstSegment.size())) {
      out.error(at + "/edge", "panel '" + *name + "' has no edge " + std::to_string(*edgeIndex));
      return std::nullopt;
    }
    const int first = m.firstSegment[static_cast<std::size_t>(*edgeIndex)];
    const int count = m.segmentCount[static_cast<std::size_t>(*edgeIndex)];
    // Mirroring keeps segment order and parameters, so a mirrored panel's ranges and senses are unchanged.
    return SeamSide{*name, static_cast<double>(first), static_cast<double>(first + count),
                    forward ? SeamDirection::Forward : SeamDirection::Reverse};
  }

  PatternDocument document(const json& root) {
    PatternDocument doc;
    doc.fabrics.push_back({"cotton", 150.0, 2000.0, 200.0, 1e-5, 0.02, 0.3, 0.3});
    doc.metadata.extra["source_format"] = "garmentcode";
    if (!r.object(root, "", {"pattern", "parameters", "parameter_order", "properties"})) return doc;
    if (const json* props = r.optional(root, "properties"); props && props->is_object()) {
      if (const json* u = r.optional(*props, "units_in_meter"))
        if (auto v = r.number(*u, "/properties/units_in_meter")) {
          if (*v <= 0.0)
            out.error("/properties/units_in_meter", "units_in_meter must be positive");
          else
            scale = 1000.0 / *v;
        }
      if (const json* cc = r.optional(*props, "curvature_coords"))
        if (auto v = r.string(*cc, "/properties/curvature_coords"); v && *v != "relative")
          out.error("/properties/curvature_coords", "only relative curvature coordinates are supported, found '" + *v + "'");
    }
    const json* pattern = r.required(root, "pattern", "");
    if (!pattern || !pattern->is_object()) {
      if (pattern) out.error("/pattern", "expected an object");
      return doc;
    }
    const json* panels = r.required(*pattern, "panels", "/pattern");
    if (!panels) return doc;
    if (!panels->is_object()) {  // a map from panel name to panel
      out.error("/pattern/panels", "expected an object of panels by name, found " + detail::typeName(*panels));
      return doc;
    }
    std::vector<std::string> order;
    if (const json* po = r.optional(*pattern, "panel_order"); po && po->is_array())
      for (const json& n : *po)
        if (n.is_string() && panels->contains(n.get<std::string>())) order.push_back(n.get<std::string>());
    for (auto it = panels->begin(); it != panels->end(); ++it)
      if (std::find(order.begin(), order.end(), it.key()) == order.end()) order.push_back(it.key());

    std::map<std::string, PanelMap> maps;
    for (const std::string& name : order) {
      PanelMap m;
      if (auto p = panel(name, (*panels)[name], m)) {
        doc.panels.push_back(std::move(*p));
        maps[name] = std::move(m);
      }
    }
    const json* stitches = r.optional(*pattern, "stitches");
    if (stitches && r.array(*stitches, "/pattern/stitches"))
      for (std::size_t i = 0; i < stitches->size(); ++i) {
        const std::string at = "/pattern/stitches/" + std::to_string(i);
        const json& sj = (*stitches)[i];
        if (!sj.is_array() || sj.size() < 2 || sj.size() > 3) {
          out.error(at, "expected [sideA, sideB] or [sideA, sideB, \"right_wrong\"]");
          continue;
        }
        bool sameDirection = false;
        if (sj.size() == 3) {
          if (!sj[2].is_string() || sj[2].get<std::string>() != "right_wrong") {
            out.error(at + "/2", "unknown stitch flag (only \"right_wrong\" is known)");
            continue;
          }
          sameDirection = true;
        }
        // By default the two edges run in opposite directions along the seam; right_wrong: the same.
        auto a = side(sj[0], at + "/0", maps, true);
        auto b = side(sj[1], at + "/1", maps, sameDirection);
        if (!a || !b) continue;
        // Named after the source's stitch and edges, so a report's open seam can be found in the file.
        const std::string name = "stitch " + std::to_string(i) + ": " + a->panel + " edge " +
                                 sj[0]["edge"].dump() + " to " + b->panel + " edge " + sj[1]["edge"].dump();
        doc.seams.push_back({name, SeamKind::Sewing, *a, *b});
      }
    return doc;
  }
};

}  // namespace

bool looksLikeGarmentCode(const std::string& text) {
  const json root = json::parse(text, nullptr, false);
  return root.is_object() && root.contains("pattern") && root["pattern"].is_object() &&
         root["pattern"].contains("panels") && root["pattern"]["panels"].is_object();
}

PatternLoad importGarmentCode(const std::string& text) {
  PatternLoad result;
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded()) {
    // Let the native parser produce the located message.
    result.diagnostics = parsePattern(text).diagnostics;
    return result;
  }
  Diagnostics structural;
  Importer importer{structural};
  PatternDocument doc = importer.document(root);
  result.diagnostics = structural;
  if (structural.hasErrors()) return result;
  result.diagnostics.append(validateDocument(doc));
  if (!result.diagnostics.hasErrors()) result.document = std::move(doc);
  return result;
}

PatternLoad importGarmentCodeFile(const std::filesystem::path& path) {
  std::string text, error;
  if (!readFile(path, text, error)) {
    PatternLoad result;
    result.diagnostics.error("", error);
    return result;
  }
  return importGarmentCode(text);
}

PatternLoad loadAnyPattern(const std::filesystem::path& path) {
  std::string text, error;
  if (!readFile(path, text, error)) {
    PatternLoad result;
    result.diagnostics.error("", error);
    return result;
  }
  return looksLikeGarmentCode(text) ? importGarmentCode(text) : parsePattern(text);
}

}  // namespace seamster
