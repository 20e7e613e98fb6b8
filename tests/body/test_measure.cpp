// Measurements of the GarmentCode average body against its authors' own figures (mean_all.yaml, cm),
// and clear errors for shapes that are not standing bodies.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <string>

#include "body/body_data.h"
#include "body/test_meshes.h"
#include "seamster/body/measure.h"

namespace seamster {
namespace {

/// The "key: value" lines of mean_all.yaml (centimetres).
std::map<std::string, double> readYaml(const std::filesystem::path& path) {
  std::map<std::string, double> values;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos || colon + 1 >= line.size()) continue;
    const std::string key = line.substr(line.find_first_not_of(' '), colon - line.find_first_not_of(' '));
    try {
      values[key] = std::stod(line.substr(colon + 1));
    } catch (const std::exception&) {
    }
  }
  return values;
}

TEST(Measure, MeanAllMatchesGarmentCodeWithinThreePercent) {
  SEAMSTER_REQUIRE_MEAN_ALL(body);
  const auto yaml = readYaml(test::sharedBody("garmentcode/mean_all.yaml"));
  ASSERT_EQ(yaml.count("bust"), 1u);
  Diagnostics diag;
  const std::optional<BodyMeasurement> m = measureBody(*body, diag);
  ASSERT_TRUE(m.has_value());
  const std::pair<const char*, double> checks[] = {{"bust", m->sizes.bust_girth},
                                                   {"waist", m->sizes.waist_girth},
                                                   {"hips", m->sizes.hip_girth},
                                                   {"height", m->sizes.height},
                                                   {"arm_length", m->sizes.arm_length}};
  for (const auto& [key, measured] : checks) {
    const double published = 10.0 * yaml.at(key);
    std::printf("%-10s measured %7.1f mm, GarmentCode %7.1f mm, %+5.2f %%\n", key, measured, published,
                100.0 * (measured - published) / published);
    EXPECT_NEAR(measured, published, 0.03 * published) << key;
  }
}

TEST(Measure, MeanAllLandmarksAreSymmetricAndInOrder) {
  SEAMSTER_REQUIRE_MEAN_ALL(body);
  Diagnostics diag;
  const std::optional<BodyMeasurement> m = measureBody(*body, diag);
  ASSERT_TRUE(m.has_value());
  const BodyLandmarks& lm = m->landmarks;
  const auto mirrored = [](const Vec3& p) { return Vec3(-p.x(), p.y(), p.z()); };
  // The body is symmetric to about a centimetre (A-pose of an average body).
  EXPECT_LT((mirrored(lm.armpitLeft) - lm.armpitRight).norm(), 0.01);
  EXPECT_LT((mirrored(lm.shoulderLeft) - lm.shoulderRight).norm(), 0.015);
  EXPECT_LT((mirrored(lm.wristLeft) - lm.wristRight).norm(), 0.015);
  EXPECT_LT((mirrored(lm.ankleLeft) - lm.ankleRight).norm(), 0.01);
  EXPECT_LT(lm.ankleLeft.y(), lm.crotchHeight);
  EXPECT_LT(lm.crotchHeight, lm.hipHeight);
  EXPECT_LT(lm.hipHeight, lm.waistHeight);
  EXPECT_LT(lm.waistHeight, lm.bustHeight);
  EXPECT_LT(lm.bustHeight, lm.armpitLeft.y());
  EXPECT_LT(lm.armpitLeft.y(), lm.shoulderLeft.y());
  EXPECT_LT(lm.shoulderLeft.y(), lm.neckBaseHeight);
  EXPECT_LT(lm.neckBaseHeight, lm.height);
  EXPECT_LT(lm.nape.z(), lm.neckCentre.z());  // the nape is at the back
  EXPECT_GT(lm.wristLeft.x(), lm.shoulderLeft.x());  // A-pose: hands out to the side
  // Girths of a person: the neck base and the inside leg against the height.
  EXPECT_GT(m->sizes.neck_base_girth, 300.0);
  EXPECT_LT(m->sizes.neck_base_girth, 500.0);
  EXPECT_GT(m->sizes.inside_leg_length, 0.4 * m->sizes.height);
  EXPECT_LT(m->sizes.inside_leg_length, 0.5 * m->sizes.height);
  EXPECT_GT(m->sizes.back_waist_length, 300.0);
  EXPECT_LT(m->sizes.back_waist_length, 480.0);
}

TEST(Measure, ShapesWithoutLegsOrArmsAreRejectedClearly) {
  Diagnostics slab;
  EXPECT_FALSE(measureBody(test::box(Vec3(-0.2, 0, -0.1), Vec3(0.2, 1.7, 0.1)), slab).has_value());
  ASSERT_TRUE(slab.hasErrors());
  EXPECT_NE(slab.items()[0].message.find("no legs found"), std::string::npos);

  // Two legs and a torso but no arms.
  TriMesh legs = test::box(Vec3(-0.2, 0, -0.1), Vec3(-0.05, 0.8, 0.1));
  test::append(legs, test::box(Vec3(0.05, 0, -0.1), Vec3(0.2, 0.8, 0.1)));
  test::append(legs, test::box(Vec3(-0.2, 0.8, -0.1), Vec3(0.2, 1.7, 0.1)));
  Diagnostics noArms;
  EXPECT_FALSE(measureBody(legs, noArms).has_value());
  ASSERT_TRUE(noArms.hasErrors());
  EXPECT_NE(noArms.items()[0].message.find("arm found"), std::string::npos);

  Diagnostics empty;
  EXPECT_FALSE(measureBody(TriMesh{}, empty).has_value());
}

}  // namespace
}  // namespace seamster
