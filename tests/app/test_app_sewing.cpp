// Live sewing from the window: Sew on the two-panel skirt (30 mm particle distance) runs on the worker
// thread to `settled` with the 3D view and the Plots dock following it, while a 10 ms GUI timer never
// waits 50 ms more than it should; the result kept as the draped state exports to glTF binary and OBJ
// with the frame's vertices, triangles and the panels' UVs, and an export that cannot be written leaves
// nothing behind; Pause, Step, Reset and Sew again end bit for bit where one uninterrupted run ends; the
// solver parameters are locked during a run and the next run takes the new ones; closing the window
// mid-run ends cleanly. Screenshots: the skirt before and after sewing, its strain map, the plots and
// the whole window.

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <QStatusBar>
#include <unistd.h>

#include "app_harness.h"
#include "garment_view_3d.h"
#include "log_dock.h"
#include "plots_dock.h"
#include "sewing_dock.h"
#include "seamster/io/garment_import.h"

using namespace seamster;
using namespace seamster::app;
using namespace seamster::app::testing;

namespace {

constexpr int kRunTimeoutMs = 240000;

// Every mesh of the file carries 2D texture coordinates, all within the flat panels' extent (m).
bool everyMeshHasUVs(const QString& path, double extent) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path.toStdString(), 0);
  if (!scene || scene->mNumMeshes == 0) return false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh->HasTextureCoords(0)) return false;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      if (std::abs(mesh->mTextureCoords[0][v].x) > extent || std::abs(mesh->mTextureCoords[0][v].y) > extent) return false;
  }
  return true;
}

}  // namespace

class SewingTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    useTestSettings();
    if (!QFileInfo::exists(defaultBodyPath())) QSKIP("default mannequin absent");
  }

  void init() {
    app_ = std::make_unique<AppWindow>(QSize(1280, 860));
    window_ = &app_->window();
    QVERIFY(app_->exposed());
    QVERIFY(openSkirtOnTheBody(*window_, 30.0));
    window_->view3d().setView(ViewDirection::Front);
  }

  void cleanup() { app_.reset(); }

  void sewsToSettledWhileTheGuiStaysResponsive() {
    SewingDock& dock = window_->sewingDock();
    SewingController& c = dock.controller();
    GarmentView3D& view = window_->view3d();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Ready, kRunTimeoutMs);
    // Before and after from the same three-quarter view, closer in on the skirt.
    turnAndZoom(view, -55, 3);
    QVERIFY(view.grabFramebuffer().save(screenshotPath("sewing_skirt_before.png")));
    // Watched as a user watches it: the 3D view and the plots in front while the garment forms.
    window_->plotsDock().show();
    window_->plotsDock().raise();
    LatencyProbe probe;
    SchedulerProbe machine;
    int framesShown = 0;
    connect(&dock, &SewingDock::frameShown, this, [&] { ++framesShown; });
    dock.sewAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Finished, kRunTimeoutMs);
    const qint64 worst = probe.worstMs(), machineWorst = machine.stopNow();
    const sim::FramePtr last = c.latestFrame();
    QCOMPARE(QString(sim::toString(last->status)), QString("settled"));
    QVERIFY(last->measures.seamGapMax <= 1e-3);
    qInfo("settled after %d frames; %d shown live; GUI timer: %d ticks, %d over 25 ms late, worst %lld ms late; "
          "a bare sleeping thread: %d wakes, %d over 25 ms late, worst %lld ms late",
          last->frame, framesShown, probe.ticks(), probe.lateTicks(), worst, machine.wakes(), machine.lateWakes(),
          machineWorst);
    QVERIFY(framesShown >= 10);
    QVERIFY(probe.ticks() >= 100);
    // The GUI must never be held up: no solver, OpenGL or chart work on the GUI thread may stall its
    // timer by 50 ms. That bound is asserted when the machine was quiet: a bare sleeping thread never
    // woke more than 25 ms late in the same span. On a shared, loaded machine (other processes on two
    // cores) that thread alone can be 50-150 ms late, no program can keep the bound, and the test then
    // checks that the GUI added less than 50 ms to the machine's own worst (docs/app.md).
    if (machineWorst <= 25)
      QVERIFY2(worst < 50, qPrintable(QString("GUI timer late by %1 ms").arg(worst)));
    else
      QVERIFY2(worst < machineWorst + 50,
               qPrintable(QString("GUI timer late by %1 ms, the machine by %2 ms").arg(worst).arg(machineWorst)));
    QTRY_COMPARE(view.frame(), last);  // the last notification reached the GUI
    QCOMPARE(dock.progress().value(), last->frame);
    QVERIFY(dock.statusLabel().text().contains("settled"));
    QVERIFY(window_->grab().save(screenshotPath("sewing_window.png")));
    window_->plotsDock().hide();  // the view at the size it had before the run
    QTRY_VERIFY(!window_->plotsDock().isVisible());
    QCoreApplication::processEvents();
    QVERIFY(view.grabFramebuffer().save(screenshotPath("sewing_skirt_after.png")));
    window_->strainMapAction()->trigger();
    QVERIFY(view.grabFramebuffer().save(screenshotPath("sewing_skirt_strain.png")));
    view.setView(ViewDirection::Back);
    turnAndZoom(view, 0, 3);
    QVERIFY(view.grabFramebuffer().save(screenshotPath("sewing_skirt_strain_back.png")));
    window_->strainMapAction()->trigger();
    // The plots hold every frame from the start, and the seam gap they show closed.
    QTRY_COMPARE(window_->plotsDock().pointCount(), last->frame + 1);
    std::size_t total = 0;
    const auto history = c.historySince(0, &total);
    double widest = 0.0;
    for (const auto& p : history) widest = std::max(widest, p.measures.seamGapMean);
    QVERIFY(widest > 0.01);  // the panels start centimetres apart
    QVERIFY(history.back().measures.seamGapMean < 0.04 * widest);
    window_->plotsDock().resize(900, 520);
    QVERIFY(window_->plotsDock().exportImage(screenshotPath("sewing_plots.png")));
    uninterrupted_ = last->positions;
    keepAndExport(last);
  }

  void parametersAreLockedDuringARunAndTakenByTheNext() {
    SewingDock& dock = window_->sewingDock();
    SewingController& c = dock.controller();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Ready, kRunTimeoutMs);
    const int at30 = dock.scene().mesh.vertexCount();
    QVERIFY(dock.edgeLength().isEnabled() && dock.method().isEnabled() && dock.fabric().isEnabled());
    dock.sewAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.latestFrame()->frame >= 2, kRunTimeoutMs);
    QTRY_VERIFY(!dock.edgeLength().isEnabled());  // once the dock has seen the run start
    QCOMPARE(c.state(), SewingController::State::Running);
    for (QWidget* control : std::initializer_list<QWidget*>{&dock.edgeLength(), &dock.method(), &dock.sewingMethod(),
                                                            &dock.rampFrames(), &dock.fabric()})
      QVERIFY2(!control->isEnabled(), "a solver parameter can be changed during a run");
    dock.stopAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Stopped, kRunTimeoutMs);
    QTRY_VERIFY(dock.edgeLength().isEnabled());
    // A longer particle distance, XPBD, constraint sewing, a short ramp and denim for every panel.
    dock.edgeLength().setValue(45.0);
    dock.method().setCurrentIndex(dock.method().findText("xpbd"));
    dock.sewingMethod().setCurrentIndex(dock.sewingMethod().findText("constraint"));
    dock.rampFrames().setValue(10.0);
    dock.fabric().setCurrentIndex(dock.fabric().findText("denim"));
    QTRY_VERIFY_WITH_TIMEOUT(dock.scene().mesh.vertexCount() != at30, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Ready, kRunTimeoutMs);
    const sim::SimSetup& setup = dock.scene().setup;
    qInfo("vertices: %d at 30 mm, %d at 45 mm", at30, dock.scene().mesh.vertexCount());
    QVERIFY(dock.scene().mesh.vertexCount() < at30 * 0.6);  // about (30/45)² of them
    QCOMPARE(setup.integrator.kind, sim::IntegratorKind::Xpbd);
    QCOMPARE(setup.sewing.method, sim::SewingMethod::ConstraintForce);
    QCOMPARE(setup.sewing.schedule.rampFrames, 10.0);
    for (const Fabric& f : setup.panelFabrics) QCOMPARE(QString::fromStdString(f.name), QString("denim"));
    dock.show();
    dock.raise();
    QTRY_VERIFY(dock.statusLabel().text().contains("ready"));
    QVERIFY(dock.grab().save(screenshotPath("sewing_dock_parameters.png")));
    // The next run sews that mesh.
    dock.stepAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.latestFrame()->frame == 1, kRunTimeoutMs);
    QCOMPARE(static_cast<int>(c.latestFrame()->positions.size()), dock.scene().mesh.vertexCount());
  }

  void pauseStepResetAndSewAgainGiveTheSameGarment() {
    if (uninterrupted_.empty()) QSKIP("needs the uninterrupted run of the previous slot");
    SewingDock& dock = window_->sewingDock();
    SewingController& c = dock.controller();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Ready, kRunTimeoutMs);
    // A few frames, reset to the start, then sew with a pause and single steps along the way.
    dock.sewAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.latestFrame()->frame >= 5, kRunTimeoutMs);
    dock.resetAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Ready, kRunTimeoutMs);
    QCOMPARE(c.latestFrame()->frame, 0);
    QTRY_VERIFY(dock.sewAction()->isEnabled());  // as a user would wait for the button
    dock.sewAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.latestFrame()->frame >= 20, kRunTimeoutMs);
    QTRY_VERIFY(dock.pauseAction()->isEnabled());
    dock.pauseAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Paused, kRunTimeoutMs);
    const int paused = c.latestFrame()->frame;
    QTest::qWait(200);
    QCOMPARE(c.latestFrame()->frame, paused);  // held
    for (int i = 1; i <= 3; ++i) {
      QTRY_VERIFY(dock.stepAction()->isEnabled());
      dock.stepAction()->trigger();
      QTRY_VERIFY_WITH_TIMEOUT(c.latestFrame()->frame == paused + i, kRunTimeoutMs);
    }
    QTRY_VERIFY(dock.sewAction()->isEnabled());
    dock.sewAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.state() == SewingController::State::Finished, kRunTimeoutMs);
    const std::vector<Vec3>& again = c.latestFrame()->positions;
    QCOMPARE(again.size(), uninterrupted_.size());
    for (std::size_t i = 0; i < again.size(); ++i)
      QVERIFY2(again[i] == uninterrupted_[i], qPrintable(QString("vertex %1 differs").arg(i)));
  }

  void closingTheWindowDuringARunEndsCleanly() {
    SewingDock& dock = window_->sewingDock();
    SewingController& c = dock.controller();
    dock.sewAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(c.latestFrame() && c.latestFrame()->frame >= 3, kRunTimeoutMs);
    QCOMPARE(c.state(), SewingController::State::Running);
    QVERIFY(window_->close());
    app_->closeWindow();  // joins the worker after at most one more frame
    QCoreApplication::processEvents();  // nothing of the gone controller is left to deliver
  }

 private:
  // Sew → Keep Draped State, then File → Export Garment… to .glb and .obj (read back: the frame's vertex
  // and triangle counts, UVs on every panel), and once into a folder that cannot be written.
  void keepAndExport(const sim::FramePtr& last) {
    SewingDock& dock = window_->sewingDock();
    QVERIFY(!window_->exportGarmentAction()->isEnabled());
    QVERIFY(dock.keepAction()->isEnabled());
    dock.keepAction()->trigger();
    QVERIFY(dock.draped());
    QCOMPARE(dock.draped()->frame, last->frame);
    QVERIFY(window_->exportGarmentAction()->isEnabled());
    const GarmentMesh& mesh = dock.scene().mesh;
    double extent = 0.0;
    for (const Vec2& p : mesh.points) extent = std::max(extent, p.cwiseAbs().maxCoeff() * 1e-3);
    for (const QString& name : {QString("skirt.glb"), QString("skirt.obj")}) {
      const QString path = app_->filePath(name);
      QCOMPARE(window_->exportGarment(path), QString());
      const GarmentImport back = importGarmentMesh(path.toStdString());
      QVERIFY2(back.garment, qPrintable(name));
      qInfo("%s: %zu vertices, %zu triangles (frame: %zu, mesh: %d)", qPrintable(name),
            back.garment->mesh.vertices.size(), back.garment->mesh.triangles.size(), last->positions.size(),
            mesh.triangleCount());
      QCOMPARE(back.garment->mesh.vertices.size(), last->positions.size());
      QCOMPARE(static_cast<int>(back.garment->mesh.triangles.size()), mesh.triangleCount());
      QVERIFY2(everyMeshHasUVs(path, extent * 1.0001), qPrintable(name + " has no UVs"));
      // The positions are the sewn ones: the bounding boxes agree to float precision.
      Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9), flo = lo, fhi = hi;
      for (const Vec3& p : back.garment->mesh.vertices) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      for (const Vec3& p : last->positions) flo = flo.cwiseMin(p), fhi = fhi.cwiseMax(p);
      QVERIFY((lo - flo).norm() < 1e-5 && (hi - fhi).norm() < 1e-5);
    }
    // Into a folder that cannot be written (a path through a plain file: the tests may run as root, whom
    // permissions do not stop): an error in the log and status bar, and nothing left in the test's folder.
    QFile plain(app_->filePath("not-a-folder"));
    QVERIFY(plain.open(QIODevice::WriteOnly));
    plain.close();
    const QStringList before = QDir(app_->filePath("")).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);
    const QString error = window_->exportGarment(app_->filePath("not-a-folder/skirt.glb"));
    qInfo("export into a path through a plain file: %s", qPrintable(error));
    QVERIFY(!error.isEmpty());
    QCOMPARE(QDir(app_->filePath("")).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden), before);
    QCOMPARE(QFileInfo(plain).size(), 0);
    QVERIFY(window_->statusBar()->currentMessage().contains("Could not export"));
    QVERIFY(window_->logDock().text().contains("Could not export"));
    if (geteuid() != 0) {  // root writes into read-only folders
      QVERIFY(QDir(app_->filePath("")).mkdir("locked"));
      const QString locked = app_->filePath("locked");
      QFile::setPermissions(locked, QFileDevice::ReadOwner | QFileDevice::ExeOwner);
      QVERIFY(!window_->exportGarment(locked + "/skirt.glb").isEmpty());
      QVERIFY(QDir(locked).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).isEmpty());
      QFile::setPermissions(locked, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    }
    // Another document drops the draped state.
    QVERIFY(window_->openFile(SEAMSTER_PATTERNS "/rectangle_pair.json"));
    QVERIFY(!dock.draped());
    QVERIFY(!window_->exportGarmentAction()->isEnabled());
  }

  std::unique_ptr<AppWindow> app_;
  MainWindow* window_ = nullptr;
  std::vector<Vec3> uninterrupted_;
};

QTEST_MAIN(SewingTest)
#include "test_app_sewing.moc"
