// Edits of a pattern document as plain values: `apply(doc, edit)` returns the edited copy and never
// touches its input, so undo is "keep the document before", redo is "apply again", and every edit is
// testable without a GUI. Edits that change a panel's outline carry the seams along: boundary positions
// on the changed segments are mapped onto the new ones, so a seam stays on the same piece of edge.
// An edit that cannot be applied (bad index, a seam it would break, a name used twice) throws
// EditRefused with a message in the pattern maker's words; the document is then unchanged.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <variant>

#include "seamster/pattern/document.h"

namespace seamster {

struct EditRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Inserts a panel at `index` (-1 appends). Its name must be new and non-empty.
struct AddPanel {
  Panel panel;
  int index = -1;
};
/// Removes a panel together with the seams and junction points that refer to it.
struct RemovePanel {
  int panel = 0;
};
/// Translates a panel's outline, internal lines and grain line in its 2D plane.
struct MovePanel {
  int panel = 0;
  Vec2 delta = Vec2::Zero();
};
/// Rotates a panel counter-clockwise by `angle_deg` about `pivot`.
struct RotatePanel {
  int panel = 0;
  Vec2 pivot = Vec2::Zero();
  double angle_deg = 0.0;
};
/// Mirrors a panel across the line through `axisPoint` along `axisDirection`. The outline is traced
/// backwards afterwards so it stays counter-clockwise; seam sides keep their piece of edge and sewing order.
struct MirrorPanel {
  int panel = 0;
  Vec2 axisPoint = Vec2::Zero();
  Vec2 axisDirection = Vec2::UnitY();
};
/// Moves one control point. Moving a segment's end also moves the neighbour's start (the loop stays closed).
struct MoveControlPoint {
  int panel = 0;
  int segment = 0;
  int control = 0;
  Vec2 to = Vec2::Zero();
};
/// Splits segment `segment` at curve parameter u ∈ (0, 1) into two segments of the same degree
/// (de Casteljau, so the outline's shape is unchanged).
struct InsertPoint {
  int panel = 0;
  int segment = 0;
  double u = 0.5;
};
/// Removes outline vertex `vertex` (the start of segment `vertex`), joining its two segments into one
/// that keeps the outer end tangents (straight when both were straight). A panel keeps at least 3 sides.
struct DeletePoint {
  int panel = 0;
  int vertex = 0;
};
/// Raises a segment to `degree` (≤ 5) by exact degree elevation, or makes it straight with degree 1.
struct SetSegmentDegree {
  int panel = 0;
  int segment = 0;
  int degree = 1;
};
/// Adds a seam; refused when a side is empty, off its panel, or overlaps another seam's side.
struct AddSeam {
  Seam seam;
};
struct RemoveSeam {
  int seam = 0;
};
/// Reverses side b's sewing direction (a twisted seam becomes straight and vice versa).
struct FlipSeam {
  int seam = 0;
};
struct SetSeamKind {
  int seam = 0;
  SeamKind kind = SeamKind::Sewing;
};
/// Renames a panel (seams and junctions follow), sets its fabric and grain line.
struct SetPanelProperties {
  int panel = 0;
  std::string name;
  std::string fabric;
  std::optional<GrainLine> grain;
};
struct AddInternalLine {
  int panel = 0;
  InternalLine line;
};
struct RemoveInternalLine {
  int panel = 0;
  int line = 0;
};
/// Cuts a V dart into segment `segment`: centred at parameter `u`, `width_mm` wide along the edge,
/// its tip `depth_mm` inside the panel along the inward normal. The two legs become outline segments,
/// joined by a dart seam (leg 1 forward, leg 2 reverse, so the opening's ends meet) and a dart internal
/// line from the opening's middle to the tip marks its centre.
struct AddDart {
  int panel = 0;
  int segment = 0;
  double u = 0.5;
  double width_mm = 30.0;
  double depth_mm = 100.0;
};

using Edit = std::variant<AddPanel, RemovePanel, MovePanel, RotatePanel, MirrorPanel, MoveControlPoint, InsertPoint,
                          DeletePoint, SetSegmentDegree, AddSeam, RemoveSeam, FlipSeam, SetSeamKind,
                          SetPanelProperties, AddInternalLine, RemoveInternalLine, AddDart>;

/// The edited document; throws EditRefused (document untouched) when the edit cannot be applied.
PatternDocument apply(const PatternDocument& doc, const Edit& edit);

/// A short description for the undo history ("Move control point", "Add seam 'side'").
std::string describe(const Edit& edit);

}  // namespace seamster
