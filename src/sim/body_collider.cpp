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

}  // namespace seamster::sim
