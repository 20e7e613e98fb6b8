#include "xpbd.h"

#include <algorithm>

namespace seamster::sim {

XpbdIntegrator::XpbdIntegrator(const ClothModel& model, int iterations) : iterations_(std::max(1, iterations)) {
  const SpringSet& sp = model.springs;
  std::vector<std::vector<int>> usedBy(static_cast<size_t>(model.vertexCount()));
  auto used = [&](int v, int c) { return std::find(usedBy[v].begin(), usedBy[v].end(), c) != usedBy[v].end(); };
  for (int i = 0; i < sp.size(); ++i) {
    int c = 0;
    while (used(sp.a[i], c) || used(sp.b[i], c)) ++c;
    usedBy[sp.a[i]].push_back(c);
    usedBy[sp.b[i]].push_back(c);
    if (c >= static_cast<int>(colours_.size())) colours_.resize(static_cast<size_t>(c) + 1);
    colours_[c].push_back(i);
  }
  lambda_.assign(static_cast<size_t>(sp.size()), 0.0);
}

StepReport XpbdIntegrator::step(ClothState& state, const StepInputs& in, double h) {
  const ClothModel& model = in.model;
  const int nv = model.vertexCount();
  previous_ = state.x;
  in.pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      if (in.pinned[v]) continue;
      state.v[v] += h * (in.gravity - in.airDrag * state.v[v]);
      state.x[v] += h * state.v[v];
    }
  });
  std::fill(lambda_.begin(), lambda_.end(), 0.0);
  inverseMass_.resize(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) inverseMass_[v] = in.pinned[v] ? 0.0 : 1.0 / model.mass[v];
  const SpringSet& sp = model.springs;
  for (int sweep = 0; sweep < iterations_; ++sweep) {
    for (const std::vector<int>& colour : colours_) {
      in.pool.parallelFor(static_cast<int>(colour.size()), [&](int begin, int end) {
        for (int j = begin; j < end; ++j) {
          const int i = colour[j];
          const SpringParameters& p = sp.params[i];
          if (p.stiffness <= 0.0) continue;
          const int a = sp.a[i], b = sp.b[i];
          const Vec3 d = state.x[a] - state.x[b];
          const double len = d.norm();
          if (len < 1e-12) continue;
          const Vec3 n = d / len;
          const double wa = inverseMass_[a], wb = inverseMass_[b];
          if (wa + wb <= 0.0) continue;
          // xpbd.h's update multiplied through by k h², so α̃ = 1/(k h²) and γ = d/(k h) need no division.
          const double kh2 = p.stiffness * h * h, dh = p.damping * h;
          const double rate = n.dot((state.x[a] - previous_[a]) - (state.x[b] - previous_[b]));
          const double dl = -(kh2 * (len - p.rest) + lambda_[i] + dh * rate) / ((kh2 + dh) * (wa + wb) + 1.0);
          lambda_[i] += dl;
          state.x[a] += wa * dl * n;
          state.x[b] -= wb * dl * n;
        }
      });
    }
  }
  in.pool.parallelFor(nv, [&](int begin, int end) {
    for (int v = begin; v < end; ++v) state.v[v] = (state.x[v] - previous_[v]) / h;
  });
  return {iterations_, 0.0};
}

}  // namespace seamster::sim
