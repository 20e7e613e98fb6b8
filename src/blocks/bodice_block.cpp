// Bodice block after Aldrich's bodice block: see include/seamster/blocks/bodice_block.h.
//
// Each half panel is drawn with the centre line at x = 0 and the waist at y = 0, counter-clockwise from
// the centre waist: waist to the dart, the dart's two legs, waist to the side, side seam up to the
// underarm, armhole up to the shoulder point, shoulder to the side neck point, neck to the centre line.
#include <algorithm>
#include <cmath>

#include "bodice_parts.h"
#include "outline_builder.h"
#include "seamster/body/size_chart.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster::blocks {
namespace {

struct BodiceHalfSpec {
  double bust_half_width;     ///< centre line to the underarm point
  double waist_half_width;    ///< along the waist, dart closed
  double side_shaping;        ///< side seam moves in by this from underarm to waist
  double dart_centre, dart_width, dart_tip_height;
  double neck_width;          ///< centre line to the side neck point
  double neck_point_height;   ///< side neck point above the waist
  double centre_neck_height;  ///< centre front neck / nape above the waist
  double shoulder_drop;       ///< shoulder point below the side neck point
  double shoulder_length;
  double armhole_hollow_x;    ///< half chest or half back width: how far in the armhole curves
  double underarm_height;     ///< above the waist
};

struct BodiceHalf {
  std::vector<Bezier> outline;
  int half_count = 0;
  int side_seam = 0;
  int armhole = 0;
  int shoulder = 0;
  int dart_in = -1, dart_out = -1;
  Vec2 shoulder_point;
};

constexpr double kMinDartWidth = 1.0;

BodiceHalf halfBodice(const BodiceHalfSpec& s) {
  BodiceHalf h;
  OutlineBuilder pen(Vec2(0.0, 0.0));
  if (s.dart_width >= kMinDartWidth) {
    pen.lineTo(Vec2(s.dart_centre - 0.5 * s.dart_width, 0.0));
    h.dart_in = pen.lineTo(Vec2(s.dart_centre, s.dart_tip_height));
    h.dart_out = pen.lineTo(Vec2(s.dart_centre + 0.5 * s.dart_width, 0.0));
  }
  const double sideWaistX = s.bust_half_width - s.side_shaping;
  pen.lineTo(Vec2(sideWaistX, 0.0));
  h.side_seam = pen.lineTo(Vec2(s.bust_half_width, s.underarm_height));

  const double dx = std::sqrt(std::max(1.0, s.shoulder_length * s.shoulder_length - s.shoulder_drop * s.shoulder_drop));
  h.shoulder_point = Vec2(s.neck_width + dx, s.neck_point_height - s.shoulder_drop);
  // The armhole leaves the underarm horizontally, hollows in to the chest (back) width and rises to
  // the shoulder point, meeting the shoulder line near a right angle.
  const double depth = h.shoulder_point.y() - s.underarm_height;
  h.armhole = pen.curveTo(Vec2(s.armhole_hollow_x, s.underarm_height),
                          Vec2(s.armhole_hollow_x, s.underarm_height + 0.55 * depth), h.shoulder_point);
  h.shoulder = pen.lineTo(Vec2(s.neck_width, s.neck_point_height));
  // Neck: down from the side neck point, arriving square at the centre line.
  const double neckDepth = s.neck_point_height - s.centre_neck_height;
  pen.curveTo(Vec2(s.neck_width, s.neck_point_height - 0.6 * neckDepth),
              Vec2(0.55 * s.neck_width, s.centre_neck_height), Vec2(0.0, s.centre_neck_height));
  h.half_count = pen.segmentCount();
  h.outline = mirrorAboutCentreLine(pen.segments());
  return h;
}

void addDarts(const std::string& panel, const BodiceHalf& h, std::vector<Seam>& seams) {
  if (h.dart_in < 0) return;
  seams.push_back(dart(panel + " left dart", panel, h.dart_in, h.dart_out));
  seams.push_back(dart(panel + " right dart", panel, mirroredIndex(h.dart_out, h.half_count),
                       mirroredIndex(h.dart_in, h.half_count)));
}

}  // namespace

BodiceParts draftBodiceParts(const Measurements& m, const BodiceBlockOptions& o) {
  const BodyProportions body = proportionsFor(m);
  const double bustQuarter = (m.bust_girth + o.bust_ease_mm) / 4.0;
  const double waistQuarter = (m.waist_girth + o.waist_ease_mm) / 4.0;
  // The front takes 1 cm more than the back at the bust and 0.5 cm more at the waist (the bust's
  // prominence), so the front dart is the larger one.
  BodiceHalfSpec front{}, back{};
  front.bust_half_width = bustQuarter + 10.0;
  back.bust_half_width = bustQuarter - 10.0;
  front.waist_half_width = waistQuarter + 5.0;
  back.waist_half_width = waistQuarter - 5.0;
  const double shaping = std::min({o.side_shaping_max_mm, front.bust_half_width - front.waist_half_width,
                                   back.bust_half_width - back.waist_half_width});
  const double underarm = m.back_waist_length - body.armscye_depth - o.armhole_ease_mm;
  // Aldrich's neck: width a fifth of the neck girth less 2 mm; the back neck rises 2 cm from the nape
  // to the side neck point, the front neck is a fifth of the neck girth plus 8 mm deep.
  const double neckWidth = m.neck_base_girth / 5.0 - 2.0;
  back.neck_point_height = m.back_waist_length + 20.0;
  back.centre_neck_height = m.back_waist_length;
  front.neck_point_height = back.neck_point_height + 15.0;  // the front is longer over the bust
  front.centre_neck_height = front.neck_point_height - (m.neck_base_girth / 5.0 + 8.0);
  front.shoulder_drop = 45.0;
  back.shoulder_drop = 35.0;
  front.armhole_hollow_x = 0.5 * (body.back_width - 20.0);  // chest width is 2 cm less than back width
  back.armhole_hollow_x = 0.5 * body.back_width;
  front.dart_centre = 0.5 * body.bust_span;
  front.dart_tip_height = underarm - 45.0;  // 2 cm below the bust point, itself 2.5 cm below the bust line
  back.dart_centre = 0.45 * back.waist_half_width + 10.0;
  back.dart_tip_height = underarm - 40.0;
  for (BodiceHalfSpec* s : {&front, &back}) {
    s->side_shaping = shaping;
    s->dart_width = std::max(0.0, s->bust_half_width - shaping - s->waist_half_width);
    s->dart_centre = std::max(s->dart_centre, 0.5 * s->dart_width + 5.0);
    s->neck_width = neckWidth;
    s->shoulder_length = body.shoulder_length;
    s->underarm_height = underarm;
  }

  const BodiceHalf f = halfBodice(front);
  const BodiceHalf b = halfBodice(back);
  BodiceParts parts;
  Placement frontPlace;
  frontPlace.translation_mm = Vec3(0.0, body.waist_height, placementDepth(m.bust_girth));
  Placement backPlace;
  backPlace.rotation_deg = Vec3(0.0, 180.0, 0.0);
  backPlace.translation_mm = Vec3(0.0, body.waist_height, -placementDepth(m.bust_girth));
  const GrainLine grain{Vec2(0.0, 40.0), Vec2(0.0, underarm)};
  parts.front = makePanel("bodice_front", f.outline, frontPlace, grain);
  parts.back = makePanel("bodice_back", b.outline, backPlace, grain);

  // The front's +x half meets the back's mirrored half once the back is turned round the body.
  const auto mir = [](const BodiceHalf& h, int i) { return mirroredIndex(i, h.half_count); };
  parts.seams.push_back(sewing("left side seam", "bodice_front", f.side_seam, f.side_seam + 1.0, "bodice_back",
                               mir(b, b.side_seam), mir(b, b.side_seam) + 1.0));
  parts.seams.push_back(sewing("right side seam", "bodice_front", mir(f, f.side_seam), mir(f, f.side_seam) + 1.0,
                               "bodice_back", b.side_seam, b.side_seam + 1.0));
  parts.seams.push_back(sewing("left shoulder seam", "bodice_front", f.shoulder, f.shoulder + 1.0, "bodice_back",
                               mir(b, b.shoulder), mir(b, b.shoulder) + 1.0));
  parts.seams.push_back(sewing("right shoulder seam", "bodice_front", mir(f, f.shoulder), mir(f, f.shoulder) + 1.0,
                               "bodice_back", b.shoulder, b.shoulder + 1.0));
  addDarts("bodice_front", f, parts.seams);
  addDarts("bodice_back", b, parts.seams);

  // The drafted (+x) halves run underarm → shoulder; their mirrors run the other way.
  parts.front_armhole_left = {f.armhole, f.armhole + 1, true};
  parts.front_armhole_right = {mir(f, f.armhole), mir(f, f.armhole) + 1, false};
  parts.back_armhole_left = {mir(b, b.armhole), mir(b, b.armhole) + 1, false};
  parts.back_armhole_right = {b.armhole, b.armhole + 1, true};
  parts.front_armhole_mm = arcLength(f.outline[f.armhole]);
  parts.back_armhole_mm = arcLength(b.outline[b.armhole]);
  parts.left_shoulder_point_mm = placePoint(frontPlace, f.shoulder_point) - Vec3(0.0, 0.0, frontPlace.translation_mm.z());
  return parts;
}

}  // namespace seamster::blocks

namespace seamster {

PatternDocument draftBodiceBlock(const Measurements& m, const BodiceBlockOptions& options) {
  blocks::BodiceParts parts = blocks::draftBodiceParts(m, options);
  PatternDocument doc;
  doc.metadata.title = "Bodice block";
  doc.metadata.author = "Seamster blocks";
  doc.metadata.description = "Bodice front and back with waist darts, after Aldrich's bodice block.";
  doc.metadata.extra["method"] = "Aldrich, Metric Pattern Cutting for Women's Wear: bodice block";
  doc.fabrics.push_back(blocks::toileFabric());
  doc.panels = {parts.front, parts.back};
  doc.seams = parts.seams;
  return doc;
}

}  // namespace seamster
