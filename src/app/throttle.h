// Runs an action at most once per interval however often it is asked for, and always once more after the
// last request (trailing edge), so the newest state is always shown. The GUI uses it to follow the
// solver at display rate: the worker may publish frames far faster than the screen can show them.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <functional>

namespace seamster::app {

class Throttle : public QObject {
 public:
  Throttle(int intervalMs, std::function<void()> action, QObject* parent = nullptr)
      : QObject(parent), interval_(intervalMs), action_(std::move(action)) {
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, [this] { run(); });
  }

  /// Runs the action now if the last run is an interval ago, else once when the interval is over.
  void request() {
    if (timer_.isActive()) return;
    const qint64 since = last_.isValid() ? last_.elapsed() : interval_;
    if (since >= interval_) run();
    else timer_.start(static_cast<int>(interval_ - since));
  }

 private:
  void run() {
    last_.start();
    action_();
  }

  int interval_;
  std::function<void()> action_;
  QTimer timer_;
  QElapsedTimer last_;
};

}  // namespace seamster::app
