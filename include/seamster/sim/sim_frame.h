// An immutable snapshot of the simulation after a frame: positions and the per-frame measures of the
// thesis (§4.6): structural and bending energy, average sewing force, seam gap, sewing efficiency.
// Viewers and exporters consume frames; the solver publishes them as shared_ptr<const SimFrame>.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "seamster/core/types.h"

namespace seamster::sim {

enum class SimPhase { Sewing, Draping };
enum class SimStatus { Running, Settled, FrameLimit, Failed };

struct FrameMeasures {
  double structuralEnergy = 0.0;  ///< J, Σ ½ k ΔL² over structural springs
  double bendingEnergy = 0.0;     ///< J, over bending springs
  double sewingForceMean = 0.0;   ///< N, mean |F| over sewing springs (0 once every seam is closed)
  double seamGapMean = 0.0;       ///< m, mean distance between the two points of a seam pair
  double seamGapMax = 0.0;        ///< m
  int openSeamPairs = 0;          ///< pairs farther apart than StopSettings::openGap
  double movingFraction = 1.0;    ///< fraction of vertices that moved more than settleMove this frame
  double sewingStiffness = 0.0;   ///< the schedule's multiple this frame
};

struct SimFrame {
  int frame = 0;     ///< frames completed
  long steps = 0;    ///< time steps (or XPBD substeps) taken in total, retries included
  double time = 0.0; ///< simulated seconds
  SimPhase phase = SimPhase::Sewing;
  SimStatus status = SimStatus::Running;
  std::vector<Vec3> positions;  ///< #V, m
  FrameMeasures measures;
  /// Steps until the mean seam gap first fell below 4 % of its start (§4.6.3), −1 until it has.
  long sewingEfficiencySteps = -1;
  int retries = 0;  ///< time-step halvings after blow-ups so far
};

using FramePtr = std::shared_ptr<const SimFrame>;

const char* toString(SimStatus status);
const char* toString(SimPhase phase);

}  // namespace seamster::sim
