// Drafting helpers shared by the blocks: an outline written as a pen path (moveTo, lineTo, curveTo),
// mirroring of a half block about its centre line into a whole panel cut on the fold, and the toile
// fabric every block is cut from by default.
#pragma once

#include <numbers>
#include <vector>

#include "seamster/pattern/document.h"

namespace seamster::blocks {

/// A pen path that becomes a closed panel outline. Each lineTo/curveTo appends one segment and returns
/// its index, so the drafting code can name the segments its seams run along.
class OutlineBuilder {
 public:
  explicit OutlineBuilder(const Vec2& start) : pen_(start) {}
  int lineTo(const Vec2& p);
  int curveTo(const Vec2& c1, const Vec2& c2, const Vec2& p);
  const Vec2& pen() const { return pen_; }
  int segmentCount() const { return static_cast<int>(segments_.size()); }
  const std::vector<Bezier>& segments() const { return segments_; }

 private:
  Vec2 pen_;
  std::vector<Bezier> segments_;
};

/// A half outline drawn on the x ≥ 0 side, from the centre line's lower point round to its upper
/// point (counter-clockwise), completed by its mirror image into a whole counter-clockwise loop.
/// Segment i of the half has its mirror at index mirroredIndex(i, n) where n is the half's count.
std::vector<Bezier> mirrorAboutCentreLine(const std::vector<Bezier>& half);
inline int mirroredIndex(int i, int halfCount) { return 2 * halfCount - 1 - i; }

/// The same outline seen in a mirror (x → −x), still counter-clockwise: segment i becomes n − 1 − i.
std::vector<Bezier> mirrored(const std::vector<Bezier>& outline);

/// Calico, the plain cotton toiles are cut from: the fabric a block is tried on in.
Fabric toileFabric();

Panel makePanel(const std::string& name, std::vector<Bezier> outline, const Placement& placement,
                const GrainLine& grain);

/// A seam between [from, to] on side a and [from, to] on side b; b runs against a (the usual case of
/// two panels laid right side to right side).
Seam sewing(const std::string& name, const std::string& panelA, double fromA, double toA,
            const std::string& panelB, double fromB, double toB);
/// A dart: the two legs of a V cut into one panel's outline, legA running toward the tip, legB away.
Seam dart(const std::string& name, const std::string& panel, int legA, int legB);

/// How far in front of (or behind) the body's centre a flat panel is first placed, for a body section of
/// this girth: the half depth of a torso section (about 0.85 × girth / 2π; torso sections are wider
/// than deep) plus a clearance so that no panel starts inside the body.
inline double placementDepth(double girth_mm) { return 0.85 * girth_mm / (2.0 * std::numbers::pi) + 40.0; }

}  // namespace seamster::blocks
