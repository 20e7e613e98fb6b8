// Trousers block after Aldrich's trouser block: see include/seamster/blocks/trousers_block.h.
//
// Each panel is drawn for the left leg with the centre front (back) line at x = 0 at the hip and the
// hem at y = 0; the front's leg lies toward +x, the back's toward −x (it is turned round the body), so
// that both crotch extensions point across the centre line. The right leg's panels are mirror images.
#include <algorithm>
#include <cstdio>

#include "outline_builder.h"
#include "seamster/blocks/trousers_block.h"
#include "seamster/body/size_chart.h"

namespace seamster {
namespace {

using blocks::OutlineBuilder;

struct TrouserLevels {
  double crotch, hip, waist;  ///< heights above the hem
};

struct TrouserPanel {
  std::vector<Bezier> outline;
  int outside_first = 0;  ///< the outside leg seam: this segment and the next
  int inside = 0;         ///< the inside leg seam: one segment
  int rise_first = 0;     ///< the centre (rise) seam: this segment and the next
  int dart_in = -1, dart_out = -1;
};

constexpr double kMinDartWidth = 1.0;

// The hip curve from the hip line up to the waist, shared by front and back (mirrored), so the outside
// leg seam's two sides are congruent.
Bezier hipCurve(const Vec2& hip, const Vec2& waist) {
  const double rise = waist.y() - hip.y();
  return Bezier{{hip, Vec2(hip.x(), hip.y() + 0.55 * rise), Vec2(waist.x() + 0.25 * (hip.x() - waist.x()), waist.y() - 0.15 * rise),
                 waist}};
}

// A dart cut into the waist line from `from` to `to`, centred at the middle of the line, its tip square
// below the line so that its legs are equal even where the waist slopes (the raised centre back).
void waistWithDart(OutlineBuilder& pen, const Vec2& to, double width, double depth, TrouserPanel& p) {
  const Vec2 from = pen.pen();
  if (width >= kMinDartWidth) {
    const Vec2 dir = (to - from).normalized();
    Vec2 down(dir.y(), -dir.x());
    if (down.y() > 0.0) down = -down;
    const Vec2 centre = 0.5 * (from + to);
    pen.lineTo(centre - 0.5 * width * dir);
    p.dart_in = pen.lineTo(centre + depth * down);
    p.dart_out = pen.lineTo(centre + 0.5 * width * dir);
  }
  pen.lineTo(to);
}

struct Quarter {
  double hip_width;     ///< centre line to side seam at the hip line
  double waist_width;   ///< along the waist, dart closed
  double centre_inset;  ///< centre line moved in toward the side at the waist
  double centre_raise;  ///< centre waist point raised above the waist line
  double extension;     ///< crotch extension past the centre line
  double hem_half_width;
  double dart_width;
  double dart_depth;
};

TrouserPanel frontPanel(const Quarter& q, const TrouserLevels& y, double shaping) {
  const double crease = 0.5 * (q.hip_width - q.extension);
  TrouserPanel p;
  OutlineBuilder pen(Vec2(crease - q.hem_half_width, 0.0));
  pen.lineTo(Vec2(crease + q.hem_half_width, 0.0));
  p.outside_first = pen.lineTo(Vec2(q.hip_width, y.hip));
  const Bezier hip = hipCurve(Vec2(q.hip_width, y.hip), Vec2(q.hip_width - shaping, y.waist));
  pen.curveTo(hip.controls[1], hip.controls[2], hip.controls[3]);
  waistWithDart(pen, Vec2(q.centre_inset, y.waist), q.dart_width, q.dart_depth, p);
  p.rise_first = pen.lineTo(Vec2(0.0, y.hip));
  // The front crotch curve drops from the hip line and turns out to the fork along the crotch line.
  const double drop = y.hip - y.crotch;
  pen.curveTo(Vec2(0.0, y.crotch + 0.35 * drop), Vec2(-0.35 * q.extension, y.crotch), Vec2(-q.extension, y.crotch));
  p.inside = pen.lineTo(pen.segments().front().start());
  p.outline = pen.segments();
  return p;
}

TrouserPanel backPanel(const Quarter& q, const TrouserLevels& y, double shaping) {
  const double crease = 0.5 * (q.hip_width - q.extension);
  TrouserPanel p;
  OutlineBuilder pen(Vec2(-(crease + q.hem_half_width), 0.0));
  pen.lineTo(Vec2(-(crease - q.hem_half_width), 0.0));
  p.inside = pen.lineTo(Vec2(q.extension, y.crotch));
  // The back crotch curve rises from the fork into the sloped centre back line, continuing its slope.
  const Vec2 hipCentre(0.0, y.hip);
  const Vec2 waistCentre(-q.centre_inset, y.waist + q.centre_raise);
  const Vec2 slope = (waistCentre - hipCentre).normalized();
  const double drop = y.hip - y.crotch;
  p.rise_first = pen.curveTo(Vec2(0.35 * q.extension, y.crotch), hipCentre - 0.35 * drop * slope, hipCentre);
  pen.lineTo(waistCentre);
  const Vec2 sideWaist(-(q.hip_width - shaping), y.waist);
  waistWithDart(pen, sideWaist, q.dart_width, q.dart_depth, p);
  const Bezier hip = reversed(hipCurve(Vec2(-q.hip_width, y.hip), sideWaist));
  p.outside_first = pen.curveTo(hip.controls[1], hip.controls[2], hip.controls[3]);
  pen.lineTo(pen.segments().front().start());
  p.outline = pen.segments();
  return p;
}

// The left and right panels overlap across the crotch extensions when laid flat: the left ones are set
// 10 mm further out so that no two panels start in the same plane.
Panel placed(const std::string& name, std::vector<Bezier> outline, double y, double z, bool back, bool left) {
  Placement place;
  if (back) place.rotation_deg = Vec3(0.0, 180.0, 0.0);
  const double depth = z + (left ? 10.0 : 0.0);
  place.translation_mm = Vec3(0.0, y, back ? -depth : depth);
  return blocks::makePanel(name, std::move(outline), place, GrainLine{Vec2(0.0, 100.0), Vec2(0.0, 600.0)});
}

}  // namespace

PatternDocument draftTrousersBlock(const Measurements& m, const TrousersBlockOptions& o) {
  const BodyProportions body = proportionsFor(m);
  TrouserLevels y;
  y.crotch = m.inside_leg_length - o.hem_above_floor_mm;
  y.waist = y.crotch + body.body_rise;
  y.hip = std::max(y.waist - body.waist_to_hip, y.crotch + 0.2 * body.body_rise);

  const double hipQuarter = (m.hip_girth + o.hip_ease_mm) / 4.0;
  const double waistQuarter = (m.waist_girth + o.waist_ease_mm) / 4.0;
  // The back is 1 cm wider than the front at the hip (the seat); Aldrich's crotch extensions are a
  // sixteenth of the hip in front and an eighth at the back.
  Quarter front{hipQuarter - 10.0, waistQuarter, 10.0, 0.0, m.hip_girth / 16.0 + 5.0, 0.5 * o.front_hem_width_mm, 0.0, 90.0};
  Quarter back{hipQuarter + 10.0, waistQuarter, o.back_rise_slope_mm, o.back_rise_raise_mm, m.hip_girth / 8.0, 0.0, 0.0,
               120.0};
  // The back hem is wider by as much as the back's crotch line is longer, which keeps the outside and
  // inside leg seams of front and back at the same slope, so their sides have equal lengths.
  back.hem_half_width = front.hem_half_width + 0.5 * ((back.hip_width + back.extension) - (front.hip_width + front.extension));
  const double shaping = std::min({o.side_shaping_max_mm, front.hip_width - front.centre_inset - front.waist_width,
                                   back.hip_width - back.centre_inset - back.waist_width});
  for (Quarter* q : {&front, &back}) {
    q->dart_width = std::max(0.0, q->hip_width - q->centre_inset - q->waist_width - shaping);
    q->dart_depth = std::min(q->dart_depth, 0.8 * (y.waist - y.hip));
  }

  const TrouserPanel f = frontPanel(front, y, shaping);
  const TrouserPanel b = backPanel(back, y, shaping);
  const int nf = static_cast<int>(f.outline.size());
  const int nb = static_cast<int>(b.outline.size());
  const double z = blocks::placementDepth(m.hip_girth);
  const double hemY = o.hem_above_floor_mm;

  PatternDocument doc;
  doc.metadata.title = "Trousers block";
  doc.metadata.author = "Seamster blocks";
  char description[256];
  std::snprintf(description, sizeof description,
                "Trousers block after Aldrich: waist %.0f mm + %.0f ease, hip %.0f mm + %.0f ease, inside leg %.0f mm, "
                "body rise %.0f mm.",
                m.waist_girth, o.waist_ease_mm, m.hip_girth, o.hip_ease_mm, y.crotch, body.body_rise);
  doc.metadata.description = description;
  doc.metadata.extra["method"] = "Aldrich, Metric Pattern Cutting for Women's Wear: trouser block";
  doc.fabrics.push_back(blocks::toileFabric());
  doc.panels.push_back(placed("trousers_front_left", f.outline, hemY, z, false, true));
  doc.panels.push_back(placed("trousers_back_left", b.outline, hemY, z, true, true));
  doc.panels.push_back(placed("trousers_front_right", blocks::mirrored(f.outline), hemY, z, false, false));
  doc.panels.push_back(placed("trousers_back_right", blocks::mirrored(b.outline), hemY, z, true, false));

  // In a mirrored panel segment i becomes n − 1 − i, so a range [i, i + k) becomes [n − i − k, n − i).
  const auto mirroredFrom = [](int i, int count, int n) { return static_cast<double>(n - i - count); };
  for (const bool left : {true, false}) {
    const std::string side = left ? "left" : "right";
    const std::string fp = "trousers_front_" + side, bp = "trousers_back_" + side;
    const double fo = left ? f.outside_first : mirroredFrom(f.outside_first, 2, nf);
    const double bo = left ? b.outside_first : mirroredFrom(b.outside_first, 2, nb);
    const double fi = left ? f.inside : mirroredFrom(f.inside, 1, nf);
    const double bi = left ? b.inside : mirroredFrom(b.inside, 1, nb);
    doc.seams.push_back(blocks::sewing(side + " outside leg seam", fp, fo, fo + 2.0, bp, bo, bo + 2.0));
    doc.seams.push_back(blocks::sewing(side + " inside leg seam", fp, fi, fi + 1.0, bp, bi, bi + 1.0));
  }
  doc.seams.push_back(blocks::sewing("front rise seam", "trousers_front_left", f.rise_first, f.rise_first + 2.0,
                                     "trousers_front_right", mirroredFrom(f.rise_first, 2, nf),
                                     mirroredFrom(f.rise_first, 2, nf) + 2.0));
  doc.seams.push_back(blocks::sewing("back rise seam", "trousers_back_left", b.rise_first, b.rise_first + 2.0,
                                     "trousers_back_right", mirroredFrom(b.rise_first, 2, nb),
                                     mirroredFrom(b.rise_first, 2, nb) + 2.0));
  for (const auto& [panel, p, n] : {std::tuple{std::string("front"), f, nf}, std::tuple{std::string("back"), b, nb}}) {
    if (p.dart_in < 0) continue;
    doc.seams.push_back(blocks::dart("trousers_" + panel + "_left dart", "trousers_" + panel + "_left", p.dart_in, p.dart_out));
    doc.seams.push_back(blocks::dart("trousers_" + panel + "_right dart", "trousers_" + panel + "_right",
                                     n - 1 - p.dart_out, n - 1 - p.dart_in));
  }
  return doc;
}

}  // namespace seamster
