// The render pipeline: visibility into a supersampled G-buffer (body, then garment), overlay lines, then
// one shading pass that filters the samples down to pixels.
#include "seamster/render/render_scene.h"

#include <algorithm>
#include <unordered_set>

#include "sample_buffer.h"
#include "shading.h"

namespace seamster {
namespace {

using namespace render_detail;

std::uint16_t panelMaterial(int panel) {
  return static_cast<std::uint16_t>(kFirstPanel + std::clamp(panel, 0, kMaterialMask - kFirstPanel));
}

/// Each triangle's material: the body's, or the panel of its first corner (a garment triangle lies in one panel).
std::vector<std::uint16_t> garmentMaterials(const RenderScene& scene) {
  std::vector<std::uint16_t> materials(scene.garment.triangles.size(), panelMaterial(0));
  for (std::size_t t = 0; t < materials.size(); ++t) {
    const int v = scene.garment.triangles[t][0];
    if (v >= 0 && static_cast<std::size_t>(v) < scene.garmentPanel.size())
      materials[t] = panelMaterial(scene.garmentPanel[v]);
  }
  return materials;
}

/// Every edge of the mesh once, as two-point polylines.
void drawWireframe(SampleBuffer& buffer, const Camera& camera, const TriMesh& mesh, double width, double tolerance) {
  std::unordered_set<std::uint64_t> seen;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      if (!seen.insert((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b)).second) continue;
      drawPolyline(buffer, camera, {mesh.vertices[a], mesh.vertices[b]}, width, tolerance, Overlay::Wire);
    }
}

/// The contact shadow under the figure: the footprint of the body's lowest 3 cm (the soles), or the
/// garment's when there is no body, widened so the shadow fades out around the feet.
GroundShadow groundShadow(const RenderScene& scene) {
  const std::vector<Vec3>& points = scene.body.vertices.empty() ? scene.garment.vertices : scene.body.vertices;
  GroundShadow shadow;
  if (points.empty()) return shadow;
  double floorY = points.front().y();
  for (const Vec3& p : points) floorY = std::min(floorY, p.y());
  Vec2 lo = Vec2::Constant(1e300), hi = -lo;
  for (const Vec3& p : points)
    if (p.y() < floorY + 0.03) {
      lo = lo.cwiseMin(Vec2(p.x(), p.z()));
      hi = hi.cwiseMax(Vec2(p.x(), p.z()));
    }
  shadow.enabled = true;
  shadow.floorY = floorY;
  shadow.centre = 0.5 * (lo + hi);
  shadow.radii = 0.5 * (hi - lo) + Vec2::Constant(0.08);
  return shadow;
}

bool validIndices(const TriMesh& mesh) {
  return std::all_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const Triangle& t) {
    return std::all_of(t.begin(), t.end(), [&](int v) { return v >= 0 && v < mesh.vertexCount(); });
  });
}

}  // namespace

std::vector<Vec3> scenePoints(const RenderScene& scene) {
  std::vector<Vec3> points = scene.body.vertices;
  points.insert(points.end(), scene.garment.vertices.begin(), scene.garment.vertices.end());
  return points;
}

Image renderScene(const RenderScene& scene, const Camera& camera, const RenderOptions& options) {
  if (camera.width <= 0 || camera.height <= 0) return {};
  const int ss = std::clamp(options.supersampling, 1, 4);
  SampleBuffer buffer(camera.width * ss, camera.height * ss, ss);
  if (validIndices(scene.body))
    rasteriseMesh(buffer, camera, scene.body, std::vector<std::uint16_t>(scene.body.triangles.size(), kBody),
                  Faces::FrontOnly);
  const bool garmentValid = validIndices(scene.garment);
  if (garmentValid) rasteriseMesh(buffer, camera, scene.garment, garmentMaterials(scene), Faces::BothSides);

  const double tolerance = options.seamDepthTolerance_m;
  if (options.wireframe && garmentValid)
    drawWireframe(buffer, camera, scene.garment, options.wireWidth_px * ss, tolerance);
  for (const std::vector<Vec3>& line : scene.seamLines)
    drawPolyline(buffer, camera, line, options.seamWidth_px * ss, tolerance, Overlay::Seam);
  GroundShadow shadow;
  if (options.groundShadow) shadow = groundShadow(scene);
  return resolve(buffer, camera, options, shadow);
}

}  // namespace seamster
