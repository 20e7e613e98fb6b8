// The 3D view (OpenGL 3.3 core on its render thread; Mesa llvmpipe under xvfb): the mannequin and
// the skirt placed around it are drawn where the camera puts them, the mouse orbits and zooms, the
// front, side and back views frame the body, the strain map recolours the garment and draws its legend,
// and Ctrl+click picks points whose shortest path is drawn on the surface.
#include "app_harness.h"
#include "garment_view_3d.h"
#include "ray_pick.h"
#include "sewing_dock.h"
#include "strain_map.h"
#include "surface_path.h"

using namespace seamster;
using namespace seamster::app;

using namespace seamster::app::testing;

namespace {

// Pixels whose colour differs between two pictures of the same size.
int changedPixels(const QImage& a, const QImage& b) {
  int changed = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if ((a.pixel(x, y) & 0xffffff) != (b.pixel(x, y) & 0xffffff)) ++changed;
  return changed;
}

// Whether some pixel of `r` is within `tolerance` per channel of `c`.
bool hasColour(const QImage& image, const QRect& r, const QColor& c, int tolerance = 6) {
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x) {
      const QColor p = image.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) <= tolerance && std::abs(p.green() - c.green()) <= tolerance &&
          std::abs(p.blue() - c.blue()) <= tolerance)
        return true;
    }
  return false;
}

}  // namespace

class View3DTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    useTestSettings();
    if (!QFileInfo::exists(defaultBodyPath())) QSKIP("default mannequin absent");
    app_ = std::make_unique<AppWindow>(QSize(1200, 860));
    window_ = &app_->window();
    QVERIFY(app_->exposed());
    QVERIFY(openSkirtOnTheBody(*window_, 25.0));
    window_->view3d().grabFramebuffer();
    QVERIFY2(window_->view3d().glReady(), "no OpenGL 3.3 core context");
  }

  void cleanupTestCase() { app_.reset(); }

  void frontViewShowsTheBodyInTheMiddle() {
    GarmentView3D& v = window_->view3d();
    v.setView(ViewDirection::Front);
    const QImage image = v.grabFramebuffer();
    QVERIFY(v.glReady());
    QVERIFY(image.save(screenshotPath("view3d_skirt_placed_front.png")));
    const int w = image.width(), h = image.height();
    // Fitted on body and garment: the middle column (chest to skirt) is covered, the corners are empty.
    QVERIFY2(coverage(image, QRect(w / 2 - w / 40, h / 4, w / 20, h / 3)) > 0.9, "body not drawn in the middle");
    QCOMPARE(coverage(image, QRect(0, 0, w / 10, h / 10)), 0.0);
    QCOMPARE(coverage(image, QRect(w - w / 10, h - h / 10, w / 10 - 1, h / 10 - 1)), 0.0);
    // The skirt's panels carry their 2D editor colours: the front panel's hue is on screen.
    const QColor front = style::panelFill(0).darker(115);
    bool found = false;
    for (int y = 0; y < h && !found; y += 2)
      for (int x = 0; x < w && !found; x += 2) {
        const QColor c = image.pixelColor(x, y);
        found = c.blue() > c.red() + 15 && qAbs(c.hslHue() - front.hslHue()) < 12;
      }
    QVERIFY2(found, "no pixel of the front panel's colour");
  }

  void sideAndBackViewsAndMouse() {
    GarmentView3D& v = window_->view3d();
    v.setView(ViewDirection::Side);
    const QImage side = v.grabFramebuffer();
    QVERIFY(side.save(screenshotPath("view3d_skirt_placed_side.png")));
    v.setView(ViewDirection::Back);
    const QImage back = v.grabFramebuffer();
    const int w = back.width(), h = back.height();
    QVERIFY(coverage(back, QRect(w / 2 - w / 40, h / 4, w / 20, h / 3)) > 0.9);
    // Seen from the side the body is narrower than from the back.
    const QRect band(0, h / 2, w, 1);
    QVERIFY(coverage(side, band) < coverage(back, band));

    // Wheel towards the screen zooms in: more of the picture is covered.
    const double before = coverage(back, QRect(0, 0, w, h));
    QWheelEvent wheel(QPointF(w / 2, h / 2), v.mapToGlobal(QPointF(w / 2, h / 2)), QPoint(), QPoint(0, 360),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(&v, &wheel);
    QVERIFY(coverage(v.grabFramebuffer(), QRect(0, 0, w, h)) > before * 1.3);
    // A left drag across half the view orbits to another side of the body.
    v.setView(ViewDirection::Back);
    QTest::mousePress(&v, Qt::LeftButton, {}, QPoint(w / 4, h / 2));
    QMouseEvent move(QEvent::MouseMove, QPointF(w / 4 + 157, h / 2), v.mapToGlobal(QPointF(w / 4 + 157, h / 2)),
                     Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(&v, &move);
    QTest::mouseRelease(&v, Qt::LeftButton, {}, QPoint(w / 4 + 157, h / 2));
    QVERIFY(coverage(v.grabFramebuffer(), band) < coverage(back, band));
  }

  void strainOfAStretchedSquare() {
    // A 1 m square of two triangles stretched 10 % along x: the x edges strain by 0.1, the y edges not,
    // the diagonal by √(1.1² + 1) / √2 − 1; each vertex carries the mean of its edges.
    const std::vector<Vec2> flat{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    const std::vector<Triangle> triangles{{0, 1, 2}, {0, 2, 3}};
    const StrainMap map(triangles, flat);
    QCOMPARE(map.edgeCount(), 5);
    const std::vector<Vec3> stretched{{0, 0, 0}, {1.1, 0, 0}, {1.1, 1, 0}, {0, 1, 0}};
    const std::vector<double> strain = map.vertexStrain(stretched);
    const double diagonal = std::sqrt(1.1 * 1.1 + 1.0) / std::sqrt(2.0) - 1.0;
    QVERIFY(std::abs(strain[0] - (0.1 + diagonal) / 3.0) < 1e-12);
    QVERIFY(std::abs(strain[1] - 0.05) < 1e-12);
    QVERIFY(std::abs(strain[2] - (0.1 + diagonal) / 3.0) < 1e-12);
    QVERIFY(std::abs(strain[3] - 0.05) < 1e-12);
    // The legend's range: a round number just above the largest strains, never under 0.5 %.
    QCOMPARE(strainRange({0.003, -0.001}), 0.005);
    QVERIFY(std::abs(strainRange({0.013, 0.0}) - 0.02) < 1e-15);
    QVERIFY(std::abs(strainRange({-0.03}) - 0.05) < 1e-15);
    QVERIFY(std::abs(strainRange({0.05}) - 0.05) < 1e-15);
    QVERIFY(std::abs(strainRange({0.07}) - 0.1) < 1e-15);
    // The ramp: grey at rest, red stretched, blue compressed, clamped beyond the range.
    QCOMPARE(strainColour(0.0, 0.05), QColor(221, 221, 221));
    QCOMPARE(strainColour(0.05, 0.05), QColor(180, 4, 38));
    QCOMPARE(strainColour(-0.2, 0.05), QColor(59, 76, 192));
  }

  void strainMapFromTheViewMenuRecoloursAndDrawsTheLegend() {
    GarmentView3D& v = window_->view3d();
    v.setView(ViewDirection::Front);
    const QImage plain = v.grabFramebuffer();
    window_->strainMapAction()->trigger();
    QVERIFY(v.strainMap());
    const QImage strain = v.grabFramebuffer();
    QVERIFY(strain.save(screenshotPath("view3d_skirt_placed_strain.png")));
    const int w = strain.width(), h = strain.height();
    // The garment covers a good part of the picture; its colours changed there.
    QVERIFY2(changedPixels(plain, strain) > w * h / 50, "the strain map changed no colours");
    // The legend at the right edge: the ramp's two ends (stretched red on top, compressed blue below)
    // and the grey of zero strain, with a range in percent.
    const QRect legend(w - 140, 0, 140, std::min(h, 340));
    QVERIFY(v.strainRange() >= 0.005);
    QVERIFY2(hasColour(strain, legend, QColor(180, 4, 38)), "no legend top colour");
    QVERIFY2(hasColour(strain, legend, QColor(59, 76, 192)), "no legend bottom colour");
    QVERIFY(hasColour(strain, legend, QColor(221, 221, 221)));
    QVERIFY(!hasColour(plain, legend, QColor(180, 4, 38)));
    window_->strainMapAction()->trigger();
    QVERIFY(!v.strainMap());
    QCOMPARE(changedPixels(plain, v.grabFramebuffer()), 0);
  }

  void aRayHitsTheNearestTriangle() {
    // Two unit squares, at z = 0 and z = −1.
    const std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1}};
    const std::vector<Triangle> t{{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
    const auto down = castRay(p, t, Vec3(0.2, 0.3, 1.0), Vec3(0, 0, -1));
    QVERIFY(down);
    QCOMPARE(down->distance, 1.0);
    QCOMPARE(down->triangle, 1);
    QVERIFY((down->point - Vec3(0.2, 0.3, 0.0)).norm() < 1e-15);
    QCOMPARE(down->vertex, 0);  // the hit triangle's corner nearest (0.2, 0.3)
    const auto up = castRay(p, t, Vec3(0.9, 0.2, -2.0), Vec3(0, 0, 1));  // from below: the lower square
    QVERIFY(up);
    QCOMPARE(up->distance, 1.0);
    QCOMPARE(up->vertex, 5);
    QVERIFY(!castRay(p, t, Vec3(2.0, 2.0, 1.0), Vec3(0, 0, -1)));  // beside both
    QVERIFY(!castRay(p, t, Vec3(0.2, 0.3, 1.0), Vec3(0, 0, 1)));   // pointing away
  }

  void ctrlClicksPickVerticesAndTheShortestPathIsDrawn() {
    GarmentView3D& v = window_->view3d();
    SurfacePath& path = window_->surfacePath();
    v.setView(ViewDirection::Front);
    v.grabFramebuffer();
    const SewingScene& scene = window_->sewingDock().scene();
    const std::vector<Vec3>& x = v.garmentPositions();
    // Two vertices of the front panel, a third and two thirds across its bounding box.
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (std::size_t i = 0; i < x.size(); ++i)
      if (scene.mesh.panelOf[i] == 0) {
        lo = lo.cwiseMin(x[i]);
        hi = hi.cwiseMax(x[i]);
      }
    const auto nearestOnFront = [&](const Vec3& target) {
      int best = -1;
      for (std::size_t i = 0; i < x.size(); ++i)
        if (scene.mesh.panelOf[i] == 0 &&
            (best < 0 || (x[i] - target).head<2>().norm() < (x[static_cast<std::size_t>(best)] - target).head<2>().norm()))
          best = static_cast<int>(i);
      return best;
    };
    const int a = nearestOnFront(lo + 0.3 * (hi - lo)), b = nearestOnFront(lo + 0.7 * (hi - lo));
    const auto click = [&](const Vec3& p) {
      QTest::mouseClick(&v, Qt::LeftButton, Qt::ControlModifier, v.project(p).toPoint());
    };
    click(x[static_cast<std::size_t>(a)]);
    click(x[static_cast<std::size_t>(b)]);
    QCOMPARE(path.mesh(), std::optional(SurfacePick::Mesh::Garment));
    QCOMPARE(path.picks(), std::vector<int>({a, b}));
    // The placed panel is flat, so the geodesic is the straight line; a path along the edges of a
    // mesh of near-equilateral triangles is at most 2/√3 of it (zig-zagging at 30° to the line).
    const double straight = (x[static_cast<std::size_t>(a)] - x[static_cast<std::size_t>(b)]).norm();
    qInfo("garment path: %zu vertices, %.1f mm along the edges, %.1f mm straight (ratio %.3f)", path.path().size(),
          path.length() * 1e3, straight * 1e3, path.length() / straight);
    QCOMPARE(path.path().front(), a);
    QCOMPARE(path.path().back(), b);
    QVERIFY(path.length() >= straight * (1.0 - 1e-12));
    QVERIFY(path.length() <= straight * 2.0 / std::sqrt(3.0));
    // The path is drawn on the cloth in its colour, and the picks are marked.
    const QImage shot = v.grabFramebuffer();
    QVERIFY(shot.save(screenshotPath("view3d_path_garment.png")));
    const QPointF middle = v.project(x[static_cast<std::size_t>(path.path()[path.path().size() / 2])]);
    QVERIFY2(hasColour(shot, QRect(middle.toPoint() - QPoint(4, 4), QSize(9, 9)), QColor(0xe0, 0x7b, 0x00), 10),
             "no path colour at the path's middle vertex");

    // On the body: two points across the chest, the path over its curve.
    const std::vector<Vec3>& body = v.body().vertices;
    const auto frontMost = [&](double atX) {
      int best = -1;
      for (std::size_t i = 0; i < body.size(); ++i)
        if (std::abs(body[i].x() - atX) < 0.015 && body[i].y() > 1.22 && body[i].y() < 1.28 &&
            (best < 0 || body[i].z() > body[static_cast<std::size_t>(best)].z()))
          best = static_cast<int>(i);
      return best;
    };
    const int c = frontMost(-0.07), d = frontMost(0.07);
    QVERIFY(c >= 0 && d >= 0);
    click(body[static_cast<std::size_t>(c)]);
    click(body[static_cast<std::size_t>(d)]);
    QCOMPARE(path.mesh(), std::optional(SurfacePick::Mesh::Body));
    QCOMPARE(path.picks().size(), std::size_t(2));
    for (std::size_t k = 0; k < 2; ++k)  // the picked vertices are where the clicks were (a pixel is ~4 mm)
      QVERIFY((body[static_cast<std::size_t>(path.picks()[k])] - body[static_cast<std::size_t>(k == 0 ? c : d)]).norm() <
              0.012);
    const Vec3 p0 = body[static_cast<std::size_t>(path.picks()[0])], p1 = body[static_cast<std::size_t>(path.picks()[1])];
    qInfo("body path: %zu vertices, %.1f mm along the surface, %.1f mm straight", path.path().size(),
          path.length() * 1e3, (p1 - p0).norm() * 1e3);
    QVERIFY(path.length() >= (p1 - p0).norm());
    QVERIFY(path.length() <= 1.3 * (p1 - p0).norm());
    QVERIFY(v.grabFramebuffer().save(screenshotPath("view3d_path_body.png")));
    path.clear();
    QVERIFY(path.path().empty());
    QVERIFY(!hasColour(v.grabFramebuffer(), QRect(0, 0, v.width(), v.height()), QColor(0xe0, 0x7b, 0x00), 3));
  }

 private:
  std::unique_ptr<AppWindow> app_;
  MainWindow* window_ = nullptr;
};

QTEST_MAIN(View3DTest)
#include "test_app_view3d.moc"
