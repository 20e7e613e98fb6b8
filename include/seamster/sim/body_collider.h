// The body as a collider: its precomputed signed distance field (body/distance_field.h), queried by
// trilinear interpolation every step instead of tree queries (ARCHITECTURE.md, "model only what a scene needs").
#pragma once

#include <memory>

#include "seamster/body/distance_field.h"
#include "seamster/sim/collider.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::sim {

ColliderPtr makeBodyCollider(std::shared_ptr<const DistanceField> field);

/// The body as the garment's cloth meets it. With `collision.bridgeCreases`, creases narrower than two
/// layers of cloth, each kept at the skin offset from its own side of the crease (2 · offset + thickness),
/// are bridged over (DistanceField::closed). Where mean_all's arm nearly touches its torso, the sleeve and
/// the bodice are otherwise both pushed into the same few millimetres and through each other: every
/// self-intersection left in the GarmentCode shirt and t-shirt drapes is there (docs/performance.md).
ColliderPtr makeBodyCollider(std::shared_ptr<const DistanceField> field, const CollisionSettings& collision);

}  // namespace seamster::sim
