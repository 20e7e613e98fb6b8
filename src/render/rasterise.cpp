// Triangle scan conversion with a depth buffer: edge functions over each triangle's bounding box in
// sample space, depth from 1/z (linear in screen space under perspective), normals weighted by the
// perspective-correct barycentrics.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "sample_buffer.h"

namespace seamster::render_detail {
namespace {

using Vec3f = Eigen::Vector3f;

/// Area-weighted vertex normals (the unnormalised face normal is twice the area times the unit normal).
std::vector<Vec3> vertexNormals(const TriMesh& mesh) {
  std::vector<Vec3> normals(mesh.vertices.size(), Vec3::Zero());
  for (const Triangle& t : mesh.triangles) {
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    for (int k = 0; k < 3; ++k) normals[t[k]] += n;
  }
  for (Vec3& n : normals) n = n.squaredNorm() > 0 ? n.normalized() : Vec3::Zero();
  return normals;
}

/// A unit vector to 16-bit fixed point, rounded to nearest.
std::array<std::int16_t, 3> packNormal(const Vec3f& n) {
  const auto fixed = [](float c) { return static_cast<std::int16_t>(c * 32767.0f + (c < 0.0f ? -0.5f : 0.5f)); };
  return {fixed(n.x()), fixed(n.y()), fixed(n.z())};
}

/// A vertex in sample space: x right, y down (sample centres at half-integers), z the camera depth.
struct ScreenVertex {
  float x, y, z;
};

}  // namespace

void rasteriseMesh(SampleBuffer& buffer, const Camera& camera, const TriMesh& mesh,
                   const std::vector<std::uint16_t>& triangleMaterial, Faces faces) {
  const float ss = static_cast<float>(buffer.supersampling);
  const std::vector<Vec3> worldNormals = vertexNormals(mesh);
  std::vector<ScreenVertex> screen(mesh.vertices.size());
  std::vector<Vec3f> normals(mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const Vec3 p = camera.project(mesh.vertices[v]);
    screen[v] = {static_cast<float>(p.x()) * ss, static_cast<float>(p.y()) * ss, static_cast<float>(p.z())};
    normals[v] = (camera.worldToCamera * worldNormals[v]).cast<float>();
  }
  const bool perspective = !camera.orthographic;

  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Triangle& tri = mesh.triangles[t];
    std::array<int, 3> idx = tri;
    const ScreenVertex* s[3] = {&screen[idx[0]], &screen[idx[1]], &screen[idx[2]]};
    if (s[0]->z <= 0.0f || s[1]->z <= 0.0f || s[2]->z <= 0.0f) continue;
    float area = (s[1]->x - s[0]->x) * (s[2]->y - s[0]->y) - (s[1]->y - s[0]->y) * (s[2]->x - s[0]->x);
    if (!(std::abs(area) > 1e-9f)) continue;  // edge-on (or NaN): covers no sample centre
    // Screen y points down, so a triangle counter-clockwise from the front has negative area here. Order
    // the corners to positive area; a triangle seen from behind gets its normals turned to the camera.
    const float facing = area < 0.0f ? 1.0f : -1.0f;
    if (facing < 0.0f && faces == Faces::FrontOnly) continue;
    if (area < 0.0f) {
      std::swap(s[1], s[2]);
      std::swap(idx[1], idx[2]);
      area = -area;
    }
    const float minX = std::min({s[0]->x, s[1]->x, s[2]->x}), maxX = std::max({s[0]->x, s[1]->x, s[2]->x});
    const float minY = std::min({s[0]->y, s[1]->y, s[2]->y}), maxY = std::max({s[0]->y, s[1]->y, s[2]->y});
    // Samples i with centre i + 0.5 inside [min, max].
    const int x0 = std::max(0, static_cast<int>(std::ceil(minX - 0.5f)));
    const int x1 = std::min(buffer.width - 1, static_cast<int>(std::floor(maxX - 0.5f)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(minY - 0.5f)));
    const int y1 = std::min(buffer.height - 1, static_cast<int>(std::floor(maxY - 0.5f)));
    if (x0 > x1 || y0 > y1) continue;

    // Where the vertex normals cancel (a fold back on itself), the flat normal facing the camera.
    const Vec3 faceWorld =
        (mesh.vertices[tri[1]] - mesh.vertices[tri[0]]).cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
    const Vec3f faceNormal = facing * (camera.worldToCamera * faceWorld).normalized().cast<float>();
    const Vec3f n0 = facing * normals[idx[0]], n1 = facing * normals[idx[1]], n2 = facing * normals[idx[2]];
    const float invArea = 1.0f / area;
    const float iz0 = 1.0f / s[0]->z, iz1 = 1.0f / s[1]->z, iz2 = 1.0f / s[2]->z;
    const bool wrongSide = facing < 0.0f && triangleMaterial[t] >= kFirstPanel;
    const std::uint16_t material = static_cast<std::uint16_t>(triangleMaterial[t] | (wrongSide ? kReverseSide : 0));
    // Edge function of the edge opposite corner k, so its value over `area` is corner k's barycentric.
    const auto edge = [](const ScreenVertex& a, const ScreenVertex& b, float px, float py) {
      return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
    };
    const float dw0 = -(s[2]->y - s[1]->y), dw1 = -(s[0]->y - s[2]->y), dw2 = -(s[1]->y - s[0]->y);
    for (int y = y0; y <= y1; ++y) {
      const float py = static_cast<float>(y) + 0.5f, px = static_cast<float>(x0) + 0.5f;
      float w0 = edge(*s[1], *s[2], px, py), w1 = edge(*s[2], *s[0], px, py), w2 = edge(*s[0], *s[1], px, py);
      std::size_t at = static_cast<std::size_t>(y) * buffer.width + x0;
      for (int x = x0; x <= x1; ++x, ++at, w0 += dw0, w1 += dw1, w2 += dw2) {
        if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
        const float b0 = w0 * invArea, b1 = w1 * invArea, b2 = w2 * invArea;
        float z, c0 = b0, c1 = b1, c2 = b2;
        if (perspective) {
          const float iz = b0 * iz0 + b1 * iz1 + b2 * iz2;
          z = 1.0f / iz;
          c0 = b0 * iz0 * z, c1 = b1 * iz1 * z, c2 = b2 * iz2 * z;
        } else {
          z = b0 * s[0]->z + b1 * s[1]->z + b2 * s[2]->z;
        }
        if (!(z < buffer.depth[at])) continue;
        Vec3f n = c0 * n0 + c1 * n1 + c2 * n2;
        const float len = n.norm();
        n = len > 1e-6f ? Vec3f(n / len) : faceNormal;
        buffer.depth[at] = z;
        buffer.normal[at] = packNormal(n);
        buffer.material[at] = material;
      }
    }
  }
}

}  // namespace seamster::render_detail
