#include "seamster/sim/arrangement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>

#include "seamster/body/cross_section.h"
#include "seamster/geometry/polygon.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/sim/garment_setup.h"

namespace seamster::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Sections are sampled every this many metres along a body part, and this far inside its ends (where the
// part joins the next one the section is not the part's own).
constexpr double kStationSpacing = 0.02;
constexpr double kEndMargin = 0.02;
// A placed panel whose centroid lies closer than this to its cylinder's axis gives its direction by its
// normal instead (a flat panel at the identity placement sits on the axis).
constexpr double kOnAxis = 0.01;

// The loop of `loops` around `point` (in the plane of the loops, seen along `normal`), else the one whose
// centroid is nearest; nullopt when there is none within `reach`.
std::optional<SectionLoop> loopAround(const std::vector<SectionLoop>& loops, const Vec3& point, const Vec3& normal,
                                      double reach) {
  const Vec3 helper = std::abs(normal.y()) < 0.9 ? Vec3::UnitY() : Vec3::UnitX();
  const Vec3 e1 = normal.cross(helper).normalized(), e2 = normal.cross(e1);
  const auto flat = [&](const Vec3& p) { return Vec2((p - point).dot(e1), (p - point).dot(e2)); };
  std::optional<SectionLoop> nearest;
  double best = reach;
  for (const SectionLoop& loop : loops) {
    Polygon polygon;
    for (const Vec3& p : loop) polygon.push_back(flat(p));
    if (pointInPolygon(Vec2::Zero(), polygon)) return loop;
    const double d = (loopCentroid(loop) - point).norm();
    if (d < best) {
      best = d;
      nearest = loop;
    }
  }
  return nearest;
}

double farthestFromAxis(const ArrangementCylinder& c, const SectionLoop& loop) {
  double r = 0.0;
  for (const Vec3& p : loop) r = std::max(r, c.distanceFromAxis(p));
  return r;
}

ArrangementCylinder cylinderAlong(const Vec3& top, const Vec3& bottom) {
  ArrangementCylinder c;
  c.origin = top;
  c.axis = (bottom - top).normalized();
  // θ = 0 faces the body's front as nearly as the axis allows; side = (−axis) × front keeps a panel's
  // right side outwards (docs/solver.md).
  c.front = (Vec3::UnitZ() - Vec3::UnitZ().dot(c.axis) * c.axis).normalized();
  c.side = (-c.axis).cross(c.front);
  return c;
}

// A limb's bounding radius from sections perpendicular to its axis, from `from` to `to` (fractions of the
// length from the origin); 0 when no section was found.
double limbRadius(const TriMesh& body, const ArrangementCylinder& c, double length, double from, double to) {
  double r = 0.0;
  for (double t = from * length; t <= to * length; t += kStationSpacing) {
    const Vec3 station = c.origin + t * c.axis;
    const auto loops = planeSection(body, station, c.axis);
    if (const auto loop = loopAround(loops, station, c.axis, 0.1)) r = std::max(r, farthestFromAxis(c, *loop));
  }
  return r;
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  for (char ch : text + " ") {
    if (std::isalnum(static_cast<unsigned char>(ch))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    } else if (!word.empty()) {
      out.push_back(word);
      word.clear();
    }
  }
  return out;
}

bool anyOf(const std::vector<std::string>& have, std::initializer_list<const char*> wanted) {
  return std::any_of(have.begin(), have.end(), [&](const std::string& w) {
    return std::any_of(wanted.begin(), wanted.end(), [&](const char* x) { return w == x; });
  });
}

// Mean start position of a panel's vertices (the origin for a panel without any).
Vec3 placedCentroid(const SimSetup& setup, int panel) {
  Vec3 sum = Vec3::Zero();
  int n = 0;
  for (int v = 0; v < setup.vertexCount(); ++v)
    if (setup.panelOf[v] == panel) {
      sum += setup.positions[v];
      ++n;
    }
  return n > 0 ? Vec3(sum / n) : sum;
}

// The direction a placed panel faces from `c`'s axis: its centroid's, or its normal's when it sits on the axis.
double placedAzimuth(const SimSetup& setup, int panel, const Panel& p, const ArrangementCylinder& c) {
  Vec3 off = placedCentroid(setup, panel) - c.origin;
  off -= off.dot(c.axis) * c.axis;
  if (off.norm() > kOnAxis) return c.azimuthOf(off);
  return c.azimuthOf(rotationMatrix(p.placement) * Vec3::UnitZ());
}

}  // namespace

Vec3 ArrangementCylinder::at(double azimuth, double down, double r) const {
  return origin + down * axis + r * (std::cos(azimuth) * front + std::sin(azimuth) * side);
}

double ArrangementCylinder::azimuthOf(const Vec3& direction) const {
  return std::atan2(direction.dot(side), direction.dot(front));
}

double ArrangementCylinder::distanceFromAxis(const Vec3& p) const {
  const Vec3 d = p - origin;
  return (d - d.dot(axis) * axis).norm();
}

std::optional<ArrangementCylinders> arrangementCylinders(const TriMesh& body, const BodyLandmarks& lm,
                                                         Diagnostics& diag) {
  ArrangementCylinders out;
  // Torso: a vertical axis through the centre of the waist section, bounding every section from the crotch to
  // the armpits (bust, seat and hips), topped at the neck base.
  const Vec3 guide = 0.5 * (lm.crotch + lm.neckCentre);
  const Vec3 up = Vec3::UnitY();
  const auto waist =
      loopAround(transverseSection(body, lm.waistHeight), Vec3(guide.x(), lm.waistHeight, guide.z()), up, 0.2);
  if (!waist) {
    diag.error("", "no torso section at the waist height " + std::to_string(lm.waistHeight) + " m");
    return std::nullopt;
  }
  const Vec3 centre = loopCentroid(*waist);
  ArrangementCylinder& torso = out.parts[static_cast<int>(BodyPart::Torso)];
  torso = cylinderAlong(Vec3(centre.x(), lm.neckBaseHeight, centre.z()), Vec3(centre.x(), 0.0, centre.z()));
  const double armpit = std::min(lm.armpitLeft.y(), lm.armpitRight.y());
  for (double h = lm.crotchHeight + kEndMargin; h <= armpit - kEndMargin; h += kStationSpacing) {
    const Vec3 station(centre.x(), h, centre.z());
    if (const auto loop = loopAround(transverseSection(body, h), station, up, 0.2))
      torso.radius = std::max(torso.radius, farthestFromAxis(torso, *loop));
  }
  out.waistDown = lm.neckBaseHeight - lm.waistHeight;

  // Arms: from the centre of the upper arm to the wrist centre, the origin level with the shoulder point;
  // sections from a fifth of the way down (nearer the shoulder they still cut the torso) to the wrist.
  const auto arm = [&](BodyPart part, const Vec3& shoulder, const Vec3& wrist) {
    const ArrangementCylinder guess = cylinderAlong(shoulder, wrist);
    const Vec3 station = shoulder + 0.25 * (wrist - shoulder);
    const auto upper = loopAround(planeSection(body, station, guess.axis), station, guess.axis, 0.1);
    if (!upper) return false;
    const Vec3 middle = loopCentroid(*upper);
    ArrangementCylinder& c = out.parts[static_cast<int>(part)];
    const Vec3 axis = (wrist - middle).normalized();
    c = cylinderAlong(middle + (shoulder - middle).dot(axis) * axis, wrist);
    c.radius = limbRadius(body, c, (wrist - c.origin).norm(), 0.2, 1.0);
    return c.radius > 0.0;
  };
  // Legs: from the centre of the thigh section just below the crotch to the ankle centre, the axis carried up
  // to the waist height (the origin) so trouser panels hang from the waist.
  const auto leg = [&](BodyPart part, double sign, const Vec3& ankle) {
    const double h = lm.crotchHeight - 2.0 * kEndMargin;
    // The thigh: the longest section loop on that side of the crotch.
    const SectionLoop* best = nullptr;
    const auto thighs = transverseSection(body, h);
    for (const SectionLoop& loop : thighs)
      if (sign * (loopCentroid(loop).x() - lm.crotch.x()) > 0.0 && (!best || loopLength(loop) > loopLength(*best)))
        best = &loop;
    if (!best) return false;
    const Vec3 thigh = loopCentroid(*best);
    ArrangementCylinder& c = out.parts[static_cast<int>(part)];
    const Vec3 down = (ankle - thigh).normalized();
    const Vec3 top = thigh - (thigh.y() - lm.waistHeight) / down.y() * down;
    c = cylinderAlong(top, ankle);
    const double length = (ankle - top).norm(), start = (thigh - top).norm() / length;
    c.radius = limbRadius(body, c, length, start, 1.0);
    return c.radius > 0.0;
  };
  bool ok = torso.radius > 0.0;
  ok = arm(BodyPart::LeftArm, lm.shoulderLeft, lm.wristLeft) && ok;
  ok = arm(BodyPart::RightArm, lm.shoulderRight, lm.wristRight) && ok;
  ok = leg(BodyPart::LeftLeg, 1.0, lm.ankleLeft) && ok;
  ok = leg(BodyPart::RightLeg, -1.0, lm.ankleRight) && ok;
  if (!ok) {
    diag.error("", "the body has no section along a torso, arm or leg where its landmarks put one");
    return std::nullopt;
  }
  return out;
}

std::vector<PanelSlot> choosePanelSlots(const PatternDocument& doc, const SimSetup& setup,
                                        const ArrangementCylinders& cylinders) {
  const int np = static_cast<int>(doc.panels.size());
  std::vector<PanelSlot> slots(static_cast<size_t>(np));
  const std::vector<std::string> title = words(doc.metadata.title);
  const bool lowerGarment = anyOf(title, {"skirt", "trousers", "trouser", "pants", "shorts"});
  std::vector<int> spread;  // unplaced torso panels that nothing names a side for
  int unsidedLimbs = 0;
  for (int p = 0; p < np; ++p) {
    const Panel& panel = doc.panels[p];
    const std::vector<std::string> name = words(panel.name);
    const auto label = panel.metadata.find("label");
    const std::string kind = label == panel.metadata.end() ? "" : label->second;
    const bool front = anyOf(name, {"front", "f", "ftorso", "fr"}), back = anyOf(name, {"back", "b", "btorso", "bk"});
    const bool left = anyOf(name, {"left", "l"}), right = anyOf(name, {"right", "r"});
    const bool placed = !(panel.placement == Placement{});
    PanelSlot& s = slots[p];
    s.reason = "name";
    const bool isArm = anyOf(name, {"sleeve", "arm", "cuff"}) || kind == "arm";
    const bool isLeg =
        !isArm && anyOf(name, {"pant", "pants", "trouser", "trousers", "leg"}) && !anyOf(name, {"skirt"});
    if (isArm || isLeg) {
      // Which limb: the name, else the side of the body the document places it on, else alternately.
      bool onLeft = left;
      if (!left && !right) {
        if (placed) {
          onLeft = placedCentroid(setup, p).x() >= cylinders[BodyPart::Torso].origin.x();
          s.reason = "placement";
        } else {
          onLeft = unsidedLimbs++ % 2 == 0;
          s.reason = "document order";
        }
      }
      s.part =
          isArm ? (onLeft ? BodyPart::LeftArm : BodyPart::RightArm) : (onLeft ? BodyPart::LeftLeg : BodyPart::RightLeg);
      s.hang = isArm ? PanelHang::FromShoulder : PanelHang::FromWaist;
      const ArrangementCylinder& c = cylinders[s.part];
      // Sleeve halves face front and back; a one-piece sleeve is centred on top of the arm (its seam under it).
      const Vec3 facing = front ? Vec3(0, 0, 1) : back ? Vec3(0, 0, -1) : isArm ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
      s.azimuth = c.azimuthOf(facing);
      continue;
    }
    s.part = BodyPart::Torso;
    if (anyOf(name, {"wb", "waistband", "belt"}))
      s.hang = PanelHang::AboveWaist;
    else if (anyOf(name, {"hood"}))
      s.hang = PanelHang::AboveNeck;
    else if (lowerGarment || kind == "leg" || anyOf(name, {"skirt", "shorts"}))
      s.hang = PanelHang::FromWaist;
    else
      s.hang = PanelHang::FromNeck;
    if (front || back) {
      s.azimuth = front ? 0.0 : kPi;
      // Halves meet at the centre line: the left half runs from it towards the body's left (+x).
      if (left || right) s.halfTowards = (front == left) ? 1 : -1;
    } else if (left || right) {
      s.azimuth = left ? 0.5 * kPi : -0.5 * kPi;
    } else if (placed) {
      s.azimuth = placedAzimuth(setup, p, panel, cylinders[BodyPart::Torso]);
      s.reason = "placement";
    } else {
      spread.push_back(p);
    }
  }
  for (size_t k = 0; k < spread.size(); ++k) {
    slots[spread[k]].azimuth = 2.0 * kPi * static_cast<double>(k) / static_cast<double>(spread.size());
    slots[spread[k]].reason = "document order";
  }
  return slots;
}

namespace {

// A panel in its own 2D frame: `up` runs up the cylinder's axis, `across` around it; the extents along both.
struct PanelFrame {
  Vec2 up = Vec2(0.0, 1.0), across = Vec2(1.0, 0.0);
  double top = -1e300, bottom = 1e300, lo = 1e300, hi = -1e300;
  bool empty() const { return top < bottom; }
};

PanelFrame panelFrame(const SimSetup& setup, const Panel& panel, int p, const ArrangementCylinder& c) {
  PanelFrame f;
  // +y, or for a placed panel the 2D direction its placement turns nearest to up the axis (a sleeve may be
  // drawn along x).
  if (!(panel.placement == Placement{})) {
    const Vec3 local = rotationMatrix(panel.placement).transpose() * -c.axis;
    if (Vec2(local.x(), local.y()).norm() > 0.3) f.up = Vec2(local.x(), local.y()).normalized();
  }
  f.across = Vec2(f.up.y(), -f.up.x());  // (across, up) turn like (x, y): the right side stays outwards
  for (int v = 0; v < setup.vertexCount(); ++v)
    if (setup.panelOf[v] == p) {
      f.top = std::max(f.top, setup.flat[v].dot(f.up));
      f.bottom = std::min(f.bottom, setup.flat[v].dot(f.up));
      f.lo = std::min(f.lo, setup.flat[v].dot(f.across));
      f.hi = std::max(f.hi, setup.flat[v].dot(f.across));
    }
  return f;
}

// Where a panel point goes in the unrolled cone (the plane the cone rolls out to) whose apex lies ρ_top = r/sine
// above the panel's reference point on its top edge: slant distance ρ and unrolled angle φ. On the cone the
// point lands at azimuth θ₀ + φ/sine, radius ρ·sine: an exact isometry, so rest lengths survive the bending.
struct Unrolled {
  double rho, phi;
};
Unrolled unrolled(const PanelFrame& f, double reference, const Vec2& flat, double r, double sine) {
  const double apexAcross = reference, apexUp = f.top + r / sine;
  const double dx = flat.dot(f.across) - apexAcross, dy = apexUp - flat.dot(f.up);
  return {std::hypot(dx, dy), std::atan2(dx, dy)};
}

}  // namespace

void arrangePanels(SimSetup& setup, const PatternDocument& doc, const ArrangementCylinders& cylinders,
                   const ArrangeOptions& options, Diagnostics* diagnostics) {
  const std::vector<PanelSlot> slots = choosePanelSlots(doc, setup, cylinders);
  const int np = static_cast<int>(doc.panels.size());
  std::vector<PanelFrame> frames;
  // Panels hung side by side: the same cylinder, hung the same way. Their summed widths say whether they fit.
  constexpr int kHangs = static_cast<int>(PanelHang::AboveNeck) + 1;
  const auto group = [&](int p) { return kHangs * static_cast<int>(slots[p].part) + static_cast<int>(slots[p].hang); };
  constexpr int kGroups = 5 * kHangs;  // five body parts
  std::array<double, kGroups> wrapped{};
  for (int p = 0; p < np; ++p) {
    frames.push_back(panelFrame(setup, doc.panels[p], p, cylinders[slots[p].part]));
    if (!frames.back().empty()) wrapped[group(p)] += frames.back().hi - frames.back().lo;
  }
  const auto referenceOf = [&](int p) {
    const PanelFrame& f = frames[p];
    return slots[p].halfTowards > 0 ? f.lo : slots[p].halfTowards < 0 ? f.hi : 0.5 * (f.lo + f.hi);
  };
  // Panels wider together than the circumference overlap where they meet (a flared hem). Skirt-like panels
  // hung from the waist go onto the steepest cone (thesis §3.5: cylinders or cones) on which they sit side by
  // side: a flared panel unrolls onto a cone without stretch. Other groups, or panels too wide even for a flat
  // disc, keep the cylinder with every second panel one layer gap further out, so coincident layers need not
  // pass through each other to close their seams.
  std::vector<double> layer(static_cast<size_t>(np), 0.0), coneSine(static_cast<size_t>(np), 0.0);
  for (int g = 0; g < kGroups; ++g) {
    const BodyPart part = static_cast<BodyPart>(g / kHangs);
    const double r = cylinders[part].radius + options.offset, circumference = 2.0 * kPi * r;
    if (!(wrapped[g] > circumference)) continue;
    std::vector<std::pair<double, int>> round;  // (azimuth in [0, 2π), panel)
    for (int p = 0; p < np; ++p)
      if (group(p) == g && !frames[p].empty())
        round.emplace_back(std::remainder(slots[p].azimuth - kPi, 2.0 * kPi) + kPi, p);
    std::sort(round.begin(), round.end());
    // On a cone of this sine, does each panel end before the next one round begins?
    const auto fits = [&](double sine) {
      std::vector<std::pair<double, double>> spans;
      for (const auto& [azimuth, p] : round) {
        double lo = 1e300, hi = -1e300;
        for (int v = 0; v < setup.vertexCount(); ++v)
          if (setup.panelOf[v] == p) {
            const double phi = unrolled(frames[p], referenceOf(p), setup.flat[v], r, sine).phi;
            lo = std::min(lo, phi);
            hi = std::max(hi, phi);
          }
        spans.emplace_back(azimuth + lo / sine, azimuth + hi / sine);
      }
      for (size_t k = 0; k < spans.size(); ++k) {
        const auto& next = spans[(k + 1) % spans.size()];
        const double wrap = k + 1 == spans.size() ? 2.0 * kPi : 0.0;
        if (spans[k].second > next.first + wrap || spans[k].second - spans[k].first > 2.0 * kPi) return false;
      }
      return true;
    };
    const bool cone = part == BodyPart::Torso && static_cast<PanelHang>(g % kHangs) == PanelHang::FromWaist && fits(1.0);
    double sine = 1.0;
    if (cone) {
      double lo = 0.0;  // the steepest fitting cone, by bisection: fits(lo) fails, fits(sine) holds
      for (int i = 0; i < 50; ++i) {
        const double mid = 0.5 * (lo + sine);
        if (fits(mid))
          sine = mid;
        else
          lo = mid;
      }
      for (const auto& entry : round) coneSine[entry.second] = sine;
    } else {
      for (size_t k = 0; k < round.size(); ++k) layer[round[k].second] = (k % 2) * options.layerGap;
    }
    if (diagnostics)
      diagnostics->warning(
          "/panels",
          "panels hung side by side around the " + std::string(toString(part)) + " are together " +
              std::to_string(static_cast<int>(1e3 * wrapped[g])) + " mm wide, more than the " +
              std::to_string(static_cast<int>(1e3 * circumference)) + " mm round cylinder: " +
              (cone ? "they are bent onto a cone opening " +
                          std::to_string(static_cast<int>(std::asin(sine) * 180.0 / kPi + 0.5)) + "° from the axis"
                    : std::string("they overlap where they meet (every second one is placed one layer "
                                  "further out)")));
  }
  for (int p = 0; p < np; ++p) {
    const PanelSlot& slot = slots[p];
    const PanelFrame& f = frames[p];
    if (f.empty()) continue;
    const ArrangementCylinder& c = cylinders[slot.part];
    const double r = c.radius + options.offset + layer[p];
    if (f.hi - f.lo > 2.0 * kPi * r && diagnostics)
      diagnostics->warning("/panels/" + std::to_string(p),
                           "panel '" + doc.panels[p].name + "' is wider than the " + toString(slot.part) +
                               " cylinder's circumference and overlaps itself when wrapped");
    double topDown = 0.0;
    switch (slot.hang) {
      case PanelHang::FromNeck:
      case PanelHang::FromShoulder: topDown = 0.0; break;  // the cylinders' origins
      case PanelHang::FromWaist: topDown = slot.part == BodyPart::Torso ? cylinders.waistDown : 0.0; break;
      case PanelHang::AboveWaist: topDown = cylinders.waistDown - (f.top - f.bottom); break;
      case PanelHang::AboveNeck: topDown = -(f.top - f.bottom); break;  // its lower edge at the neck base
    }
    const double reference = referenceOf(p), sine = coneSine[p];
    const double cosine = std::sqrt(std::max(0.0, 1.0 - sine * sine));
    for (int v = 0; v < setup.vertexCount(); ++v)
      if (setup.panelOf[v] != p) {
        continue;
      } else if (sine > 0.0) {  // on the cone: apex r/sine up the slant from the top edge's reference point
        const Unrolled u = unrolled(f, reference, setup.flat[v], r, sine);
        setup.positions[v] = c.at(slot.azimuth + u.phi / sine, topDown + (u.rho - r / sine) * cosine, u.rho * sine);
      } else {
        const double theta = slot.azimuth + (setup.flat[v].dot(f.across) - reference) / r;
        setup.positions[v] = c.at(theta, topDown + f.top - setup.flat[v].dot(f.up), r);
      }
  }
  setup.touchingPanels = touchingPanelPairs(setup);
}

bool hasNoPlacement(const PatternDocument& doc) {
  return std::all_of(doc.panels.begin(), doc.panels.end(), [](const Panel& p) { return p.placement == Placement{}; });
}

const char* toString(BodyPart part) {
  switch (part) {
    case BodyPart::Torso: return "torso";
    case BodyPart::LeftArm: return "left_arm";
    case BodyPart::RightArm: return "right_arm";
    case BodyPart::LeftLeg: return "left_leg";
    case BodyPart::RightLeg: return "right_leg";
  }
  return "torso";
}

}  // namespace seamster::sim
