// Speed of cloth–cloth self-collision (src/sim/self_collision.cpp): resolve(), vertex–triangle then
// edge–edge proximity. One pass on a stored state, with a fresh SelfCollision every call, so the candidate
// lists are built (argument 0), or with one SelfCollision for all calls, so the lists are kept (argument 1:
// the state has not moved; the least a pass costs), on (a) the ten-panel skirt at 14 mm edges after 150
// frames of XPBD sewing on the mannequin (40 substeps, as `seamster-cli sew --method xpbd --substeps 40`)
// and (b) two 40 × 40 sheets of 1 cm squares 1 mm apart, turned 30° against each other: every vertex and
// most crossing edges are closer than the 2 mm thickness, so the narrow phase and the response dominate.
// And (c) passes as the solver runs them, keeping the lists between passes: one on each of the skirt's
// frames 150–159, or 700–709 (when it moves slowly, settling), in turn, each 1/30 s after the last (twice
// the solver's interval between passes). One thread; the state is restored (untimed) before every call.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <vector>

#include "bench_sim_scene.h"
#include "cloth_model.h"
#include "cloth_state.h"
#include "seam_welds.h"
#include "seamster/sim/fabric_presets.h"
#include "seamster/sim/solver.h"
#include "self_collision.h"

namespace {

using namespace seamster;

struct StoredState {
  sim::SimSetup setup;
  sim::ClothState state;  ///< positions, and velocities over the last frame
};

// The skirt's states after frames first … first + count − 1 of XPBD sewing.
std::vector<StoredState> skirtFrames(int first, int count) {
  StoredState s{bench::loadScene("scenes/skirt_ten_panel.json", 14.0, true), {}};
  s.setup.integrator = sim::defaultIntegratorSettings(sim::IntegratorKind::Xpbd);
  s.setup.integrator.substeps = 40;
  s.setup.stop.maxFrames = first + count - 1;
  s.setup.stop.settleFraction = 0.0;
  sim::Solver solver(s.setup);
  std::vector<StoredState> frames;
  while (!solver.finished()) {
    const std::vector<Vec3> previous = solver.frame()->positions;
    solver.step();
    if (solver.frame()->frame < first) continue;
    s.state.x = solver.frame()->positions;
    s.state.v.clear();
    for (size_t v = 0; v < previous.size(); ++v)
      s.state.v.push_back((s.state.x[v] - previous[v]) / s.setup.integrator.frameTime);
    frames.push_back(s);
  }
  return frames;
}

// An n × n grid of `spacing` squares in the plane y = 0, centred on the origin, one panel.
void addSheet(sim::SimSetup& s, int n, double spacing, const Eigen::Isometry3d& place) {
  const int first = s.vertexCount(), panel = static_cast<int>(s.panelFabrics.size());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const Vec2 p((i - 0.5 * n) * spacing, (j - 0.5 * n) * spacing);
      s.flat.push_back(p);
      s.positions.push_back(place * Vec3(p.x(), 0.0, -p.y()));
      s.panelOf.push_back(panel);
    }
  const auto id = [&](int i, int j) { return first + j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  s.panelFabrics.push_back(sim::defaultFabric());
  s.panelGrain.emplace_back(0.0, 1.0);
}

StoredState twoOverlappingSheets() {
  StoredState s;
  addSheet(s.setup, 40, 0.01, Eigen::Isometry3d::Identity());
  Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
  turned.translate(Vec3(0.0, 1e-3, 0.0)).rotate(Eigen::AngleAxisd(M_PI / 6.0, Vec3::UnitY()));
  addSheet(s.setup, 40, 0.01, turned);
  s.setup.touchingPanels = {{0, 0}, {0, 1}, {1, 1}};
  s.state.x = s.setup.positions;
  s.state.v.assign(s.state.x.size(), Vec3(0.0, 0.0, 0.0));
  for (size_t v = s.state.x.size() / 2; v < s.state.x.size(); ++v) s.state.v[v] = Vec3(0.0, -0.05, 0.0);  // closing
  return s;
}

// keepLists 0: a fresh SelfCollision every call, so the candidate lists are built; 1: one for all calls,
// so every call after the first keeps the lists (the state has not moved): the least a pass costs.
void timeResolve(benchmark::State& st, const StoredState& scene) {
  const bool keepLists = st.range(0) != 0;
  const sim::ClothModel model = sim::buildClothModel(scene.setup);
  std::optional<sim::SelfCollision> collision(std::in_place, scene.setup, model);
  sim::SeamWelds welds(model.vertexCount());
  welds.snap(model.seamPairs, scene.state.x, scene.setup.sewing.snapDistance);
  sim::WorkerPool pool(1);
  sim::ClothState state;
  int pushed = 0;
  for (auto _ : st) {
    st.PauseTiming();
    if (!keepLists) collision.emplace(scene.setup, model);
    state = scene.state;
    st.ResumeTiming();
    pushed = collision->resolve(state, welds, pool);
  }
  st.counters["vertices"] = model.vertexCount();
  st.counters["pushed"] = pushed;
  const sim::SelfCollision::Counts& counts = collision->counts();
  st.counters["vt_listed"] = static_cast<double>(counts.vertexTriangleCandidates) / static_cast<double>(counts.passes);
  st.counters["ee_listed"] = static_cast<double>(counts.edgeEdgeCandidates) / static_cast<double>(counts.passes);
}

void BM_SelfCollisionTenPanelSkirt(benchmark::State& st) {
  static const StoredState scene = skirtFrames(150, 1).front();
  timeResolve(st, scene);
}

void timeFrames(benchmark::State& st, const std::vector<StoredState>& frames) {
  const sim::SimSetup& setup = frames.front().setup;
  const sim::ClothModel model = sim::buildClothModel(setup);
  sim::SeamWelds welds(model.vertexCount());
  welds.snap(model.seamPairs, frames.front().state.x, setup.sewing.snapDistance);
  sim::WorkerPool pool(1);
  sim::ClothState state;
  sim::SelfCollision::Counts counts;
  for (auto _ : st) {
    st.PauseTiming();
    sim::SelfCollision collision(setup, model);
    for (const StoredState& frame : frames) {
      state = frame.state;
      st.ResumeTiming();
      collision.resolve(state, welds, pool);
      st.PauseTiming();
    }
    counts = collision.counts();
    st.ResumeTiming();
  }
  const double passes = static_cast<double>(counts.passes);
  st.counters["passes"] = passes;
  st.counters["vt_builds"] = static_cast<double>(counts.vertexTriangleBuilds);
  st.counters["ee_builds"] = static_cast<double>(counts.edgeEdgeBuilds);
  st.counters["vt_listed_per_pass"] = static_cast<double>(counts.vertexTriangleCandidates) / passes;
  st.counters["ee_listed_per_pass"] = static_cast<double>(counts.edgeEdgeCandidates) / passes;
}

void BM_SelfCollisionTwoOverlappingSheets(benchmark::State& st) {
  static const StoredState scene = twoOverlappingSheets();
  timeResolve(st, scene);
}

void BM_SelfCollisionTenPanelSkirtFrames150To159(benchmark::State& st) {
  static const std::vector<StoredState> frames = skirtFrames(150, 10);
  timeFrames(st, frames);
}

void BM_SelfCollisionTenPanelSkirtFrames700To709(benchmark::State& st) {
  static const std::vector<StoredState> frames = skirtFrames(700, 10);
  timeFrames(st, frames);
}

BENCHMARK(BM_SelfCollisionTenPanelSkirt)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfCollisionTwoOverlappingSheets)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfCollisionTenPanelSkirtFrames150To159)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelfCollisionTenPanelSkirtFrames700To709)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
