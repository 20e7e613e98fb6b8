// Backward Euler for the mass-spring cloth (Baraff & Witkin 1998): one Newton step of
//   (M − h ∂f/∂v − h² ∂f/∂x) Δv = h (f₀ + h ∂f/∂x v₀),   v₁ = v₀ + Δv,   x₁ = x₀ + h v₁,
// assembled as 3x3 blocks over the spring graph and solved by conjugate gradients preconditioned by
// symmetric block Gauss–Seidel, with constraint filtering (pinned vertices and resting contacts). The
// accurate reference; at one step a frame and a low iteration cap also the fastest run (docs/performance.md).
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
  /// out = A p, unfiltered (for the prescribed part z of Δv).
  void multiply(const std::vector<Vec3>& p, std::vector<Vec3>& out, WorkerPool& pool) const;
  /// out = P⁻¹ u and out = P⁻ᵀ u for P = D + L, the lower block triangle of the filtered system. Sequential:
  /// each row needs the rows before it, so the result is the same for any thread count.
  void forwardSolve(const std::vector<Vec3>& u, std::vector<Vec3>& out) const;
  void backwardSolve(const std::vector<Vec3>& u, std::vector<Vec3>& out) const;
  /// out = P⁻¹ A P⁻ᵀ v (Eisenstat 1981: two triangular solves, no product with A); returns v·out.
  double transformedMultiply(const std::vector<Vec3>& v, std::vector<Vec3>& out);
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
  // Sparsity: per row, one off-diagonal entry per incident spring, each with the spring's other end: first
  // those to lower rows (to rowSplit_, the lower triangle), then those to higher rows, each part in
  // ClothModel::incident's order. Two springs between the same pair stay two entries: each keeps its form.
  std::vector<int> rowStart_, rowSplit_, rowSpring_, column_;
  // Per step.
  std::vector<Vec3> springForce_;
  std::vector<SpringBlock> springDx_, springBlock_, offDiagonal_;
  std::vector<Mat3> diagonal_, filteredDiagonal_, inverseDiagonal_;
  std::vector<Vec3> rhs_, dv_, r_, c_, q_, s_, t_, y_, xhat_;
  std::vector<char> filterKind_;  ///< 0 free, 1 normal constrained, 2 fixed, 3 both normals of a crease
  std::vector<Vec3> filterNormal_, filterSecond_;  ///< the held directions (orthonormal for kind 3)
  std::vector<double> pressed_;  ///< the normal velocity each filtered contact was denied this step

 public:
  /// After step(): per vertex, the normal velocity its resting contact took away (for friction).
  const std::vector<double>& pressed() const { return pressed_; }
};

}  // namespace seamster::sim
