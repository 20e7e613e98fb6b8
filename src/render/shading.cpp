// Shading the sample buffer and filtering it down to the picture. Lights live in camera space so every
// view is lit the same way, like a photographer's studio that turns with the camera:
//   colour = albedo · (ambient(n) + key · wrap(n·l_key) + fill · wrap(n·l_fill)) + rim · (1 − n·v)³
// with a sky/ground hemisphere ambient, wrapped Lambert terms (soft terminator, as cloth scatters light)
// and a Fresnel-like rim term that brightens silhouettes and fold ridges. A thin darker line marks where
// a surface passes in front of something well behind it (the outline an illustrator draws), the garment's
// wrong side is a shade darker, and a contact shadow grounds the figure. Samples are averaged in linear
// light (box filter over the supersampling grid), then encoded as sRGB.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "sample_buffer.h"
#include "shading.h"

namespace seamster::render_detail {
namespace {

using Vec3f = Eigen::Vector3f;

float srgbToLinear(std::uint8_t c) {
  const float s = static_cast<float>(c) / 255.0f;
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

Vec3f linear(Rgb8 c) { return Vec3f(srgbToLinear(c.r), srgbToLinear(c.g), srgbToLinear(c.b)); }

/// Linear [0, 1] to 8-bit sRGB through a table fine enough (4096 steps) that no output code is skipped.
class SrgbEncoder {
 public:
  SrgbEncoder() {
    for (int i = 0; i < kSteps; ++i) {
      const float l = static_cast<float>(i) / (kSteps - 1);
      const float s = l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
      table_[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(std::clamp(s, 0.0f, 1.0f) * 255.0f));
    }
  }
  std::uint8_t operator()(float l) const {
    const int i = static_cast<int>(std::clamp(l, 0.0f, 1.0f) * (kSteps - 1) + 0.5f);
    return table_[static_cast<std::size_t>(i)];
  }

 private:
  static constexpr int kSteps = 4096;
  std::array<std::uint8_t, kSteps> table_{};
};

// Directions towards the lights, camera space (x right, y up, z into the scene).
// The key comes from well to the side so vertical folds alternate between lit and shaded flanks.
const Vec3f kKeyDirection = Vec3f(-0.72f, 0.55f, -0.45f).normalized();  // upper left, in front
const Vec3f kFillDirection = Vec3f(0.75f, 0.10f, -0.65f).normalized();  // right, low
const Vec3f kKeyColour(0.90f, 0.86f, 0.80f);                            // warm
const Vec3f kFillColour(0.22f, 0.24f, 0.28f);                           // cool
const Vec3f kSkyAmbient(0.26f, 0.27f, 0.29f), kGroundAmbient(0.10f, 0.095f, 0.09f);
constexpr float kRimStrength = 0.22f;
constexpr float kKeyWrap = 0.15f, kFillWrap = 0.5f;
constexpr float kWireDarkening = 0.45f;
constexpr float kWrongSideDarkening = 0.72f;
constexpr float kOutlineDarkening = 0.6f;
/// Depth steps (metres) that count as an outline: any step onto the backdrop, a step of 3 cm onto the
/// same material, 4 mm onto another (a garment edge over the body).
constexpr float kOutlineStep = 0.03f, kOutlineStepOtherMaterial = 0.004f;
constexpr float kShadowStrength = 0.42f;
constexpr double kShadowFalloff = 2.0;  // exp(−2·d²) over the footprint-normalised floor distance d
constexpr double kShadowReach = 1.7;    // exp(−2·1.7²) ≈ 0.003: no visible shadow beyond

float wrapped(float cosine, float wrap) { return std::max(0.0f, (cosine + wrap) / (1.0f + wrap)); }

Vec3f shade(const Vec3f& albedo, const Vec3f& n, const Vec3f& toEye) {
  const float hemisphere = 0.5f + 0.5f * n.y();
  const Vec3f ambient = kGroundAmbient + hemisphere * (kSkyAmbient - kGroundAmbient);
  const Vec3f light = ambient + wrapped(n.dot(kKeyDirection), kKeyWrap) * kKeyColour +
                      wrapped(n.dot(kFillDirection), kFillWrap) * kFillColour;
  const float grazing = 1.0f - std::clamp(n.dot(toEye), 0.0f, 1.0f);
  const float rim = kRimStrength * grazing * grazing * grazing * (0.4f + 0.6f * hemisphere);
  return albedo.cwiseProduct(light) + Vec3f::Constant(rim);
}

class Resolver {
 public:
  Resolver(const SampleBuffer& buffer, const Camera& camera, const RenderOptions& options, const GroundShadow& shadow)
      : buffer_(buffer), camera_(camera), options_(options), shadow_(shadow), seam_(linear(options.seamColour)) {
    std::uint16_t maxMaterial = kBody;
    for (std::uint16_t m : buffer.material) maxMaterial = std::max<std::uint16_t>(maxMaterial, m & kMaterialMask);
    albedo_.assign(static_cast<std::size_t>(maxMaterial) + 1, Vec3f::Zero());
    albedo_[kBody] = linear(options.bodyColour);
    for (std::size_t m = kFirstPanel; m < albedo_.size(); ++m)
      albedo_[m] = linear(panelColour(static_cast<int>(m - kFirstPanel)));
    findShadowPixels();
  }

  Image run() const {
    static const SrgbEncoder encode;
    const int ss = buffer_.supersampling;
    const float perPixel = 1.0f / static_cast<float>(ss * ss);
    Image image(camera_.width, camera_.height);
    for (int y = 0; y < image.height; ++y) {
      const Rgb8 backdrop = backdropAt(y, image.height);
      const Vec3f backdropLinear = linear(backdrop);
      for (int x = 0; x < image.width; ++x) {
        // The viewing ray and the floor shadow vary slowly: once per pixel, not per sample.
        const Vec3f ray = rayDirection(x + 0.5, y + 0.5);
        const float shadow = shadowFactor(x, y, ray);
        const Vec3f floorColour = backdropLinear * shadow;
        Vec3f sum = Vec3f::Zero();
        bool onlyBackdrop = true;
        for (int j = 0; j < ss; ++j)
          for (int i = 0; i < ss; ++i) {
            const int sx = x * ss + i, sy = y * ss + j;
            const std::size_t at = static_cast<std::size_t>(sy) * buffer_.width + sx;
            if (buffer_.material[at] == kBackground && buffer_.overlay[at] == Overlay::None) {
              sum += floorColour;
              continue;
            }
            onlyBackdrop = false;
            sum += sampleColour(sx, sy, at, floorColour, -ray);
          }
        if (onlyBackdrop && shadow == 1.0f)
          image.at(x, y) = backdrop;  // exactly the backdrop colour, so untouched pixels are recognisable
        else
          image.at(x, y) = {encode(sum.x() * perPixel), encode(sum.y() * perPixel), encode(sum.z() * perPixel)};
      }
    }
    return image;
  }

 private:
  Rgb8 backdropAt(int y, int height) const {
    const float t = height > 1 ? static_cast<float>(y) / static_cast<float>(height - 1) : 0.0f;
    const auto mix = [t](std::uint8_t a, std::uint8_t b) {
      return static_cast<std::uint8_t>(std::lround(a + t * (static_cast<float>(b) - a)));
    };
    const Rgb8& top = options_.backgroundTop;
    const Rgb8& bottom = options_.backgroundBottom;
    return {mix(top.r, bottom.r), mix(top.g, bottom.g), mix(top.b, bottom.b)};
  }

  /// Camera-space unit direction of the viewing ray through a point of the picture (pixel coordinates).
  Vec3f rayDirection(double px, double py) const {
    if (camera_.orthographic) return Vec3f(0, 0, 1);
    return Vec3f(static_cast<float>((px - camera_.principal_px.x()) / camera_.focal_px),
                 static_cast<float>(-(py - camera_.principal_px.y()) / camera_.focal_px), 1.0f)
        .normalized();
  }

  /// The pixels where the floor shadow can show: the projection of the floor rectangle beyond which the
  /// shadow's Gaussian is below 1/255 of its strength (3 radii), or every pixel if that rectangle reaches
  /// behind the camera.
  void findShadowPixels() {
    if (!shadow_.enabled || camera_.orthographic) return;
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
    for (int cx : {-1, 1})
      for (int cz : {-1, 1}) {
        const Vec3 corner(shadow_.centre.x() + cx * kShadowReach * shadow_.radii.x(), shadow_.floorY,
                          shadow_.centre.y() + cz * kShadowReach * shadow_.radii.y());
        const Vec3 p = camera_.project(corner);
        if (!(p.z() > 0.0)) {
          shadowPixels_ = {0, camera_.width - 1, 0, camera_.height - 1};
          return;
        }
        minX = std::min(minX, p.x()), maxX = std::max(maxX, p.x()), minY = std::min(minY, p.y()),
        maxY = std::max(maxY, p.y());
      }
    shadowPixels_ = {
        static_cast<int>(std::max(-1.0, std::floor(minX))), static_cast<int>(std::min(1e9, std::ceil(maxX))),
        static_cast<int>(std::max(-1.0, std::floor(minY))), static_cast<int>(std::min(1e9, std::ceil(maxY)))};
  }

  /// 1 where the backdrop is unshaded; less where the pixel's ray meets the floor near the footprint.
  float shadowFactor(int x, int y, const Vec3f& ray) const {
    if (x < shadowPixels_[0] || x > shadowPixels_[1] || y < shadowPixels_[2] || y > shadowPixels_[3]) return 1.0f;
    const Vec3 world = camera_.worldToCamera.transpose() * ray.cast<double>();
    if (world.y() > -1e-6) return 1.0f;
    const Vec3 floor = camera_.eye + ((shadow_.floorY - camera_.eye.y()) / world.y()) * world;
    const double dx = (floor.x() - shadow_.centre.x()) / shadow_.radii.x();
    const double dz = (floor.z() - shadow_.centre.y()) / shadow_.radii.y();
    const double d2 = dx * dx + dz * dz;
    if (d2 >= kShadowReach * kShadowReach) return 1.0f;
    return 1.0f - kShadowStrength * static_cast<float>(std::exp(-kShadowFalloff * d2));
  }

  /// Whether the sample is the near side of a depth step (an outline).
  bool onOutline(int sx, int sy, std::size_t at) const {
    const float depth = buffer_.depth[at];
    const std::uint16_t material = buffer_.material[at] & kMaterialMask;
    constexpr int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& d : kNeighbours) {
      const int nx = sx + d[0], ny = sy + d[1];
      if (nx < 0 || ny < 0 || nx >= buffer_.width || ny >= buffer_.height) continue;
      const std::size_t n = static_cast<std::size_t>(ny) * buffer_.width + nx;
      const float step = buffer_.depth[n] - depth;  // +inf onto the backdrop
      const bool otherMaterial = (buffer_.material[n] & kMaterialMask) != material;
      if (step > kOutlineStep || (otherMaterial && step > kOutlineStepOtherMaterial)) return true;
    }
    return false;
  }

  Vec3f sampleColour(int sx, int sy, std::size_t at, const Vec3f& backdrop, const Vec3f& toEye) const {
    if (buffer_.overlay[at] == Overlay::Seam) return seam_;
    const std::uint16_t material = buffer_.material[at];
    Vec3f colour = backdrop;
    if (material != kBackground) {
      const auto& packed = buffer_.normal[at];
      const Vec3f n = Vec3f(packed[0], packed[1], packed[2]) / 32767.0f;
      colour = shade(albedo_[material & kMaterialMask], n, toEye);
      if (material & kReverseSide) colour *= kWrongSideDarkening;
      if (onOutline(sx, sy, at)) colour *= kOutlineDarkening;
    }
    if (buffer_.overlay[at] == Overlay::Wire) colour *= kWireDarkening;
    return colour;
  }

  const SampleBuffer& buffer_;
  const Camera& camera_;
  const RenderOptions& options_;
  const GroundShadow& shadow_;
  const Vec3f seam_;
  std::vector<Vec3f> albedo_;
  std::array<int, 4> shadowPixels_{0, -1, 0, -1};  ///< min x, max x, min y, max y
};

}  // namespace

Image resolve(const SampleBuffer& buffer, const Camera& camera, const RenderOptions& options,
              const GroundShadow& shadow) {
  return Resolver(buffer, camera, options, shadow).run();
}

}  // namespace seamster::render_detail
