#include "collider_response.h"

#include <algorithm>

namespace seamster::sim {
namespace {

// A vertex within this distance (m) beyond the offset surface counts as resting on it for the next step.
constexpr double kContactSlack = 1e-4;

}  // namespace

void respondToColliders(ClothState& state, const ClothModel& model, const std::vector<ColliderPtr>& colliders,
                        double offset, double h, const std::vector<char>& pinned,
                        const std::vector<double>* filterPressed, bool positionBased,
                        const std::vector<char>& nearColliders, ContactSet& contacts, WorkerPool& pool) {
  pool.parallelFor(model.vertexCount(), [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      contacts.touching[v] = 0;
      contacts.pressed[v] = filterPressed ? (*filterPressed)[v] : 0.0;
      if (pinned[v] || !nearColliders[v]) continue;
      for (const ColliderPtr& c : colliders) {
        const SurfaceSample s = c->sample(state.x[v]);
        if (s.distance >= offset + kContactSlack) continue;
        contacts.touching[v] = 1;
        contacts.normal[v] = s.normal;
        double removed = contacts.pressed[v];
        if (s.distance < offset) {
          state.x[v] += (offset - s.distance) * s.normal;
          removed += (offset - s.distance) / h;
        }
        Vec3& vel = state.v[v];
        const double vn = vel.dot(s.normal);
        if (vn < 0.0) {
          vel -= vn * s.normal;
          removed += -vn;
        }
        const Vec3 tangential = vel - vel.dot(s.normal) * s.normal;
        const double speed = tangential.norm();
        if (speed > 0.0) {
          const Vec3 stopped = std::min(1.0, model.friction[v] * removed / speed) * tangential;
          vel -= stopped;
          if (positionBased) state.x[v] -= h * stopped;
        }
        contacts.pressed[v] = removed;
      }
    }
  });
}

void nearColliderMask(const ClothState& state, const std::vector<ColliderPtr>& colliders, double offset,
                      double frameTime, std::vector<char>& near, WorkerPool& pool) {
  constexpr double kReachMargin = 0.02;  // m, beyond what the current velocity carries a vertex in a frame
  near.resize(state.x.size());
  pool.parallelFor(static_cast<int>(state.x.size()), [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      const double reach = offset + kReachMargin + 2.0 * state.v[v].norm() * frameTime;
      near[v] = 0;
      for (const ColliderPtr& c : colliders)
        if (c->sample(state.x[v]).distance < reach) near[v] = 1;
    }
  });
}

PushOut pushOutOfColliders(std::vector<Vec3>& positions, const std::vector<ColliderPtr>& colliders, double offset) {
  PushOut out;
  for (Vec3& p : positions) {
    bool moved = false;
    for (const ColliderPtr& c : colliders) {
      const SurfaceSample s = c->sample(p);
      if (s.distance >= offset) continue;
      out.maxDepth = std::max(out.maxDepth, offset - s.distance);
      p += (offset - s.distance) * s.normal;
      moved = true;
    }
    out.vertices += moved ? 1 : 0;
  }
  return out;
}

}  // namespace seamster::sim
