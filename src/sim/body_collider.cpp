#include "seamster/sim/body_collider.h"

namespace seamster::sim {
namespace {

class BodyCollider final : public Collider {
 public:
  explicit BodyCollider(std::shared_ptr<const DistanceField> field) : field_(std::move(field)) {}
  SurfaceSample sample(const Vec3& p) const override { return {field_->distance(p), field_->gradient(p)}; }

 private:
  std::shared_ptr<const DistanceField> field_;
};

}  // namespace

ColliderPtr makeBodyCollider(std::shared_ptr<const DistanceField> field) {
  return std::make_shared<BodyCollider>(std::move(field));
}

ColliderPtr makeBodyCollider(std::shared_ptr<const DistanceField> field, const CollisionSettings& collision) {
  if (!collision.bridgeCreases) return makeBodyCollider(std::move(field));
  // Two layers fit where the crease is 2 · offset + thickness wide. Measured on the t-shirt at 10 mm with
  // --arrange: 22 self-intersections unbridged, 14 at this radius, 25 at 6 mm and 41 at 8 mm (a wider bridge
  // meets the arm and torso lower down, and the layers cross there instead).
  const double radius = collision.skinOffset + 0.5 * collision.clothThickness;
  return makeBodyCollider(std::make_shared<const DistanceField>(field->closed(radius)));
}

}  // namespace seamster::sim
