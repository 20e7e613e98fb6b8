// Placing the garment around the body in the 3D tab (skirt scene, 25 mm particle distance): a panel moved
// into the body is drawn in the warning colour and named in the view and the status line; Sew → Arrange
// Around Body clears it in one undo step, front panels in front, every vertex off the skin, and the
// arranged skirt sews to settled; the ten-gore skirt arranges round the body clear of it; Shift+drag moves
// a panel in the view plane and Alt+drag turns it about the body's vertical axis, each drag one undo step;
// the seams are drawn on the garment and the UV checker alternates across a panel.
#include <Eigen/Geometry>

#include "app_harness.h"
#include "garment_view_3d.h"
#include "placement_fit.h"
#include "sewing_dock.h"
#include "seamster/pattern/panel_geometry.h"

using namespace seamster;
using namespace seamster::app;
using namespace seamster::app::testing;

namespace {

constexpr int kReadyTimeoutMs = 120000;

// Pixels of `image` within `tolerance` per channel of `c`.
int pixelsOf(const QImage& image, const QColor& c, int tolerance) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) <= tolerance && std::abs(p.green() - c.green()) <= tolerance &&
          std::abs(p.blue() - c.blue()) <= tolerance)
        ++n;
    }
  return n;
}

// Strongly red pixels: the warning colour of vertices inside the body (shaded, so by hue and saturation).
int warningPixels(const QImage& image) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      if (p.red() > 90 && p.red() > 3 * p.green() && p.red() > 3 * p.blue()) ++n;
    }
  return n;
}

}  // namespace

class PlacementTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    useTestSettings();
    if (!QFileInfo::exists(defaultBodyPath())) QSKIP("default mannequin absent");
  }

  void init() {
    app_ = std::make_unique<AppWindow>(QSize(1200, 860));
    window_ = &app_->window();
    QVERIFY(app_->exposed());
    QVERIFY(openSkirtOnTheBody(*window_, 25.0));
    QVERIFY(waitReady());
    window_->view3d().setView(ViewDirection::Front);
  }

  void cleanup() { app_.reset(); }

  void aPanelInsideTheBodyIsWarnedOfUntilArranged() {
    SewingDock& dock = window_->sewingDock();
    GarmentView3D& view = window_->view3d();
    QCOMPARE(view.warningText(), QString());  // the scene's own placement is clear of the body
    QVERIFY(warningPixels(view.grabFramebuffer()) == 0);

    // The front panel pushed back through the body: 200 mm in front of the axis → 20 mm.
    PatternDocument moved = app_->session().document();
    moved.panels[0].placement.translation_mm.z() = 20.0;
    app_->session().applyChange(moved, "into the body");
    QVERIFY(waitPlaced());
    QTRY_VERIFY(view.warningText().contains("front"));
    QVERIFY(!view.warningText().contains("back"));
    QVERIFY(dock.statusLabel().text().contains("front"));
    const std::vector<int> inside = dock.controller().startInsideBody();
    QVERIFY(inside.size() > 20);
    for (int v : inside) QCOMPARE(dock.scene().mesh.panelOf[static_cast<std::size_t>(v)], 0);
    const QImage warned = view.grabFramebuffer();
    QVERIFY(warned.save(screenshotPath("placement_front_inside_body.png")));
    QVERIFY2(warningPixels(warned) > 200, "the vertices inside the body are not drawn in the warning colour");
    qInfo("front panel at z = 20 mm: %zu vertices inside the body, %d warning pixels", inside.size(),
          warningPixels(warned));

    // Arrange Around Body: one undo step, nothing inside, front in front, back behind, off the skin.
    const int steps = app_->session().undoStack().count();
    QTRY_VERIFY(dock.arrangeAction()->isEnabled());
    dock.arrangeAction()->trigger();
    QCOMPARE(app_->session().undoStack().count(), steps + 1);
    QVERIFY(waitPlaced());
    QTRY_COMPARE(view.warningText(), QString());
    QVERIFY(dock.controller().startInsideBody().empty());
    const SewingScene& scene = dock.scene();
    const sim::ColliderPtr body = dock.controller().bodyCollider();
    QVERIFY(body);
    double nearest = 1e9;
    for (std::size_t v = 0; v < scene.setup.positions.size(); ++v) {
      const Vec3& p = scene.setup.positions[v];
      const std::string& panel = scene.mesh.panels[static_cast<std::size_t>(scene.mesh.panelOf[v])].name;
      if (panel == "front") QVERIFY2(p.z() > 0.0, "a front vertex behind the body's axis");
      if (panel == "back") QVERIFY2(p.z() < 0.0, "a back vertex in front of the body's axis");
      nearest = std::min(nearest, body->sample(p).distance);
    }
    qInfo("arranged: nearest vertex %.1f mm off the skin (skin offset %.1f mm)", nearest * 1e3,
          scene.setup.collision.skinOffset * 1e3);
    QVERIFY(nearest > scene.setup.collision.skinOffset);
    const QImage arranged = view.grabFramebuffer();
    QVERIFY(arranged.save(screenshotPath("placement_arranged.png")));
    QCOMPARE(warningPixels(arranged), 0);
    // Undo gives back the document as it was, the panel inside the body.
    app_->session().undoStack().undo();
    QCOMPARE(app_->session().document(), moved);
  }

  void tenGoresArrangeAroundTheBodyClearOfIt() {
    // Ten gores hung round the waist: each gets its own direction around the body, none touches it.
    QVERIFY(window_->openFile(SEAMSTER_PATTERNS "/scenes/skirt_ten_panel.json"));
    QVERIFY(waitPlaced());
    SewingDock& dock = window_->sewingDock();
    QTRY_VERIFY(dock.arrangeAction()->isEnabled());
    dock.arrangeAction()->trigger();
    QVERIFY(waitPlaced());
    QTRY_COMPARE(window_->view3d().warningText(), QString());
    const SewingScene& scene = dock.scene();
    const sim::ColliderPtr body = dock.controller().bodyCollider();
    double nearest = 1e9;
    std::vector<Vec3> centre(scene.mesh.panels.size(), Vec3::Zero());
    for (std::size_t v = 0; v < scene.setup.positions.size(); ++v) {
      nearest = std::min(nearest, body->sample(scene.setup.positions[v]).distance);
      centre[static_cast<std::size_t>(scene.mesh.panelOf[v])] += scene.setup.positions[v];
    }
    // The gores' middles go round the body: their azimuths cover the circle, none twice within 18°.
    std::vector<double> azimuth;
    for (Vec3& c : centre) azimuth.push_back(std::atan2(c.x(), c.z()) * 180.0 / M_PI);
    std::sort(azimuth.begin(), azimuth.end());
    double closest = 360.0 + azimuth.front() - azimuth.back();
    for (std::size_t i = 1; i < azimuth.size(); ++i) closest = std::min(closest, azimuth[i] - azimuth[i - 1]);
    qInfo("ten gores arranged: nearest vertex %.1f mm off the skin, closest two gore directions %.1f° apart",
          nearest * 1e3, closest);
    QVERIFY(nearest > scene.setup.collision.skinOffset);
    QVERIFY(closest > 18.0);
    window_->view3d().setView(ViewDirection::Front);
    QVERIFY(window_->view3d().grabFramebuffer().save(screenshotPath("placement_ten_gores_arranged.png")));
  }

  void theArrangedSkirtSewsToSettled() {
    // Arranged placements are a start the solver can sew from (30 mm, as the sewing test).
    SewingDock& dock = window_->sewingDock();
    dock.edgeLength().setValue(30.0);
    QTRY_VERIFY_WITH_TIMEOUT(dock.scene().mesh.vertexCount() < 1000, 5000);
    QVERIFY(waitReady());
    dock.arrangeAction()->trigger();
    QVERIFY(waitPlaced());
    dock.sewAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(dock.controller().state() == SewingController::State::Finished, 600000);
    const sim::FramePtr f = dock.controller().latestFrame();
    qInfo("the arranged skirt: %s after %d frames, largest seam gap %.2f mm", sim::toString(f->status), f->frame,
          f->measures.seamGapMax * 1e3);
    QCOMPARE(QString(sim::toString(f->status)), QString("settled"));
    QVERIFY(f->measures.seamGapMax <= 1e-3);
    window_->view3d().setView(ViewDirection::Front);
    QVERIFY(window_->view3d().grabFramebuffer().save(screenshotPath("placement_arranged_sewn.png")));
  }

  void shiftDragMovesAPanelAndAltDragTurnsIt() {
    GarmentView3D& view = window_->view3d();
    view.grabFramebuffer();
    DocumentSession& session = app_->session();
    const Placement before = session.document().panels[0].placement;
    const int steps = session.undoStack().count();
    const QPoint at = view.project(frontCentre()).toPoint();
    drag(view, at, QPoint(60, -30), Qt::ShiftModifier);
    QCOMPARE(session.undoStack().count(), steps + 1);
    const Placement movedTo = session.document().panels[0].placement;
    const Vec3 shift = movedTo.translation_mm - before.translation_mm;
    qInfo("Shift+drag by (60, -30) px moved the front panel by (%.1f, %.1f, %.1f) mm", shift.x(), shift.y(), shift.z());
    // Seen from the front the view plane is the xy plane: right and up on screen, no depth, no turn.
    QVERIFY(shift.x() > 30.0 && shift.y() > 15.0);
    QVERIFY(std::abs(shift.x() - 2.0 * shift.y()) < 0.05 * shift.x());
    QVERIFY(std::abs(shift.z()) < 0.05 * shift.x());
    QVERIFY((movedTo.rotation_deg - before.rotation_deg).norm() < 1e-6);
    QVERIFY(waitPlaced());
    // The point picked (the panel's middle) followed the pointer.
    const QPointF followed = view.project(frontCentre());
    qInfo("the picked point ends at (%.1f, %.1f), the pointer at (%d, %d)", followed.x(), followed.y(), at.x() + 60,
          at.y() - 30);
    QVERIFY((followed - QPointF(at + QPoint(60, -30))).manhattanLength() < 3.0);
    QVERIFY(view.grabFramebuffer().save(screenshotPath("placement_shift_drag.png")));

    // Alt+drag by 50 px turns the panel by 0.5 rad about the vertical axis through the body's middle.
    const QPoint again = view.project(frontCentre()).toPoint();
    drag(view, again, QPoint(50, 0), Qt::AltModifier);
    QCOMPARE(session.undoStack().count(), steps + 2);
    const Placement turned = session.document().panels[0].placement;
    const Mat3 turn = rotationMatrix(turned) * rotationMatrix(movedTo).transpose();
    const Eigen::AngleAxisd axisAngle(turn);
    qInfo("Alt+drag by 50 px turned the front panel by %.2f° about (%.3f, %.3f, %.3f)", axisAngle.angle() * 180 / M_PI,
          axisAngle.axis().x(), axisAngle.axis().y(), axisAngle.axis().z());
    QVERIFY(std::abs(axisAngle.angle() - 0.5) < 1e-6);
    QVERIFY(std::abs(std::abs(axisAngle.axis().y()) - 1.0) < 1e-6);
    // Its distance from the vertical axis and its height stay.
    QVERIFY(std::abs(turned.translation_mm.y() - movedTo.translation_mm.y()) < 1e-6);
    QVERIFY(waitPlaced());
    QVERIFY(view.grabFramebuffer().save(screenshotPath("placement_alt_drag.png")));
    // Each drag is one undo step.
    session.undoStack().undo();
    QCOMPARE(session.document().panels[0].placement, movedTo);
    session.undoStack().undo();
    QCOMPARE(session.document().panels[0].placement, before);
  }

  void seamLinesAreDrawnAndTheCheckerAlternates() {
    GarmentView3D& view = window_->view3d();
    const QColor seam0 = style::seamColour(0), seam1 = style::seamColour(1);
    const QImage withSeams = view.grabFramebuffer();
    QVERIFY(withSeams.save(screenshotPath("placement_seam_lines.png")));
    const int seamPixels = pixelsOf(withSeams, seam0, 8) + pixelsOf(withSeams, seam1, 8);
    window_->seamLinesAction()->trigger();
    const QImage without = view.grabFramebuffer();
    const int seamPixelsOff = pixelsOf(without, seam0, 8) + pixelsOf(without, seam1, 8);
    qInfo("seam-colour pixels: %d with seam lines, %d without", seamPixels, seamPixelsOff);
    QVERIFY(seamPixels > 300);
    QVERIFY(seamPixelsOff < seamPixels / 20);
    window_->seamLinesAction()->trigger();

    // Along a row across the middle 60 % of the front panel: with the checker the brightness jumps at
    // every square's edge (5 cm squares, the panel about half a metre wide).
    const auto jumps = [&](const QImage& image) {
      const QPoint c = view.project(frontCentre()).toPoint();
      const int half = static_cast<int>(0.3 * frontWidthPx());
      int n = 0;
      for (int x = c.x() - half; x < c.x() + half; ++x) {
        const int a = qGray(image.pixel(x, c.y())), b = qGray(image.pixel(x + 1, c.y()));
        if (std::abs(a - b) > 30) ++n;
      }
      return n;
    };
    const int plain = jumps(withSeams);
    window_->checkerAction()->trigger();
    QVERIFY(view.checker());
    const QImage checker = view.grabFramebuffer();
    QVERIFY(checker.save(screenshotPath("placement_uv_checker.png")));
    const int chequered = jumps(checker);
    qInfo("brightness jumps over %d px of the front panel: %d plain, %d with the checker",
          static_cast<int>(0.6 * frontWidthPx()), plain, chequered);
    QVERIFY(plain <= 1);
    QVERIFY(chequered >= 4);
    window_->checkerAction()->trigger();
  }

 private:
  bool waitReady() {
    return QTest::qWaitFor(
        [&] { return window_->sewingDock().controller().state() == SewingController::State::Ready; }, kReadyTimeoutMs);
  }

  // Until the garment is placed where the document now says (after the edit's pause) and ready to sew.
  bool waitPlaced() {
    const auto placed = [&] {
      const SewingScene& scene = window_->sewingDock().scene();
      const PatternDocument& doc = app_->session().document();
      for (const PanelMeshInfo& info : scene.mesh.panels) {
        const std::size_t v = static_cast<std::size_t>(info.firstVertex);
        const Placement& p = doc.panels[static_cast<std::size_t>(doc.panelIndex(info.name))].placement;
        if ((placePoint(p, scene.mesh.points[v]) * 1e-3 - scene.setup.positions[v]).norm() > 1e-9) return false;
      }
      return true;
    };
    return QTest::qWaitFor(placed, 5000) && waitReady();
  }

  // The front panel's width on screen.
  double frontWidthPx() {
    const std::vector<Vec3>& x = window_->view3d().garmentPositions();
    const SewingScene& scene = window_->sewingDock().scene();
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (scene.mesh.panelOf[i] == 0) {
        const double px = window_->view3d().project(x[i]).x();
        lo = std::min(lo, px);
        hi = std::max(hi, px);
      }
    return hi - lo;
  }

  // The middle of the front panel as drawn.
  Vec3 frontCentre() {
    const std::vector<Vec3>& x = window_->view3d().garmentPositions();
    const SewingScene& scene = window_->sewingDock().scene();
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (scene.mesh.panelOf[i] == 0) {
        sum += x[i];
        ++n;
      }
    return sum / n;
  }

  static void drag(GarmentView3D& v, const QPoint& from, const QPoint& by, Qt::KeyboardModifiers modifiers) {
    QTest::mousePress(&v, Qt::LeftButton, modifiers, from);
    for (int k = 1; k <= 4; ++k) {
      const QPointF to = from + by * k / 4;
      QMouseEvent move(QEvent::MouseMove, to, v.mapToGlobal(to), Qt::NoButton, Qt::LeftButton, modifiers);
      QCoreApplication::sendEvent(&v, &move);
    }
    QTest::mouseRelease(&v, Qt::LeftButton, modifiers, from + by);
  }

  std::unique_ptr<AppWindow> app_;
  MainWindow* window_ = nullptr;
};

QTEST_MAIN(PlacementTest)
#include "test_app_placement.moc"
