#include "implicit_euler.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace seamster::sim {

ImplicitEulerIntegrator::ImplicitEulerIntegrator(const ClothModel& model, int maxIterations, double tolerance)
    : maxIterations_(std::max(1, maxIterations)), tolerance_(tolerance) {
  const int nv = model.vertexCount();
  const SpringSet& sp = model.springs;
  // Row r's off-diagonal entries are its incident springs, each with its other end: those to lower rows (the
  // lower triangle, up to rowSplit_), then those to higher rows, each part in the fixed incident order.
  rowStart_.assign(static_cast<size_t>(nv) + 1, 0);
  rowSplit_.assign(static_cast<size_t>(nv), 0);
  for (int r = 0; r < nv; ++r) {
    rowStart_[r + 1] = rowStart_[r] + static_cast<int>(model.incident[r].size());
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) rowSplit_[r] = static_cast<int>(column_.size());
      for (int i : model.incident[r]) {
        const int other = sp.a[i] == r ? sp.b[i] : sp.a[i];
        if ((other < r) != (pass == 0)) continue;
        rowSpring_.push_back(i);
        column_.push_back(other);
      }
    }
  }
  springForce_.resize(static_cast<size_t>(sp.size()));
  springDx_.resize(static_cast<size_t>(sp.size()));
  springBlock_.resize(static_cast<size_t>(sp.size()));
  diagonal_.resize(static_cast<size_t>(nv));
  inverseDiagonal_.resize(static_cast<size_t>(nv));
  filteredDiagonal_.resize(static_cast<size_t>(nv));
  offDiagonal_.resize(column_.size());
  for (auto* v : {&rhs_, &dv_, &r_, &c_, &q_, &s_, &t_, &y_, &xhat_, &filterNormal_, &filterSecond_}) v->assign(static_cast<size_t>(nv), Vec3::Zero());
  filterKind_.assign(static_cast<size_t>(nv), 0);
  pressed_.assign(static_cast<size_t>(nv), 0.0);
}

void ImplicitEulerIntegrator::assemble(const ClothState& state, const StepInputs& in, double h) {
  const SpringSet& sp = in.model.springs;
  // Per spring: force on a, ∂F_a/∂x_a, and its block B = h ∂F/∂v + h² ∂F/∂x (independent, so parallel).
  in.pool.parallelFor(sp.size(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const int a = sp.a[i], b = sp.b[i];
      const SpringParameters& p = sp.params[i];
      springForce_[i] = springForce(p, state.x[a], state.x[b], state.v[a], state.v[b]);
      springDx_[i] = springPositionJacobian(p, state.x[a], state.x[b]);
      springBlock_[i] = springVelocityJacobian(p, state.x[a], state.x[b]).combinedWith(h, springDx_[i], h * h);
    }
  });
  // Per row, gathered in the fixed order of the incident-spring list (deterministic, race-free):
  //   A_rr = m_r (1 + h·drag) I − Σ B,  A_ro = + B,  b_r = h (f_r + h Σ ∂F/∂x (v_r − v_o)).
  in.pool.parallelFor(in.model.vertexCount(), [&](int begin, int end) {
    for (int r = begin; r < end; ++r) {
      const double m = in.model.mass[r];
      Mat3 diag = m * (1.0 + h * in.airDrag) * Mat3::Identity();
      Vec3 force = m * (in.gravity - in.airDrag * state.v[r]);
      Vec3 stiffnessTimesV = Vec3::Zero();
      for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k) {
        const int i = rowSpring_[k];
        const bool isA = sp.a[i] == r;
        const int other = column_[k];
        offDiagonal_[k] = springBlock_[i];
        diag -= springBlock_[i].matrix();
        force += isA ? springForce_[i] : Vec3(-springForce_[i]);
        stiffnessTimesV += springDx_[i] * (state.v[r] - state.v[other]);
      }
      diagonal_[r] = diag;
      rhs_[r] = h * (force + h * stiffnessTimesV);
      // Filter: pinned vertices do not move; a resting contact pushed into its collider keeps Δv·n = 0.
      filterKind_[r] = 0;
      pressed_[r] = 0.0;
      if (in.pinned[r]) {
        filterKind_[r] = 2;
      } else if (in.contacts.touching[r]) {
        // Each surface the force presses the vertex into holds it: one, or both sides of a crease.
        Vec3 held[2];
        int count = 0;
        for (const Vec3& n : {in.contacts.normal[r], in.contacts.crease[r]}) {
          const double into = force.dot(n);
          if (!(into < 0.0)) continue;
          pressed_[r] += -h * into / m;
          held[count++] = n;
        }
        if (count == 2) {  // orthonormalise the second: the filter is I − ppᵀ − qqᵀ
          const Vec3 q = held[1] - held[0] * held[0].dot(held[1]);
          count = q.norm() > 1e-6 ? 2 : 1;
          if (count == 2) filterSecond_[r] = q.normalized();
        }
        if (count > 0) {
          filterKind_[r] = count == 2 ? 3 : 1;
          filterNormal_[r] = held[0];
        }
      }
      // The filtered system's diagonal block S D S + (I − S), and its inverse for the triangular solves.
      Mat3 S = Mat3::Identity();
      for (int c = 0; c < 3; ++c) S.col(c) = filtered(r, Vec3::Unit(c));
      filteredDiagonal_[r] = S * diag * S + (Mat3::Identity() - S);
      inverseDiagonal_[r] = filteredDiagonal_[r].inverse();
    }
  });
}

void ImplicitEulerIntegrator::forwardSolve(const std::vector<Vec3>& u, std::vector<Vec3>& out) const {
  const int nv = static_cast<int>(u.size());
  for (int r = 0; r < nv; ++r) {
    Vec3 sum = u[r];
    for (int k = rowStart_[r]; k < rowSplit_[r]; ++k) sum -= offDiagonal_[k] * out[column_[k]];
    out[r] = inverseDiagonal_[r] * filtered(r, sum);
  }
}

void ImplicitEulerIntegrator::backwardSolve(const std::vector<Vec3>& u, std::vector<Vec3>& out) const {
  for (int r = static_cast<int>(u.size()) - 1; r >= 0; --r) {
    Vec3 sum = u[r];
    for (int k = rowSplit_[r]; k < rowStart_[r + 1]; ++k) sum -= offDiagonal_[k] * out[column_[k]];
    out[r] = inverseDiagonal_[r] * filtered(r, sum);
  }
}

double ImplicitEulerIntegrator::transformedMultiply(const std::vector<Vec3>& v, std::vector<Vec3>& out) {
  // A = P + Pᵀ − D, so P⁻¹ A P⁻ᵀ v = t + P⁻¹ (v − D t) with t = P⁻ᵀ v. The forward solve forms its right-hand
  // side, adds t and sums v·out as it goes: work independent of the chain of rows, so it is nearly free.
  backwardSolve(v, t_);
  double dot = 0.0;
  for (int r = 0; r < static_cast<int>(v.size()); ++r) {
    Vec3 sum = v[r] - filteredDiagonal_[r] * t_[r];
    for (int k = rowStart_[r]; k < rowSplit_[r]; ++k) sum -= offDiagonal_[k] * y_[column_[k]];
    y_[r] = inverseDiagonal_[r] * filtered(r, sum);
    out[r] = y_[r] + t_[r];
    dot += v[r].dot(out[r]);
  }
  return dot;
}

void ImplicitEulerIntegrator::multiply(const std::vector<Vec3>& p, std::vector<Vec3>& out, WorkerPool& pool) const {
  pool.parallelFor(static_cast<int>(p.size()), [&](int begin, int end) {
    for (int r = begin; r < end; ++r) {
      Vec3 sum = diagonal_[r] * p[r];
      for (int k = rowStart_[r]; k < rowStart_[r + 1]; ++k) sum += offDiagonal_[k] * p[column_[k]];
      out[r] = sum;
    }
  });
}

StepReport ImplicitEulerIntegrator::step(ClothState& state, const StepInputs& in, double h) {
  assemble(state, in, h);
  const int nv = in.model.vertexCount();
  WorkerPool& pool = in.pool;
  // Modified preconditioned CG (Baraff & Witkin 1998 §5.3): the search never changes a constrained component.
  // The constrained components of Δv are prescribed (Baraff & Witkin's z): a pinned vertex stops, a resting
  // contact loses its normal velocity, so it stays on the surface it rests on instead of drifting off it
  // and being pushed back after the step. CG then solves for the free components only.
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      switch (filterKind_[v]) {
        case 1: dv_[v] = -filterNormal_[v] * filterNormal_[v].dot(state.v[v]); break;
        case 2: dv_[v] = -state.v[v]; break;
        case 3:
          dv_[v] = -filterNormal_[v] * filterNormal_[v].dot(state.v[v]) -
                   filterSecond_[v] * filterSecond_[v].dot(state.v[v]);
          break;
        default: dv_[v] = Vec3::Zero();
      }
    }
  });
  multiply(dv_, q_, pool);
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) q_[v] = filtered(v, rhs_[v] - q_[v]);
  });
  // Symmetric Gauss–Seidel preconditioning, M = P D⁻¹ Pᵀ with P = D + L the filtered system's lower block
  // triangle, by Eisenstat's trick (Eisenstat 1981): CG runs on P⁻¹ A P⁻ᵀ x̂ = P⁻¹ r₀ preconditioned by D,
  // whose product costs the two triangular solves of transformedMultiply and no product with A, and
  // Δv = z + P⁻ᵀ x̂ at the end. The reference run takes half block Jacobi's time (docs/performance.md).
  forwardSolve(q_, r_);
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) c_[v] = filteredDiagonal_[v] * r_[v];
  });
  for (Vec3& x : xhat_) x = Vec3::Zero();
  const double delta0 = pool.parallelSum(nv, [&](int v) { return r_[v].dot(c_[v]); });
  double deltaNew = delta0;
  StepReport report;
  const double threshold = tolerance_ * tolerance_ * delta0;
  while (deltaNew > threshold && report.iterations < maxIterations_) {
    const double cq = transformedMultiply(c_, q_);
    if (!(cq > 0.0)) break;  // lost positive definiteness to round-off: keep the best iterate so far
    const double alpha = deltaNew / cq;
    const double deltaOld = deltaNew;
    deltaNew = pool.parallelSum(nv, [&](int v) {
      xhat_[v] += alpha * c_[v];
      r_[v] -= alpha * q_[v];
      s_[v] = filteredDiagonal_[v] * r_[v];
      return r_[v].dot(s_[v]);
    });
    const double beta = deltaNew / deltaOld;
    pool.parallelFor(nv, [&](int begin, int end) {
      for (int v = begin; v < end; ++v) c_[v] = s_[v] + beta * c_[v];
    });
    ++report.iterations;
  }
  backwardSolve(xhat_, q_);
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) dv_[v] += filtered(v, q_[v]);
  });
  report.residual = delta0 > 0.0 ? std::sqrt(std::max(deltaNew, 0.0) / delta0) : 0.0;
  pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      state.v[v] += dv_[v];
      state.x[v] += h * state.v[v];
    }
  });
  return report;
}

}  // namespace seamster::sim
