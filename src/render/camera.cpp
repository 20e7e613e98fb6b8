#include "seamster/render/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

namespace seamster {
namespace {

struct ViewName {
  View view;
  std::string_view name;
};
constexpr ViewName kViewNames[] = {
    {View::Front, "front"}, {View::Side, "side"}, {View::Back, "back"}, {View::ThreeQuarter, "three-quarter"}};

/// The direction the camera looks in for each view (body/body.h: Y up, facing +Z, its left at +X).
Vec3 lookDirection(View view) {
  switch (view) {
    case View::Front: return Vec3(0, 0, -1);
    case View::Side: return Vec3(-1, 0, 0);
    case View::Back: return Vec3(0, 0, 1);
    case View::ThreeQuarter: return Vec3(-1, 0, -1).normalized();
  }
  return Vec3(0, 0, -1);
}

}  // namespace

std::optional<View> parseView(std::string_view name) {
  for (const ViewName& v : kViewNames)
    if (v.name == name) return v.view;
  return std::nullopt;
}

std::string_view toString(View view) {
  for (const ViewName& v : kViewNames)
    if (v.view == view) return v.name;
  return "front";
}

Vec3 Camera::project(const Vec3& world) const {
  const Vec3 c = worldToCamera * (world - eye);
  if (orthographic) return Vec3(principal_px.x() + focal_px * c.x(), principal_px.y() - focal_px * c.y(), c.z());
  return Vec3(principal_px.x() + focal_px * c.x() / c.z(), principal_px.y() - focal_px * c.y() / c.z(), c.z());
}

Camera frameView(View view, const std::vector<Vec3>& points, int width, int height, const Framing& framing) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 centre = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * (hi - lo).norm(), 1e-6);

  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.orthographic = framing.orthographic;
  const Vec3 forward = lookDirection(view);
  const Vec3 right = forward.cross(Vec3::UnitY()).normalized();
  const Vec3 up = right.cross(forward);
  cam.worldToCamera.row(0) = right.transpose();
  cam.worldToCamera.row(1) = up.transpose();
  cam.worldToCamera.row(2) = forward.transpose();
  // Perspective: the distance at which the bounding sphere subtends the field of view. Orthographic: any
  // point outside the sphere, so every depth is positive.
  const double halfAngle = 0.5 * std::clamp(framing.fieldOfView_deg, 1.0, 120.0) * std::numbers::pi / 180.0;
  const double distance = framing.orthographic ? 2.0 * radius : radius / std::sin(halfAngle);
  cam.eye = centre - distance * forward;

  // Fit the projected extent exactly: image-plane coordinates (x/z, y/z) or (x, y) of every point, then the
  // one focal length that fits both directions and the principal point that centres them.
  double uMin = std::numeric_limits<double>::max(), uMax = -uMin, vMin = uMin, vMax = -uMin;
  for (const Vec3& p : points) {
    const Vec3 c = cam.worldToCamera * (p - cam.eye);
    const double u = framing.orthographic ? c.x() : c.x() / c.z();
    const double v = framing.orthographic ? c.y() : c.y() / c.z();
    uMin = std::min(uMin, u), uMax = std::max(uMax, u), vMin = std::min(vMin, v), vMax = std::max(vMax, v);
  }
  const double usable = std::clamp(1.0 - 2.0 * framing.margin, 0.1, 1.0);
  const double fu = uMax > uMin ? usable * width / (uMax - uMin) : std::numeric_limits<double>::max();
  const double fv = vMax > vMin ? usable * height / (vMax - vMin) : std::numeric_limits<double>::max();
  cam.focal_px = std::min(fu, fv) < std::numeric_limits<double>::max() ? std::min(fu, fv) : 1.0;
  cam.principal_px =
      Vec2(0.5 * width - cam.focal_px * 0.5 * (uMin + uMax), 0.5 * height + cam.focal_px * 0.5 * (vMin + vMax));
  return cam;
}

}  // namespace seamster
