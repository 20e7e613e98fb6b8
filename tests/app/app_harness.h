// What the app tests share: the real main window on a throw-away recovery folder, the skirt scene opened in
// the 3D tab, screenshots into the build folder, pixel coverage of a picture, and the two latency probes of
// the sewing test.
#pragma once

#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "garment_view_3d.h"
#include "main_window.h"
#include "pattern_style.h"
#include "recovery_store.h"
#include "sewing_dock.h"

namespace seamster::app::testing {

/// Settings and standard paths of a test, never the user's.
inline void useTestSettings() {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName("Seamster");
  QCoreApplication::setApplicationName("seamster-test");
}

/// The main window with its own session and recovery folder, shown at `size`.
class AppWindow {
 public:
  explicit AppWindow(QSize size)
      : dir_(std::make_unique<QTemporaryDir>()),
        recovery_(std::make_unique<RecoveryStore>(dir_->filePath("recovery"))),
        session_(std::make_unique<DocumentSession>(*recovery_)),
        window_(std::make_unique<MainWindow>(*session_)) {
    window_->resize(size);
    window_->show();
  }
  ~AppWindow() { closeWindow(); }

  bool exposed() { return QTest::qWaitForWindowExposed(window_.get()); }
  MainWindow& window() { return *window_; }
  DocumentSession& session() { return *session_; }
  /// A path in the test's own temporary folder.
  QString filePath(const QString& name) const { return dir_->filePath(name); }
  /// Destroys the window (joining its worker threads); the session stays.
  void closeWindow() { window_.reset(); }

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<RecoveryStore> recovery_;
  std::unique_ptr<DocumentSession> session_;
  std::unique_ptr<MainWindow> window_;
};

/// Opens the two-panel skirt on the default mannequin, meshed at `edge_mm`, in the 3D tab, and waits until
/// the garment is placed around the body. False if any of it failed.
inline bool openSkirtOnTheBody(MainWindow& w, double edge_mm) {
  if (!w.openFile(SEAMSTER_PATTERNS "/scenes/skirt_two_panel_on_body.json")) return false;
  w.sewingDock().edgeLength().setValue(edge_mm);
  w.showTab(1);
  return QTest::qWaitFor([&] { return w.sewingDock().scene().mesh.vertexCount() > 0; });
}

inline QString screenshotPath(const QString& name) { return QStringLiteral(SEAMSTER_SCREENSHOTS "/") + name; }

/// Fraction of pixels in `r` that are not the background colour.
inline double coverage(const QImage& image, const QRect& r) {
  const QRgb bg = style::kBackground.rgb();
  int covered = 0;
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      if ((image.pixel(x, y) & 0xffffff) != (bg & 0xffffff)) ++covered;
  return static_cast<double>(covered) / (r.width() * r.height());
}

/// Turns the 3D camera about the body by a left drag of `dragPx` pixels (positive: the view swings to
/// the body's left) and zooms in by `notches` wheel notches, as a user frames a screenshot.
inline void turnAndZoom(GarmentView3D& v, int dragPx, int notches) {
  const QPointF from(v.width() / 2, v.height() / 2), to = from + QPointF(dragPx, 0);
  QTest::mousePress(&v, Qt::LeftButton, {}, from.toPoint());
  QMouseEvent move(QEvent::MouseMove, to, v.mapToGlobal(to), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&v, &move);
  QTest::mouseRelease(&v, Qt::LeftButton, {}, to.toPoint());
  QWheelEvent wheel(from, v.mapToGlobal(from), QPoint(), QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QCoreApplication::sendEvent(&v, &wheel);
}

/// Longest extra wait of a 10 ms timer on the GUI thread: how long the event loop was held up.
class LatencyProbe : public QObject {
 public:
  LatencyProbe() {
    timer_.setInterval(10);
    connect(&timer_, &QTimer::timeout, this, [this] {
      const qint64 late = clock_.restart() - 10;
      worst_ = std::max(worst_, late);
      if (late > 25) ++lateTicks_;
      ++ticks_;
    });
    clock_.start();
    timer_.start();
  }
  qint64 worstMs() const { return worst_; }
  int ticks() const { return ticks_; }
  /// Ticks more than 25 ms late.
  int lateTicks() const { return lateTicks_; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 worst_ = 0;
  int ticks_ = 0, lateTicks_ = 0;
};

/// Longest oversleep of a plain thread sleeping 10 ms at a time: how late the machine itself woke a
/// thread that had nothing to do, over the same span. On a shared, loaded machine this alone can pass
/// 50 ms, and then no GUI can keep a 50 ms bound.
class SchedulerProbe {
 public:
  SchedulerProbe()
      : thread_([this] {
          using Clock = std::chrono::steady_clock;
          while (!stop_) {
            const auto before = Clock::now();
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            const auto late = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - before).count() - 10;
            if (late > worst_) worst_ = late;
            ++wakes_;
            if (late > 25) ++lateWakes_;
          }
        }) {}
  ~SchedulerProbe() { stopNow(); }
  qint64 stopNow() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return worst_;
  }
  /// After stopNow(): wakes in all, and those more than 25 ms late.
  int wakes() const { return wakes_; }
  int lateWakes() const { return lateWakes_; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<qint64> worst_{0};
  std::atomic<int> wakes_{0}, lateWakes_{0};
  std::thread thread_;  // last: started once the flags exist
};

}  // namespace seamster::app::testing
