// Straight skirt block after Aldrich's close-fitting skirt: see include/seamster/blocks/skirt_block.h.
#include "seamster/blocks/skirt_block.h"

#include <algorithm>
#include <cstdio>

#include "outline_builder.h"
#include "seamster/body/size_chart.h"

namespace seamster {
namespace {

struct SkirtQuarter {
  double hip_half_width;    ///< centre line to side seam at the hip line
  double waist_half_width;  ///< centre line to side seam along the waist, darts closed
  double dart_width;
  double dart_depth;
  double dart_centre;       ///< distance of the dart from the centre line
};

// A half panel, hem at y = 0 and waist at y = length, and where its seams run. Segments: hem, side
// straight, side curve (hip to waist), waist side part, [dart leg toward the tip, dart leg back to the
// waist,] waist centre part.
struct HalfSkirt {
  std::vector<Bezier> outline;  ///< the whole panel: this half and its mirror
  int half_count = 0;
  int side_straight = 1;        ///< the side seam is this segment and the next (the hip curve)
  int dart_in = -1, dart_out = -1;
};

// Darts narrower than this are left out: they would be slits, not darts.
constexpr double kMinDartWidth = 1.0;

HalfSkirt halfSkirt(const SkirtQuarter& q, double length, double waistToHip, double sideShaping) {
  const double hipY = length - waistToHip;
  const double sideWaistX = q.hip_half_width - sideShaping;
  HalfSkirt h;
  blocks::OutlineBuilder pen(Vec2(0.0, 0.0));
  pen.lineTo(Vec2(q.hip_half_width, 0.0));
  h.side_straight = pen.lineTo(Vec2(q.hip_half_width, hipY));
  // The hip curve leaves the hip line vertically and meets the waist bending in by the side shaping.
  pen.curveTo(Vec2(q.hip_half_width, hipY + 0.55 * waistToHip),
              Vec2(sideWaistX + 0.25 * sideShaping, length - 0.15 * waistToHip), Vec2(sideWaistX, length));
  if (q.dart_width >= kMinDartWidth) {
    pen.lineTo(Vec2(q.dart_centre + 0.5 * q.dart_width, length));
    h.dart_in = pen.lineTo(Vec2(q.dart_centre, length - q.dart_depth));
    h.dart_out = pen.lineTo(Vec2(q.dart_centre - 0.5 * q.dart_width, length));
  }
  pen.lineTo(Vec2(0.0, length));
  h.half_count = pen.segmentCount();
  h.outline = blocks::mirrorAboutCentreLine(pen.segments());
  return h;
}

}  // namespace

PatternDocument draftSkirtBlock(const Measurements& m, const SkirtBlockOptions& o) {
  const BodyProportions body = proportionsFor(m);
  const double length = o.length_mm > 0.0 ? o.length_mm : body.waist_to_knee;
  const double waistToHip = std::min(body.waist_to_hip, 0.6 * length);

  // Aldrich moves the side seam 1 cm toward the back at the hip and takes more waist suppression at the
  // back (the seat) than in front: front quarter +10 mm at the hip, back −10 mm; at the waist front
  // +15 mm, back −15 mm, so the back dart is the bigger one.
  const double hipQuarter = (m.hip_girth + o.hip_ease_mm) / 4.0;
  const double waistQuarter = (m.waist_girth + o.waist_ease_mm) / 4.0;
  SkirtQuarter front{hipQuarter + 10.0, waistQuarter + 15.0, 0.0, o.front_dart_depth_mm, 0.0};
  SkirtQuarter back{hipQuarter - 10.0, waistQuarter - 15.0, 0.0, o.back_dart_depth_mm, 0.0};
  // The side seam takes the same shaping front and back so that the two sides of each side seam match.
  const double sideShaping =
      std::min({o.side_shaping_max_mm, front.hip_half_width - front.waist_half_width,
                back.hip_half_width - back.waist_half_width});
  for (SkirtQuarter* q : {&front, &back}) {
    q->dart_width = std::max(0.0, q->hip_half_width - sideShaping - q->waist_half_width);
    q->dart_centre = 0.5 * (q->waist_half_width + q->dart_width);
    q->dart_depth = std::min(q->dart_depth, 0.8 * waistToHip);
  }

  PatternDocument doc;
  doc.metadata.title = "Skirt block";
  doc.metadata.author = "Seamster blocks";
  char description[256];
  std::snprintf(description, sizeof description,
                "Straight skirt block after Aldrich's close-fitting skirt: waist %.0f mm + %.0f ease, hip %.0f mm + "
                "%.0f ease, length %.0f mm.",
                m.waist_girth, o.waist_ease_mm, m.hip_girth, o.hip_ease_mm, length);
  doc.metadata.description = description;
  doc.metadata.extra["method"] = "Aldrich, Metric Pattern Cutting for Women's Wear: close-fitting skirt block";
  doc.fabrics.push_back(blocks::toileFabric());

  const double hemY = body.waist_height - length;
  const GrainLine grain{Vec2(0.0, 50.0), Vec2(0.0, length - 50.0)};
  Placement frontPlace;
  frontPlace.translation_mm = Vec3(0.0, hemY, blocks::placementDepth(m.hip_girth));
  Placement backPlace;
  backPlace.rotation_deg = Vec3(0.0, 180.0, 0.0);
  backPlace.translation_mm = Vec3(0.0, hemY, -blocks::placementDepth(m.hip_girth));
  const HalfSkirt frontHalf = halfSkirt(front, length, waistToHip, sideShaping);
  const HalfSkirt backHalf = halfSkirt(back, length, waistToHip, sideShaping);
  doc.panels.push_back(blocks::makePanel("skirt_front", frontHalf.outline, frontPlace, grain));
  doc.panels.push_back(blocks::makePanel("skirt_back", backHalf.outline, backPlace, grain));

  // The front's +x side meets the back's mirrored (−x) side once the back is turned round the body.
  auto mirroredSide = [](const HalfSkirt& h) { return blocks::mirroredIndex(h.side_straight + 1, h.half_count); };
  doc.seams.push_back(blocks::sewing("left side seam", "skirt_front", frontHalf.side_straight,
                                     frontHalf.side_straight + 2.0, "skirt_back", mirroredSide(backHalf),
                                     mirroredSide(backHalf) + 2.0));
  doc.seams.push_back(blocks::sewing("right side seam", "skirt_front", mirroredSide(frontHalf),
                                     mirroredSide(frontHalf) + 2.0, "skirt_back", backHalf.side_straight,
                                     backHalf.side_straight + 2.0));
  for (const auto& [panel, half] : {std::pair{std::string("skirt_front"), frontHalf}, std::pair{std::string("skirt_back"), backHalf}}) {
    if (half.dart_in < 0) continue;
    doc.seams.push_back(blocks::dart(panel + " left dart", panel, half.dart_in, half.dart_out));
    doc.seams.push_back(blocks::dart(panel + " right dart", panel, blocks::mirroredIndex(half.dart_out, half.half_count),
                                     blocks::mirroredIndex(half.dart_in, half.half_count)));
  }
  return doc;
}

}  // namespace seamster
