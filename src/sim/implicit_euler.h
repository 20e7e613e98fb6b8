// Backward Euler for the mass-spring cloth (Baraff & Witkin 1998): one Newton step of
//   (M − h ∂f/∂v − h² ∂f/∂x) Δv = h (f₀ + h ∂f/∂x v₀),   v₁ = v₀ + Δv,   x₁ = x₀ + h v₁,
// assembled as 3x3 blocks over the spring graph and solved by block-Jacobi preconditioned conjugate
// gradients with constraint filtering (pinned vertices and resting contacts). The accurate reference.
#pragma once

#include <vector>

#include "cloth_state.h"

namespace seamster::sim {

class ImplicitEulerIntegrator {
 public:
  ImplicitEulerIntegrator(const ClothModel& model, int maxIterations, double tolerance);
  StepReport step(ClothState& state, const StepInputs& in, double h);

 private:
  void assemble(const ClothState& state, const StepInputs& in, double h);
  void multiply(const std::vector<Vec3>& p, std::vector<Vec3>& out, WorkerPool& pool, bool filter = true) const;
  /// S applied to one vertex's component: the part a constraint leaves free (inline: CG's inner loops).
  Vec3 filtered(int v, const Vec3& value) const {
    switch (filterKind_[v]) {
      case 1: return value - filterNormal_[v] * filterNormal_[v].dot(value);
      case 2: return Vec3::Zero();
      default: return value;
    }
  }

  int maxIterations_;
  double tolerance_;
  // Sparsity: per row, the columns of its off-diagonal blocks; per spring, the slot of (a,b) in row a and of
  // (b,a) in row b.
  std::vector<int> rowStart_, column_;
  std::vector<int> slotInA_, slotInB_;
  // Per step.
  std::vector<Vec3> springForce_;
  std::vector<Mat3> springDx_, springBlock_;
  std::vector<Mat3> diagonal_, offDiagonal_, preconditioner_;
  std::vector<Vec3> rhs_, dv_, r_, c_, q_, s_;
  std::vector<char> filterKind_;  ///< 0 free, 1 normal constrained, 2 fixed
  std::vector<Vec3> filterNormal_;
  std::vector<double> pressed_;  ///< the normal velocity each filtered contact was denied this step

 public:
  /// After step(): per vertex, the normal velocity its resting contact took away (for friction).
  const std::vector<double>& pressed() const { return pressed_; }
};

}  // namespace seamster::sim
