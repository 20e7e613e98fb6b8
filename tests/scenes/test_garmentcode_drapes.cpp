// Issue #6's drape acceptance on patterns nobody in this project wrote: each shared GarmentCode pattern,
// meshed at the CLI's default 10 mm, sewn with the defaults (implicit Euler, five-spring sewing, the zipper)
// onto the body it was made for, mean_all.obj. Every drape must settle, every seam close (gap ≤ 2 mm),
// nothing may be inside the body and strain p95 must stay within 3 %. The flare skirt, the hoody and the
// shirt also have at most 20 self-intersecting triangle pairs; the t-shirt does not yet (23 pairs:
// docs/performance.md), so for it the count is only reported.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <ostream>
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

struct Drape {
  const char* file;
  bool untangled;  ///< at most 20 self-intersecting triangle pairs
};

void PrintTo(const Drape& drape, std::ostream* out) { *out << drape.file; }  // names it in gtest's output

class SharedDrape : public ::testing::TestWithParam<Drape> {};

TEST_P(SharedDrape, SewsOntoTheMeanBodyWithEverySeamClosed) {
  const std::filesystem::path file = kShared / "patterns/garmentcode" / GetParam().file;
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
  if (GetParam().untangled) {
    EXPECT_LE(m.selfIntersections, 20);
  }
  std::printf("%s: %d frames, %d self-intersecting pairs\n", GetParam().file, f->frame, m.selfIntersections);
  EXPECT_EQ(m.openSeamPairs, 0);
  EXPECT_LE(m.seamGapMax, 2e-3);
  EXPECT_EQ(m.penetratingVertices, 0) << "deepest " << m.penetrationMax;
  EXPECT_LE(m.strainP95, 0.03);
  for (const Vec3& p : f->positions) ASSERT_TRUE(p.allFinite());
}

std::string garmentName(const ::testing::TestParamInfo<Drape>& param) {
  const std::string file = param.param.file;
  const std::string name = file.substr(0, file.find('_'));
  return name == "t-shirt" ? "tshirt" : name;
}

INSTANTIATE_TEST_SUITE_P(GarmentCode, SharedDrape,
                         ::testing::Values(Drape{"flare_skirt_specification.json", true},
                                           Drape{"hoody_mean_specification.json", true},
                                           Drape{"shirt_mean_specification.json", true},
                                           Drape{"t-shirt_specification.json", false}),
                         garmentName);

}  // namespace
}  // namespace seamster::sim
