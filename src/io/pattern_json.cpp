#include "seamster/io/pattern_json.h"

#include "json_reader.h"
#include "pattern_migration.h"
#include "seamster/io/atomic_file.h"
#include "seamster/pattern/validation.h"

namespace seamster {

using nlohmann::json;
using detail::JsonReader;

namespace {

std::string lineColumn(const std::string& text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// ---- reading -------------------------------------------------------------------------------------------

struct DocumentReader {
  JsonReader r;

  std::optional<Bezier> curve(const json& j, const std::string& at) {
    if (!r.object(j, at, {"controls"})) return std::nullopt;
    const json* controls = r.required(j, "controls", at);
    if (!controls || !r.array(*controls, at + "/controls")) return std::nullopt;
    Bezier b;
    bool ok = true;
    for (std::size_t k = 0; k < controls->size(); ++k) {
      auto p = r.vec2((*controls)[k], at + "/controls/" + std::to_string(k));
      ok = ok && p.has_value();
      if (p) b.controls.push_back(*p);
    }
    if (!ok) return std::nullopt;
    return b;
  }

  Fabric fabric(const json& j, const std::string& at) {
    Fabric f;
    if (!r.object(j, at, {"name", "density_gsm", "stretch_stiffness", "shear_stiffness", "bend_stiffness",
                          "damping", "thickness_mm", "friction"}))
      return f;
    if (const json* n = r.required(j, "name", at))
      if (auto s = r.string(*n, at + "/name")) f.name = *s;
    r.readNumber(j, "density_gsm", at, f.density_gsm);
    r.readNumber(j, "stretch_stiffness", at, f.stretch_stiffness);
    r.readNumber(j, "shear_stiffness", at, f.shear_stiffness);
    r.readNumber(j, "bend_stiffness", at, f.bend_stiffness);
    r.readNumber(j, "damping", at, f.damping);
    r.readNumber(j, "thickness_mm", at, f.thickness_mm);
    r.readNumber(j, "friction", at, f.friction);
    return f;
  }

  std::map<std::string, std::string> stringMap(const json& j, const std::string& at) {
    std::map<std::string, std::string> m;
    if (!j.is_object()) {
      r.diagnostics().error(at, "expected an object of strings, found " + detail::typeName(j));
      return m;
    }
    for (auto it = j.begin(); it != j.end(); ++it)
      if (auto s = r.string(it.value(), at + "/" + it.key())) m[it.key()] = *s;
    return m;
  }

  Panel panel(const json& j, const std::string& at) {
    Panel p;
    if (!r.object(j, at, {"name", "fabric", "segments", "internal_lines", "placement", "grain", "metadata"})) return p;
    if (const json* n = r.required(j, "name", at))
      if (auto s = r.string(*n, at + "/name")) p.name = *s;
    r.readString(j, "fabric", at, p.fabric);
    if (const json* segs = r.required(j, "segments", at); segs && r.array(*segs, at + "/segments"))
      for (std::size_t s = 0; s < segs->size(); ++s)
        if (auto b = curve((*segs)[s], at + "/segments/" + std::to_string(s))) p.outline.push_back(*b);
    if (const json* lines = r.optional(j, "internal_lines"); lines && r.array(*lines, at + "/internal_lines"))
      for (std::size_t i = 0; i < lines->size(); ++i) {
        const std::string la = at + "/internal_lines/" + std::to_string(i);
        const json& lj = (*lines)[i];
        if (!r.object(lj, la, {"name", "kind", "controls"})) continue;
        InternalLine line;
        r.readString(lj, "name", la, line.name);
        if (const json* k = r.required(lj, "kind", la))
          if (auto s = r.string(*k, la + "/kind")) {
            if (auto kind = internalLineKindFromString(*s))
              line.kind = *kind;
            else
              r.diagnostics().error(la + "/kind", "unknown internal line kind '" + *s + "' (fold, dart or placement)");
          }
        if (auto b = curve(json{{"controls", lj.value("controls", json())}}, la)) line.curve = *b;
        p.internalLines.push_back(line);
      }
    if (const json* pl = r.optional(j, "placement"); pl && r.object(*pl, at + "/placement", {"rotation_deg", "translation_mm"})) {
      if (const json* rot = r.optional(*pl, "rotation_deg"))
        if (auto v = r.vec3(*rot, at + "/placement/rotation_deg")) p.placement.rotation_deg = *v;
      if (const json* tr = r.optional(*pl, "translation_mm"))
        if (auto v = r.vec3(*tr, at + "/placement/translation_mm")) p.placement.translation_mm = *v;
    }
    if (const json* g = r.optional(j, "grain"); g && r.object(*g, at + "/grain", {"from", "to"})) {
      GrainLine grain;
      if (const json* f = r.required(*g, "from", at + "/grain"))
        if (auto v = r.vec2(*f, at + "/grain/from")) grain.from = *v;
      if (const json* t = r.required(*g, "to", at + "/grain"))
        if (auto v = r.vec2(*t, at + "/grain/to")) grain.to = *v;
      p.grain = grain;
    }
    if (const json* m = r.optional(j, "metadata")) p.metadata = stringMap(*m, at + "/metadata");
    return p;
  }

  SeamSide side(const json& j, const std::string& at) {
    SeamSide s;
    if (!r.object(j, at, {"panel", "from", "to", "segments", "direction"})) return s;
    if (const json* p = r.required(j, "panel", at))
      if (auto v = r.string(*p, at + "/panel")) s.panel = *v;
    // Either a curve parameter range (from, to) or a segment range shorthand [first, last].
    if (const json* segs = r.optional(j, "segments")) {
      if (r.optional(j, "from") || r.optional(j, "to"))
        r.diagnostics().error(at, "give either 'segments' or 'from'/'to', not both");
      if (!segs->is_array() || segs->size() != 2) {
        r.diagnostics().error(at + "/segments", "expected a segment range [first, last]");
      } else {
        auto first = r.integer((*segs)[0], at + "/segments/0"), last = r.integer((*segs)[1], at + "/segments/1");
        if (first && last) {
          s.from = *first;
          s.to = *last + 1;
        }
      }
    } else {
      if (const json* f = r.required(j, "from", at))
        if (auto v = r.number(*f, at + "/from")) s.from = *v;
      if (const json* t = r.required(j, "to", at))
        if (auto v = r.number(*t, at + "/to")) s.to = *v;
    }
    if (const json* d = r.optional(j, "direction"))
      if (auto v = r.string(*d, at + "/direction")) {
        if (auto dir = seamDirectionFromString(*v))
          s.direction = *dir;
        else
          r.diagnostics().error(at + "/direction", "unknown direction '" + *v + "' (forward or reverse)");
      }
    return s;
  }

  Seam seam(const json& j, const std::string& at) {
    Seam s;
    if (!r.object(j, at, {"name", "kind", "a", "b"})) return s;
    r.readString(j, "name", at, s.name);
    if (const json* k = r.required(j, "kind", at))
      if (auto v = r.string(*k, at + "/kind")) {
        if (auto kind = seamKindFromString(*v))
          s.kind = *kind;
        else
          r.diagnostics().error(at + "/kind", "unknown seam kind '" + *v + "' (sewing, dart or attaching)");
      }
    if (const json* a = r.required(j, "a", at)) s.a = side(*a, at + "/a");
    if (const json* b = r.required(j, "b", at)) s.b = side(*b, at + "/b");
    return s;
  }

  Junction junction(const json& j, const std::string& at) {
    Junction jn;
    if (!r.object(j, at, {"name", "points"})) return jn;
    r.readString(j, "name", at, jn.name);
    if (const json* pts = r.required(j, "points", at); pts && r.array(*pts, at + "/points"))
      for (std::size_t k = 0; k < pts->size(); ++k) {
        const std::string pa = at + "/points/" + std::to_string(k);
        const json& pj = (*pts)[k];
        if (!r.object(pj, pa, {"panel", "at"})) continue;
        JunctionPoint jp;
        if (const json* p = r.required(pj, "panel", pa))
          if (auto v = r.string(*p, pa + "/panel")) jp.panel = *v;
        if (const json* a = r.required(pj, "at", pa))
          if (auto v = r.number(*a, pa + "/at")) jp.at = *v;
        jn.points.push_back(jp);
      }
    return jn;
  }

  Scene scene(const json& j, const std::string& at) {
    Scene sc;
    if (!r.object(j, at, {"body", "obstacles"})) return sc;
    r.readString(j, "body", at, sc.body);
    if (const json* obs = r.optional(j, "obstacles"); obs && r.array(*obs, at + "/obstacles"))
      for (std::size_t i = 0; i < obs->size(); ++i) {
        const std::string oa = at + "/obstacles/" + std::to_string(i);
        const json& oj = (*obs)[i];
        if (!r.object(oj, oa, {"kind", "centre_mm", "axis", "radius_mm", "minor_radius_mm", "height_mm"})) continue;
        Obstacle o;
        if (const json* k = r.required(oj, "kind", oa))
          if (auto v = r.string(*k, oa + "/kind")) {
            if (auto kind = obstacleKindFromString(*v))
              o.kind = *kind;
            else
              r.diagnostics().error(oa + "/kind", "unknown obstacle '" + *v + "' (cylinder, torus or table)");
          }
        if (const json* c = r.optional(oj, "centre_mm"))
          if (auto v = r.vec3(*c, oa + "/centre_mm")) o.centre_mm = *v;
        if (const json* a = r.optional(oj, "axis"))
          if (auto v = r.vec3(*a, oa + "/axis")) o.axis = *v;
        r.readNumber(oj, "radius_mm", oa, o.radius_mm);
        r.readNumber(oj, "minor_radius_mm", oa, o.minor_radius_mm);
        r.readNumber(oj, "height_mm", oa, o.height_mm);
        sc.obstacles.push_back(o);
      }
    return sc;
  }

  template <typename T, typename F>
  void list(const json& root, const char* key, std::vector<T>& into, F&& readOne) {
    const json* arr = r.optional(root, key);
    if (!arr || !r.array(*arr, std::string("/") + key)) return;
    for (std::size_t i = 0; i < arr->size(); ++i) into.push_back(readOne((*arr)[i], "/" + std::string(key) + "/" + std::to_string(i)));
  }

  PatternDocument document(const json& root) {
    PatternDocument doc;
    if (const json* m = r.optional(root, "metadata"); m && r.object(*m, "/metadata", {"title", "author", "description", "extra"})) {
      r.readString(*m, "title", "/metadata", doc.metadata.title);
      r.readString(*m, "author", "/metadata", doc.metadata.author);
      r.readString(*m, "description", "/metadata", doc.metadata.description);
      if (const json* e = r.optional(*m, "extra")) doc.metadata.extra = stringMap(*e, "/metadata/extra");
    }
    list(root, "fabrics", doc.fabrics, [&](const json& j, const std::string& at) { return fabric(j, at); });
    list(root, "panels", doc.panels, [&](const json& j, const std::string& at) { return panel(j, at); });
    list(root, "seams", doc.seams, [&](const json& j, const std::string& at) { return seam(j, at); });
    list(root, "junctions", doc.junctions, [&](const json& j, const std::string& at) { return junction(j, at); });
    if (const json* s = r.optional(root, "scene")) doc.scene = scene(*s, "/scene");
    return doc;
  }
};

// ---- writing -------------------------------------------------------------------------------------------

json point(const Vec2& p) { return json::array({p.x(), p.y()}); }
json point(const Vec3& p) { return json::array({p.x(), p.y(), p.z()}); }

json curveJson(const Bezier& b) {
  json controls = json::array();
  for (const Vec2& p : b.controls) controls.push_back(point(p));
  return controls;
}

json toJson(const PatternDocument& doc) {
  json root;
  root["format"] = kPatternFormatName;
  root["version"] = kPatternFormatVersion;
  root["units"] = "mm";
  root["metadata"] = {{"title", doc.metadata.title}, {"author", doc.metadata.author},
                      {"description", doc.metadata.description}, {"extra", doc.metadata.extra}};
  root["fabrics"] = json::array();
  for (const Fabric& f : doc.fabrics)
    root["fabrics"].push_back({{"name", f.name}, {"density_gsm", f.density_gsm},
                               {"stretch_stiffness", f.stretch_stiffness}, {"shear_stiffness", f.shear_stiffness},
                               {"bend_stiffness", f.bend_stiffness}, {"damping", f.damping},
                               {"thickness_mm", f.thickness_mm}, {"friction", f.friction}});
  root["panels"] = json::array();
  for (const Panel& p : doc.panels) {
    json pj;
    pj["name"] = p.name;
    pj["fabric"] = p.fabric;
    pj["segments"] = json::array();
    for (const Bezier& b : p.outline) pj["segments"].push_back({{"controls", curveJson(b)}});
    pj["internal_lines"] = json::array();
    for (const InternalLine& l : p.internalLines)
      pj["internal_lines"].push_back({{"name", l.name}, {"kind", toString(l.kind)}, {"controls", curveJson(l.curve)}});
    pj["placement"] = {{"rotation_deg", point(p.placement.rotation_deg)},
                       {"translation_mm", point(p.placement.translation_mm)}};
    if (p.grain) pj["grain"] = {{"from", point(p.grain->from)}, {"to", point(p.grain->to)}};
    pj["metadata"] = p.metadata;
    root["panels"].push_back(pj);
  }
  const auto sideJson = [](const SeamSide& s) {
    return json{{"panel", s.panel}, {"from", s.from}, {"to", s.to}, {"direction", toString(s.direction)}};
  };
  root["seams"] = json::array();
  for (const Seam& s : doc.seams)
    root["seams"].push_back({{"name", s.name}, {"kind", toString(s.kind)}, {"a", sideJson(s.a)}, {"b", sideJson(s.b)}});
  root["junctions"] = json::array();
  for (const Junction& jn : doc.junctions) {
    json pts = json::array();
    for (const JunctionPoint& jp : jn.points) pts.push_back({{"panel", jp.panel}, {"at", jp.at}});
    root["junctions"].push_back({{"name", jn.name}, {"points", pts}});
  }
  json obstacles = json::array();
  for (const Obstacle& o : doc.scene.obstacles)
    obstacles.push_back({{"kind", toString(o.kind)}, {"centre_mm", point(o.centre_mm)}, {"axis", point(o.axis)},
                         {"radius_mm", o.radius_mm}, {"minor_radius_mm", o.minor_radius_mm}, {"height_mm", o.height_mm}});
  root["scene"] = {{"body", doc.scene.body}, {"obstacles", obstacles}};
  return root;
}

}  // namespace

PatternLoad parsePattern(const std::string& text) {
  PatternLoad result;
  Diagnostics& out = result.diagnostics;
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message ends with the reason after "; "; keep that part, locate it ourselves.
    std::string why = e.what();
    if (auto pos = why.find(": syntax error"); pos != std::string::npos) why = why.substr(pos + 2);
    const std::size_t start = e.byte > 8 ? e.byte - 8 : 0;
    const std::string near = text.substr(start, 16);
    if (near.find("NaN") != std::string::npos || near.find("Infinity") != std::string::npos)
      why += " (NaN and Infinity are not numbers in JSON)";
    out.error(lineColumn(text, e.byte > 0 ? e.byte - 1 : 0), "malformed JSON: " + why);
    return result;
  } catch (const json::exception& e) {
    // A number too large for a double (e.g. 1e999) would become infinite: refuse it, and point at it.
    std::string why = e.what(), location;
    if (auto q0 = why.find('\''), q1 = why.rfind('\''); q0 != std::string::npos && q1 > q0)
      if (auto at = text.find(why.substr(q0 + 1, q1 - q0 - 1)); at != std::string::npos) location = lineColumn(text, at);
    out.error(location, "number is not finite (too large for a double): " + why.substr(why.find(']') + 2));
    return result;
  }
  JsonReader r(out);
  if (!r.object(root, "", {"format", "version", "units", "metadata", "fabrics", "panels", "seams", "junctions", "scene"}))
    return result;
  if (const json* f = r.optional(root, "format"))
    if (auto s = r.string(*f, "/format"); s && *s != kPatternFormatName)
      out.error("/format", "not a Seamster pattern (format is '" + *s + "', expected '" + kPatternFormatName + "')");
  if (const json* u = r.optional(root, "units"))
    if (auto s = r.string(*u, "/units"); s && *s != "mm")
      out.error("/units", "pattern units must be 'mm', found '" + *s + "'");
  const json* v = r.required(root, "version", "");
  if (!v) return result;
  auto version = r.integer(*v, "/version");
  if (!version || !detail::migratePattern(root, *version, out)) return result;

  DocumentReader reader{JsonReader(out)};
  PatternDocument doc = reader.document(root);
  if (out.hasErrors()) return result;  // structure is broken: semantic checks would only repeat it
  out.append(validateDocument(doc));
  if (!out.hasErrors()) result.document = std::move(doc);
  return result;
}

PatternLoad loadPattern(const std::filesystem::path& path) {
  std::string text, error;
  if (!readFile(path, text, error)) {
    PatternLoad result;
    result.diagnostics.error("", error);
    return result;
  }
  return parsePattern(text);
}

std::string serializePattern(const PatternDocument& doc) { return toJson(doc).dump(2) + "\n"; }

std::string savePattern(const PatternDocument& doc, const std::filesystem::path& path) {
  return writeFileAtomically(path, serializePattern(doc));
}

}  // namespace seamster
