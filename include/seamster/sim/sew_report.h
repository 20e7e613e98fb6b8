// What `seamster-cli sew` writes: the JSON run report (mesh size, result, measures, warnings) and the CSV
// series with one row per frame of the thesis's per-step measures (§4.6). Non-finite numbers are written
// as JSON null / empty CSV cells, never as NaN.
#pragma once

#include <string>
#include <vector>

#include "seamster/sim/garment_measures.h"
#include "seamster/sim/sim_frame.h"

namespace seamster::sim {

struct SewReport {
  int vertices = 0, triangles = 0, seamPairs = 0, panels = 0;
  std::string method, sewing;
  int threads = 1;
  SimStatus status = SimStatus::Running;
  int frames = 0;
  long steps = 0;
  double wall_s = 0.0, cpu_s = 0.0;
  GarmentMeasures measures;
  long sewingEfficiencySteps = -1;
  double structuralEnergy = 0.0, bendingEnergy = 0.0;
  std::vector<std::string> warnings;
};

std::string reportJson(const SewReport& report);

std::string seriesCsvHeader();
std::string seriesCsvRow(const SimFrame& frame);

}  // namespace seamster::sim
