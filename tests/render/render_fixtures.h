// Small scenes with known pictures for the renderer's tests: axis-aligned quads and boxes, a flat
// backdrop so "not background" is exact, and the bounding box of what was drawn.
#pragma once

#include <algorithm>
#include <filesystem>
#include <optional>

#include "seamster/render/render_scene.h"

namespace seamster::test {

/// A quad in the plane z = `z` facing +Z (towards the front camera), x in [x0, x1], y in [y0, y1].
inline void addQuad(TriMesh& mesh, double x0, double x1, double y0, double y1, double z) {
  const int base = mesh.vertexCount();
  mesh.vertices.insert(mesh.vertices.end(), {Vec3(x0, y0, z), Vec3(x1, y0, z), Vec3(x1, y1, z), Vec3(x0, y1, z)});
  mesh.triangles.push_back({base, base + 1, base + 2});
  mesh.triangles.push_back({base, base + 2, base + 3});
}

/// A closed box [lo, hi] with outward counter-clockwise triangles.
inline TriMesh box(const Vec3& lo, const Vec3& hi) {
  TriMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    mesh.triangles.push_back({f[0], f[1], f[2]});
    mesh.triangles.push_back({f[0], f[2], f[3]});
  }
  return mesh;
}

inline RenderOptions flatBackdrop() {
  RenderOptions options;
  options.backgroundTop = options.backgroundBottom = Rgb8{250, 250, 250};
  options.groundShadow = false;
  return options;
}

struct PixelBox {
  int minX = 0, maxX = -1, minY = 0, maxY = -1;
  bool empty() const { return maxX < minX; }
};

/// The pixels that differ from `backdrop`.
inline PixelBox drawnBox(const Image& image, Rgb8 backdrop) {
  PixelBox b{image.width, -1, image.height, -1};
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!(image.at(x, y) == backdrop)) {
        b.minX = std::min(b.minX, x), b.maxX = std::max(b.maxX, x);
        b.minY = std::min(b.minY, y), b.maxY = std::max(b.maxY, y);
      }
  return b;
}

/// The pixels whose centres the projected points' bounding box covers.
inline PixelBox projectedBox(const Camera& camera, const std::vector<Vec3>& points) {
  double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
  for (const Vec3& p : points) {
    const Vec3 q = camera.project(p);
    minX = std::min(minX, q.x()), maxX = std::max(maxX, q.x()), minY = std::min(minY, q.y()),
    maxY = std::max(maxY, q.y());
  }
  return {static_cast<int>(std::floor(minX)), static_cast<int>(std::floor(maxX)), static_cast<int>(std::floor(minY)),
          static_cast<int>(std::floor(maxY))};
}

inline int colourDistanceSq(Rgb8 a, Rgb8 b) {
  const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return dr * dr + dg * dg + db * db;
}

}  // namespace seamster::test
