// Preview rendering speed against antialiasing error: the GarmentCode average body (47.5k triangles) with a
// 15.2k-triangle flared, folded skirt around it, 1000×1400, at 1×1 to 3×3 supersampling. Counters: the mean
// absolute difference (8-bit levels per channel) from a 4×4-supersampled reference of the same view, and the
// number of pixels more than 8 levels off it (the visible jaggies along silhouettes and seams).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "seamster/io/body_import.h"
#include "seamster/render/render_scene.h"

namespace seamster {
namespace {

/// A flared skirt from waist (y = 1.02 m) to hem (0.42 m) in four panels, with 14 folds deepening to the hem.
void addFoldedSkirt(RenderScene& scene) {
  constexpr int around = 200, down = 38;
  for (int j = 0; j <= down; ++j)
    for (int i = 0; i <= around; ++i) {
      const double u = 2.0 * std::numbers::pi * i / around, t = static_cast<double>(j) / down;
      const double r = 0.19 + 0.16 * t + 0.035 * t * std::sin(14.0 * u);
      scene.garment.vertices.emplace_back(1.05 * r * std::sin(u), 1.02 - 0.6 * t, 0.8 * r * std::cos(u) - 0.01);
      scene.garmentPanel.push_back(std::min(3, i * 4 / around));
    }
  for (int j = 0; j < down; ++j)
    for (int i = 0; i < around; ++i) {
      const int a = j * (around + 1) + i, b = a + 1, c = a + around + 1, d = c + 1;
      scene.garment.triangles.push_back({a, c, b});
      scene.garment.triangles.push_back({b, c, d});
    }
  for (int k = 0; k < 4; ++k) {
    std::vector<Vec3> seam;
    for (int j = 0; j <= down; ++j)
      seam.push_back(scene.garment.vertices[static_cast<std::size_t>(j * (around + 1) + k * around / 4)]);
    scene.seamLines.push_back(seam);
  }
}

const RenderScene* dressedBody() {
  static const RenderScene scene = [] {
    RenderScene s;
    const BodyLoad load = loadBody(std::filesystem::path(SEAMSTER_SHARED_DATA) / "bodies/garmentcode/mean_all.obj");
    if (load.body) s.body = load.body->mesh;
    addFoldedSkirt(s);
    return s;
  }();
  return scene.body.vertices.empty() ? nullptr : &scene;
}

struct ImageError {
  double meanAbsolute = 0.0;  ///< 8-bit levels per channel, over the whole picture
  int visiblyOff = 0;         ///< pixels with a channel more than 8 levels from the reference (jaggies)
};

ImageError compare(const Image& a, const Image& b) {
  ImageError e;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int dr = std::abs(a.pixels[i].r - b.pixels[i].r), dg = std::abs(a.pixels[i].g - b.pixels[i].g),
              db = std::abs(a.pixels[i].b - b.pixels[i].b);
    sum += dr + dg + db;
    if (std::max({dr, dg, db}) > 8) ++e.visiblyOff;
  }
  e.meanAbsolute = sum / (3.0 * static_cast<double>(a.pixels.size()));
  return e;
}

void BM_DressedBody(benchmark::State& state) {
  const RenderScene* scene = dressedBody();
  if (!scene) {
    state.SkipWithError("shared body mean_all.obj missing");
    return;
  }
  const View view = static_cast<View>(state.range(1));
  const Camera camera = frameView(view, scenePoints(*scene), 1000, 1400);
  RenderOptions options;
  options.supersampling = static_cast<int>(state.range(0));
  Image image;
  for (auto _ : state) {
    image = renderScene(*scene, camera, options);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  RenderOptions reference = options;
  reference.supersampling = 4;
  const ImageError error = compare(image, renderScene(*scene, camera, reference));
  state.counters["mean_abs_error"] = error.meanAbsolute;
  state.counters["pixels_off_8"] = error.visiblyOff;
  state.counters["triangles"] = scene->body.triangleCount() + scene->garment.triangleCount();
}
BENCHMARK(BM_DressedBody)
    ->ArgNames({"ss", "view"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({3, 0})
    ->Args({2, 3})
    ->Unit(benchmark::kMillisecond);

void BM_BodyAlone(benchmark::State& state) {
  const RenderScene* dressed = dressedBody();
  if (!dressed) {
    state.SkipWithError("shared body mean_all.obj missing");
    return;
  }
  RenderScene scene;
  scene.body = dressed->body;
  const Camera camera = frameView(View::Front, scene.body.vertices, 1000, 1400);
  for (auto _ : state) benchmark::DoNotOptimize(renderScene(scene, camera).pixels.data());
  state.counters["triangles"] = scene.body.triangleCount();
}
BENCHMARK(BM_BodyAlone)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace seamster
BENCHMARK_MAIN();
