// Meshing speed against quality: a 1 m² square panel at 5 mm (~46k vertices) with 0, 5 and 10 Lloyd passes,
// and the shipped examples at 10 mm. Counters: vertices, Q (mean quality) and the smallest angle.
#include <benchmark/benchmark.h>

#include <string>

#include "seamster/io/pattern_json.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_quality.h"

namespace seamster {
namespace {

PatternDocument squareMetre() {
  PatternDocument doc;
  Fabric f;
  f.name = "cotton";
  doc.fabrics.push_back(f);
  Panel p;
  p.name = "square";
  p.fabric = "cotton";
  const Vec2 c[] = {{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}};
  for (int i = 0; i < 4; ++i) p.outline.push_back(Bezier{{c[i], c[(i + 1) % 4]}});
  doc.panels.push_back(p);
  return doc;
}

void report(benchmark::State& state, const GarmentMesh& mesh) {
  const MeshQuality q = meshQuality(mesh.points, mesh.triangles);
  state.counters["vertices"] = mesh.vertexCount();
  state.counters["Q"] = q.mean;
  state.counters["min_angle_deg"] = q.minAngle_deg;
}

void BM_SquareMetre(benchmark::State& state) {
  const PatternDocument doc = squareMetre();
  MeshOptions options;
  options.edgeLength_mm = static_cast<double>(state.range(0));
  options.relaxIterations = static_cast<int>(state.range(1));
  GarmentMesh mesh;
  for (auto _ : state) {
    mesh = meshPattern(doc, options);
    benchmark::DoNotOptimize(mesh.points.data());
  }
  report(state, mesh);
}
BENCHMARK(BM_SquareMetre)->ArgsProduct({{5, 10}, {0, 2, 5, 10}})->Unit(benchmark::kMillisecond);

void BM_Example(benchmark::State& state, const std::string& file) {
  const PatternDocument doc = *loadPattern(std::string(SEAMSTER_PATTERNS) + "/" + file).document;
  GarmentMesh mesh;
  for (auto _ : state) {
    mesh = meshPattern(doc);
    benchmark::DoNotOptimize(mesh.points.data());
  }
  report(state, mesh);
}
BENCHMARK_CAPTURE(BM_Example, skirt_10mm, std::string("skirt_two_panel.json"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Example, bodice_10mm, std::string("bodice_dart.json"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace seamster

BENCHMARK_MAIN();
