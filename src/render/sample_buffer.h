// The supersampled frame the renderer draws into before shading (a G-buffer): per sample the depth, the
// camera-space normal and what was hit, so each sample is shaded exactly once, after visibility is known.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "seamster/mesh/tri_mesh.h"
#include "seamster/render/camera.h"

namespace seamster::render_detail {

/// What a sample shows: nothing, the body, or garment panel p (kFirstPanel + p), with kReverseSide set
/// where the camera sees the garment's wrong side (the inside of a skirt through its waist).
inline constexpr std::uint16_t kBackground = 0;
inline constexpr std::uint16_t kBody = 1;
inline constexpr std::uint16_t kFirstPanel = 2;
inline constexpr std::uint16_t kReverseSide = 0x8000;
inline constexpr std::uint16_t kMaterialMask = 0x7FFF;

/// Lines drawn over the surface at a sample; a seam wins over a wireframe edge.
enum class Overlay : std::uint8_t { None = 0, Wire = 1, Seam = 2 };

struct SampleBuffer {
  int width = 0, height = 0;  ///< samples: picture size times the supersampling factor
  int supersampling = 1;
  std::vector<float> depth;  ///< metres along the camera's forward axis; +inf empty
  /// Unit camera-space normal · 32767, facing the camera; left unset (never read) where material is the
  /// backdrop, so the memory of empty samples is never touched.
  std::unique_ptr<std::array<std::int16_t, 3>[]> normal;
  std::vector<std::uint16_t> material;
  std::vector<Overlay> overlay;

  SampleBuffer(int w, int h, int ss)
      : width(w),
        height(h),
        supersampling(ss),
        depth(static_cast<std::size_t>(w) * h, kEmpty),
        normal(new std::array<std::int16_t, 3>[depth.size()]),
        material(depth.size(), kBackground),
        overlay(depth.size(), Overlay::None) {}

  static constexpr float kEmpty = std::numeric_limits<float>::infinity();
};

/// Which triangles seen from behind are drawn: all (cloth has two sides), or none (a closed surface
/// with outward triangles, whose back faces are always hidden by its front faces).
enum class Faces { BothSides, FrontOnly };

/// Draws `mesh` with depth test; triangle t gets material triangleMaterial[t]. Normals are the mesh's
/// area-weighted vertex normals, interpolated perspective-correctly and turned towards the camera on
/// triangles seen from behind.
void rasteriseMesh(SampleBuffer& buffer, const Camera& camera, const TriMesh& mesh,
                   const std::vector<std::uint16_t>& triangleMaterial, Faces faces);

/// Draws a polyline `width_samples` wide as `kind` wherever it is not behind the surface by more than
/// `depthTolerance_m`. Segments with an end at or behind the camera plane are skipped.
void drawPolyline(SampleBuffer& buffer, const Camera& camera, const std::vector<Vec3>& points, double width_samples,
                  double depthTolerance_m, Overlay kind);

}  // namespace seamster::render_detail
