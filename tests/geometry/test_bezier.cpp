// Bezier evaluation, splitting and arc length against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "seamster/geometry/bezier.h"

using namespace seamster;

namespace {

// Closed-form arc length of a quadratic Bezier (integral of sqrt(a t² + b t + c)).
double quadraticLength(const Vec2& p0, const Vec2& p1, const Vec2& p2) {
  const Vec2 a = p0 - 2 * p1 + p2, b = 2 * (p1 - p0);
  const double A = 4 * a.squaredNorm(), B = 4 * a.dot(b), C = b.squaredNorm();
  const double sabc = 2 * std::sqrt(A + B + C), a2 = std::sqrt(A), a32 = 2 * A * a2, c2 = 2 * std::sqrt(C),
               ba = B / a2;
  return (a32 * sabc + a2 * B * (sabc - c2) + (4 * C * A - B * B) * std::log((2 * a2 + ba + sabc) / (ba + c2))) /
         (4 * a32);
}

}  // namespace

TEST(Bezier, StraightCubicHasTheLengthOfItsChord) {
  // Collinear, evenly spaced controls: a straight line traced at constant speed.
  const Bezier line{{Vec2(0, 0), Vec2(10, 20), Vec2(20, 40), Vec2(30, 60)}};
  EXPECT_NEAR(arcLength(line), std::sqrt(30.0 * 30 + 60.0 * 60), 1e-9);
  // Unevenly spaced collinear controls: same trace, non-uniform speed, same length.
  const Bezier uneven{{Vec2(0, 0), Vec2(1, 2), Vec2(25, 50), Vec2(30, 60)}};
  EXPECT_NEAR(arcLength(uneven), std::sqrt(30.0 * 30 + 60.0 * 60), 1e-8);
}

TEST(Bezier, QuadraticLengthMatchesClosedForm) {
  const Vec2 p0(0, 0), p1(50, 80), p2(120, -10);
  const Bezier q{{p0, p1, p2}};
  const double exact = quadraticLength(p0, p1, p2);
  EXPECT_NEAR(arcLength(q), exact, 1e-6 * exact);
}

TEST(Bezier, QuarterCircleApproximationIsWithinItsKnownError) {
  // The standard cubic quarter circle, k = 4/3 (√2 − 1): its radius deviates by at most 2.7e-4 r, so its
  // length lies within that relative error of π r / 2 (it overshoots slightly: ≈ +1.5e-4 relative).
  const double r = 100.0, k = 4.0 / 3.0 * (std::sqrt(2.0) - 1.0);
  const Bezier arc{{Vec2(r, 0), Vec2(r, k * r), Vec2(k * r, r), Vec2(0, r)}};
  const double len = arcLength(arc);
  EXPECT_NEAR(len, M_PI * r / 2, 2.7e-4 * M_PI * r / 2);
  // Radius error bound at many points.
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(evaluate(arc, i / 100.0).norm(), r, 2.8e-4 * r);
  // The adaptive length agrees with a very fine polyline to better than 1e-6 relative.
  double poly = 0;
  Vec2 prev = arc.start();
  for (int i = 1; i <= 200000; ++i) {
    const Vec2 p = evaluate(arc, i / 200000.0);
    poly += (p - prev).norm();
    prev = p;
  }
  EXPECT_NEAR(len, poly, 1e-6 * len);
}

TEST(Bezier, SplitPiecesTraceTheOriginal) {
  const Bezier c{{Vec2(0, 0), Vec2(30, 90), Vec2(60, -40), Vec2(100, 50), Vec2(140, 10), Vec2(170, 70)}};
  const double u = 0.37;
  auto [left, right] = split(c, u);
  ASSERT_EQ(left.degree(), 5);
  ASSERT_EQ(right.degree(), 5);
  for (int i = 0; i <= 20; ++i) {
    const double t = i / 20.0;
    EXPECT_LT((evaluate(left, t) - evaluate(c, u * t)).norm(), 1e-10);
    EXPECT_LT((evaluate(right, t) - evaluate(c, u + (1 - u) * t)).norm(), 1e-10);
  }
  EXPECT_NEAR(arcLength(left) + arcLength(right), arcLength(c), 1e-8 * arcLength(c));
  EXPECT_NEAR(arcLength(left), arcLength(c, 0, u), 1e-8 * arcLength(c));
}

TEST(Bezier, SubCurveAndElevationAndReversalKeepTheShape) {
  const Bezier c{{Vec2(0, 0), Vec2(40, 60), Vec2(90, 20)}};
  const Bezier mid = subCurve(c, 0.2, 0.7);
  EXPECT_LT((mid.start() - evaluate(c, 0.2)).norm(), 1e-12);
  EXPECT_LT((mid.end() - evaluate(c, 0.7)).norm(), 1e-12);
  EXPECT_LT((evaluate(mid, 0.5) - evaluate(c, 0.45)).norm(), 1e-12);
  const Bezier up = elevateDegree(c);
  ASSERT_EQ(up.degree(), 3);
  const Bezier back = reversed(c);
  for (int i = 0; i <= 10; ++i) {
    EXPECT_LT((evaluate(up, i / 10.0) - evaluate(c, i / 10.0)).norm(), 1e-12);
    EXPECT_LT((evaluate(back, i / 10.0) - evaluate(c, 1 - i / 10.0)).norm(), 1e-12);
  }
}

TEST(Bezier, DerivativesMatchFiniteDifferences) {
  const Bezier c{{Vec2(0, 0), Vec2(30, 90), Vec2(60, -40), Vec2(100, 50)}};
  const double h = 1e-6;
  for (double u : {0.1, 0.5, 0.9}) {
    const Vec2 fd = (evaluate(c, u + h) - evaluate(c, u - h)) / (2 * h);
    EXPECT_LT((derivative(c, u) - fd).norm(), 1e-5);
    const Vec2 fd2 = (derivative(c, u + h) - derivative(c, u - h)) / (2 * h);
    EXPECT_LT((secondDerivative(c, u) - fd2).norm(), 1e-4);
  }
}

TEST(Bezier, ArcLengthSamplingIsEvenlySpaced) {
  const Bezier c{{Vec2(0, 0), Vec2(0, 100), Vec2(100, 100), Vec2(100, 0)}};
  const int n = 16;
  const auto us = parametersByArcLength(c, n);
  ASSERT_EQ(us.size(), 17u);
  const double total = arcLength(c);
  for (int i = 0; i <= n; ++i) EXPECT_NEAR(arcLength(c, 0, us[i]), total * i / n, 1e-7 * total);
}

TEST(Bezier, FlattenStaysWithinTolerance) {
  const double r = 100.0, k = 4.0 / 3.0 * (std::sqrt(2.0) - 1.0);
  const Bezier arc{{Vec2(r, 0), Vec2(r, k * r), Vec2(k * r, r), Vec2(0, r)}};
  const auto pts = flatten(arc, 0.01);
  EXPECT_GT(pts.size(), 10u);
  EXPECT_EQ(pts.front(), arc.start());
  EXPECT_EQ(pts.back(), arc.end());
  // Midpoints of polyline edges lie within the tolerance of the (near-)circle.
  for (std::size_t i = 1; i < pts.size(); ++i)
    EXPECT_NEAR((0.5 * (pts[i] + pts[i - 1])).norm(), r, 0.01 + 2.8e-4 * r);
}
