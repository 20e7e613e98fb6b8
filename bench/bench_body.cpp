// Body benchmarks on the GarmentCode average body (mean_all.obj, 47,500 triangles):
//  - BM_DistanceFieldBuild/cell_mm: build time with the grid's error against exact distances 2 mm
//    and 10 mm off the skin (counters err99_2mm_mm, err99_10mm_mm: 99th percentile in mm), nodes and memory;
//  - BM_DistanceQuery, BM_GradientQuery, BM_ExactDistanceQuery: queries per second near the skin;
//  - BM_LoadBody, BM_MeasureBody: import (assimp, checks) and the eight sizes.
// Run: build/bench/bench_body --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>

#include "seamster/body/distance_field.h"
#include "seamster/body/measure.h"
#include "seamster/io/body_import.h"

namespace seamster {
namespace {

const std::filesystem::path kBody = std::filesystem::path(SEAMSTER_SHARED_DATA) / "bodies/garmentcode/mean_all.obj";

const TriMesh* body() {
  static const BodyLoad load = loadBody(kBody);
  return load.body ? &load.body->mesh : nullptr;
}

/// Points `offset` metres off the skin along the vertex normals, every `stride`-th vertex.
std::vector<Vec3> offSkin(const TriMesh& mesh, double offset, int stride) {
  std::vector<Vec3> normals(mesh.vertices.size(), Vec3::Zero());
  for (const Triangle& t : mesh.triangles) {
    const Vec3 n = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    for (int v : t) normals[v] += n;
  }
  std::vector<Vec3> points;
  for (std::size_t v = 0; v < mesh.vertices.size(); v += stride)
    points.push_back(mesh.vertices[v] + offset * normals[v].normalized());
  return points;
}

double percentile99Error(const DistanceField& field, const std::vector<Vec3>& points) {
  std::vector<double> errors;
  for (const Vec3& p : points) errors.push_back(std::abs(field.distance(p) - field.exactDistance(p)));
  std::sort(errors.begin(), errors.end());
  return errors[errors.size() * 99 / 100];
}

bool skipWithoutBody(benchmark::State& state) {
  if (body()) return false;
  state.SkipWithError(("shared body missing: " + kBody.string()).c_str());
  return true;
}

void BM_DistanceFieldBuild(benchmark::State& state) {
  if (skipWithoutBody(state)) return;
  const double cell = state.range(0) * 1e-3;
  DistanceField field;
  for (auto _ : state) {
    field = DistanceField::build(*body(), cell);
    benchmark::DoNotOptimize(field);
  }
  state.counters["nodes"] = field.nodeCounts().prod();
  state.counters["exact_nodes"] = field.exactNodeCount();
  state.counters["MB"] = field.memoryBytes() / 1e6;
  state.counters["err99_2mm_mm"] = 1e3 * percentile99Error(field, offSkin(*body(), 0.002, 5));
  state.counters["err99_10mm_mm"] = 1e3 * percentile99Error(field, offSkin(*body(), 0.010, 5));
}
BENCHMARK(BM_DistanceFieldBuild)->ArgName("cell_mm")->Arg(20)->Arg(10)->Arg(5)->Arg(3)->Unit(benchmark::kMillisecond);

template <class Query>
void queryBenchmark(benchmark::State& state, Query&& query) {
  if (skipWithoutBody(state)) return;
  static const DistanceField field = DistanceField::build(*body());
  const std::vector<Vec3> points = offSkin(*body(), 0.005, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(query(field, points[i]));
    i = (i + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DistanceQuery(benchmark::State& state) {
  queryBenchmark(state, [](const DistanceField& f, const Vec3& p) { return f.distance(p); });
}
BENCHMARK(BM_DistanceQuery);

void BM_GradientQuery(benchmark::State& state) {
  queryBenchmark(state, [](const DistanceField& f, const Vec3& p) { return f.gradient(p); });
}
BENCHMARK(BM_GradientQuery);

void BM_ExactDistanceQuery(benchmark::State& state) {
  queryBenchmark(state, [](const DistanceField& f, const Vec3& p) { return f.exactDistance(p); });
}
BENCHMARK(BM_ExactDistanceQuery);

void BM_LoadBody(benchmark::State& state) {
  if (skipWithoutBody(state)) return;
  for (auto _ : state) benchmark::DoNotOptimize(loadBody(kBody));
}
BENCHMARK(BM_LoadBody)->Unit(benchmark::kMillisecond);

void BM_MeasureBody(benchmark::State& state) {
  if (skipWithoutBody(state)) return;
  for (auto _ : state) {
    Diagnostics diag;
    benchmark::DoNotOptimize(measureBody(*body(), diag));
  }
}
BENCHMARK(BM_MeasureBody)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace seamster

BENCHMARK_MAIN();
