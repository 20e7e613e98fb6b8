// Issue #6's drape acceptance on patterns nobody in this project wrote: each shared GarmentCode pattern,
// meshed at the CLI's default 10 mm, sewn with the defaults (implicit Euler, five-spring sewing, the zipper)
// onto the body it was made for, mean_all.obj. Every drape must settle, every seam close (gap ≤ 2 mm),
// nothing may be inside the body, at most 20 triangle pairs may intersect and strain p95 must stay within 3 %.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "seamster/body/distance_field.h"
#include "seamster/io/body_import.h"
#include "seamster/io/garmentcode.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/sim/body_collider.h"
#include "seamster/sim/garment_measures.h"
#include "seamster/sim/garment_setup.h"
#include "seamster/sim/solver.h"

namespace seamster::sim {
namespace {

const std::filesystem::path kShared(SEAMSTER_SHARED_DATA);

std::shared_ptr<const DistanceField> meanBody() {
  static const std::shared_ptr<const DistanceField> field = [] {
    BodyLoad b = loadBody(kShared / "bodies/garmentcode/mean_all.obj");
    return b.body ? std::make_shared<const DistanceField>(DistanceField::build(b.body->mesh)) : nullptr;
  }();
  return field;
}

class SharedDrape : public ::testing::TestWithParam<const char*> {};

TEST_P(SharedDrape, SewsOntoTheMeanBodyWithEverySeamClosed) {
  const std::filesystem::path file = kShared / "patterns/garmentcode" / GetParam();
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " absent";
  if (!std::filesystem::exists(kShared / "bodies/garmentcode/mean_all.obj")) GTEST_SKIP() << "mean_all.obj absent";
  const auto body = meanBody();
  ASSERT_TRUE(body) << "mean_all.obj did not load";
  const PatternLoad load = importGarmentCodeFile(file);
  ASSERT_TRUE(load.document);
  MeshOptions options;
  options.edgeLength_mm = 10.0;
  SimSetup s = makeGarmentSetup(*load.document, meshPattern(*load.document, options));
  s.colliders.push_back(makeBodyCollider(body));
  Solver solver(s);
  const FramePtr f = solver.run();
  const GarmentMeasures m = measureGarment(solver, *f);
  EXPECT_EQ(f->status, SimStatus::Settled) << "after " << f->frame << " frames";
  std::printf("%s: %d frames, %d self-intersecting pairs\n", GetParam(), f->frame, m.selfIntersections);
  EXPECT_LE(m.selfIntersections, 20);
  EXPECT_EQ(m.openSeamPairs, 0);
  EXPECT_LE(m.seamGapMax, 2e-3);
  EXPECT_EQ(m.penetratingVertices, 0) << "deepest " << m.penetrationMax;
  EXPECT_LE(m.strainP95, 0.03);
  for (const Vec3& p : f->positions) ASSERT_TRUE(p.allFinite());
}

std::string garmentName(const ::testing::TestParamInfo<const char*>& param) {
  const std::string file = param.param;
  const std::string name = file.substr(0, file.find('_'));
  return name == "t-shirt" ? "tshirt" : name;
}

INSTANTIATE_TEST_SUITE_P(GarmentCode, SharedDrape,
                         ::testing::Values("flare_skirt_specification.json", "hoody_mean_specification.json",
                                           "shirt_mean_specification.json", "t-shirt_specification.json"),
                         garmentName);

}  // namespace
}  // namespace seamster::sim
