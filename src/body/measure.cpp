#include "seamster/body/measure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "seamster/body/cross_section.h"
#include "seamster/core/units.h"

namespace seamster {
namespace {

/// Arc length along a closed loop from parameter a to b going forward (parameters are arc lengths).
double forwardArc(double a, double b, double total) { return b >= a ? b - a : total - a + b; }

/// Back waist length: along the back of the mid-sagittal section, from the nape down to the waist
/// level (thesis §3.2: lengths between feature points along the body surface in the sagittal plane).
double backWaistLength(const TriMesh& body, const BodyLandmarks& lm) {
  const std::vector<SectionLoop> loops = planeSection(body, Vec3(lm.nape.x(), 0, 0), Vec3::UnitX());
  const SectionLoop* profile = nullptr;
  for (const SectionLoop& loop : loops)
    if (!profile || loopLength(loop) > loopLength(*profile)) profile = &loop;
  if (!profile) return 0.0;
  const SectionLoop& p = *profile;
  // Arc-length parameters of the back crossings (smallest z) of the nape and waist levels.
  std::vector<double> s(p.size() + 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) s[i + 1] = s[i] + (p[(i + 1) % p.size()] - p[i]).norm();
  const double total = s.back();
  const auto backCrossing = [&](double height, double& param) {
    double bestZ = std::numeric_limits<double>::max();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3& a = p[i];
      const Vec3& b = p[(i + 1) % p.size()];
      if ((a.y() - height) * (b.y() - height) > 0 || a.y() == b.y()) continue;
      const double t = (height - a.y()) / (b.y() - a.y());
      const double z = a.z() + t * (b.z() - a.z());
      if (z < bestZ) {
        bestZ = z;
        param = s[i] + t * (s[i + 1] - s[i]);
      }
    }
    return bestZ < std::numeric_limits<double>::max();
  };
  double nape = 0.0, waist = 0.0;
  if (!backCrossing(lm.nape.y(), nape) || !backCrossing(lm.waistHeight, waist)) return 0.0;
  // Of the two arcs between them, the back one stays behind (smaller mean z).
  double zForward = 0.0, zBackward = 0.0;
  int nForward = 0, nBackward = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool forward = forwardArc(nape, s[i], total) < forwardArc(nape, waist, total);
    (forward ? zForward : zBackward) += p[i].z();
    ++(forward ? nForward : nBackward);
  }
  const double arc = forwardArc(nape, waist, total);
  if (nForward == 0 || nBackward == 0) return arc;
  return zForward / nForward < zBackward / nBackward ? arc : total - arc;
}

}  // namespace

double torsoGirth(const TriMesh& body, double height, double midX) {
  double best = 0.0;
  for (const SectionLoop& loop : transverseSection(body, height))
    if (loopMinX(loop) < midX && loopMaxX(loop) > midX) best = std::max(best, convexHullPerimeter(loop, Vec3::UnitY()));
  return best;
}

std::optional<BodyMeasurement> measureBody(const TriMesh& body, Diagnostics& diag) {
  const std::optional<BodyLandmarks> landmarks = findLandmarks(body, diag);
  if (!landmarks) return std::nullopt;
  const BodyLandmarks& lm = *landmarks;
  const double midX = lm.crotch.x();
  BodyMeasurement m;
  m.landmarks = lm;
  Measurements& s = m.sizes;
  s.height = units::mToMm(lm.height);
  s.bust_girth = units::mToMm(torsoGirth(body, lm.bustHeight, midX));
  s.waist_girth = units::mToMm(torsoGirth(body, lm.waistHeight, midX));
  s.hip_girth = units::mToMm(torsoGirth(body, lm.hipHeight, midX));
  s.neck_base_girth = units::mToMm(torsoGirth(body, lm.neckBaseHeight, midX));
  s.back_waist_length = units::mToMm(backWaistLength(body, lm));
  s.inside_leg_length = units::mToMm(lm.crotchHeight);
  // Shoulder point to wrist: the arm is straight in a standing pose, so the path over the elbow is
  // the straight distance; the mean of both arms.
  const double left = (lm.wristLeft - lm.shoulderLeft).norm();
  const double right = (lm.wristRight - lm.shoulderRight).norm();
  s.arm_length = units::mToMm(0.5 * (left + right));
  return m;
}

}  // namespace seamster
