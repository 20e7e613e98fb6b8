// GarmentCode import: counts, areas and perimeters against the source geometry computed independently
// from the file, 3D placement preserved, seam senses, and clear errors on broken input.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "seamster/io/garmentcode.h"
#include "seamster/pattern/panel_geometry.h"

using namespace seamster;
using nlohmann::json;

namespace {

const std::filesystem::path kDir = std::filesystem::path(SEAMSTER_SHARED_DATA) / "patterns/garmentcode";
const char* kFiles[] = {"shirt_mean_specification.json", "hoody_mean_specification.json",
                        "flare_skirt_specification.json", "t-shirt_specification.json"};

json readJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Area (signed, CCW > 0) and perimeter of a source panel straight from the format's definitions: the
// polygon of its vertices plus, per curved edge, the exact circular segment or a fine Bernstein sampling.
std::pair<double, double> sourceAreaPerimeter(const json& panel) {
  std::vector<Vec2> v;
  for (const json& p : panel["vertices"]) v.emplace_back(p[0].get<double>(), p[1].get<double>());
  double twiceArea = 0.0, perimeter = 0.0;
  for (const json& e : panel["edges"]) {
    const Vec2 s = v[e["endpoints"][0].get<int>()], t = v[e["endpoints"][1].get<int>()];
    const Vec2 d = t - s, n(-d.y(), d.x());
    twiceArea += s.x() * t.y() - t.x() * s.y();
    if (!e.contains("curvature")) {
      perimeter += d.norm();
      continue;
    }
    const json& c = e["curvature"];
    if (c["type"] == "circle") {
      const double r = c["params"][0], L = d.norm();
      const bool large = c["params"][1].get<double>() != 0, right = c["params"][2].get<double>() != 0;
      double theta = 2 * std::asin(std::min(1.0, L / (2 * r)));
      if (large) theta = 2 * M_PI - theta;
      const double segment = 0.5 * r * r * (theta - std::sin(theta));
      twiceArea += 2 * (right ? segment : -segment);
      perimeter += r * theta;
      continue;
    }
    std::vector<Vec2> ctrl{s};
    for (const json& uv : c["params"]) ctrl.push_back(s + uv[0].get<double>() * d + uv[1].get<double>() * n);
    ctrl.push_back(t);
    const int N = 20000;
    Vec2 prev = s;
    for (int i = 1; i <= N; ++i) {
      const double u = static_cast<double>(i) / N;
      Vec2 p = Vec2::Zero();
      const int deg = static_cast<int>(ctrl.size()) - 1;
      for (int k = 0; k <= deg; ++k) {
        double binom = 1;
        for (int j = 1; j <= k; ++j) binom = binom * (deg - k + j) / j;
        p += binom * std::pow(u, k) * std::pow(1 - u, deg - k) * ctrl[static_cast<std::size_t>(k)];
      }
      perimeter += (p - prev).norm();
      // Area between the curve and its chord, by the shoelace sum over the sampled fan closed by the chord.
      twiceArea += (prev.x() * p.y() - p.x() * prev.y());
      prev = p;
    }
    twiceArea -= s.x() * t.y() - t.x() * s.y();  // the curve replaces the chord
  }
  return {0.5 * twiceArea, perimeter};
}

Vec3 garmentCodePlace(const json& panel, const Vec2& p) {
  const double k = M_PI / 180;
  const Vec3 r(panel["rotation"][0].get<double>() * k, panel["rotation"][1].get<double>() * k,
               panel["rotation"][2].get<double>() * k);
  const Mat3 R = (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(r.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  const Vec3 t(panel["translation"][0].get<double>(), panel["translation"][1].get<double>(),
               panel["translation"][2].get<double>());
  return 10.0 * (R * Vec3(p.x(), p.y(), 0) + t);  // centimetres to millimetres
}

}  // namespace

class GarmentCodeFile : public ::testing::TestWithParam<const char*> {};

TEST_P(GarmentCodeFile, ImportsWithTheSourceGeometry) {
  const auto file = kDir / GetParam();
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data not found at " << file;
  const json src = readJson(file);
  const PatternLoad load = importGarmentCodeFile(file);
  ASSERT_TRUE(load.document.has_value()) << load.diagnostics.items().front().message;
  const PatternDocument& doc = *load.document;
  EXPECT_EQ(doc.panels.size(), src["pattern"]["panels"].size());
  EXPECT_EQ(doc.seams.size(), src["pattern"]["stitches"].size());

  for (const Panel& p : doc.panels) {
    SCOPED_TRACE(p.name);
    const json& sp = src["pattern"]["panels"][p.name];
    auto [area, perimeter] = sourceAreaPerimeter(sp);
    // Areas in cm² → mm² (×100), lengths cm → mm (×10). Back panels are clockwise in the source.
    EXPECT_NEAR(panelArea(p), std::abs(area) * 100, 1e-3 * std::abs(area) * 100);
    EXPECT_NEAR(outlineLength(p), perimeter * 10, 1e-3 * perimeter * 10);
    EXPECT_GT(panelArea(p), 0.0);
    // Every source vertex lands at the same 3D point as GarmentCode places it.
    for (const json& e : sp["edges"]) {
      const json& v = sp["vertices"][e["endpoints"][0].get<int>()];
      const Vec3 expected = garmentCodePlace(sp, Vec2(v[0].get<double>(), v[1].get<double>()));
      double best = 1e9;
      for (const Bezier& b : p.outline) best = std::min(best, (placePoint(p.placement, b.start()) - expected).norm());
      EXPECT_LT(best, 1e-6);
    }
    if (sp.contains("label")) {
      EXPECT_EQ(p.metadata.at("label"), sp["label"].get<std::string>());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SharedPatterns, GarmentCodeFile, ::testing::ValuesIn(kFiles),
                         [](const auto& test) {
                           std::string n = test.param;
                           n = n.substr(0, n.find('_') == std::string::npos ? n.find('.') : n.find('_'));
                           std::erase(n, '-');
                           return n;
                         });

TEST(GarmentCode, CircularArcsAreWithinTolerance) {
  // A 50 cm semicircle bulging right of S→E, as a panel closed by its diameter.
  const std::string text = R"({"properties": {"units_in_meter": 100, "curvature_coords": "relative"},
    "pattern": {"panels": {"half_disc": {"translation": [0, 0, 0], "rotation": [0, 0, 0],
      "vertices": [[-50, 0], [50, 0]],
      "edges": [{"endpoints": [0, 1], "curvature": {"type": "circle", "params": [50, 0, 1]}},
                {"endpoints": [1, 0]}]}}, "stitches": []}})";
  const PatternLoad load = importGarmentCode(text);
  ASSERT_TRUE(load.document.has_value());
  const Panel& p = load.document->panels[0];
  EXPECT_NEAR(panelArea(p), 0.5 * M_PI * 500 * 500, 1e-4 * 0.5 * M_PI * 500 * 500);
  for (const Bezier& b : p.outline) {
    if (b.degree() != 3) continue;
    for (int i = 0; i <= 50; ++i) EXPECT_NEAR(evaluate(b, i / 50.0).norm(), 500.0, 0.05);
    EXPECT_LE(evaluate(b, 0.5).y(), 1e-9);  // bulges to the right of S→E, i.e. below the diameter
  }
}

TEST(GarmentCode, StitchSensesFollowTheFormat) {
  // Two squares side by side; the shared side is stitched. Default: opposite senses; right_wrong: same.
  const auto pattern = [](const std::string& flag) {
    return R"({"pattern": {"panels": {
      "a": {"translation": [0, 0, 0], "rotation": [0, 0, 0], "vertices": [[0,0],[10,0],[10,10],[0,10]],
            "edges": [{"endpoints":[0,1]},{"endpoints":[1,2]},{"endpoints":[2,3]},{"endpoints":[3,0]}]},
      "b": {"translation": [10, 0, 0], "rotation": [0, 0, 0], "vertices": [[0,0],[10,0],[10,10],[0,10]],
            "edges": [{"endpoints":[0,1]},{"endpoints":[1,2]},{"endpoints":[2,3]},{"endpoints":[3,0]}]}},
      "stitches": [[{"panel": "a", "edge": 1}, {"panel": "b", "edge": 3})" + flag + "]]}}";
  };
  const PatternLoad plain = importGarmentCode(pattern(""));
  ASSERT_TRUE(plain.document.has_value());
  const Seam& s = plain.document->seams[0];
  EXPECT_EQ(s.a.direction, SeamDirection::Forward);
  EXPECT_EQ(s.b.direction, SeamDirection::Reverse);
  EXPECT_EQ(s.a.from, 1.0);
  EXPECT_EQ(s.b.from, 3.0);
  EXPECT_EQ(s.name, "stitch 0: a edge 1 to b edge 3");  // findable in the source file from a run report
  const PatternLoad rw = importGarmentCode(pattern(R"(, "right_wrong")"));
  ASSERT_TRUE(rw.document.has_value());
  EXPECT_EQ(rw.document->seams[0].b.direction, SeamDirection::Forward);
}

TEST(GarmentCode, BrokenInputNamesThePlace) {
  const auto errorAt = [](const std::string& text, const std::string& location) {
    const PatternLoad load = importGarmentCode(text);
    EXPECT_FALSE(load.document.has_value());
    for (const Diagnostic& d : load.diagnostics.items())
      if (d.location == location) return true;
    ADD_FAILURE() << "no error at " << location << "; first: "
                  << (load.diagnostics.empty() ? "none" : load.diagnostics.items()[0].location);
    return false;
  };
  const std::string head = R"({"pattern": {"panels": {"p": {"translation": [0,0,0], "rotation": [0,0,0], "vertices": [[0,0],[10,0],[10,10]], "edges": [)";
  errorAt(head + R"({"endpoints":[0,1]},{"endpoints":[1,7]},{"endpoints":[2,0]}]}}, "stitches": []}})",
          "/pattern/panels/p/edges/1/endpoints");
  errorAt(head + R"({"endpoints":[0,1]},{"endpoints":[2,0]},{"endpoints":[1,2]}]}}, "stitches": []}})",
          "/pattern/panels/p/edges/1");
  errorAt(head + R"({"endpoints":[0,1],"curvature":{"type":"spline","params":[]}},{"endpoints":[1,2]},{"endpoints":[2,0]}]}}, "stitches": []}})",
          "/pattern/panels/p/edges/0/curvature/type");
  errorAt(head + R"({"endpoints":[0,1]},{"endpoints":[1,2]},{"endpoints":[2,0]}]}}, "stitches": [[{"panel":"q","edge":0},{"panel":"p","edge":1}]]}})",
          "/pattern/stitches/0/0/panel");
  errorAt(head + R"({"endpoints":[0,1]},{"endpoints":[1,2]},{"endpoints":[2,0]}]}}, "stitches": [[{"panel":"p","edge":0},{"panel":"p","edge":9}]]}})",
          "/pattern/stitches/0/1/edge");
  errorAt(R"({"pattern": {"panels": []}})", "/pattern/panels");
  EXPECT_TRUE(importGarmentCode("{not json").diagnostics.hasErrors());
}

TEST(GarmentCode, LoadAnyPatternDetectsTheFormat) {
  const auto file = kDir / "flare_skirt_specification.json";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "shared data not found";
  EXPECT_TRUE(looksLikeGarmentCode(readText(file)));
  EXPECT_TRUE(loadAnyPattern(file).document.has_value());
  EXPECT_FALSE(looksLikeGarmentCode(readText(std::filesystem::path(SEAMSTER_PATTERNS) / "skirt_two_panel.json")));
  EXPECT_TRUE(loadAnyPattern(std::filesystem::path(SEAMSTER_PATTERNS) / "skirt_two_panel.json").document.has_value());
}
