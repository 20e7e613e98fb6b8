// Speed of the solver: the thesis's ten-panel skirt (about 3,700 vertices at 14 mm edges; thesis: 3,748)
// sewn onto the body for 1000 frames of 1/30 s, one thread. The thesis needed 5–30 minutes for 1000 frames.
// The counters say what was made (untimed): strain, self-intersections, how much still moved in the last
// frame, and the height of the highest point, the waist (1.035 m where implicit Euler hangs it).
#include <benchmark/benchmark.h>

#include <algorithm>

#include "bench_sim_scene.h"
#include "seamster/sim/garment_measures.h"
#include "seamster/sim/solver.h"

namespace {

using namespace seamster;

void runSkirt(benchmark::State& state, sim::IntegratorKind kind, bool untilSettled = false) {
  sim::SimSetup setup = bench::loadScene("scenes/skirt_ten_panel.json", 14.0, true);
  setup.integrator = sim::defaultIntegratorSettings(kind);
  setup.integrator.substeps = static_cast<int>(state.range(0));
  if (state.range(1) > 0) setup.integrator.iterations = static_cast<int>(state.range(1));
  setup.stop.maxFrames = 1000;
  if (!untilSettled) setup.stop.settleFraction = 0.0;  // run all 1000 frames
  for (auto _ : state) {
    sim::Solver solver(setup);
    const sim::FramePtr f = solver.run();
    state.PauseTiming();
    // Speed means nothing without the result: a skirt that slid off the body sews "fast" too.
    const sim::GarmentMeasures m = sim::measureGarment(solver, *f);
    double waist = -1e9;
    for (const Vec3& p : f->positions) waist = std::max(waist, p.y());
    state.counters["vertices"] = setup.vertexCount();
    state.counters["frames"] = f->frame;
    state.counters["seam_gap_max_mm"] = m.seamGapMax * 1e3;
    state.counters["strain_p95"] = m.strainP95;
    state.counters["self_intersections"] = m.selfIntersections;
    state.counters["moving_fraction"] = f->measures.movingFraction;
    state.counters["waist_height_m"] = waist;
    state.ResumeTiming();
  }
}

void BM_TenPanelSkirt1000FramesXpbd(benchmark::State& state) {
  runSkirt(state, sim::IntegratorKind::Xpbd);
}
void BM_TenPanelSkirt1000FramesImplicitEuler(benchmark::State& state) {
  runSkirt(state, sim::IntegratorKind::ImplicitEuler);
}

// What a user waits for: the same run stopped by the solver's settle test (at most 1000 frames).
void BM_TenPanelSkirtUntilSettledXpbd(benchmark::State& state) {
  runSkirt(state, sim::IntegratorKind::Xpbd, true);
}
void BM_TenPanelSkirtUntilSettledImplicitEuler(benchmark::State& state) {
  runSkirt(state, sim::IntegratorKind::ImplicitEuler, true);
}

// Arguments: steps (substeps) per frame, then CG iteration cap or XPBD sweeps (0: the method's default).
BENCHMARK(BM_TenPanelSkirt1000FramesXpbd)->Args({40, 0})->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_TenPanelSkirt1000FramesImplicitEuler)->Args({1, 0})->Args({1, 30})->Args({1, 15})->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_TenPanelSkirtUntilSettledXpbd)->Args({40, 0})->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_TenPanelSkirtUntilSettledImplicitEuler)->Args({1, 0})->Args({1, 30})->Args({1, 15})->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
