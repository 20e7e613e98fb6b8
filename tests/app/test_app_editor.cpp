// The editor driven like a user drives it: real mouse and keyboard events on the real widgets draw two
// panels, bend and drag a side, pick a seam between the panels; then everything is undone back to the
// empty document and redone, the document compared with the recorded state at every step; then saved,
// reopened and compared. Screenshots of the editor go to the build folder.
#include <QLineEdit>

#include "app_harness.h"
#include "log_dock.h"
#include "measurements_dock.h"
#include "mesh_preview.h"
#include "seams_dock.h"
#include "seamster/io/pattern_json.h"
#include "seamster/mesh/mesh_report.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

using namespace seamster;
using namespace seamster::app;
using namespace seamster::app::testing;

namespace {

void saveScreenshot(QWidget& w, const QString& name) {
  QCoreApplication::processEvents();
  const QString path = screenshotPath(name);
  QVERIFY2(w.grab().save(path), qPrintable("cannot write " + path));
}

}  // namespace

class EditorTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { useTestSettings(); }

  void init() {
    app_ = std::make_unique<AppWindow>(QSize(1400, 860));
    window_ = &app_->window();
    session_ = &app_->session();
    QVERIFY(app_->exposed());
    // Shortcuts reach only the active window.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_));
    window_->view().setFocus();
  }

  void cleanup() { app_.reset(); }

  void drawBendSewUndoRedoSaveReopen() {
    PatternView& view = window_->view();
    session_->newDocument();
    view.zoomToFit();
    saveScreenshot(*window_, "editor_empty.png");
    std::vector<PatternDocument> states{session_->document()};
    const auto click = [&](const Vec2& mm, Qt::KeyboardModifiers mods = {}) {
      QTest::mouseClick(&view, Qt::LeftButton, mods, view.screenPoint(mm).toPoint());
    };

    // Two panels, each drawn by clicking its corners and then the first corner again.
    QTest::keyClick(&view, Qt::Key_P);
    QCOMPARE(view.toolKind(), ToolKind::DrawPanel);
    for (const Vec2& origin : {Vec2(40, 40), Vec2(340, 40)}) {
      for (const Vec2& corner : {Vec2(0, 0), Vec2(200, 0), Vec2(200, 250), Vec2(0, 250), Vec2(0, 0)})
        click(origin + corner);
      states.push_back(session_->document());
    }
    QCOMPARE(int(session_->document().panels.size()), 2);
    for (const Panel& p : session_->document().panels) QCOMPARE(panelArea(p), 200.0 * 250.0);
    QCOMPARE(session_->document().panels[1].outline[0].start(), Vec2(340, 40));

    // Select the first panel's right side, bend it into a cubic (Ctrl+Up) and drag a control point out.
    QTest::keyClick(&view, Qt::Key_V);
    QCOMPARE(view.toolKind(), ToolKind::Select);
    click(Vec2(240, 165));  // selects the panel
    QCOMPARE(view.selection().panel, 0);
    click(Vec2(240, 165));  // then its side
    QCOMPARE(view.selection().panel, 0);
    QCOMPARE(view.selection().segment, 1);
    QTest::keyClick(&view, Qt::Key_Up, Qt::ControlModifier);
    QCOMPARE(session_->document().panels[0].outline[1].degree(), 3);
    states.push_back(session_->document());
    const Vec2 handle = session_->document().panels[0].outline[1].controls[1];
    QTest::mousePress(&view, Qt::LeftButton, {}, view.screenPoint(handle).toPoint());
    for (int step = 1; step <= 6; ++step) QTest::mouseMove(&view, view.screenPoint(handle + Vec2(10.0 * step, 0)).toPoint());
    QTest::mouseRelease(&view, Qt::LeftButton, {}, view.screenPoint(handle + Vec2(60, 0)).toPoint());
    const Vec2 dragged = session_->document().panels[0].outline[1].controls[1];
    QCOMPARE(dragged, Vec2(300, 120));  // snapped to the centimetre grid
    QCOMPARE(session_->undoStack().count(), 4);  // the whole drag is one step
    states.push_back(session_->document());

    // A seam: side A up the bent side, side B up the second panel's left side (picked bottom to top,
    // against its outline, so the seam is not twisted).
    QTest::keyClick(&view, Qt::Key_S);
    const Panel& left = session_->document().panels[0];
    const Panel& right = session_->document().panels[1];
    click(boundaryPoint(left, 1.1));
    click(boundaryPoint(left, 1.9));
    click(boundaryPoint(right, 3.9));
    QTest::mouseMove(&view, view.screenPoint(boundaryPoint(right, 3.3)).toPoint());
    saveScreenshot(*window_, "editor_seam_picking.png");
    click(boundaryPoint(right, 3.1));
    QCOMPARE(int(session_->document().seams.size()), 1);
    const Seam& seam = session_->document().seams[0];
    QCOMPARE(seam.a.panel, std::string("panel 1"));
    QCOMPARE(seam.b.panel, std::string("panel 2"));
    QVERIFY(std::abs(seam.a.from - 1.1) < 0.01 && std::abs(seam.a.to - 1.9) < 0.01);
    QVERIFY(std::abs(seam.b.from - 3.1) < 0.01 && std::abs(seam.b.to - 3.9) < 0.01);
    QCOMPARE(seam.b.direction, SeamDirection::Reverse);
    QCOMPARE(window_->seamsDock().table().rowCount(), 1);
    states.push_back(session_->document());

    // A second seam over the same edge is refused and says why.
    click(boundaryPoint(left, 1.3));
    click(boundaryPoint(left, 1.7));
    click(boundaryPoint(right, 0.2));
    click(boundaryPoint(right, 0.8));
    QCOMPARE(int(session_->document().seams.size()), 1);
    QVERIFY(window_->logDock().text().contains("overlaps"));
    QTest::keyClick(&view, Qt::Key_Escape);

    // Undo everything with Ctrl+Z, comparing each state, then redo it all with Ctrl+Shift+Z.
    const int steps = static_cast<int>(states.size()) - 1;
    QCOMPARE(session_->undoStack().count(), steps);
    for (int k = steps - 1; k >= 0; --k) {
      QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier);
      QVERIFY2(session_->document() == states[static_cast<std::size_t>(k)], qPrintable(QString("undo to %1").arg(k)));
    }
    QVERIFY(session_->document().panels.empty());
    QVERIFY(!session_->isModified());
    for (int k = 1; k <= steps; ++k) {
      QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
      QVERIFY2(session_->document() == states[static_cast<std::size_t>(k)], qPrintable(QString("redo to %1").arg(k)));
    }
    QVERIFY(window_->windowTitle().startsWith("Untitled"));
    QVERIFY(window_->isWindowModified());

    // Save, reopen, compare.
    const QString path = app_->filePath("drawn.json");
    QVERIFY(session_->saveAs(path).isEmpty());
    QVERIFY(!window_->isWindowModified());
    QVERIFY(window_->windowTitle().startsWith("drawn.json"));
    session_->newDocument();
    QVERIFY(window_->openFile(path));
    QVERIFY(session_->document() == states.back());
  }

  void skirtExampleScreenshot() {
    QVERIFY(window_->openFile(MainWindow::defaultExamplePath()));
    PatternView& view = window_->view();
    // The example's front and back lie on top of each other in 2D; drag the back (drawn on top) aside
    // as a designer would, then fit and select the front to show its handles and side lengths.
    const QPoint grab = view.screenPoint(Vec2(0, 300)).toPoint();
    QTest::mousePress(&view, Qt::LeftButton, {}, grab);
    QCOMPARE(view.selection().panel, 1);
    QTest::mouseMove(&view, view.screenPoint(Vec2(300, 300)).toPoint());
    QTest::mouseRelease(&view, Qt::LeftButton, {}, view.screenPoint(Vec2(640, 300)).toPoint());
    QCOMPARE(session_->document().panels[1].outline[0].start(), Vec2(360, 0));
    QCOMPARE(session_->undoStack().count(), 1);
    view.zoomToFit();
    QTest::mouseClick(&view, Qt::LeftButton, {}, view.screenPoint(Vec2(0, 300)).toPoint());
    QCOMPARE(view.selection().panel, 0);
    saveScreenshot(*window_, "editor_skirt.png");
    // Clicking a row of the seams dock selects that seam in the view (both sides drawn highlighted).
    QTableWidget& table = window_->seamsDock().table();
    QCOMPARE(table.rowCount(), 2);
    const QRect cell = table.visualItemRect(table.item(1, 0));
    QTest::mouseClick(table.viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(view.selection().seam, 1);
    QCOMPARE(view.selection().panel, -1);

    // Renaming the front in the properties dock renames it in its seams too, as one undo step.
    QTest::mouseClick(&view, Qt::LeftButton, {}, view.screenPoint(Vec2(0, 300)).toPoint());
    auto* name = window_->findChild<QLineEdit*>("panelName");
    QVERIFY(name && name->text() == "front");
    name->setFocus();
    name->selectAll();
    QTest::keyClicks(name, "front skirt");
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(session_->document().panels[0].name, std::string("front skirt"));
    QCOMPARE(session_->document().seams[0].a.panel, std::string("front skirt"));
    QVERIFY(!validateDocument(session_->document()).hasErrors());
  }

  void panelMenuDartLineAndDeleteFromKeysAndClicks() {
    QVERIFY(window_->openFile(MainWindow::defaultExamplePath()));
    QVERIFY(session_->applyEdit(MovePanel{1, Vec2(640, 0)}));
    PatternView& view = window_->view();
    view.zoomToFit();
    const PatternDocument laidOut = session_->document();
    const double area = panelArea(laidOut.panels[0]);
    const auto click = [&](const Vec2& mm) { QTest::mouseClick(&view, Qt::LeftButton, {}, view.screenPoint(mm).toPoint()); };

    click(Vec2(0, 300));
    QCOMPARE(view.selection().panel, 0);
    QTest::keyClick(&view, Qt::Key_BracketRight);  // rotate 15° clockwise about the panel's middle
    QCOMPARE(panelArea(session_->document().panels[0]), area);
    QVERIFY((session_->document().panels[0].outline[0].start() - laidOut.panels[0].outline[0].start()).norm() > 10);
    QTest::keyClick(&view, Qt::Key_M, Qt::ControlModifier);  // mirror: still counter-clockwise, same area
    QVERIFY(std::abs(panelArea(session_->document().panels[0]) - area) < 1e-6);
    QVERIFY(!validateDocument(session_->document()).hasErrors());
    QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier);
    QTest::keyClick(&view, Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(session_->document() == laidOut);

    // A dart in the middle of the front waist, clicked with the dart tool.
    QTest::keyClick(&view, Qt::Key_D);
    click(boundaryPoint(laidOut.panels[0], 2.5));
    QCOMPARE(int(session_->document().seams.size()), 3);
    QCOMPARE(session_->document().seams[2].kind, SeamKind::Dart);
    QVERIFY(panelArea(session_->document().panels[0]) < area - 0.4 * 30 * 100);  // about ½·30·100 mm² less
    QVERIFY(!validateDocument(session_->document()).hasErrors());
    QCOMPARE(view.selection().seam, 2);

    // A fold line inside the back, with the line tool.
    QTest::keyClick(&view, Qt::Key_L);
    click(Vec2(640, 100));
    click(Vec2(640, 500));
    QCOMPARE(int(session_->document().panels[1].internalLines.size()), 1);
    QCOMPARE(session_->document().panels[1].internalLines[0].curve.controls,
             (std::vector<Vec2>{Vec2(640, 100), Vec2(640, 500)}));

    // Delete removes the selected seam.
    QTest::keyClick(&view, Qt::Key_V);
    view.setSelection(Selection{-1, -1, -1, 2});
    QTest::keyClick(&view, Qt::Key_Delete);
    QCOMPARE(int(session_->document().seams.size()), 2);
  }

  void meshPreviewShowsQualityAndSubdivides() {
    QVERIFY(window_->openFile(MainWindow::defaultExamplePath()));
    QVERIFY(session_->applyEdit(MovePanel{1, Vec2(640, 0)}));  // lay the back beside the front
    window_->view().zoomToFit();
    MeshPreview& preview = window_->meshPreview();
    preview.show();
    preview.raise();
    QTest::mouseClick(&preview.showToggle(), Qt::LeftButton, {}, QPoint(8, preview.showToggle().height() / 2));
    QVERIFY(preview.showToggle().isChecked());
    const GarmentMesh coarse = preview.mesh();
    QVERIFY(coarse.triangleCount() > 100);
    for (const PanelReport& p : reportMesh(coarse).panels) QVERIFY2(p.quality.mean > 0.85, p.name.c_str());
    saveScreenshot(*window_, "editor_mesh_preview.png");
    const auto button = [&](const QString& text) {
      for (QPushButton* b : preview.findChildren<QPushButton*>())
        if (b->text() == text) return b;
      return static_cast<QPushButton*>(nullptr);
    };
    QTest::mouseClick(button("Smooth"), Qt::LeftButton);
    // Boundary vertices carry the seams: smoothing leaves them where they were.
    for (const PanelMeshInfo& p : coarse.panels)
      for (const BoundaryVertex& b : p.boundary)
        QCOMPARE(preview.mesh().points[static_cast<std::size_t>(b.vertex)], coarse.points[static_cast<std::size_t>(b.vertex)]);
    QTest::mouseClick(button(QString::fromUtf8("Subdivide 1→4")), Qt::LeftButton);
    QCOMPARE(preview.mesh().triangleCount(), 4 * coarse.triangleCount());
    for (const SeamMatch& m : preview.mesh().seams) QCOMPARE(m.sideA.size(), m.sideB.size());
  }

  void blockKeyPointsAreSnapTargets() {
    session_->newDocument();
    MeasurementsDock& dock = window_->measurementsDock();
    dock.show();
    dock.raise();
    QTest::mouseClick(&dock.blockToggle(), Qt::LeftButton, {}, QPoint(8, dock.blockToggle().height() / 2));
    PatternView& view = window_->view();
    QVERIFY(!view.guidePoints().empty());
    view.zoomToFit();
    saveScreenshot(*window_, "editor_block_overlay.png");
    // Draw a triangle whose first corner is clicked 1.5 mm off a key point: it lands on the point.
    const Vec2 key = view.guidePoints().front();
    QTest::keyClick(&view, Qt::Key_P);
    for (const Vec2& offset : {Vec2(1.5, 1.0), Vec2(100, 0), Vec2(0, 100)})
      QTest::mouseClick(&view, Qt::LeftButton, {}, view.screenPoint(key + offset).toPoint());
    QTest::keyClick(&view, Qt::Key_Return);
    QCOMPARE(int(session_->document().panels.size()), 1);
    bool onKey = false;
    for (const Bezier& b : session_->document().panels[0].outline) onKey = onKey || b.start() == key;
    QVERIFY(onKey);
  }

  void openingAnInvalidFileKeepsTheDocument() {
    QVERIFY(window_->openFile(MainWindow::defaultExamplePath()));
    const PatternDocument before = session_->document();
    const QString bad = app_->filePath("bad.json");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"format\": \"seamster-pattern\", \"version\": 1, \"panels\": [{\"name\": 3}]}");
    f.close();
    QVERIFY(!window_->openFile(bad));
    QVERIFY(session_->document() == before);
    QVERIFY(window_->logDock().text().contains("/panels/0"));
  }

 private:
  std::unique_ptr<AppWindow> app_;
  MainWindow* window_ = nullptr;
  DocumentSession* session_ = nullptr;
};

QTEST_MAIN(EditorTest)
#include "test_app_editor.moc"
