#include "collider_response.h"

#include <algorithm>

namespace seamster::sim {
namespace {

// A vertex within this distance (m) beyond the offset surface counts as resting on it for the next step.
constexpr double kContactSlack = 1e-4;
// Two contact normals further apart than 60° belong to two sides of a crease, not to one curved surface:
// a cloth vertex moves at most millimetres a step, over which a smooth offset surface turns by a few degrees.
constexpr double kCreaseCosine = 0.5;
// Pushes out of a collider per vertex and step: one on a smooth surface, a few in a crease.
constexpr int kPushPasses = 4;
// Start-up: translations tried per panel, and how squarely a vertex inside must face the panel's push
// direction to set its length (cos 60°).
constexpr int kPanelPushPasses = 8;
constexpr double kFacingCosine = 0.5;

// The other side of the crease a touching vertex sits in, given its normal now and at the last step (see
// the header); zero when it rests on one surface.
Vec3 creaseNormal(const Vec3& now, const Vec3& before, const Vec3& otherBefore) {
  if (otherBefore.squaredNorm() > 0.0 && now.dot(otherBefore) < kCreaseCosine) return otherBefore;
  if (now.dot(before) < kCreaseCosine) return before;
  return Vec3::Zero();
}

}  // namespace

void respondToColliders(ClothState& state, const ClothModel& model, const std::vector<ColliderPtr>& colliders,
                        double offset, double h, const std::vector<char>& pinned,
                        const std::vector<double>* filterPressed, bool positionBased,
                        const std::vector<char>& nearColliders, ContactSet& contacts, WorkerPool& pool) {
  pool.parallelFor(model.vertexCount(), [&](int begin, int end) {
    for (int v = begin; v < end; ++v) {
      const bool wasTouching = contacts.touching[v] != 0;
      const Vec3 normalBefore = contacts.normal[v], creaseBefore = contacts.crease[v];
      contacts.touching[v] = 0;
      contacts.crease[v] = Vec3::Zero();
      contacts.pressed[v] = filterPressed ? (*filterPressed)[v] : 0.0;
      if (pinned[v] || !nearColliders[v]) continue;
      for (const ColliderPtr& c : colliders) {
        SurfaceSample s = c->sample(state.x[v]);
        if (s.distance >= offset + kContactSlack) continue;
        contacts.touching[v] = 1;
        Vec3 other = wasTouching ? creaseNormal(s.normal, normalBefore, creaseBefore) : Vec3::Zero();
        double removed = contacts.pressed[v];
        // Out to the offset surface. In a crease the push out of one side goes into the other, so push
        // again from there (alternating projections onto the two sides' half-spaces converge to the corner).
        for (int pass = 0; pass < kPushPasses && s.distance < offset; ++pass) {
          state.x[v] += (offset - s.distance) * s.normal;
          removed += (offset - s.distance) / h;
          const SurfaceSample after = c->sample(state.x[v]);
          if (after.normal.dot(s.normal) < kCreaseCosine) other = s.normal;
          s = after;
        }
        if (other.dot(s.normal) >= kCreaseCosine) other = Vec3::Zero();
        contacts.normal[v] = s.normal;
        contacts.crease[v] = other;
        Vec3& vel = state.v[v];
        for (const Vec3& n : {s.normal, contacts.crease[v]}) {
          const double vn = vel.dot(n);
          if (vn < 0.0) {
            vel -= vn * n;
            removed += -vn;
          }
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

PushOut pushOutOfColliders(std::vector<Vec3>& positions, const std::vector<int>& panelOf,
                           const std::vector<ColliderPtr>& colliders, double offset) {
  PushOut out;
  // Deepest collider sample of a point inside some offset surface (distance < offset), if any.
  const auto deepest = [&](const Vec3& p, SurfaceSample& inside) {
    bool found = false;
    for (const ColliderPtr& c : colliders) {
      const SurfaceSample s = c->sample(p);
      if (s.distance < offset && (!found || s.distance < inside.distance)) {
        inside = s;
        found = true;
      }
    }
    return found;
  };
  for (const Vec3& p : positions) {
    SurfaceSample s;
    if (!deepest(p, s)) continue;
    ++out.vertices;
    out.maxDepth = std::max(out.maxDepth, offset - s.distance);
  }
  if (out.vertices == 0) return out;
  const int panels = panelOf.empty() ? 0 : *std::max_element(panelOf.begin(), panelOf.end()) + 1;
  for (int panel = 0; panel < panels; ++panel) {
    Vec3 moved = Vec3::Zero();
    for (int pass = 0; pass < kPanelPushPasses; ++pass) {
      Vec3 direction = Vec3::Zero();
      std::vector<SurfaceSample> inside;
      for (size_t v = 0; v < positions.size(); ++v) {
        SurfaceSample s;
        if (panelOf[v] == panel && deepest(positions[v], s)) {
          direction += (offset - s.distance) * s.normal;
          inside.push_back(s);
        }
      }
      if (inside.empty() || !(direction.norm() > 0.0)) break;
      direction.normalize();
      // Far enough along `direction` that the deepest vertex would clear its surface, were it flat; vertices
      // facing away from the direction (a panel astride a limb) are left to the per-vertex push below.
      double step = 0.0;
      for (const SurfaceSample& s : inside) {
        const double along = s.normal.dot(direction);
        if (along > kFacingCosine) step = std::max(step, (offset - s.distance) / along);
      }
      if (!(step > 0.0)) break;
      for (size_t v = 0; v < positions.size(); ++v)
        if (panelOf[v] == panel) positions[v] += step * direction;
      moved += step * direction;
    }
    out.maxPanelMove = std::max(out.maxPanelMove, moved.norm());
  }
  for (Vec3& p : positions) {
    for (const ColliderPtr& c : colliders) {
      const SurfaceSample s = c->sample(p);
      if (s.distance < offset) p += (offset - s.distance) * s.normal;
    }
  }
  return out;
}

}  // namespace seamster::sim
