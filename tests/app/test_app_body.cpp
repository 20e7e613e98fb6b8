// The Body dock on the real window: loading the shipped size-38 mannequin as a body file measures it
// back to the sizes it was built for (bodies/mannequin_size38.measurements.json; docs/mannequin.md gives
// 0.54 % as its worst measured error), and the 3D view and the sewing take it; building the parametric
// mannequin for a larger bust and hip gives a body that measures those sizes and is sewn onto; the
// pattern's own body comes back on request.
#include "app_harness.h"
#include "body_dock.h"
#include "garment_view_3d.h"
#include "seamster/body/size_chart.h"
#include "sewing_dock.h"

using namespace seamster;
using namespace seamster::app;
using namespace seamster::app::testing;

namespace {

constexpr int kJobTimeoutMs = 300000;

double relativeError(double measured, double wanted) { return std::abs(measured - wanted) / wanted; }

}  // namespace

class BodyTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    useTestSettings();
    if (!QFileInfo::exists(defaultBodyPath())) QSKIP("default mannequin absent");
    app_ = std::make_unique<AppWindow>(QSize(1280, 860));
    window_ = &app_->window();
    QVERIFY(app_->exposed());
    QVERIFY(openSkirtOnTheBody(*window_, 30.0));
    // The pattern's body is measured as soon as the garment is placed around it.
    QTRY_VERIFY_WITH_TIMEOUT(window_->bodyDock().measured().has_value(), kJobTimeoutMs);
    patternBody_ = window_->sewingDock().scene().body;
    QVERIFY(patternBody_);
  }

  void cleanupTestCase() { app_.reset(); }

  void aBodyFileIsMeasuredAndSewnOnto() {
    BodyDock& dock = window_->bodyDock();
    dock.loadBodyFile(defaultBodyPath());
    QVERIFY(dock.busy());
    QTRY_VERIFY_WITH_TIMEOUT(!dock.busy() && dock.bodyName() == "mannequin_size38.obj", kJobTimeoutMs);
    const Measurements built = defaultMeasurements();  // what the shipped file was built for
    const Measurements& got = *dock.measured();
    qInfo("measured bust %.1f waist %.1f hip %.1f height %.1f mm", got.bust_girth, got.waist_girth, got.hip_girth,
          got.height);
    QVERIFY(relativeError(got.bust_girth, built.bust_girth) < 0.01);
    QVERIFY(relativeError(got.waist_girth, built.waist_girth) < 0.01);
    QVERIFY(relativeError(got.hip_girth, built.hip_girth) < 0.01);
    QVERIFY(relativeError(got.height, built.height) < 0.01);
    // A body of its own, loaded from the file: the sewing and the view use it.
    const auto& scene = window_->sewingDock().scene();
    QTRY_VERIFY(scene.body && scene.body != patternBody_);
    QCOMPARE(scene.body->vertexCount(), patternBody_->vertexCount());
    QCOMPARE(window_->view3d().body().vertexCount(), scene.body->vertexCount());
  }

  void theMannequinIsRebuiltFromEditedSizes() {
    BodyDock& dock = window_->bodyDock();
    Measurements wanted = defaultMeasurements();
    wanted.bust_girth += 60.0;
    wanted.hip_girth += 60.0;
    dock.setDesign(wanted);
    QCOMPARE(dock.design(), wanted);
    const std::shared_ptr<const TriMesh> before = window_->sewingDock().scene().body;
    dock.generateMannequin();
    QTRY_VERIFY_WITH_TIMEOUT(!dock.busy() && dock.bodyName().startsWith("mannequin (bust 940"), kJobTimeoutMs);
    QVERIFY(dock.measured().has_value());
    const Measurements& got = *dock.measured();
    qInfo("built for bust %.0f hip %.0f: measured bust %.1f waist %.1f hip %.1f height %.1f mm", wanted.bust_girth,
          wanted.hip_girth, got.bust_girth, got.waist_girth, got.hip_girth, got.height);
    QVERIFY(relativeError(got.bust_girth, wanted.bust_girth) < 0.01);
    QVERIFY(relativeError(got.hip_girth, wanted.hip_girth) < 0.01);
    QVERIFY(relativeError(got.waist_girth, wanted.waist_girth) < 0.01);
    QVERIFY(relativeError(got.height, wanted.height) < 0.01);
    // The garment is placed around the new body, and the view shows it: wider at the bust than size 38.
    const auto& scene = window_->sewingDock().scene();
    QTRY_VERIFY(scene.body && scene.body != before);
    QCOMPARE(window_->view3d().body().vertexCount(), scene.body->vertexCount());
    QVERIFY(window_->view3d().grabFramebuffer().save(screenshotPath("body_mannequin_bust940.png")));
  }

  void thePatternsBodyComesBack() {
    window_->bodyDock().usePatternBody();
    QTRY_COMPARE(window_->sewingDock().scene().body, patternBody_);
    QCOMPARE(window_->view3d().body().vertexCount(), patternBody_->vertexCount());
  }

 private:
  std::unique_ptr<AppWindow> app_;
  MainWindow* window_ = nullptr;
  std::shared_ptr<const TriMesh> patternBody_;
};

QTEST_MAIN(BodyTest)
#include "test_app_body.moc"
