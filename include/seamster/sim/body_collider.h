// The body as a collider: its precomputed signed distance field (body/distance_field.h), queried by
// trilinear interpolation every step instead of tree queries (ARCHITECTURE.md, "model only what a scene needs").
#pragma once

#include <memory>

#include "seamster/body/distance_field.h"
#include "seamster/sim/collider.h"

namespace seamster::sim {

ColliderPtr makeBodyCollider(std::shared_ptr<const DistanceField> field);

}  // namespace seamster::sim
