// The preview camera: the four views a designer shows (front, side, back, three-quarter), framed so
// the body and garment fill the picture, with a mild perspective or an orthographic projection.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "seamster/core/types.h"

namespace seamster {

/// Views around a body standing Y up and facing +Z (body/body.h): front looks along −Z, side looks
/// along −X (from the body's left, +X), back looks along +Z, three-quarter halfway between front and side.
enum class View { Front, Side, Back, ThreeQuarter };

std::optional<View> parseView(std::string_view name);  ///< "front", "side", "back", "three-quarter"
std::string_view toString(View view);

/// A pinhole (or orthographic) camera. Camera coordinates: x right, y up, z forward into the scene.
struct Camera {
  Vec3 eye = Vec3::Zero();
  Mat3 worldToCamera = Mat3::Identity();  ///< rows: right, up, forward (unit, world coordinates)
  bool orthographic = false;
  double focal_px = 1.0;             ///< pixels per unit of x/z (perspective) or per metre (orthographic)
  Vec2 principal_px = Vec2::Zero();  ///< where the optical axis meets the picture, pixels
  int width = 0, height = 0;         ///< picture size, pixels

  /// (pixel x to the right, pixel y downwards, depth along the forward axis in metres) of a world point;
  /// pixel centres are at half-integers, so the top-left pixel covers [0, 1)².
  Vec3 project(const Vec3& world) const;
  Vec3 forward() const { return worldToCamera.row(2).transpose(); }
};

struct Framing {
  bool orthographic = false;
  /// Perspective strength: the camera stands where the scene's bounding sphere fills this vertical angle,
  /// so ~20° looks like a portrait lens (little distortion) and larger angles exaggerate depth.
  double fieldOfView_deg = 20.0;
  double margin = 0.05;  ///< free border on the tighter side, as a fraction of the picture size
};

/// The camera for `view` at eye height of the points' bounding-box centre, with focal length and
/// principal point chosen so the projection of every point fits the picture exactly (within the margin)
/// and is centred. `points` must not be empty; width and height must be positive.
Camera frameView(View view, const std::vector<Vec3>& points, int width, int height, const Framing& framing = {});

}  // namespace seamster
