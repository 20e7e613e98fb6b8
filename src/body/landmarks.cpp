#include "seamster/body/landmarks.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "seamster/body/cross_section.h"
#include "seamster/body/measure.h"

namespace seamster {
namespace {

constexpr double kStepPerHeight = 1.0 / 850.0;  // scanning step: 2 mm for a 1.7 m body
constexpr int kBisections = 12;

/// The largest section loop around the mid line x = midX (the torso, with the arms once they join it).
const SectionLoop* spanningLoop(const std::vector<SectionLoop>& loops, double midX) {
  const SectionLoop* best = nullptr;
  double bestLength = 0.0;
  for (const SectionLoop& loop : loops)
    if (loopMinX(loop) < midX && loopMaxX(loop) > midX) {
      const double length = loopLength(loop);
      if (length > bestLength) {
        bestLength = length;
        best = &loop;
      }
    }
  return best;
}

/// The loop wholly on one side of the mid line (side +1: the body's left, x > midX) nearest to it.
const SectionLoop* sideLoop(const std::vector<SectionLoop>& loops, double midX, int side) {
  const SectionLoop* best = nullptr;
  double bestGap = std::numeric_limits<double>::max();
  for (const SectionLoop& loop : loops) {
    const double gap = side > 0 ? loopMinX(loop) - midX : midX - loopMaxX(loop);
    if (gap > 0 && gap < bestGap) {
      bestGap = gap;
      best = &loop;
    }
  }
  return best;
}

/// The height in [below, above] where `present` changes, given present(below) != present(above).
double bisect(double below, double above, const std::function<bool(double)>& present) {
  const bool atBelow = present(below);
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (below + above);
    (present(mid) == atBelow ? below : above) = mid;
  }
  return 0.5 * (below + above);
}

/// The height in [from, to] where `value` is largest (sign +1) or smallest (sign -1), scanning by `step`.
double extremeHeight(double from, double to, double step, int sign, const std::function<double(double)>& value) {
  double best = from;
  double bestValue = std::numeric_limits<double>::lowest();
  for (double y = from; y <= to; y += step) {
    const double v = value(y);
    if (v > 0.0 && sign * v > bestValue) {
      bestValue = sign * v;
      best = y;
    }
  }
  return best;
}

/// Centre of the section perpendicular to the arm where the arm is thinnest (the wrist), searched
/// between 55 % and 88 % of the way from the shoulder point to the fingertips.
bool findWrist(const TriMesh& body, const Vec3& shoulder, const Vec3& fingertip, Vec3& wrist, Vec3& direction) {
  const double length = (fingertip - shoulder).norm();
  direction = (fingertip - shoulder) / length;
  double bestGirth = std::numeric_limits<double>::max();
  for (double t = 0.55; t <= 0.88; t += 0.005) {
    const Vec3 onAxis = shoulder + t * length * direction;
    const std::vector<SectionLoop> loops = planeSection(body, onAxis, direction);
    const SectionLoop* arm = nullptr;
    double nearest = 0.1 * length;  // the arm's own section is centred on the axis
    for (const SectionLoop& loop : loops) {
      const double d = (loopCentroid(loop) - onAxis).norm();
      if (d < nearest) {
        nearest = d;
        arm = &loop;
      }
    }
    if (!arm) continue;
    const double girth = convexHullPerimeter(*arm, direction);
    if (girth < bestGirth) {
      bestGirth = girth;
      wrist = loopCentroid(*arm);
    }
  }
  return bestGirth < std::numeric_limits<double>::max();
}

}  // namespace

std::optional<BodyLandmarks> findLandmarks(const TriMesh& body, Diagnostics& diag) {
  if (body.vertices.empty()) {
    diag.error("", "no body to measure");
    return std::nullopt;
  }
  BodyLandmarks lm;
  double minX = std::numeric_limits<double>::max(), maxX = std::numeric_limits<double>::lowest();
  for (const Vec3& p : body.vertices) {
    lm.height = std::max(lm.height, p.y());
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
  }
  const double H = lm.height;
  const double midX = 0.5 * (minX + maxX);  // standing bodies are near enough symmetric
  const double step = kStepPerHeight * H;
  const auto torsoAt = [&](double y) { return spanningLoop(transverseSection(body, y), midX) != nullptr; };
  const auto sideAt = [&](double y, int side) { return sideLoop(transverseSection(body, y), midX, side) != nullptr; };

  // Crotch: scanning up from a quarter of the height, the first section around the mid line.
  const double legLevel = 0.25 * H;
  if (torsoAt(legLevel) || !sideAt(legLevel, +1) || !sideAt(legLevel, -1)) {
    diag.error("", "no legs found: at a quarter of the height the body should be two separate legs "
                   "(is this a standing body with its legs apart?)");
    return std::nullopt;
  }
  double y = legLevel;
  while (y < 0.65 * H && !torsoAt(y)) y += step;
  if (y >= 0.65 * H) {
    diag.error("", "no crotch found below 65 % of the height");
    return std::nullopt;
  }
  lm.crotchHeight = bisect(y - step, y, torsoAt);
  {
    const std::vector<SectionLoop> loops = transverseSection(body, lm.crotchHeight + 0.001);
    const SectionLoop* torso = spanningLoop(loops, midX);
    lm.crotch = Vec3(midX, lm.crotchHeight, torso ? loopCentroid(*torso).z() : 0.0);
  }

  // Armpits: going up the arm from the fingertips (the first section beside the torso above the
  // crotch), the last section where it is still apart from the torso. Going up rather than taking the
  // highest separate section skips islands where a plane grazes the top of a shoulder.
  Vec3 handEnd[2];  // lowest section of each arm: the fingertips, or the hand if it reaches lower
  for (int side : {+1, -1}) {
    double level = lm.crotchHeight + 0.02 * H;
    while (level < 0.9 * H && !sideAt(level, side)) level += step;
    if (level < 0.9 * H) {
      const std::vector<SectionLoop> loops = transverseSection(body, level);
      handEnd[side > 0 ? 0 : 1] = loopCentroid(*sideLoop(loops, midX, side));
    }
    while (level < 0.9 * H && sideAt(level, side)) level += step;
    const double highest = level - step;
    if (level >= 0.9 * H || highest < lm.crotchHeight + 0.02 * H) {
      diag.error("", std::string("no ") + (side > 0 ? "left" : "right") +
                         " arm found apart from the torso (arms should hang away from the body, A- or T-pose)");
      return std::nullopt;
    }
    const double armpitHeight = bisect(highest, highest + step, [&](double h) { return sideAt(h, side); });
    const std::vector<SectionLoop> loops = transverseSection(body, armpitHeight - 0.001);
    const SectionLoop* torso = spanningLoop(loops, midX);
    const SectionLoop* arm = sideLoop(loops, midX, side);
    Vec3 armpit(midX, armpitHeight, 0.0);
    if (torso && arm) {
      const double torsoEdge = side > 0 ? loopMaxX(*torso) : loopMinX(*torso);
      const double armEdge = side > 0 ? loopMinX(*arm) : loopMaxX(*arm);
      const double z = 0.5 * (loopCentroid(*torso).z() + loopCentroid(*arm).z());
      armpit = Vec3(0.5 * (torsoEdge + armEdge), armpitHeight, z);
    }
    (side > 0 ? lm.armpitLeft : lm.armpitRight) = armpit;
  }
  const double armpitHeight = std::min(lm.armpitLeft.y(), lm.armpitRight.y());

  // Girth levels (thesis §3.2): hips fullest above the crotch, bust fullest in the chest band below
  // the armpits, waist the smallest between them.
  const auto girth = [&](double h) { return torsoGirth(body, h, midX); };
  // The hip search starts 3 % of the height above the crotch: right at the crotch the section holds
  // the tops of both thighs, whose hull is no hip girth.
  lm.hipHeight = extremeHeight(lm.crotchHeight + 0.03 * H, lm.crotchHeight + 0.12 * H, step, +1, girth);
  lm.bustHeight = extremeHeight(armpitHeight - 0.1 * H, armpitHeight - 0.005 * H, step, +1, girth);
  {
    // Bust points: the most forward points of the bust section on each side of the mid line.
    const std::vector<SectionLoop> loops = transverseSection(body, lm.bustHeight);
    if (const SectionLoop* torso = spanningLoop(loops, midX)) {
      lm.bustPointLeft = lm.bustPointRight = Vec3(midX, lm.bustHeight, std::numeric_limits<double>::lowest());
      for (const Vec3& p : *torso) {
        Vec3& point = p.x() > midX ? lm.bustPointLeft : lm.bustPointRight;
        if (p.z() > point.z()) point = p;
      }
    }
  }
  lm.waistHeight = extremeHeight(lm.hipHeight, lm.bustHeight, step, -1, girth);

  // Neck base: going up from the armpits, where the section narrows from the shoulder slope to
  // within 25 % of the neck's narrowest width.
  const auto width = [&](double h) {
    const std::vector<SectionLoop> loops = transverseSection(body, h);
    const SectionLoop* torso = spanningLoop(loops, midX);
    return torso ? loopMaxX(*torso) - loopMinX(*torso) : 0.0;
  };
  const double neckHeight = extremeHeight(armpitHeight, 0.9 * H, step, -1, width);
  const double neckWidth = width(neckHeight);
  double base = armpitHeight;
  while (base < neckHeight && width(base) > 1.25 * neckWidth) base += step;
  lm.neckBaseHeight = base;
  {
    const std::vector<SectionLoop> loops = transverseSection(body, base);
    const SectionLoop* neck = spanningLoop(loops, midX);
    if (!neck) {
      diag.error("", "no neck found above the shoulders");
      return std::nullopt;
    }
    lm.neckCentre = loopCentroid(*neck);
    lm.nape = *std::min_element(neck->begin(), neck->end(), [](const Vec3& a, const Vec3& b) { return a.z() < b.z(); });
  }

  // Shoulder point: the corner between the shoulder's top and the arm's outer line, i.e. the point
  // reaching furthest up and out (30° from vertical) above the armpit, beside the neck.
  for (int side : {+1, -1}) {
    const Vec3& armpit = side > 0 ? lm.armpitLeft : lm.armpitRight;
    const Vec3 outward(side * std::sin(M_PI / 6), std::cos(M_PI / 6), 0.0);
    double best = std::numeric_limits<double>::lowest();
    Vec3 shoulder = armpit;
    for (const Vec3& p : body.vertices) {
      if (side * (p.x() - armpit.x()) < 0) continue;
      if (p.y() > armpit.y() && p.y() < lm.neckBaseHeight) {
        const double reach = (p - Vec3(midX, 0, 0)).dot(outward);
        if (reach > best) {
          best = reach;
          shoulder = p;
        }
      }
    }
    const Vec3 fingertip = handEnd[side > 0 ? 0 : 1];
    Vec3 wrist = fingertip, direction = Vec3::UnitY();
    if (!findWrist(body, shoulder, fingertip, wrist, direction)) {
      diag.error("", "no wrist found along the arm");
      return std::nullopt;
    }
    (side > 0 ? lm.shoulderLeft : lm.shoulderRight) = shoulder;
    (side > 0 ? lm.wristLeft : lm.wristRight) = wrist;
    (side > 0 ? lm.wristNormalLeft : lm.wristNormalRight) = direction;

    // Ankle: the thinnest leg section between 3 % and 12 % of the height.
    const auto legGirth = [&](double h) {
      const std::vector<SectionLoop> loops = transverseSection(body, h);
      const SectionLoop* leg = sideLoop(loops, midX, side);
      return leg ? convexHullPerimeter(*leg, Vec3::UnitY()) : 0.0;
    };
    const double ankleHeight = extremeHeight(0.03 * H, 0.12 * H, step, -1, legGirth);
    const std::vector<SectionLoop> ankleLoops = transverseSection(body, ankleHeight);
    const SectionLoop* leg = sideLoop(ankleLoops, midX, side);
    (side > 0 ? lm.ankleLeft : lm.ankleRight) = leg ? loopCentroid(*leg) : Vec3(midX, ankleHeight, 0.0);
  }
  return lm;
}

}  // namespace seamster
