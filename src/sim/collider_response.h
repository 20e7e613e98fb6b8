// Cloth against colliders (body, table, cylinder ...): a vertex closer than the skin offset is put back
// on the offset surface, its inward normal velocity removed, and Coulomb friction takes up to μ times the
// removed normal velocity off its tangential velocity (Bridson, Fedkiw & Anderson 2002 §7.2).
#pragma once

#include <vector>

#include "cloth_state.h"
#include "seamster/sim/collider.h"

namespace seamster::sim {

/// `filterPressed` (may be null): normal velocity the integrator's constraint filter already withheld.
void respondToColliders(ClothState& state, const ClothModel& model, const std::vector<ColliderPtr>& colliders,
                        double offset, double h, const std::vector<char>& pinned,
                        const std::vector<double>* filterPressed, ContactSet& contacts, WorkerPool& pool);

/// Before the first step: moves every vertex lying inside a collider's offset surface out along the
/// gradient. Returns how many moved and the deepest penetration (m).
struct PushOut {
  int vertices = 0;
  double maxDepth = 0.0;
};
PushOut pushOutOfColliders(std::vector<Vec3>& positions, const std::vector<ColliderPtr>& colliders, double offset);

}  // namespace seamster::sim
