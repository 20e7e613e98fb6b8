// Cloth against colliders (body, table, cylinder ...): a vertex closer than the skin offset is put back
// on the offset surface, its inward normal velocity removed, and Coulomb friction takes up to μ times the
// removed normal velocity off its tangential velocity (Bridson, Fedkiw & Anderson 2002 §7.2).
//
// Creases: where two parts of a body nearly touch (an armpit), the offset surface has a concave edge and
// the distance field's nearest surface, hence its normal, flips between the two sides from one step to the
// next. A vertex held there by one normal at a time is pushed out of one side into the other, every step,
// and the surrounding cloth rings at two steps a period (measured on the GarmentCode hoody: normals
// (−0.67, −0.73, −0.15) and (0.60, −0.75, −0.28) alternating, 1–4 mm pushes, and 4 % of the garment never
// settling). So a touching vertex whose normal turns by more than 60° between steps keeps the other
// side's normal as a second constraint (ContactSet::crease) for as long as it stays in contact: both
// inward velocities are removed, and implicit Euler's filter holds both (Baraff & Witkin 1998 §5.3, the
// two-constraint filter I − ppᵀ − qqᵀ).
#pragma once

#include <vector>

#include "cloth_state.h"
#include "seamster/sim/collider.h"

namespace seamster::sim {

/// `filterPressed` (may be null): normal velocity the integrator's constraint filter already withheld.
/// `positionBased`: the integrator moves positions directly (XPBD), so the step's tangential slide is in the
/// positions, not only in the velocity: friction then takes back h times the velocity it stops. Otherwise
/// every substep's constraint projection lets a resting vertex creep along the surface unopposed, and a
/// skirt slides down the hips (Macklin et al. 2014, "Unified particle physics", §6.1: friction in PBD acts
/// on the positions).
/// `nearColliders`: #V, vertices that may reach a collider this frame (nearColliderMask); the rest are skipped.
void respondToColliders(ClothState& state, const ClothModel& model, const std::vector<ColliderPtr>& colliders,
                        double offset, double h, const std::vector<char>& pinned,
                        const std::vector<double>* filterPressed, bool positionBased,
                        const std::vector<char>& nearColliders, ContactSet& contacts, WorkerPool& pool);

/// At a frame's start: which vertices could come within the offset of a collider during the frame, i.e.
/// whose distance is under offset + 2 cm + 2·|v|·frameTime. Collider queries are the dearest part of a
/// substep on a body (a distance-field lookup per vertex per substep), so the others skip them.
void nearColliderMask(const ClothState& state, const std::vector<ColliderPtr>& colliders, double offset,
                      double frameTime, std::vector<char>& near, WorkerPool& pool);

/// Before the first step (issue item 5: "push panels out"): each panel with a vertex inside a collider's
/// offset surface is moved out whole, by translations along the mean outward normal of its vertices inside,
/// so it starts unstrained; a vertex still inside after that (a panel wrapped around a limb) is moved out
/// alone along the gradient. Pushing only the vertices inside bent a flat panel around the body before the
/// first step: the GarmentCode flare skirt started with 390 vertices up to 25 mm inside mean_all, 21 J of
/// stretch, and sprang through its other panels in the first frames (445 intersecting triangle pairs at
/// frame 10). Returns how many vertices were inside, the deepest (m) and the longest panel move (m).
struct PushOut {
  int vertices = 0;
  double maxDepth = 0.0;
  double maxPanelMove = 0.0;
};
PushOut pushOutOfColliders(std::vector<Vec3>& positions, const std::vector<int>& panelOf,
                           const std::vector<ColliderPtr>& colliders, double offset);

}  // namespace seamster::sim
