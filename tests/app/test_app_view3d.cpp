// The 3D view under a real OpenGL 3.3 core context (Mesa llvmpipe under xvfb): the mannequin and the
// skirt placed around it are drawn where the camera puts them, the mouse orbits and zooms, and the
// front, side and back views frame the body.
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "garment_view_3d.h"
#include "main_window.h"
#include "sewing_dock.h"
#include "pattern_style.h"

using namespace seamster;
using namespace seamster::app;

namespace {

// Fraction of pixels in `r` that are not the background colour.
double coverage(const QImage& image, const QRect& r) {
  const QRgb bg = style::kBackground.rgb();
  int covered = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      if ((image.pixel(x, y) & 0xffffff) != (bg & 0xffffff)) ++covered;
  return static_cast<double>(covered) / (r.width() * r.height());
}

}  // namespace

class View3DTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("Seamster");
    QCoreApplication::setApplicationName("seamster-test");
    if (!QFileInfo::exists(defaultBodyPath())) QSKIP("default mannequin absent");
    dir_ = std::make_unique<QTemporaryDir>();
    recovery_ = std::make_unique<RecoveryStore>(dir_->filePath("recovery"));
    session_ = std::make_unique<DocumentSession>(*recovery_);
    window_ = std::make_unique<MainWindow>(*session_);
    window_->resize(1200, 860);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->openFile(SEAMSTER_PATTERNS "/scenes/skirt_two_panel_on_body.json"));
    window_->sewingDock().edgeLength().setValue(25.0);
    window_->showTab(1);
    QTRY_VERIFY(window_->sewingDock().scene().mesh.vertexCount() > 0);
    window_->view3d().grabFramebuffer();
    QVERIFY2(window_->view3d().glReady(), "no OpenGL 3.3 core context");
  }

  void cleanupTestCase() {
    window_.reset();
    session_.reset();
    recovery_.reset();
    dir_.reset();
  }

  void frontViewShowsTheBodyInTheMiddle() {
    GarmentView3D& v = window_->view3d();
    v.setView(ViewDirection::Front);
    const QImage image = v.grabFramebuffer();
    QVERIFY(v.glReady());
    QVERIFY(image.save(SEAMSTER_SCREENSHOTS "/view3d_skirt_placed_front.png"));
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
    QVERIFY(side.save(SEAMSTER_SCREENSHOTS "/view3d_skirt_placed_side.png"));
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

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<RecoveryStore> recovery_;
  std::unique_ptr<DocumentSession> session_;
  std::unique_ptr<MainWindow> window_;
};

QTEST_MAIN(View3DTest)
#include "test_app_view3d.moc"
