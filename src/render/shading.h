// Shading a filled sample buffer into the final picture (see shading.cpp for the light model).
#pragma once

#include "sample_buffer.h"
#include "seamster/render/image.h"
#include "seamster/render/render_scene.h"

namespace seamster::render_detail {

/// A soft contact shadow on the floor plane y = floorY: an elliptical footprint (world x, z) that darkens
/// the backdrop where the viewing ray meets the floor, so the figure stands instead of floating.
struct GroundShadow {
  bool enabled = false;
  double floorY = 0.0;
  Vec2 centre = Vec2::Zero();  ///< world (x, z)
  Vec2 radii = Vec2::Ones();   ///< world half-extents (x, z), metres
};

/// Shades every sample once and box-filters each supersampling block into one sRGB pixel.
Image resolve(const SampleBuffer& buffer, const Camera& camera, const RenderOptions& options,
              const GroundShadow& shadow);

}  // namespace seamster::render_detail
