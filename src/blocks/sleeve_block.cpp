// One-piece sleeve block: see include/seamster/blocks/sleeve_block.h.
//
// The half sleeve is drawn with the centre (crown) line at x = 0 and the wrist at y = 0: wrist line,
// underarm seam up to the biceps line, sleeve head up to the crown; the other half is its mirror.
#include <cmath>
#include <numbers>

#include "bodice_parts.h"
#include "outline_builder.h"
#include "seamster/body/size_chart.h"
#include "seamster/pattern/panel_geometry.h"
#include "sleeve_parts.h"

namespace seamster::blocks {
namespace {

// The sleeve head from the underarm (half biceps width s, biceps line at height y0) to the crown.
// It leaves the underarm nearly flat (the hollow under the arm) and arrives at the crown horizontally.
Bezier sleeveHead(double s, double y0, double crownHeight) {
  return Bezier{{Vec2(s, y0), Vec2(0.6 * s, y0 + 0.12 * crownHeight), Vec2(0.45 * s, y0 + crownHeight),
                 Vec2(0.0, y0 + crownHeight)}};
}

// The half biceps width whose head (both halves) has the wanted length, by bisection: the head's
// length grows monotonically with its width.
double halfBicepsFor(double headLength, double y0, double crownHeight, double minHalfWidth) {
  double lo = minHalfWidth, hi = 4.0 * headLength;
  if (2.0 * arcLength(sleeveHead(lo, y0, crownHeight)) >= headLength) return lo;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (2.0 * arcLength(sleeveHead(mid, y0, crownHeight)) < headLength ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

SleeveParts draftSleeveParts(const Measurements& m, double frontArmhole, double backArmhole,
                             const Vec3& shoulderPoint, Arm arm, const SleeveBlockOptions& o) {
  const BodyProportions body = proportionsFor(m);
  const double armhole = frontArmhole + backArmhole;
  const double headLength = armhole + o.head_ease_mm;
  // Aldrich: crown height a third of the armhole less 1.5 cm.
  const double crownHeight = armhole / 3.0 - 15.0;
  const double length = m.arm_length;
  const double y0 = length - crownHeight;
  const double halfWrist = 0.5 * (body.wrist_girth + o.wrist_ease_mm);
  const double halfBiceps = halfBicepsFor(headLength, y0, crownHeight, halfWrist);

  OutlineBuilder pen(Vec2(0.0, 0.0));
  pen.lineTo(Vec2(halfWrist, 0.0));
  const int underarm = pen.lineTo(Vec2(halfBiceps, y0));
  const Bezier head = sleeveHead(halfBiceps, y0, crownHeight);
  const int headFirst = pen.curveTo(head.controls[1], head.controls[2], head.controls[3]);
  const int halfCount = pen.segmentCount();

  SleeveParts parts;
  const std::string name = arm == Arm::Left ? "sleeve_left" : "sleeve_right";
  // Lay the sleeve flat above the arm, crown at the shoulder point, its axis along the A-pose arm
  // (45° from vertical): Rz(±45°)·Ry(±90°) turns the panel's y axis up the arm and its right side out.
  const double sign = arm == Arm::Left ? 1.0 : -1.0;
  Placement place;
  place.rotation_deg = Vec3(0.0, 90.0 * sign, 45.0 * sign);
  const Vec3 outward(sign * std::sqrt(0.5), std::sqrt(0.5), 0.0);
  const Vec3 shoulder(sign * std::abs(shoulderPoint.x()), shoulderPoint.y(), shoulderPoint.z());
  const double clearance = body.top_arm_girth / (2.0 * std::numbers::pi) + 40.0;
  place.translation_mm = shoulder + clearance * outward - rotationMatrix(place) * Vec3(0.0, length, 0.0);
  parts.panel = makePanel(name, mirrorAboutCentreLine(pen.segments()), place,
                          GrainLine{Vec2(0.0, 40.0), Vec2(0.0, y0)});

  const int mirroredUnderarm = mirroredIndex(underarm, halfCount);
  parts.underarm_seam = sewing(name + " underarm seam", name, underarm, underarm + 1.0, name, mirroredUnderarm,
                               mirroredUnderarm + 1.0);
  parts.head_first = headFirst;
  parts.head_end = mirroredIndex(headFirst, halfCount) + 1;
  parts.head_mm = 2.0 * arcLength(head);
  // The +x half of the left sleeve faces the back, of the right sleeve the front (see the rotation).
  const double plusXShare = (arm == Arm::Left ? backArmhole : frontArmhole) / armhole;
  const double target = plusXShare * parts.head_mm;
  const double half = 0.5 * parts.head_mm;
  parts.head_split = target <= half ? headFirst + parameterAtLength(head, target, half)
                                    : headFirst + 1 + parameterAtLength(reversed(head), target - half, half);
  return parts;
}

}  // namespace seamster::blocks

namespace seamster {

PatternDocument draftSleeveBlock(const Measurements& m, const SleeveBlockOptions& options) {
  const blocks::BodiceParts bodice = blocks::draftBodiceParts(m, options.bodice);
  const blocks::SleeveParts sleeve =
      blocks::draftSleeveParts(m, bodice.front_armhole_mm, bodice.back_armhole_mm, bodice.left_shoulder_point_mm,
                               blocks::Arm::Left, options);
  PatternDocument doc;
  doc.metadata.title = "Sleeve block";
  doc.metadata.author = "Seamster blocks";
  doc.metadata.description = "One-piece sleeve fitting the bodice block's armhole, after Aldrich.";
  doc.metadata.extra["method"] = "Aldrich, Metric Pattern Cutting for Women's Wear: one-piece sleeve block";
  doc.fabrics.push_back(blocks::toileFabric());
  doc.panels = {sleeve.panel};
  doc.seams = {sleeve.underarm_seam};
  return doc;
}

}  // namespace seamster
