// The collision distance field against exact point-mesh distances: on a sphere (where the answer is
// also known analytically) and on a real body, with the error measured against the cell size.
#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "body/body_data.h"
#include "body/test_meshes.h"
#include "seamster/body/distance_field.h"

namespace seamster {
namespace {

struct ErrorStats {
  double max = 0.0;
  double mean = 0.0;
  double p99 = 0.0;  ///< 99th percentile
  int signMismatches = 0;  ///< grid and exact sign disagree at points farther than one cell
};

template <class PointSource>
ErrorStats compareWithExact(const DistanceField& field, int samples, PointSource&& point) {
  ErrorStats stats;
  std::vector<double> errors;
  for (int s = 0; s < samples; ++s) {
    const Vec3 p = point(s);
    const double exact = field.exactDistance(p);
    const double grid = field.distance(p);
    const double error = std::abs(grid - exact);
    stats.max = std::max(stats.max, error);
    errors.push_back(error);
    stats.mean += error / samples;
    if (std::abs(exact) > field.cellSize() && (exact < 0) != (grid < 0)) ++stats.signMismatches;
  }
  std::sort(errors.begin(), errors.end());
  stats.p99 = errors[errors.size() * 99 / 100];
  return stats;
}

Vec3 randomInShell(std::mt19937& rng, double rMin, double rMax) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(rMin, rMax);
  return uniform(rng) * Vec3(normal(rng), normal(rng), normal(rng)).normalized();
}

TEST(DistanceField, ExactDistanceOfSphereMatchesAnalyticWithinChordError) {
  const double r = 0.5;
  const TriMesh sphere = test::icosphere(r, 4);
  const DistanceField field = DistanceField::build(sphere, 0.02);
  // The flat faces lie inside the sphere, the deepest face plane `chord` below it.
  double chord = 0.0;
  for (const Triangle& t : sphere.triangles) {
    const Vec3 n = (sphere.vertices[t[1]] - sphere.vertices[t[0]])
                       .cross(sphere.vertices[t[2]] - sphere.vertices[t[0]])
                       .normalized();
    chord = std::max(chord, r - n.dot(sphere.vertices[t[0]]));
  }
  std::mt19937 rng(1);
  for (int s = 0; s < 500; ++s) {
    const Vec3 p = randomInShell(rng, 0.1, 1.5);
    EXPECT_NEAR(field.exactDistance(p), p.norm() - r, chord + 1e-12);
  }
  EXPECT_LT(field.exactDistance(Vec3::Zero()), 0.0);
}

TEST(DistanceField, SphereGridErrorFallsWithCellSize) {
  const TriMesh sphere = test::icosphere(0.5, 4);
  double previous = 1.0;
  for (double h : {0.04, 0.02, 0.01}) {
    const DistanceField field = DistanceField::build(sphere, h);
    // Next to the skin every cell corner is an exact node: only interpolation errs. The distance to
    // a polyhedron bends sharply over its edges, so the error is first order: measured 0.03 h.
    std::mt19937 rng(7);
    const ErrorStats skin =
        compareWithExact(field, 4000, [&](int) { return randomInShell(rng, 0.5 - 0.25 * h, 0.5 + 0.25 * h); });
    EXPECT_LT(skin.max, 0.04 * h) << "h = " << h;
    EXPECT_LT(skin.max, previous) << "h = " << h;
    previous = skin.max;
    // Deep inside, passed-on triangles give an upper bound a little above the true distance.
    const ErrorStats deep = compareWithExact(field, 4000, [&](int) { return randomInShell(rng, 0.25, 0.55); });
    EXPECT_LT(deep.max, 0.02 * 0.25 + h * h) << "h = " << h;
    EXPECT_EQ(skin.signMismatches + deep.signMismatches, 0) << "h = " << h;
    std::printf("sphere r 0.5 m, cell %.3f m: max |grid - exact| %.2e m at the skin, %.2e m down to 0.25 m deep; "
                "%d of %d nodes exact\n",
                h, skin.max, deep.max, field.exactNodeCount(), field.nodeCounts().prod());
  }
}

TEST(DistanceField, SignAndGradientOnSphere) {
  const DistanceField field = DistanceField::build(test::icosphere(0.5, 4), 0.01);
  std::mt19937 rng(3);
  for (int s = 0; s < 2000; ++s) {
    const Vec3 p = randomInShell(rng, 0.05, 0.52);
    const Vec3 g = field.gradient(p);
    EXPECT_NEAR(g.norm(), 1.0, 1e-9);
    if (p.norm() < 0.45) {
      EXPECT_LT(field.distance(p), 0.0);
    }
    // Within 3 cm of the skin the gradient is radial; deeper it stays outward, and at the centre every
    // direction is a closest direction.
    if (p.norm() > 0.47) {
      EXPECT_GT(g.dot(p.normalized()), 0.99) << p.transpose();
      EXPECT_NEAR(field.closestPoint(p).norm(), 0.5, 0.001) << p.transpose();
    } else if (p.norm() > 0.15) {
      EXPECT_GT(g.dot(p.normalized()), 0.9) << p.transpose();
    }
  }
}

TEST(DistanceField, OutsideTheGridStaysPositiveAndSensible) {
  const DistanceField field = DistanceField::build(test::icosphere(0.5, 3), 0.02);
  for (const Vec3& dir : {Vec3(1, 0, 0), Vec3(0, -1, 0), Vec3(1, 1, 1).normalized()}) {
    for (double far : {0.7, 1.5, 5.0}) {
      const Vec3 p = far * dir;
      const double d = field.distance(p);
      EXPECT_GT(d, 0.0);
      // Box distance plus boundary value overestimates only where the box's corner is passed.
      EXPECT_GE(d, field.exactDistance(p) - 0.01);
      EXPECT_LE(d, std::sqrt(3.0) * field.exactDistance(p) + 0.01);
      EXPECT_GT(field.gradient(p).dot(dir), 0.5);
    }
  }
}

TEST(DistanceField, NonFinitePointsGiveNaNNotACrash) {
  const DistanceField field = DistanceField::build(test::icosphere(0.5, 2), 0.05);
  const Vec3 bad(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_TRUE(std::isnan(field.distance(bad)));
  EXPECT_TRUE(std::isnan(field.distance(Vec3(std::numeric_limits<double>::infinity(), 0, 0))));
  EXPECT_NEAR(field.gradient(bad).norm(), 1.0, 1e-12);
  // Exactly on a node, on the surface and at the grid's corner.
  EXPECT_NEAR(field.distance(field.origin()), field.exactDistance(field.origin()), 1e-6);
  EXPECT_NEAR(field.distance(Vec3(0.5, 0, 0)), 0.0, 0.003);
}

TEST(DistanceField, RejectsEmptyMeshAndNegativeCell) {
  EXPECT_THROW(DistanceField::build(TriMesh{}), std::invalid_argument);
  EXPECT_THROW(DistanceField::build(test::icosphere(1, 1), -1.0), std::invalid_argument);
  EXPECT_THROW(DistanceField::build(test::icosphere(1, 1), 1e-5), std::invalid_argument);  // 10¹⁵ nodes
}

TEST(DistanceField, BodyGridMatchesExactNearTheSkin) {
  SEAMSTER_REQUIRE_MEAN_ALL(body);
  const DistanceField field = DistanceField::build(*body);
  EXPECT_NEAR(field.cellSize(), 1.72 / 340.0, 1e-3);
  // Points off the skin along the vertex normals, where cloth will be.
  std::vector<Vec3> normals(body->vertices.size(), Vec3::Zero());
  for (const Triangle& t : body->triangles) {
    const Vec3 n = (body->vertices[t[1]] - body->vertices[t[0]]).cross(body->vertices[t[2]] - body->vertices[t[0]]);
    for (int v : t) normals[v] += n;
  }
  for (double offset : {-0.005, 0.002, 0.01, 0.03}) {
    const ErrorStats e = compareWithExact(field, body->vertexCount() / 7, [&](int s) {
      const int v = (s * 7) % body->vertexCount();
      return Vec3(body->vertices[v] + offset * normals[v].normalized());
    });
    std::printf("mean_all, cell %.4f m, offset %+.3f m: |grid - exact| max %.2e m, 99 %% below %.2e m, mean %.2e m\n",
                field.cellSize(), offset, e.max, e.p99, e.mean);
    EXPECT_EQ(e.signMismatches, 0) << "offset " << offset;
    // Creases (armpits, crotch) bend the distance sharply and fingers are thinner than three cells,
    // so the worst points err by a cell or so; almost all points by a small fraction of one.
    EXPECT_LT(e.p99, 0.5 * field.cellSize()) << "offset " << offset;
    EXPECT_LT(e.mean, 0.1 * field.cellSize()) << "offset " << offset;
    EXPECT_LT(e.max, 2.0 * field.cellSize()) << "offset " << offset;
  }
}

}  // namespace
}  // namespace seamster
