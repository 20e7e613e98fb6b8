#include "mannequin_shape.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seamster::mannequin {
namespace {

// Polynomial smooth minimum (Quilez): equals min(a, b) when |a − b| ≥ k, rounds the crease otherwise.
double smoothMin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * h * h * k;
}

// Cosine interpolation between two keys: zero slope at every key, so a key that is wider (narrower)
// than both neighbours is exactly the widest (narrowest) section near it.
double ease(double t) { return 0.5 - 0.5 * std::cos(std::numbers::pi * t); }

TorsoSection sectionAt(const std::vector<TorsoSection>& keys, double y) {
  if (y <= keys.front().y) return keys.front();
  if (y >= keys.back().y) return keys.back();
  const auto hi = std::upper_bound(keys.begin(), keys.end(), y, [](double v, const TorsoSection& s) { return v < s.y; });
  const TorsoSection& b = *hi;
  const TorsoSection& a = *(hi - 1);
  const double t = ease((y - a.y) / (b.y - a.y));
  auto mix = [t](double u, double v) { return u + t * (v - u); };
  return {y, mix(a.half_width, b.half_width), mix(a.half_depth, b.half_depth), mix(a.centre_z, b.centre_z),
          mix(a.exponent, b.exponent)};
}

double torsoValue(const std::vector<TorsoSection>& keys, double cap, const Vec3& p) {
  TorsoSection s = sectionAt(keys, p.y());
  const double bottom = keys.front().y - cap - p.y();
  if (p.y() < keys.front().y) {
    // Elliptical rounding of the bottom: sections shrink as sqrt(1 − (depth below / cap)²).
    const double t = std::min(1.0, (keys.front().y - p.y()) / cap);
    const double scale = std::max(1e-3, std::sqrt(1.0 - t * t));
    s.half_width *= scale;
    s.half_depth *= scale;
  }
  const double u = std::abs(p.x()) / s.half_width;
  const double v = std::abs(p.z() - s.centre_z) / s.half_depth;
  const double r = std::pow(std::pow(u, s.exponent) + std::pow(v, s.exponent), 1.0 / s.exponent);
  // Scaled so that it is about a distance near the surface; the top is a flat plane (inside the neck).
  const double side = (r - 1.0) * std::min(s.half_width, s.half_depth);
  const double top = p.y() - keys.back().y;
  return std::max({side, bottom, top});
}

double limbValue(const Limb& l, const Vec3& p) {
  const Vec3 axis = l.p1 - l.p0;
  const double t = std::clamp((p - l.p0).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
  Vec3 off = p - (l.p0 + t * axis);
  off.z() /= l.depth_scale;  // an elliptical section, for limbs along y (the legs)
  const double d = off.norm() - (l.r0 + t * (l.r1 - l.r0));
  return std::max(d, p.y() - l.cut_above_y);
}

double ellipsoidValue(const Ellipsoid& e, const Vec3& p) {
  const Vec3 q = (p - e.centre).cwiseQuotient(e.radii);
  return (q.norm() - 1.0) * e.radii.minCoeff();
}

}  // namespace

double BodyShape::value(const Vec3& p) const {
  double d = torsoValue(torso, bottom_cap_mm, p);
  for (const Limb& l : limbs) d = smoothMin(d, limbValue(l, p), l.blend_mm > 0.0 ? l.blend_mm : blend_mm);
  for (const Ellipsoid& e : blobs) d = smoothMin(d, ellipsoidValue(e, p), blend_mm);
  return d;
}

double superellipsePerimeter(double a, double b, double n) {
  // Parametrised by the angle θ: (a·sgn(c)|c|^(2/n), b·sgn(s)|s|^(2/n)); 4096 chords are within 1e-6.
  constexpr int kSteps = 4096;
  double length = 0.0;
  Vec2 prev(a, 0.0);
  for (int i = 1; i <= kSteps; ++i) {
    const double th = 2.0 * std::numbers::pi * i / kSteps;
    const double c = std::cos(th), s = std::sin(th);
    const Vec2 q(a * std::copysign(std::pow(std::abs(c), 2.0 / n), c), b * std::copysign(std::pow(std::abs(s), 2.0 / n), s));
    length += (q - prev).norm();
    prev = q;
  }
  return length;
}

}  // namespace seamster::mannequin
