// Areas, perimeters and boundary lengths of panels against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "seamster/pattern/panel_geometry.h"

using namespace seamster;

namespace {

Panel rectangle(double w, double h) {
  Panel p;
  p.name = "rect";
  p.outline = {Bezier{{Vec2(0, 0), Vec2(w, 0)}}, Bezier{{Vec2(w, 0), Vec2(w, h)}}, Bezier{{Vec2(w, h), Vec2(0, h)}},
               Bezier{{Vec2(0, h), Vec2(0, 0)}}};
  return p;
}

// A disc of radius r from four cubic quarter arcs (k = 4/3 (√2 − 1)).
Panel disc(double r) {
  const double k = 4.0 / 3.0 * (std::sqrt(2.0) - 1.0) * r;
  Panel p;
  p.name = "disc";
  for (int q = 0; q < 4; ++q) {
    const double a = q * M_PI / 2;
    const Vec2 u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
    p.outline.push_back(Bezier{{r * u, r * u + k * v, r * v + k * u, r * v}});
  }
  return p;
}

}  // namespace

TEST(PanelGeometry, RectangleAreaPerimeterAndRanges) {
  const Panel p = rectangle(300, 200);
  EXPECT_NEAR(panelArea(p), 60000.0, 1e-9);
  EXPECT_NEAR(outlineLength(p), 1000.0, 1e-9);
  EXPECT_NEAR(boundaryLength(p, 1.0, 2.0), 200.0, 1e-9);
  EXPECT_NEAR(boundaryLength(p, 0.5, 1.5), 250.0, 1e-9);
  EXPECT_NEAR(boundaryLength(p, 3.5, 0.5), 250.0, 1e-9);  // wraps past the loop's end
  EXPECT_NEAR(boundaryLength(p, 0.0, 4.0), 1000.0, 1e-9);
  EXPECT_LT((boundaryPoint(p, 2.5) - Vec2(150, 200)).norm(), 1e-12);
  EXPECT_LT((boundaryPoint(p, 4.0) - Vec2(0, 0)).norm(), 1e-12);
}

TEST(PanelGeometry, CubicDiscAreaIsExact) {
  // The area enclosed by the four-cubic circle has a closed form: A = r² (π + ε) with the known small
  // excess of the cubic approximation; compare against a fine polygon of the same curves instead, and
  // against πr² within the curve's radial error bound (2.7e-4).
  const double r = 150.0;
  const Panel p = disc(r);
  const double area = panelArea(p);
  EXPECT_NEAR(area, M_PI * r * r, 2 * 2.8e-4 * M_PI * r * r);
  EXPECT_NEAR(area, signedArea(outlinePolygon(p, 1e-5)), 1e-6 * area);
}

TEST(PanelGeometry, PlacementRotatesXThenYThenZ) {
  Placement pl;
  pl.rotation_deg = Vec3(0, 180, 0);
  pl.translation_mm = Vec3(0, 400, -160);
  const Vec3 q = placePoint(pl, Vec2(100, 50));
  EXPECT_LT((q - Vec3(-100, 450, -160)).norm(), 1e-9);
  pl.rotation_deg = Vec3(90, 0, 90);  // X first: (x, y, 0) → (x, 0, y); then Z: → (0, x, y)
  pl.translation_mm = Vec3::Zero();
  EXPECT_LT((placePoint(pl, Vec2(1, 2)) - Vec3(0, 1, 2)).norm(), 1e-12);
}
