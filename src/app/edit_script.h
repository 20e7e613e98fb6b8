// A plain-text list of edits, one per line ("move-point 0 2 1 120 610"), for `seamster --apply-edits FILE`:
// the crash-recovery test drives the real executable with it, and it doubles as a way to replay edits.
// Lines are `<verb> <numbers...>`; '#' starts a comment. The verbs and their numbers:
//   move-panel P DX DY        rotate-panel P PX PY DEG      mirror-panel P AX AY DX DY
//   move-point P S C X Y      insert-point P S U            delete-point P V
//   set-degree P S D          add-dart P S U WIDTH DEPTH    remove-panel P
//   flip-seam I               remove-seam I
// (P panel index, S segment, C control point, V vertex, I seam index; lengths in mm, angles in degrees.)
#pragma once

#include <string>
#include <vector>

#include "seamster/pattern/edit.h"

namespace seamster::app {

struct EditScript {
  std::vector<Edit> edits;
  std::string error;  ///< "line 3: ..." when the script cannot be read; then `edits` is empty
};

EditScript parseEditScript(const std::string& text);

}  // namespace seamster::app
