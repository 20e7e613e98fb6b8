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
      case 3:
        return value - filterNormal_[v] * filterNormal_[v].dot(value) - filterSecond_[v] * filterSecond_[v].dot(value);
      default: return value;
    }
  }

  int maxIterations_;
  double tolerance_;
  // Sparsity: per row, one off-diagonal entry per incident spring (in ClothModel::incident's order), each
  // with the spring's other end. Two springs between the same pair stay two entries: each keeps its form.
  std::vector<int> rowStart_, column_;
  // Per step.
  std::vector<Vec3> springForce_;
  std::vector<SpringBlock> springDx_, springBlock_, offDiagonal_;
  std::vector<Mat3> diagonal_, preconditioner_;
  std::vector<Vec3> rhs_, dv_, r_, c_, q_, s_;
  std::vector<char> filterKind_;  ///< 0 free, 1 normal constrained, 2 fixed, 3 both normals of a crease
  std::vector<Vec3> filterNormal_, filterSecond_;  ///< the held directions (orthonormal for kind 3)
  std::vector<double> pressed_;  ///< the normal velocity each filtered contact was denied this step

 public:
  /// After step(): per vertex, the normal velocity its resting contact took away (for friction).
  const std::vector<double>& pressed() const { return pressed_; }
};

}  // namespace seamster::sim
