// The solver's mutable state and what an integrator step sees: positions, velocities, the contacts found
// after the previous step, and the forces that act.
#pragma once

#include <vector>

#include "cloth_model.h"
#include "seamster/core/types.h"
#include "worker_pool.h"

namespace seamster::sim {

struct ClothState {
  std::vector<Vec3> x;  ///< #V positions, m
  std::vector<Vec3> v;  ///< #V velocities, m/s
};

/// Vertices resting on a collider after the last step, with the surface normal there. The implicit solve
/// keeps their normal velocity change at zero while the forces push them into the surface (Baraff & Witkin
/// 1998 §5 constraint filtering); a vertex pulled away is released.
struct ContactSet {
  std::vector<char> touching;  ///< #V
  std::vector<Vec3> normal;    ///< #V, valid where touching
  /// #V, where a touching vertex sits in a concave crease of the offset surface (an armpit, between arm and
  /// torso): the unit normal of the other surface; zero elsewhere. See collider_response.h.
  std::vector<Vec3> crease;
  /// #V normal velocity (m/s) the surface took from the vertex in the last step, by the constraint filter or
  /// by the projection out of the collider; Coulomb friction may remove up to μ times this tangentially.
  std::vector<double> pressed;
};

struct StepInputs {
  const ClothModel& model;
  const std::vector<char>& pinned;  ///< #V
  const ContactSet& contacts;
  Vec3 gravity;
  double airDrag;                   ///< 1/s
  WorkerPool& pool;
};

/// What an integrator step reports: CG iterations and its final relative residual, or sweeps for XPBD.
struct StepReport {
  int iterations = 0;
  double residual = 0.0;
};

}  // namespace seamster::sim
