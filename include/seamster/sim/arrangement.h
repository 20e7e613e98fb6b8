// Automatic pre-positioning (thesis §3.5, ALGORITHMS.md "Pre-positioning"): panels are bent onto
// arrangement cylinders that bound the torso, each arm and each leg (a flared skirt onto a cone below the
// waist), a few centimetres off the skin, so sewing starts from panels that already wrap the body instead of
// hanging flat in front of it. The cylinders come from the body's landmarks and cross-sections; which panel
// goes where comes from its name, metadata and current placement (the rule is written out in
// docs/solver.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "seamster/body/landmarks.h"
#include "seamster/core/diagnostics.h"
#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"
#include "seamster/pattern/document.h"
#include "seamster/sim/sim_setup.h"

namespace seamster::sim {

enum class BodyPart { Torso, LeftArm, RightArm, LeftLeg, RightLeg };

/// A cylinder around one body part. Points are origin + down·axis + r(cos θ·front + sin θ·side): θ is the
/// azimuth, 0 towards `front`; a panel's 2D +x runs towards growing θ and its +y up the axis, so its
/// right side faces outwards.
struct ArrangementCylinder {
  Vec3 origin = Vec3::Zero();  ///< on the axis at its top: neck base (torso), shoulder (arm), waist (leg)
  Vec3 axis = -Vec3::UnitY();  ///< unit, pointing down the body part
  Vec3 front = Vec3::UnitZ();  ///< unit, perpendicular to the axis: θ = 0
  Vec3 side = Vec3::UnitX();   ///< unit, (−axis) × front: θ = π/2
  double radius = 0.0;         ///< m, largest distance of the part's sections from the axis

  Vec3 at(double azimuth, double down, double r) const;
  /// The azimuth a world direction points to, seen around the axis.
  double azimuthOf(const Vec3& direction) const;
  /// Distance of a point from the axis line.
  double distanceFromAxis(const Vec3& p) const;
};

struct ArrangementCylinders {
  std::array<ArrangementCylinder, 5> parts;  ///< indexed by BodyPart
  double waistDown = 0.0;                    ///< distance down the torso axis from its origin to the waist line, m

  const ArrangementCylinder& operator[](BodyPart p) const { return parts[static_cast<int>(p)]; }
};

/// Cylinders bounding the torso (crotch to armpits), each arm (shoulder to wrist) and each leg (crotch to
/// ankle, its axis carried up to the waist so trouser panels can hang from it). Returns nullopt with an
/// error when a body part has no cross-section where its landmarks say it is.
std::optional<ArrangementCylinders> arrangementCylinders(const TriMesh& body, const BodyLandmarks& landmarks,
                                                         Diagnostics& diag);

/// Where a panel goes: the body part, the azimuth its vertical centre line (or, for a half panel, its
/// centre-front or centre-back edge) faces, and how it hangs.
/// AboveNeck: a hood, standing up from the neck base round the head.
enum class PanelHang { FromNeck, FromWaist, AboveWaist, FromShoulder, AboveNeck };
struct PanelSlot {
  BodyPart part = BodyPart::Torso;
  double azimuth = 0.0;
  PanelHang hang = PanelHang::FromNeck;
  int halfTowards = 0;  ///< torso halves: +1 the panel runs from the centre line towards growing θ, −1 back
  std::string reason;   ///< what decided it ("name", "placement", "document order"), for the report
};

/// The rule of docs/solver.md: body part and side from the panel's name and metadata (sleeve/arm → arm,
/// pant/trouser/leg → leg, front/back/left/right), how it hangs from the garment kind (skirt, trousers,
/// waistband, hood), and otherwise the direction the document already places it in; unplaced, unnamed torso
/// panels are spread evenly around the torso in document order.
std::vector<PanelSlot> choosePanelSlots(const PatternDocument& doc, const SimSetup& setup,
                                        const ArrangementCylinders& cylinders);

struct ArrangeOptions {
  double offset = 0.04;    ///< m between a cylinder and the panels bent onto it (ALGORITHMS.md: a few cm)
  double layerGap = 0.02;  ///< m between overlapping panels hung side by side (every second one further out)
};

/// Bends every panel of `setup` onto its cylinder at radius + offset (positions only; the flat rest shape
/// is untouched) and recomputes the panel pairs that can touch. Panels hung side by side that are wider
/// together than the circumference would overlap (with a warning): skirt-like panels hung from the waist go
/// onto the steepest cone on which they fit side by side (unrolled exactly, so without strain); others stay
/// on the cylinder with every second one a layer gap further out. A panel wider than the circumference by
/// itself overlaps itself, also with a warning.
/// Penetration of the body is left to the solver, which pushes any vertex inside a collider out before the
/// first step, with a warning.
void arrangePanels(SimSetup& setup, const PatternDocument& doc, const ArrangementCylinders& cylinders,
                   const ArrangeOptions& options = {}, Diagnostics* diagnostics = nullptr);

/// True when no panel of the document has a placement (every one at the identity): the document leaves
/// pre-positioning to the program.
bool hasNoPlacement(const PatternDocument& doc);

const char* toString(BodyPart part);  ///< "torso", "left_arm", "right_arm", "left_leg", "right_leg"

}  // namespace seamster::sim
