// The measurements file: round trip, and errors that point at the offending value.
#include <gtest/gtest.h>

#include "seamster/io/measurements_json.h"

namespace seamster {
namespace {

Measurements sample() {
  Measurements m;
  m.bust_girth = 998.4;
  m.waist_girth = 843.3;
  m.hip_girth = 1034.8;
  m.neck_base_girth = 390.0;
  m.back_waist_length = 410.5;
  m.inside_leg_length = 752.0;
  m.arm_length = 539.7;
  m.height = 1719.9;
  return m;
}

TEST(MeasurementsJson, RoundTrips) {
  Diagnostics diag;
  const std::optional<Measurements> back = parseMeasurements(serializeMeasurements(sample()), diag);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(diag.empty());
  EXPECT_EQ(*back, sample());
}

TEST(MeasurementsJson, ErrorsNameTheValue) {
  Diagnostics invalid;
  EXPECT_FALSE(parseMeasurements("{", invalid).has_value());
  EXPECT_EQ(invalid.items().at(0).message, "not valid JSON");

  Diagnostics missing;
  EXPECT_FALSE(parseMeasurements(R"({"measurements_mm": {"bust_girth": 900}})", missing).has_value());
  EXPECT_EQ(missing.items().size(), 7u);
  EXPECT_EQ(missing.items().at(0).location, "/measurements_mm/waist_girth");

  std::string text = serializeMeasurements(sample());
  text.replace(text.find("1719.9"), 6, "-5");
  Diagnostics negative;
  EXPECT_FALSE(parseMeasurements(text, negative).has_value());
  EXPECT_EQ(negative.items().at(0).location, "/measurements_mm/height");

  Diagnostics noObject;
  EXPECT_FALSE(parseMeasurements("[]", noObject).has_value());
  EXPECT_EQ(noObject.items().at(0).location, "/measurements_mm");
}

TEST(MeasurementsJson, UnknownKeysWarn) {
  std::string text = serializeMeasurements(sample());
  text.insert(text.find('{', 1) + 1, "\"shoe_size\": 270, ");
  Diagnostics diag;
  EXPECT_TRUE(parseMeasurements(text, diag).has_value());
  ASSERT_EQ(diag.items().size(), 1u);
  EXPECT_EQ(diag.items()[0].location, "/measurements_mm/shoe_size");
}

TEST(MeasurementsJson, ReportHasUnitSizesLevelsAndLandmarks) {
  BodyMeasurement m;
  m.sizes = sample();
  m.landmarks.wristLeft = Vec3(0.5431, 1.0197, 0.0277);
  const std::string report = serializeMeasurementReport(m, LengthUnit::Decimetre, true);
  for (const char* key : {"\"unit\": \"dm\"", "\"unit_detected\": true", "\"measurements_mm\"", "\"levels_mm\"",
                          "\"landmarks_mm\"", "\"wrist_left\"", "543.1", "\"neck_base_girth\": 390.0"})
    EXPECT_NE(report.find(key), std::string::npos) << key;
  Diagnostics diag;
  const std::optional<Measurements> back = parseMeasurements(report, diag);  // a report is a measurements file
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, sample());
}

}  // namespace
}  // namespace seamster
