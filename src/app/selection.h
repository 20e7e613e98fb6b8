// What the user has selected in the pattern view: a panel, optionally one of its segments or control
// points, or a seam. Indices into the current document; -1 is "none".
#pragma once

namespace seamster::app {

struct Selection {
  int panel = -1;
  int segment = -1;  ///< a segment of `panel`
  int control = -1;  ///< a control point of `segment`
  int seam = -1;
  bool operator==(const Selection&) const = default;
};

}  // namespace seamster::app
