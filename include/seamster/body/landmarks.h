// Feature points of a standing body found from its shape (thesis §3.2), used to take the
// measurements and later to place panels around the body. All in metres, in the body conventions of
// body/body.h; "left" is the body's own left (+x).
#pragma once

#include <optional>

#include "seamster/core/diagnostics.h"
#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

struct BodyLandmarks {
  double height = 0.0;       ///< top of the head above the floor
  double crotchHeight = 0.0; ///< where the legs join the torso
  double hipHeight = 0.0;    ///< fullest girth between crotch and waist
  double waistHeight = 0.0;  ///< smallest girth between hips and bust
  double bustHeight = 0.0;   ///< fullest girth in the chest band below the armpits
  double neckBaseHeight = 0.0;  ///< where the neck rises out of the shoulder slope

  Vec3 crotch = Vec3::Zero();
  Vec3 neckCentre = Vec3::Zero();  ///< centre of the neck-base section
  Vec3 nape = Vec3::Zero();        ///< cervicale: back of the neck-base section, mid-back
  Vec3 armpitLeft = Vec3::Zero(), armpitRight = Vec3::Zero();
  Vec3 bustPointLeft = Vec3::Zero(), bustPointRight = Vec3::Zero();  ///< most forward points of the bust section
  Vec3 shoulderLeft = Vec3::Zero(), shoulderRight = Vec3::Zero();  ///< shoulder points (acromion)
  Vec3 wristLeft = Vec3::Zero(), wristRight = Vec3::Zero();        ///< centres of the wrist sections
  Vec3 ankleLeft = Vec3::Zero(), ankleRight = Vec3::Zero();        ///< centres of the ankle sections
  Vec3 wristNormalLeft = Vec3::UnitY(), wristNormalRight = Vec3::UnitY();  ///< arm direction at the wrist
};

/// Finds the landmarks of a standing body (legs apart, arms away from the torso: A- or T-pose).
/// Returns nullopt with an error in `diag` when the shape has no legs, arms or neck where a standing
/// body has them.
std::optional<BodyLandmarks> findLandmarks(const TriMesh& body, Diagnostics& diag);

}  // namespace seamster
