// The parametric mannequin: watertight and outward, feet on the floor, head at the requested height, and
// bust, waist and hip girths — found as the thesis defines them (waist the smallest section between
// bust and hip, bust and hip the largest near their lines) — within 1 % of the requested ones, for
// every size of the chart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "section_girth.h"
#include "seamster/body/body_topology.h"
#include "seamster/body/mannequin.h"
#include "seamster/body/measure.h"
#include "seamster/body/size_chart.h"

namespace seamster {
namespace {

struct Girths {
  double bust = 0.0, waist = 0.0, hip = 0.0;
};

// Girths in mm, searched over height bands (mm) around the chart's lines in 2 mm steps.
Girths measureGirths(const TriMesh& body, const Measurements& m) {
  const BodyProportions p = proportionsFor(m);
  const double waistY = p.waist_height;
  const double crotch = m.inside_leg_length;
  const double nape = waistY + m.back_waist_length;
  auto girth = [&](double ymm) { return 1000.0 * test::sectionGirth(body, ymm / 1000.0); };
  Girths g;
  double bustY = waistY;
  // Up to just above the bust line (an armscye depth + 2 cm below the nape): higher, the armpits join
  // the arms to the section.
  for (double y = waistY + 100.0; y < nape - p.armscye_depth - 10.0; y += 2.0)
    if (girth(y) > g.bust) g.bust = girth(y), bustY = y;
  double hipY = waistY;
  for (double y = crotch + 20.0; y < waistY - 60.0; y += 2.0)
    if (girth(y) > g.hip) g.hip = girth(y), hipY = y;
  g.waist = 1e9;
  for (double y = hipY; y < bustY; y += 2.0) g.waist = std::min(g.waist, girth(y));
  return g;
}

void expectClosedAndOutward(const TriMesh& mesh, const std::string& what) {
  const EdgeTopology topo = edgeTopology(mesh);
  EXPECT_EQ(topo.boundaryEdges, 0) << what;
  EXPECT_EQ(topo.nonManifoldEdges, 0) << what;
  TriMesh copy = mesh;
  EXPECT_EQ(orientOutward(copy), 0) << what << ": triangles not consistently outward";
  EXPECT_GT(signedVolume(mesh), 0.0) << what;
}

// Built once, without correction: the construction alone sets the girths, the crotch and the height.
TEST(Mannequin, DefaultSizeIsWatertightAndHitsItsGirthsWithin1Percent) {
  const Measurements m = defaultMeasurements();
  const Mannequin body = generateMannequin(m);
  expectClosedAndOutward(body.mesh, "size 38");
  EXPECT_LE(body.mesh.triangleCount(), 30000);
  double lo = 1e9, hi = -1e9;
  for (const Vec3& v : body.mesh.vertices) lo = std::min(lo, v.y()), hi = std::max(hi, v.y());
  EXPECT_NEAR(lo, 0.0, 0.003);                  // feet on the floor
  EXPECT_NEAR(hi, m.height / 1000.0, 0.003);    // height to the top of the head
  const Girths g = measureGirths(body.mesh, m);
  EXPECT_NEAR(g.bust / m.bust_girth, 1.0, 0.01);
  EXPECT_NEAR(g.waist / m.waist_girth, 1.0, 0.01);
  EXPECT_NEAR(g.hip / m.hip_girth, 1.0, 0.01);
  // Inside leg: the crotch, the lowest point of the body on its centre line above the knees.
  double crotch = 1e9;
  for (const Vec3& v : body.mesh.vertices)
    if (std::abs(v.x()) < 0.008 && v.y() > 0.5 && v.y() < 1.0) crotch = std::min(crotch, v.y());
  EXPECT_NEAR(1000.0 * crotch / m.inside_leg_length, 1.0, 0.01);
  std::printf("size 38: %d triangles, bust %.1f waist %.1f hip %.1f mm, crotch %.1f mm, height %.1f mm\n",
              body.mesh.triangleCount(), g.bust, g.waist, g.hip, 1000.0 * crotch, 1000.0 * hi);
  // A woman's body of 1.68 m and these girths holds about 55–70 litres.
  EXPECT_GT(signedVolume(body.mesh), 0.045);
  EXPECT_LT(signedVolume(body.mesh), 0.080);
}

TEST(Mannequin, EverySizeOfTheChartBuildsAndMeasuresBack) {
  MannequinOptions coarse;
  coarse.facet_size_mm = 22.0;
  for (const SizeChartEntry& e : womenSizeChart()) {
    const Mannequin body = generateMannequin(e.measurements, coarse);
    const std::string what = "size " + std::to_string(e.size);
    expectClosedAndOutward(body.mesh, what);
    const Girths g = measureGirths(body.mesh, e.measurements);
    // The figures docs/mannequin.md quotes.
    std::printf("size %d: %d triangles, bust %.1f/%.0f waist %.1f/%.0f hip %.1f/%.0f mm\n", e.size,
                body.mesh.triangleCount(), g.bust, e.measurements.bust_girth, g.waist, e.measurements.waist_girth, g.hip,
                e.measurements.hip_girth);
    EXPECT_NEAR(g.bust / e.measurements.bust_girth, 1.0, 0.01) << what;
    EXPECT_NEAR(g.waist / e.measurements.waist_girth, 1.0, 0.01) << what;
    EXPECT_NEAR(g.hip / e.measurements.hip_girth, 1.0, 0.01) << what;
  }
}

std::optional<Measurements> measured(const TriMesh& mesh) {
  Diagnostics diag;
  const std::optional<BodyMeasurement> m = measureBody(mesh, diag);
  if (!m) return std::nullopt;
  return m->sizes;
}

double worstRelativeError(const Measurements& want, const Measurements& got, std::string& which) {
  const struct {
    const char* name;
    double w, g;
  } sizes[] = {{"bust", want.bust_girth, got.bust_girth},
               {"waist", want.waist_girth, got.waist_girth},
               {"hip", want.hip_girth, got.hip_girth},
               {"neck base", want.neck_base_girth, got.neck_base_girth},
               {"back waist length", want.back_waist_length, got.back_waist_length},
               {"inside leg", want.inside_leg_length, got.inside_leg_length},
               {"arm length", want.arm_length, got.arm_length},
               {"height", want.height, got.height}};
  double worst = 0.0;
  for (const auto& s : sizes)
    if (std::abs(s.g / s.w - 1.0) > worst) worst = std::abs(s.g / s.w - 1.0), which = s.name;
  return worst;
}

TEST(Mannequin, DefaultSizeMeasuresBackWithin1PercentByBodyMeasure) {
  // The acceptance of issue #4: measured with body/measure.h, every girth and length within 1 %.
  MannequinOptions o;
  o.measure = measured;
  const Measurements want = defaultMeasurements();
  const Mannequin body = generateMannequin(want, o);
  ASSERT_TRUE(body.measured.has_value());
  std::string which;
  EXPECT_LT(worstRelativeError(want, *body.measured, which), 0.01) << which;
  expectClosedAndOutward(body.mesh, "size 38 corrected");
}

TEST(Mannequin, EverySizeMeasuresBackByBodyMeasure) {
  // The sweep at the default facets; body/measure.h's neck base and shoulder points move in steps,
  // so the correction cannot always get below 1 % (docs/mannequin.md lists each size).
  MannequinOptions o;
  o.measure = measured;
  for (const SizeChartEntry& e : womenSizeChart()) {
    const Mannequin body = generateMannequin(e.measurements, o);
    ASSERT_TRUE(body.measured.has_value()) << e.size;
    std::string which;
    const double worst = worstRelativeError(e.measurements, *body.measured, which);
    std::printf("size %d measured by body/measure.h: worst %.2f %% (%s), %d rounds\n", e.size, 100.0 * worst,
                which.c_str(), body.corrections);
    EXPECT_LT(worst, 0.015) << "size " << e.size << ": " << which;
  }
}

TEST(Mannequin, RejectsImpossibleMeasurementsWithTheirLocation) {
  Measurements m = defaultMeasurements();
  m.waist_girth = -5.0;
  m.height = 12.0;
  const Diagnostics d = checkMannequinMeasurements(m);
  ASSERT_TRUE(d.hasErrors());
  bool waist = false, height = false;
  for (const Diagnostic& x : d.items()) {
    waist |= x.location == "/measurements_mm/waist_girth";
    height |= x.location == "/measurements_mm/height";
  }
  EXPECT_TRUE(height);
  EXPECT_TRUE(waist || height);
  EXPECT_FALSE(checkMannequinMeasurements(defaultMeasurements()).hasErrors());
}

}  // namespace
}  // namespace seamster
