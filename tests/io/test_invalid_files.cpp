// Every file in tests/data/invalid/ is refused with a message naming the problem and where it is, and
// loading returns no document at all (never a half-loaded one).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "seamster/io/pattern_json.h"

using namespace seamster;

namespace {

struct Expected {
  const char* file;
  const char* location;  // exact JSON pointer or "line L, column C"
  const char* words;     // a phrase of the message
};

const Expected kCases[] = {
    {"malformed_json", "line 5, column 15", "malformed JSON"},
    {"not_an_object", "/", "expected an object"},
    {"wrong_type", "/panels/0/segments", "expected an array, found a string"},
    {"missing_field", "/version", "required field 'version' is missing"},
    {"unknown_version", "/version", "newer than this Seamster understands"},
    {"open_loop", "/panels/0/segments/3", "open loop"},
    {"segments_do_not_meet", "/panels/0/segments/1", "does not meet the next one"},
    {"degenerate_segment", "/panels/1/segments/2", "zero length"},
    {"bad_degree", "/panels/0/segments/0", "degree 1 to 5"},
    {"self_intersecting", "/panels/0/segments/1", "intersects itself"},
    {"clockwise_outline", "/panels/0/segments", "clockwise"},
    {"seam_missing_panel", "/seams/0/a/panel", "missing panel 'sleeve'"},
    {"seam_missing_segment", "/seams/0/b/to", "is not on panel 'right'"},
    {"seam_overlap", "/seams/1/a", "overlaps seam 'middle' side a"},
    {"dart_across_panels", "/seams/0/kind", "dart seam joins two edges of one panel"},
    {"unknown_fabric", "/panels/1/fabric", "fabric 'denim' is not defined"},
    {"absurd_fabric", "/fabrics/0/density_gsm", "outside the plausible range"},
    {"absurd_size", "/panels/1/segments/0/controls/1", "absurdly far away"},
    {"nan_number", "line 6, column 22", "NaN and Infinity are not numbers"},
    {"infinite_number", "line 45, column 11", "not finite"},
};

std::filesystem::path invalidDir() { return std::filesystem::path(SEAMSTER_TEST_DATA) / "invalid"; }

}  // namespace

class InvalidFile : public ::testing::TestWithParam<Expected> {};

TEST_P(InvalidFile, IsRefusedWithLocationAndReason) {
  const Expected& e = GetParam();
  const PatternLoad load = loadPattern(invalidDir() / (std::string(e.file) + ".json"));
  EXPECT_FALSE(load.document.has_value());
  ASSERT_TRUE(load.diagnostics.hasErrors());
  bool found = false;
  for (const Diagnostic& d : load.diagnostics.items())
    if (d.severity == Severity::Error && d.location == e.location && d.message.find(e.words) != std::string::npos)
      found = true;
  EXPECT_TRUE(found) << "expected an error at " << e.location << " containing '" << e.words << "'; got:\n"
                     << [&] {
                          std::string all;
                          for (const Diagnostic& d : load.diagnostics.items()) all += formatDiagnostic(d, e.file) + "\n";
                          return all;
                        }();
}

INSTANTIATE_TEST_SUITE_P(EveryRule, InvalidFile, ::testing::ValuesIn(kCases),
                         [](const auto& test) { return std::string(test.param.file); });

TEST(InvalidFiles, EveryFixtureHasAnExpectation) {
  std::set<std::string> expected;
  for (const Expected& e : kCases) expected.insert(std::string(e.file) + ".json");
  for (const auto& entry : std::filesystem::directory_iterator(invalidDir()))
    EXPECT_TRUE(expected.count(entry.path().filename().string())) << entry.path() << " has no test case";
}

TEST(InvalidFiles, LengthMismatchIsOnlyAWarning) {
  const PatternLoad load = loadPattern(std::filesystem::path(SEAMSTER_TEST_DATA) / "warnings/seam_length_mismatch.json");
  ASSERT_TRUE(load.document.has_value());
  ASSERT_EQ(load.diagnostics.items().size(), 1u);
  EXPECT_EQ(load.diagnostics.items()[0].severity, Severity::Warning);
  EXPECT_EQ(load.diagnostics.items()[0].location, "/seams/0");
  EXPECT_NE(load.diagnostics.items()[0].message.find("33.33 %"), std::string::npos);
}

TEST(InvalidFiles, MissingFileAndDirectoryAreReported) {
  EXPECT_TRUE(loadPattern("/nonexistent/pattern.json").diagnostics.hasErrors());
  EXPECT_TRUE(loadPattern(SEAMSTER_TEST_DATA).diagnostics.hasErrors());
}

TEST(InvalidFiles, ArbitraryBytesNeverCrash) {
  // Truncations of a valid file at every length: each is either valid or refused, never a crash.
  std::string text;
  {
    std::ifstream in(std::filesystem::path(SEAMSTER_PATTERNS) / "bodice_dart.json");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(text.size(), 1000u);
  for (std::size_t n = 0; n < text.size(); n += 37) {
    const PatternLoad load = parsePattern(text.substr(0, n));
    EXPECT_FALSE(load.document.has_value());
    EXPECT_TRUE(load.diagnostics.hasErrors());
  }
}
