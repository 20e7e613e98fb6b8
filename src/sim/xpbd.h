// Extended position-based dynamics with small steps (Macklin, Müller & Chentanez 2016; Macklin et al. 2019
// "Small steps in physics simulation"): every spring is a distance constraint C = |x_a − x_b| − L with
// compliance α = 1/k and damping β = d, projected once per substep by
//   Δλ = (−C − α̃λ − γ ∇C·(x − xⁿ)) / ((1 + γ)(w_a + w_b) + α̃),   α̃ = α/h²,  γ = α β / h.
// Constraints are Gauss–Seidel sweeps over a greedy colouring (no two springs of a colour share a vertex),
// so a colour may be projected in parallel and the result does not depend on the thread count. The fast method.
#pragma once

#include <vector>

#include "cloth_state.h"

namespace seamster::sim {

class XpbdIntegrator {
 public:
  XpbdIntegrator(const ClothModel& model, int iterations);
  StepReport step(ClothState& state, const StepInputs& in, double h);

 private:
  int iterations_;
  std::vector<std::vector<int>> colours_;  ///< spring indices per colour
  std::vector<double> lambda_;
  std::vector<Vec3> previous_;
  std::vector<double> inverseMass_;  ///< #V, 0 for a pinned vertex
};

}  // namespace seamster::sim
