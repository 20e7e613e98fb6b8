// Speed against error (issue #5 item 10): one scene, every method over a sweep of its knobs, each compared
// with a reference run of the same scene (implicit Euler, 16× smaller time step, CG to 1e-9):
//   early_rms_mm / early_max_mm   vertex distance at a fixed early frame, while sewing, before buckling;
//   final_rms_mm                  vertex distance at the last frame (the settled shapes);
//   strain_error                  mean |strain − reference strain| over the structural edges at the end;
//   seam_gap_max_mm               the run's own final seam gap.
// Usage: bench_sim_pareto [PATTERN (relative to patterns/)] [EDGE_MM] [FRAMES] [body|none] > pareto.csv
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "bench_sim_scene.h"
#include "seamster/sim/garment_measures.h"
#include "seamster/sim/solver.h"

namespace {

using namespace seamster;

struct Run {
  std::vector<Vec3> early, final;
  std::vector<double> strain;
  double wall = 0.0, cpu = 0.0, gap = 0.0;
  long steps = 0;
};

Run simulate(sim::SimSetup setup, int frames, int earlyFrame) {
  setup.stop.maxFrames = frames;
  setup.stop.settleFraction = 0.0;  // every run goes the full length, so shapes compare at equal times
  Run r;
  const auto wall0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  sim::Solver solver(setup);
  const sim::FramePtr last = solver.run([&](const sim::FramePtr& f) {
    if (f->frame == earlyFrame) r.early = f->positions;
    return true;
  });
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  r.final = last->positions;
  r.gap = last->measures.seamGapMax;
  r.steps = last->steps;
  for (const auto& e : solver.structuralEdges())
    r.strain.push_back((last->positions[e.a] - last->positions[e.b]).norm() / e.rest - 1.0);
  return r;
}

void distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double& rms, double& max) {
  double sum = 0.0;
  max = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = (a[i] - b[i]).norm();
    sum += d * d;
    max = std::max(max, d);
  }
  rms = std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string pattern = argc > 1 ? argv[1] : "scenes/skirt_two_panel_on_body.json";
  const double edge = argc > 2 ? std::stod(argv[2]) : 30.0;
  const int frames = argc > 3 ? std::stoi(argv[3]) : 150;
  const bool body = argc > 4 ? std::string(argv[4]) != "none" : true;
  const int earlyFrame = 15;
  const sim::SimSetup base = bench::loadScene(pattern, edge, body);
  std::fprintf(stderr, "%s: %d vertices, %d frames, reference running\n", pattern.c_str(), base.vertexCount(), frames);

  sim::SimSetup refSetup = base;
  refSetup.integrator = sim::defaultIntegratorSettings(sim::IntegratorKind::ImplicitEuler);
  refSetup.integrator.substeps = 32;  // 16× the default two steps per frame
  refSetup.integrator.tolerance = 1e-9;
  refSetup.integrator.iterations = 2000;
  const Run ref = simulate(refSetup, frames, earlyFrame);

  std::printf("method,substeps,iterations,tolerance,steps,wall_s,cpu_s,early_rms_mm,early_max_mm,final_rms_mm,"
              "final_max_mm,strain_error,seam_gap_max_mm\n");
  auto report = [&](const char* name, const sim::IntegratorSettings& s, const Run& r) {
    double erms, emax, frms, fmax;
    distance(r.early, ref.early, erms, emax);
    distance(r.final, ref.final, frms, fmax);
    double strainError = 0.0;
    for (size_t i = 0; i < r.strain.size(); ++i) strainError += std::abs(r.strain[i] - ref.strain[i]);
    strainError /= static_cast<double>(std::max<size_t>(1, r.strain.size()));
    std::printf("%s,%d,%d,%g,%ld,%.3f,%.3f,%.4f,%.4f,%.4f,%.4f,%.6f,%.4f\n", name, s.substeps, s.iterations, s.tolerance,
                r.steps, r.wall, r.cpu, erms * 1e3, emax * 1e3, frms * 1e3, fmax * 1e3, strainError, r.gap * 1e3);
    std::fflush(stdout);
  };
  report("reference", refSetup.integrator, ref);
  // The CG cap binds before the tolerance on cloth this stiff (docs/performance.md), so the sweep is over the
  // cap; the tolerance stays at its default.
  for (int substeps : {1, 2, 4})
    for (int iterations : {15, 30, 100}) {
      sim::SimSetup s = base;
      s.integrator = sim::defaultIntegratorSettings(sim::IntegratorKind::ImplicitEuler);
      s.integrator.substeps = substeps;
      s.integrator.iterations = iterations;
      report("implicit-euler", s.integrator, simulate(s, frames, earlyFrame));
    }
  for (int substeps : {5, 10, 20, 40})
    for (int iterations : {1, 2}) {
      sim::SimSetup s = base;
      s.integrator = sim::defaultIntegratorSettings(sim::IntegratorKind::Xpbd);
      s.integrator.substeps = substeps;
      s.integrator.iterations = iterations;
      report("xpbd", s.integrator, simulate(s, frames, earlyFrame));
    }
  return 0;
}
