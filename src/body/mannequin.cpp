// The parametric mannequin: sizes → implicit body → mesh → (measure → correct)*. See body/mannequin.h.
#include "seamster/body/mannequin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "mannequin_mesher.h"
#include "mannequin_shape.h"
#include "seamster/body/size_chart.h"

namespace seamster {
namespace {

using mannequin::BodyShape;
using mannequin::TorsoSection;

constexpr double kPi = std::numbers::pi;

// A torso section of the wanted girth: depth = ratio × width, superellipse exponent n.
TorsoSection section(double y, double girth, double depthRatio, double n, double centreZ) {
  const double unit = mannequin::superellipsePerimeter(1.0, depthRatio, n);
  const double a = girth / unit;
  return {y, a, depthRatio * a, centreZ, n};
}

// Heights of the landmarks (mm above the floor) the shape is built round.
struct Levels {
  double crotch, hip, waist, underbust, bust, armpit, shoulder, nape, head_top;
};

Levels levelsFor(const Measurements& d, const BodyProportions& p) {
  Levels l;
  l.crotch = d.inside_leg_length;
  l.waist = d.inside_leg_length + p.body_rise;
  l.hip = l.waist - std::min(p.waist_to_hip, 0.8 * p.body_rise);
  l.nape = l.waist + d.back_waist_length;
  l.bust = l.nape - p.armscye_depth - 20.0;  // bust points just below the bust (underarm) line
  l.underbust = l.bust - 0.35 * (l.bust - l.waist);
  l.armpit = l.bust + 0.3 * (l.nape - l.bust);
  l.shoulder = l.nape - 45.0;
  l.head_top = d.height;
  return l;
}

BodyShape buildShape(const Measurements& d, const BodyProportions& p) {
  const Levels y = levelsFor(d, p);
  BodyShape body;

  // Torso: a seat that sits back at the hip, a chest forward at the bust. The bust, waist and hip keys
  // are local extremes of the girth profile (cosine interpolation has zero slope at every key).
  const TorsoSection hip = section(y.hip, d.hip_girth, 0.78, 2.3, -0.08 * d.hip_girth / (2 * kPi));
  const TorsoSection bust = section(y.bust, d.bust_girth, 0.72, 2.2, 0.06 * d.bust_girth / (2 * kPi));
  // Below the hip line the torso rounds off like the lower half of an ellipsoid down to the crotch.
  const double capHeight = y.hip - y.crotch;
  body.bottom_cap_mm = capHeight;
  const double underbustGirth = d.waist_girth + 0.55 * (d.bust_girth - d.waist_girth);
  const double neckR = d.neck_base_girth / (2 * kPi);
  const double shoulderHalf = neckR + p.shoulder_length;
  TorsoSection armpit = section(y.armpit, 0.96 * d.bust_girth, 0.62, 2.6, 0.0);
  armpit.half_width = std::max(armpit.half_width, bust.half_width);
  TorsoSection shoulder{y.shoulder, shoulderHalf - 20.0, 0.5 * bust.half_depth + 0.25 * neckR, -10.0, 2.4};
  // The neck base: a short cylinder of exactly the neck-base girth from the nape up.
  TorsoSection neckBase{y.nape, neckR, neckR, -0.25 * neckR, 2.0};
  TorsoSection neckTop = neckBase;
  neckTop.y += 8.0;
  body.torso = {hip,
                section(y.waist, d.waist_girth, 0.75, 2.2, 0.0),
                section(y.underbust, underbustGirth, 0.70, 2.2, 0.03 * d.bust_girth / (2 * kPi)),
                bust,
                armpit,
                shoulder,
                neckBase,
                neckTop};

  // Neck and head: the head's top is the body's height. The neck is a cylinder of the neck-base radius
  // rising from the shoulder slope, so the neck base is where the slope meets a neck of steady width.
  // The head fills 3/4 of what the height leaves above the nape (at most a 200 mm tall head), so the
  // neck keeps a visible length at every size.
  const double headHalfHeight = std::min(100.0, 0.375 * (y.head_top - y.nape));
  const double headScale = headHalfHeight / 100.0;
  const Vec3 headCentre(0.0, y.head_top - headHalfHeight, 5.0);
  body.limbs.push_back({Vec3(0.0, y.nape - 20.0, neckBase.centre_z), Vec3(0.0, headCentre.y() - 0.4 * headHalfHeight, -0.1 * neckR),
                        neckR, 0.95 * neckR});
  body.blobs.push_back({headCentre, Vec3(72.0 * std::sqrt(headScale), headHalfHeight, 90.0 * std::sqrt(headScale))});

  // Arms in A-pose, 45° from vertical, from the shoulder joint over the elbow to the wrist; the arm length
  // runs from the shoulder point, so the joint sits an upper-arm radius in from it.
  const double upperR = p.top_arm_girth / (2 * kPi), wristR = p.wrist_girth / (2 * kPi);
  for (double side : {1.0, -1.0}) {
    const Vec3 dir(side * std::sin(kPi / 4), -std::cos(kPi / 4), 0.0);
    // The top of the upper arm stays under the shoulder slope: no section above the armpit cuts it apart.
    const Vec3 joint(side * (shoulderHalf - upperR), y.shoulder - upperR - 5.0, -10.0);
    const Vec3 elbow = joint + 0.45 * d.arm_length * dir;
    const Vec3 wrist = joint + d.arm_length * dir;
    body.limbs.push_back({joint, elbow, upperR, 0.8 * upperR});
    body.limbs.push_back({elbow, wrist, 0.8 * upperR, wristR});
    // A mitten hand, wider than the wrist all along so that the wrist stays the arm's narrowest section.
    body.limbs.push_back({wrist + 0.8 * wristR * dir, wrist + 140.0 * dir, 1.25 * wristR, 1.1 * wristR});
  }

  // Legs: thighs cut flat inside the torso, deeper than wide, and apart enough at the top that the
  // crotch stays open down to the torso's lowest point (their gap exceeds what the blend fills);
  // knees, ankles, and feet whose soles touch y = 0.
  const double legBlend = 35.0, thighGap = 40.0;
  const double thighR = 0.5 * (0.9 * hip.half_width - thighGap);
  const double legX = 0.5 * thighGap + thighR;
  const double cutY = y.crotch + 0.6 * capHeight;  // where the rounded torso still contains the thighs
  const double kneeY = 0.28 * d.height, ankleY = 0.055 * d.height;
  for (double side : {1.0, -1.0}) {
    const Vec3 top(side * legX, cutY + 20.0, 0.5 * hip.centre_z);
    const Vec3 knee(side * 0.9 * legX, kneeY, 0.0);
    const Vec3 ankle(side * 0.85 * legX, ankleY, -10.0);
    body.limbs.push_back({top, knee, thighR, 0.7 * thighR, cutY, 1.35, legBlend});
    body.limbs.push_back({knee, ankle, 0.7 * thighR, 0.48 * thighR, 1e9, 1.15, 0.0});
    const double footH = 0.5 * ankleY + 5.0;
    body.blobs.push_back({Vec3(ankle.x(), footH, 40.0), Vec3(0.6 * thighR, footH, 0.072 * d.height)});
  }
  return body;
}

// The largest relative difference between wanted and measured sizes.
double worstError(const Measurements& want, const Measurements& got) {
  const double pairs[][2] = {{want.bust_girth, got.bust_girth},         {want.waist_girth, got.waist_girth},
                             {want.hip_girth, got.hip_girth},           {want.neck_base_girth, got.neck_base_girth},
                             {want.back_waist_length, got.back_waist_length},
                             {want.inside_leg_length, got.inside_leg_length},
                             {want.arm_length, got.arm_length},         {want.height, got.height}};
  double worst = 0.0;
  for (const auto& p : pairs) worst = std::max(worst, std::abs(p[1] - p[0]) / p[0]);
  return worst;
}

// One damped fixed-point step: girths scale by (wanted/measured)^ω, lengths shift by ω·(wanted − measured).
// ω < 1 because the neck base and the nape move a little with the sizes around them (the shoulder slope
// depends on the neck girth), which an undamped step overshoots.
Measurements corrected(const Measurements& design, const Measurements& want, const Measurements& got) {
  constexpr double omega = 0.7;
  Measurements d = design;
  auto ratio = [](double w, double g) { return g > 0.0 ? std::pow(w / g, omega) : 1.0; };
  d.bust_girth *= ratio(want.bust_girth, got.bust_girth);
  d.waist_girth *= ratio(want.waist_girth, got.waist_girth);
  d.hip_girth *= ratio(want.hip_girth, got.hip_girth);
  d.neck_base_girth *= ratio(want.neck_base_girth, got.neck_base_girth);
  d.back_waist_length += omega * (want.back_waist_length - got.back_waist_length);
  d.inside_leg_length += omega * (want.inside_leg_length - got.inside_leg_length);
  d.arm_length += omega * (want.arm_length - got.arm_length);
  d.height += omega * (want.height - got.height);
  return d;
}

}  // namespace

Diagnostics checkMannequinMeasurements(const Measurements& m) {
  Diagnostics diag;
  const struct {
    const char* name;
    double value, lo, hi;  // plausible range as a fraction of the height
  } checks[] = {{"height", m.height / 1000.0, 1.3, 2.2},
                {"bust_girth", m.bust_girth / m.height, 0.35, 0.9},
                {"waist_girth", m.waist_girth / m.height, 0.28, 0.9},
                {"hip_girth", m.hip_girth / m.height, 0.38, 0.9},
                {"neck_base_girth", m.neck_base_girth / m.height, 0.15, 0.35},
                {"back_waist_length", m.back_waist_length / m.height, 0.18, 0.32},
                {"inside_leg_length", m.inside_leg_length / m.height, 0.36, 0.55},
                {"arm_length", m.arm_length / m.height, 0.28, 0.42}};
  for (const auto& c : checks) {
    const std::string where = std::string("/measurements_mm/") + c.name;
    if (!(c.value > 0.0) || !std::isfinite(c.value))
      diag.error(where, std::string(c.name) + " must be a positive number of millimetres");
    else if (c.value < c.lo || c.value > c.hi)
      diag.error(where, std::string(c.name) + " is out of proportion for a standing adult (" +
                            (std::string(c.name) == "height" ? "1.3–2.2 m" : "relative to the height") + ")");
  }
  if (!diag.hasErrors() && m.waist_girth > std::max(m.bust_girth, m.hip_girth))
    diag.warning("/measurements_mm/waist_girth", "waist larger than both bust and hip: the waist line will not be the narrowest section");
  return diag;
}

Mannequin generateMannequin(const Measurements& want, const MannequinOptions& o) {
  const BodyProportions proportions = proportionsFor(want);
  Measurements design = want;
  Mannequin best;
  double bestError = std::numeric_limits<double>::infinity();
  for (int round = 0; round <= o.max_corrections; ++round) {
    const BodyShape shape = buildShape(design, proportions);
    const Levels y = levelsFor(design, proportions);
    Mannequin candidate;
    candidate.mesh = mannequin::polygonise(shape, Vec3(0.0, y.waist, 0.0), o.facet_size_mm, o.facet_distance_mm);
    candidate.design = design;
    candidate.corrections = round;
    if (!o.measure) return candidate;
    candidate.measured = o.measure(candidate.mesh);
    if (!candidate.measured) break;  // keep the best body measured so far (or this one if none)
    // Keep the best round: a measurer's landmarks can jump a step between rounds (its neck base and
    // shoulder points move in steps), so a round may be worse than the one before; it is not returned.
    const double error = worstError(want, *candidate.measured);
    const bool better = error < bestError;
    if (better) {
      bestError = error;
      best = candidate;
    }
    if (error <= o.tolerance) break;
    design = corrected(design, want, *candidate.measured);
  }
  if (!std::isfinite(bestError)) {
    // The measurer never succeeded: return the body built from the wanted sizes as they are.
    const BodyShape shape = buildShape(want, proportions);
    best.mesh = mannequin::polygonise(shape, Vec3(0.0, levelsFor(want, proportions).waist, 0.0), o.facet_size_mm,
                                      o.facet_distance_mm);
    best.design = want;
  }
  return best;
}

}  // namespace seamster
