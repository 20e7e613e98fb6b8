// The sewing solver (thesis §4): a plain object built from a SimSetup, advanced one frame at a time by
// step(), queried for an immutable SimFrame. It owns no thread of its own; with SimSetup::threads > 1 it
// spreads work over a fixed partition, so the result is bit-identical for any thread count.
// The design is written up in docs/solver.md.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seamster/sim/sim_frame.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::sim {

class SolverState;

class Solver {
 public:
  explicit Solver(SimSetup setup);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  /// Advances one frame (IntegratorSettings::frameTime) and returns the new frame. After the status leaves
  /// Running, further calls return the last frame unchanged.
  FramePtr step();
  /// Steps until settled, the frame limit or failure. `onFrame` sees every frame and may return false to stop.
  FramePtr run(const std::function<bool(const FramePtr&)>& onFrame = {});

  FramePtr frame() const { return frame_; }
  bool finished() const { return frame_->status != SimStatus::Running; }
  const SimSetup& setup() const;
  /// What went wrong or was repaired along the way (start-up penetration pushed out, step retries, failure).
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// Rest lengths and kinds of every structural spring (the triangle edges), for strain measures.
  struct EdgeRest {
    int a, b;
    double rest;
  };
  const std::vector<EdgeRest>& structuralEdges() const;
  /// Union of welded seam points: weldRoot()[v] is the vertex v was merged into (itself when unmerged).
  std::vector<int> weldRoot() const;

 private:
  std::unique_ptr<SolverState> state_;
  FramePtr frame_;
  std::vector<std::string> warnings_;
};

}  // namespace seamster::sim
