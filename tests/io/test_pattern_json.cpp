// The pattern document round-trips byte for byte, and the examples are in canonical form.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "seamster/io/pattern_json.h"

using namespace seamster;

namespace {

std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::filesystem::path> examples() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(SEAMSTER_PATTERNS))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(PatternJson, ExamplesLoadAndRoundTripByteForByte) {
  const auto files = examples();
  ASSERT_GE(files.size(), 3u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const std::string text = readText(file);
    const PatternLoad load = parsePattern(text);
    ASSERT_TRUE(load.document.has_value());
    EXPECT_FALSE(load.diagnostics.hasErrors());
    // The examples are stored canonically: saving what was loaded gives the same bytes.
    EXPECT_EQ(serializePattern(*load.document), text);
    // And load(save(doc)) == doc.
    const PatternLoad again = parsePattern(serializePattern(*load.document));
    ASSERT_TRUE(again.document.has_value());
    EXPECT_EQ(*again.document, *load.document);
  }
}

TEST(PatternJson, EveryFieldSurvivesTheRoundTrip) {
  PatternDocument doc;
  doc.metadata = {"Test", "Seamster", "all fields", {{"source", "unit test"}}};
  doc.fabrics.push_back({"denim", 350.0, 9000.0, 900.0, 2e-5, 0.05, 0.8, 0.45});
  Panel p;
  p.name = "front";
  p.fabric = "denim";
  p.outline = {Bezier{{Vec2(0, 0), Vec2(100, 0)}}, Bezier{{Vec2(100, 0), Vec2(130, 40), Vec2(100, 100)}},
               Bezier{{Vec2(100, 100), Vec2(66, 110), Vec2(33, 90), Vec2(0, 100)}}, Bezier{{Vec2(0, 100), Vec2(0, 0)}}};
  p.internalLines.push_back({"fold", InternalLineKind::Fold, Bezier{{Vec2(50, 10), Vec2(50, 90)}}});
  p.placement = {Vec3(0, 180, 0), Vec3(1.5, 1000.25, -120)};
  p.grain = GrainLine{Vec2(20, 10), Vec2(20, 90)};
  p.metadata = {{"label", "body"}};
  doc.panels.push_back(p);
  Panel q = p;
  q.name = "back";
  q.internalLines.clear();
  q.grain.reset();
  doc.panels.push_back(q);
  doc.panels.push_back([&] {
    Panel r = q;
    r.name = "yoke";
    return r;
  }());
  doc.seams.push_back({"side", SeamKind::Sewing, {"front", 1.0, 2.0, SeamDirection::Forward},
                       {"back", 3.0, 4.0, SeamDirection::Reverse}});
  doc.seams.push_back({"overlay", SeamKind::Attaching, {"front", 0.25, 0.75, SeamDirection::Forward},
                       {"yoke", 0.25, 0.75, SeamDirection::Forward}});
  doc.junctions.push_back({"corner", {{"front", 0.0}, {"back", 1.0}, {"yoke", 2.0}}});
  doc.scene.body = "none";
  doc.scene.obstacles.push_back({ObstacleKind::Torus, Vec3(0, 500, 0), Vec3::UnitY(), 200.0, 50.0, 0.0});

  const std::string text = serializePattern(doc);
  const PatternLoad load = parsePattern(text);
  ASSERT_TRUE(load.document.has_value()) << [&] {
    std::string all;
    for (const Diagnostic& d : load.diagnostics.items()) all += formatDiagnostic(d, "doc") + "\n";
    return all;
  }();
  EXPECT_EQ(*load.document, doc);
  EXPECT_EQ(serializePattern(*load.document), text);
}

TEST(PatternJson, SegmentRangeShorthandMeansWholeSegments) {
  std::string text = readText(std::filesystem::path(SEAMSTER_PATTERNS) / "rectangle_pair.json");
  const std::string from = "\"direction\": \"forward\",\n        \"from\": 1.0,\n        \"panel\": \"left\",\n        \"to\": 2.0";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "\"direction\": \"forward\", \"panel\": \"left\", \"segments\": [1, 1]");
  const PatternLoad load = parsePattern(text);
  ASSERT_TRUE(load.document.has_value());
  EXPECT_EQ(load.document->seams[0].a.from, 1.0);
  EXPECT_EQ(load.document->seams[0].a.to, 2.0);
}

TEST(PatternJson, UnknownFieldsAreWarnedAboutNotLost) {
  std::string text = readText(std::filesystem::path(SEAMSTER_PATTERNS) / "rectangle_pair.json");
  text.insert(text.find('{') + 1, "\n  \"colour\": \"blue\",");
  const PatternLoad load = parsePattern(text);
  ASSERT_TRUE(load.document.has_value());
  ASSERT_EQ(load.diagnostics.items().size(), 1u);
  EXPECT_EQ(load.diagnostics.items()[0].location, "/colour");
  EXPECT_EQ(load.diagnostics.items()[0].severity, Severity::Warning);
}

TEST(PatternJson, SaveIsAtomicAndKeepsABackup) {
  const auto dir = std::filesystem::temp_directory_path() / "seamster_test_save";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const PatternLoad load = loadPattern(std::filesystem::path(SEAMSTER_PATTERNS) / "skirt_two_panel.json");
  ASSERT_TRUE(load.document);
  const auto file = dir / "skirt.json";
  ASSERT_EQ(savePattern(*load.document, file), "");
  PatternDocument changed = *load.document;
  changed.metadata.title = "changed";
  ASSERT_EQ(savePattern(changed, file), "");
  EXPECT_EQ(loadPattern(file).document->metadata.title, "changed");
  auto bak = file;
  bak += ".bak";
  EXPECT_EQ(loadPattern(bak).document->metadata.title, load.document->metadata.title);
  std::filesystem::remove_all(dir);
}
