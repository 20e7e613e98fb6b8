// Live sewing on a worker thread. The controller owns a std::thread and, on it, the Solver; the GUI
// talks to it only by messages (Load, Sew, Pause, Step, Reset, Stop) and reads the latest frame from a
// mutex-guarded slot. The worker only counts what it publishes (an atomic); a GUI-thread timer, running
// while the worker has work, notices a new count and emits `updated()`, so a slow GUI skips frames
// instead of queueing them, and nothing crosses threads through Qt's event queue (whose locking
// ThreadSanitizer cannot see in an uninstrumented Qt). A run is
// interrupted between frames through an atomic flag, so a message takes effect after at most one frame,
// and destruction cancels and joins. Reset rebuilds the solver from the same setup, and the solver is
// deterministic, so pausing and stepping never change the result (tested bit for bit).
#pragma once

#include <QObject>
#include <QTimer>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "seamster/mesh/tri_mesh.h"
#include "seamster/sim/sim_frame.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::app {

class SewingController : public QObject {
  Q_OBJECT

 public:
  enum class State { Empty, Preparing, Ready, Running, Paused, Finished, Stopped };

  explicit SewingController(QObject* parent = nullptr);
  ~SewingController() override;

  /// A new garment: the worker builds the body's distance field (once per body; seconds) and the solver,
  /// then publishes the start frame. `body` null sews without one.
  void load(sim::SimSetup setup, std::shared_ptr<const TriMesh> body);
  void sew();    ///< run until settled, the frame limit or a failure (from the start after Stop)
  void pause();  ///< hold after the current frame
  void step();   ///< one frame, then hold
  void reset();  ///< back to the start frame, ready to sew again
  void stop();   ///< end the run; the last frame stays shown

  sim::FramePtr latestFrame() const;
  State state() const;
  int maxFrames() const;
  /// Wall-clock seconds per frame over the frames run so far (0 before the first), for a time-left estimate.
  double secondsPerFrame() const;
  /// The measures of every frame of the current run, from the start frame on (thesis §4.6).
  struct MeasurePoint {
    int frame;
    sim::FrameMeasures measures;
  };
  /// The points from index `from` on; fewer than `from` points means a new run began.
  std::vector<MeasurePoint> historySince(std::size_t from, std::size_t* total) const;
  /// The solver's warnings after the last finished run.
  std::vector<std::string> warnings() const;
  /// Vertices of the loaded setup that start inside the body (its collider's distance below zero),
  /// found by the worker once the body's distance field is ready; empty before then and without a body.
  std::vector<int> startInsideBody() const;
  /// The body's collider (its distance field) once the worker has built it, else null.
  sim::ColliderPtr bodyCollider() const;

 signals:
  /// A new frame or state is ready (on the GUI thread, at most once per poll).
  void updated();

 private:
  enum class Command { Load, Sew, Pause, Step, Reset, Stop };
  void post(Command c);
  void workerLoop();
  void publish(sim::FramePtr frame, State state);
  void poll();  // GUI thread: emit updated() when the worker published since the last poll

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Command> queue_;  // guarded by mutex_, as are the fields down to warnings_
  bool quit_ = false;
  bool handling_ = false;  // the worker took a message and has not finished it
  sim::SimSetup pendingSetup_;
  std::shared_ptr<const TriMesh> pendingBody_;
  sim::FramePtr latest_;
  State state_ = State::Empty;
  int maxFrames_ = 0;
  double runSeconds_ = 0.0;
  int framesRun_ = 0;
  std::vector<std::string> warnings_;
  std::vector<MeasurePoint> history_;
  std::vector<int> startInside_;
  sim::ColliderPtr bodyCollider_;  // immutable once built; the pointer is what the mutex guards

  std::atomic<bool> interrupt_{false};
  std::atomic<long> published_{0};  // frames and states published so far
  long seen_ = 0;                    // GUI thread: the count the last poll saw
  QTimer poll_;                      // GUI thread: runs while the worker may publish
  std::thread worker_;  // last: started once every other member exists
};

}  // namespace seamster::app
