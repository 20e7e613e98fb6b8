#include "sewing_controller.h"

#include <chrono>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "seamster/body/distance_field.h"
#include "seamster/sim/body_collider.h"
#include "seamster/sim/solver.h"

namespace seamster::app {

SewingController::SewingController(QObject* parent) : QObject(parent), worker_([this] { workerLoop(); }) {
  // Twice the display rate: a frame waits at most 15 ms to be noticed.
  poll_.setInterval(15);
  connect(&poll_, &QTimer::timeout, this, &SewingController::poll);
}

SewingController::~SewingController() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  interrupt_ = true;
  wake_.notify_all();
  worker_.join();
}

void SewingController::load(sim::SimSetup setup, std::shared_ptr<const TriMesh> body) {
  {
    std::lock_guard lock(mutex_);
    pendingSetup_ = std::move(setup);
    pendingBody_ = std::move(body);
    maxFrames_ = pendingSetup_.stop.maxFrames;
    state_ = State::Preparing;
  }
  post(Command::Load);
}

void SewingController::sew() { post(Command::Sew); }
void SewingController::pause() { post(Command::Pause); }
void SewingController::step() { post(Command::Step); }
void SewingController::reset() { post(Command::Reset); }
void SewingController::stop() { post(Command::Stop); }

void SewingController::post(Command c) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(c);
  }
  interrupt_ = true;
  wake_.notify_all();
  poll_.start();
}

sim::FramePtr SewingController::latestFrame() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

SewingController::State SewingController::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

int SewingController::maxFrames() const {
  std::lock_guard lock(mutex_);
  return maxFrames_;
}

double SewingController::secondsPerFrame() const {
  std::lock_guard lock(mutex_);
  return framesRun_ > 0 ? runSeconds_ / framesRun_ : 0.0;
}

std::vector<std::string> SewingController::warnings() const {
  std::lock_guard lock(mutex_);
  return warnings_;
}

std::vector<int> SewingController::startInsideBody() const {
  std::lock_guard lock(mutex_);
  return startInside_;
}

sim::ColliderPtr SewingController::bodyCollider() const {
  std::lock_guard lock(mutex_);
  return bodyCollider_;
}

std::vector<SewingController::MeasurePoint> SewingController::historySince(std::size_t from, std::size_t* total) const {
  std::lock_guard lock(mutex_);
  *total = history_.size();
  if (from >= history_.size()) return {};
  return {history_.begin() + static_cast<std::ptrdiff_t>(from), history_.end()};
}

void SewingController::publish(sim::FramePtr frame, State state) {
  {
    std::lock_guard lock(mutex_);
    if (frame && (history_.empty() || frame->frame > history_.back().frame))
      history_.push_back({frame->frame, frame->measures});
    latest_ = std::move(frame);
    state_ = state;
  }
  ++published_;
}

void SewingController::poll() {
  const long now = published_.load();
  if (now != seen_) {
    seen_ = now;
    emit updated();
    return;
  }
  // Nothing new: keep polling only while the worker has work (a message not yet handled, a body being
  // prepared, a run).
  std::lock_guard lock(mutex_);
  if (queue_.empty() && !handling_ && state_ != State::Preparing && state_ != State::Running) poll_.stop();
}

void SewingController::workerLoop() {
#ifdef __linux__
  // The solver is background work: on a machine with few cores it must yield to the GUI and render
  // threads whenever they have something to do (nice 5 gets a third of the share of nice 0), else a
  // busy core delays the GUI's timers and repaints. Linux applies nice per thread.
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 5);
#endif
  // Worker-only state: the setup runs start from, the body its field was built for, the live solver.
  sim::SimSetup base;
  bool loaded = false;
  std::shared_ptr<const TriMesh> fieldBody;
  sim::ColliderPtr bodyCollider;
  std::unique_ptr<sim::Solver> solver;
  bool running = false;
  const auto restart = [&] {
    solver = std::make_unique<sim::Solver>(base);
    std::lock_guard lock(mutex_);
    runSeconds_ = 0.0;
    framesRun_ = 0;
    history_.clear();
  };
  const auto held = [&] { return solver->finished() ? State::Finished : State::Paused; };

  for (;;) {
    std::optional<Command> command;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || !queue_.empty() || (running && solver && !solver->finished()); });
      if (quit_) return;
      if (!queue_.empty()) {
        command = queue_.front();
        queue_.pop_front();
        handling_ = true;
      }
      if (queue_.empty()) interrupt_ = false;
    }
    if (!command) {
      // Run frames until done or a message arrives; each frame is published as it comes.
      const auto start = std::chrono::steady_clock::now();
      auto last = start;
      solver->run([&](const sim::FramePtr& f) {
        const auto now = std::chrono::steady_clock::now();
        {
          std::lock_guard lock(mutex_);
          runSeconds_ += std::chrono::duration<double>(now - last).count();
          ++framesRun_;
        }
        last = now;
        publish(f, solver->finished() ? State::Finished : State::Running);
        return !interrupt_.load();
      });
      if (solver->finished()) {
        running = false;
        std::lock_guard lock(mutex_);
        warnings_ = solver->warnings();
      }
      continue;
    }
    switch (*command) {
      case Command::Load: {
        std::shared_ptr<const TriMesh> body;
        {
          std::lock_guard lock(mutex_);
          base = std::move(pendingSetup_);
          body = std::move(pendingBody_);
          warnings_.clear();
          startInside_.clear();
        }
        if (body != fieldBody) {
          // The body's signed distance field, once per body (thesis §4.5: collisions against the body).
          bodyCollider = body ? sim::makeBodyCollider(std::make_shared<const DistanceField>(DistanceField::build(*body)))
                              : nullptr;
          fieldBody = body;
        }
        if (bodyCollider) {
          // Before the solver pushes them out (with a warning): where the placement puts cloth inside the body.
          std::vector<int> inside;
          for (int v = 0; v < base.vertexCount(); ++v)
            if (bodyCollider->sample(base.positions[static_cast<std::size_t>(v)]).distance < 0.0) inside.push_back(v);
          std::lock_guard lock(mutex_);
          startInside_ = std::move(inside);
          bodyCollider_ = bodyCollider;
          base.colliders.push_back(bodyCollider);
        } else {
          std::lock_guard lock(mutex_);
          bodyCollider_ = nullptr;
        }
        loaded = true;
        running = false;
        restart();
        publish(solver->frame(), State::Ready);
        break;
      }
      case Command::Sew:
        if (!loaded) break;
        if (!solver) restart();
        running = !solver->finished();
        publish(solver->frame(), running ? State::Running : State::Finished);
        break;
      case Command::Pause:
        running = false;
        if (solver) publish(solver->frame(), held());
        break;
      case Command::Step:
        running = false;
        if (!loaded) break;
        if (!solver) restart();
        {
          sim::FramePtr f = solver->step();
          publish(std::move(f), held());
        }
        break;
      case Command::Reset:
        running = false;
        if (!loaded) break;
        restart();
        publish(solver->frame(), State::Ready);
        break;
      case Command::Stop:
        running = false;
        if (!solver) break;
        {
          std::lock_guard lock(mutex_);
          warnings_ = solver->warnings();
        }
        publish(solver->frame(), State::Stopped);
        solver.reset();
        break;
    }
    std::lock_guard lock(mutex_);
    handling_ = false;
  }
}

}  // namespace seamster::app
