// What cloth collides with: anything that can tell a point's signed distance to its surface (m, negative
// inside) and the outward normal there. Analytic obstacles for the thesis's scenes (§4.5: table, cylinder,
// sphere, torus) live here; the body's precomputed distance field is one more implementation (body_collider.h).
#pragma once

#include <memory>

#include "seamster/core/types.h"

namespace seamster::sim {

struct SurfaceSample {
  double distance = 0.0;        ///< signed distance to the surface, m (negative inside)
  Vec3 normal = Vec3::UnitY();  ///< unit outward normal (the distance gradient)
};

class Collider {
 public:
  virtual ~Collider() = default;
  virtual SurfaceSample sample(const Vec3& p) const = 0;
};

using ColliderPtr = std::shared_ptr<const Collider>;

/// The half-space below a plane through `point` with outward `normal` (a floor).
ColliderPtr makePlane(const Vec3& point, const Vec3& normal);
ColliderPtr makeSphere(const Vec3& centre, double radius);
/// A solid cylinder of `radius` around `axis` through `centre`; `length` 0 makes it infinite, otherwise it is
/// capped at ±length/2 (a round table is a short, wide capped cylinder).
ColliderPtr makeCylinder(const Vec3& centre, const Vec3& axis, double radius, double length);
/// A solid torus: tube of `minorRadius` around a circle of `majorRadius` about `axis` through `centre`.
ColliderPtr makeTorus(const Vec3& centre, const Vec3& axis, double majorRadius, double minorRadius);

}  // namespace seamster::sim
