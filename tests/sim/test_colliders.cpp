// Analytic colliders against their closed-form distances, and the schedule's end points.
#include <gtest/gtest.h>

#include <cmath>

#include "seamster/sim/collider.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::sim {
namespace {

TEST(Colliders, PlaneSphereCylinderTorusDistances) {
  EXPECT_NEAR(makePlane(Vec3::Zero(), Vec3::UnitY())->sample(Vec3(3, -0.2, 1)).distance, -0.2, 1e-15);
  const SurfaceSample s = makeSphere(Vec3(1, 0, 0), 0.5)->sample(Vec3(1, 2, 0));
  EXPECT_NEAR(s.distance, 1.5, 1e-15);
  EXPECT_NEAR((s.normal - Vec3::UnitY()).norm(), 0.0, 1e-15);
  const ColliderPtr infinite = makeCylinder(Vec3::Zero(), Vec3::UnitY(), 0.1, 0.0);
  EXPECT_NEAR(infinite->sample(Vec3(0.3, 100.0, 0.4)).distance, 0.4, 1e-12);
  const ColliderPtr table = makeCylinder(Vec3::Zero(), Vec3::UnitY(), 0.5, 0.02);
  EXPECT_NEAR(table->sample(Vec3(0.1, 0.11, 0)).distance, 0.1, 1e-12);  // above the top face
  EXPECT_NEAR((table->sample(Vec3(0.1, 0.11, 0)).normal - Vec3::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(table->sample(Vec3(0.8, 0.05, 0)).distance, std::hypot(0.3, 0.04), 1e-12);  // off the rim
  EXPECT_NEAR(table->sample(Vec3(0.0, 0.005, 0)).distance, -0.005, 1e-12);  // inside, nearest the top
  const ColliderPtr torus = makeTorus(Vec3::Zero(), Vec3::UnitY(), 0.3, 0.1);
  EXPECT_NEAR(torus->sample(Vec3(0.3, 0.25, 0)).distance, 0.15, 1e-12);
  EXPECT_NEAR(torus->sample(Vec3(0, 0, 0.0)).distance, 0.2, 1e-12);
}

TEST(SewingSchedule, RampsFromStartToEndAndHolds) {
  for (RampShape shape : {RampShape::Linear, RampShape::Smoothstep, RampShape::Geometric}) {
    SewingSchedule s{1e-3, 1.0, 30.0, shape};
    EXPECT_NEAR(s.stiffnessAt(0.0), 1e-3, 1e-15);
    EXPECT_NEAR(s.stiffnessAt(30.0), 1.0, 1e-15);
    EXPECT_NEAR(s.stiffnessAt(500.0), 1.0, 1e-15);
    for (double f = 0.0; f < 30.0; f += 1.0) EXPECT_LT(s.stiffnessAt(f), s.stiffnessAt(f + 1.0));
  }
  EXPECT_NEAR((SewingSchedule{1e-4, 1.0, 40.0, RampShape::Geometric}).stiffnessAt(20.0), 1e-2, 1e-12);
  EXPECT_EQ((SewingSchedule{1e-3, 2.0, 0.0, RampShape::Linear}).stiffnessAt(0.0), 2.0);
}

}  // namespace
}  // namespace seamster::sim
