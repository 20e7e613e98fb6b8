#include "seamster/sim/solver.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cloth_model.h"
#include "cloth_state.h"
#include "collider_response.h"
#include "implicit_euler.h"
#include "seam_welds.h"
#include "self_collision.h"
#include "worker_pool.h"
#include "xpbd.h"

namespace seamster::sim {
namespace {

// A step is a blow-up when anything is not finite, a point moves faster than this (m/s; cloth in a sewing
// scene moves centimetres per second) or a structural spring grows past this multiple of its rest length.
constexpr double kBlowUpSpeed = 50.0;
constexpr double kBlowUpStretch = 10.0;
// Frames of draping before the settle test may pass: gravity has only just been switched on.
constexpr int kMinDrapingFrames = 3;
// The thesis's sewing efficiency threshold: mean seam gap below 4 % of its start (§4.6.3).
constexpr double kEfficiencyFraction = 0.04;
// Simulated time between two cloth–cloth proximity passes, s (see SolverState::timeStep).
constexpr double kProximityInterval = 1.0 / 60.0;
// The sewing ramp's clock runs at the pace limitSewingSpeed lets the cloth move, but never slower than this
// (frames of ramp per frame): a few vertices held to the limit (a seam end yanked shut, a swinging sleeve)
// must not stall the stiffening of every other seam (at 0 the GarmentCode shirt left 129 pairs open after
// 240 frames of sewing; docs/solver.md, "Sewing speed").
constexpr double kRampPaceFloor = 0.5;

void validate(const SimSetup& s) {
  const int nv = s.vertexCount();
  auto fail = [](const std::string& what) { throw std::invalid_argument("sim setup: " + what); };
  if (static_cast<int>(s.flat.size()) != nv || static_cast<int>(s.panelOf.size()) != nv)
    fail("positions, flat positions and panel indices differ in count");
  for (int v = 0; v < nv; ++v) {
    if (!s.positions[v].allFinite() || !s.flat[v].allFinite()) fail("vertex " + std::to_string(v) + " is not finite");
    if (s.panelOf[v] < 0 || s.panelOf[v] >= static_cast<int>(s.panelFabrics.size()))
      fail("vertex " + std::to_string(v) + " has no fabric");
  }
  if (s.panelGrain.size() != s.panelFabrics.size()) fail("one grain direction per panel is needed");
  auto inRange = [&](int v) { return v >= 0 && v < nv; };
  for (const Triangle& t : s.triangles)
    if (!inRange(t[0]) || !inRange(t[1]) || !inRange(t[2])) fail("a triangle refers to a missing vertex");
  for (const SeamPairing& seam : s.seams) {
    if (seam.sideA.size() != seam.sideB.size()) fail("seam '" + seam.name + "' has sides of different counts");
    for (size_t i = 0; i < seam.sideA.size(); ++i)
      if (!inRange(seam.sideA[i]) || !inRange(seam.sideB[i])) fail("seam '" + seam.name + "' refers to a missing vertex");
  }
  for (int v : s.pinned)
    if (!inRange(v)) fail("a pinned vertex is missing");
  if (!(s.integrator.frameTime > 0.0) || s.integrator.substeps < 1) fail("frame time and substeps must be positive");
}

}  // namespace

class SolverState {
 public:
  explicit SolverState(SimSetup s)
      : setup(std::move(s)),
        model(buildClothModel(setup)),
        pool(setup.threads),
        welds(setup.vertexCount()),
        selfCollision(setup, model),
        substeps(setup.integrator.substeps) {
    const int nv = setup.vertexCount();
    state.x = setup.positions;
    state.v.assign(static_cast<size_t>(nv), Vec3::Zero());
    pinned.assign(static_cast<size_t>(nv), 0);
    for (int v : setup.pinned) pinned[v] = 1;
    contacts.touching.assign(static_cast<size_t>(nv), 0);
    contacts.normal.assign(static_cast<size_t>(nv), Vec3::UnitY());
    contacts.crease.assign(static_cast<size_t>(nv), Vec3::Zero());
    contacts.pressed.assign(static_cast<size_t>(nv), 0.0);
    if (setup.integrator.kind == IntegratorKind::ImplicitEuler)
      implicit.emplace(model, setup.integrator.iterations, setup.integrator.tolerance);
    else
      xpbd.emplace(model, setup.integrator.iterations);
  }

  SimSetup setup;
  ClothModel model;
  WorkerPool pool;
  ClothState state;
  std::vector<char> pinned;
  ContactSet contacts;
  SeamWelds welds;
  SelfCollision selfCollision;
  std::optional<ImplicitEulerIntegrator> implicit;
  std::optional<XpbdIntegrator> xpbd;
  int substeps;
  int drapingFrames = 0;
  double rampClock = 0.0;  ///< frames of the sewing ramp gone by: fewer than frames while sewing is slowed
  double paceSum = 0.0;    ///< this frame's sum over its steps of the motion limitSewingSpeed kept (1 = all)
  double startGap = 0.0;
  std::vector<Solver::EdgeRest> edges;
  std::vector<char> nearColliders;  ///< this frame's vertices within reach of a collider

  double meanGap() const {
    if (model.seamPairs.empty()) return 0.0;
    double sum = 0.0;
    for (const SeamPair& p : model.seamPairs) sum += (state.x[p.a] - state.x[p.b]).norm();
    return sum / static_cast<double>(model.seamPairs.size());
  }

  bool healthy() const {
    for (int v = 0; v < model.vertexCount(); ++v)
      if (!state.x[v].allFinite() || !state.v[v].allFinite() || state.v[v].norm() > kBlowUpSpeed) return false;
    const SpringSet& sp = model.springs;
    for (int i = 0; i < sp.structuralEnd; ++i)
      if ((state.x[sp.a[i]] - state.x[sp.b[i]]).norm() > kBlowUpStretch * sp.params[i].rest) return false;
    return true;
  }

  // One time step of length h: integrate, collide, snap and weld seams. Cloth–cloth proximity runs after
  // every 1/60 s of simulated time (every step at implicit Euler's default two a frame, every tenth of
  // XPBD's twenty substeps): cloth in a drape moves a few millimetres in that time, about the layer
  // thickness, and the spatial hash is the dearest part of a step. Once a frame let the flare skirt's
  // front and back pass through each other where they flare at the side seams (docs/performance.md).
  void timeStep(double h, const Vec3& gravity, bool proximityPass, bool sewing) {
    const StepInputs in{model, pinned, contacts, gravity, setup.integrator.airDrag, pool};
    const std::vector<double>* filterPressed = nullptr;
    const std::vector<Vec3> start = sewing ? state.x : std::vector<Vec3>{};
    if (implicit) {
      implicit->step(state, in, h);
      filterPressed = &implicit->pressed();
    } else {
      xpbd->step(state, in, h);
    }
    if (sewing) limitSewingSpeed(start, h);
    if (setup.collision.selfCollision && proximityPass) selfCollision.resolve(state, welds, pool);
    respondToColliders(state, model, setup.colliders, setup.collision.skinOffset, h, pinned, filterPressed,
                       xpbd.has_value(), nearColliders, contacts, pool);
    welds.holdZipped(model.seamPairs, state, model.mass, pinned);
    welds.snap(model.seamPairs, state.x, setup.sewing.snapDistance);
    welds.enforce(state, model.mass, pinned);
  }

  // While sewing, panels cross the gaps between them (up to 26 cm on the GarmentCode flare skirt) at up to
  // a metre a second, 15 mm between two proximity passes: far more than the 2 mm thickness that discrete
  // proximity can catch, so side panels tunnelled through each other where they met (166 intersecting
  // pairs by frame 30 on the flare skirt at 10 mm, even at 8 steps a frame). Sewing without gravity has no
  // motion worth keeping, only a closed seam to reach, so no vertex moves more than the thickness per
  // proximity interval; the sewing springs still decide where it goes. The ramp's clock then slows by the
  // same factor (rampClock): springs stiffened faster than the panels may follow only store their pull as
  // stretch, which the slowed panels' lost momentum cannot relieve (XPBD at one sweep a substep: 552 J and
  // 1,112 crossed pairs on the two-panel skirt; docs/solver.md).
  void limitSewingSpeed(const std::vector<Vec3>& start, double h) {
    const double limit = setup.collision.clothThickness / kProximityInterval;
    double fastest = 0.0;
    for (int v = 0; v < model.vertexCount(); ++v) fastest = std::max(fastest, (state.x[v] - start[v]).norm() / h);
    if (!(fastest > limit)) {
      paceSum += 1.0;
      return;
    }
    const double scale = limit / fastest;
    paceSum += scale;
    pool.parallelFor(model.vertexCount(), [&](int begin, int end) {
      for (int v = begin; v < end; ++v) {
        state.x[v] = start[v] + (state.x[v] - start[v]) * scale;
        state.v[v] *= scale;
      }
    });
  }

  FrameMeasures measure(const std::vector<Vec3>& previous) const {
    FrameMeasures m;
    const SpringSet& sp = model.springs;
    for (int i = 0; i < sp.size(); ++i) {
      const double e = springEnergy(sp.params[i], state.x[sp.a[i]], state.x[sp.b[i]]);
      if (i < sp.structuralEnd) m.structuralEnergy += e;
      else if (i < sp.bendingEnd) m.bendingEnergy += e;
      else m.sewingForceMean += sp.params[i].stiffness * std::abs((state.x[sp.a[i]] - state.x[sp.b[i]]).norm() - sp.params[i].rest);
    }
    if (sp.size() > sp.bendingEnd) m.sewingForceMean /= static_cast<double>(sp.size() - sp.bendingEnd);
    for (const SeamPair& p : model.seamPairs) {
      const double gap = (state.x[p.a] - state.x[p.b]).norm();
      m.seamGapMean += gap;
      m.seamGapMax = std::max(m.seamGapMax, gap);
      if (gap > setup.stop.openGap) ++m.openSeamPairs;
    }
    if (!model.seamPairs.empty()) m.seamGapMean /= static_cast<double>(model.seamPairs.size());
    int moving = 0;
    for (int v = 0; v < model.vertexCount(); ++v)
      if ((state.x[v] - previous[v]).norm() > setup.stop.settleMove) ++moving;
    m.movingFraction = model.vertexCount() > 0 ? static_cast<double>(moving) / model.vertexCount() : 0.0;
    return m;
  }

  bool seamsClosed() const {
    for (const SeamPair& p : model.seamPairs)
      if (p.weld ? !welds.welded(p.a, p.b) : (state.x[p.a] - state.x[p.b]).norm() > setup.stop.openGap) return false;
    return true;
  }
};

Solver::Solver(SimSetup setup) {
  validate(setup);
  state_ = std::make_unique<SolverState>(std::move(setup));
  SolverState& s = *state_;
  const PushOut pushed =
      pushOutOfColliders(s.state.x, s.setup.panelOf, s.setup.colliders, s.setup.collision.skinOffset);
  if (pushed.vertices > 0) {
    std::ostringstream msg;
    msg << pushed.vertices << " vertices started inside a collider (deepest " << pushed.maxDepth * 1e3
        << " mm); their panels were moved out before the first step (up to " << pushed.maxPanelMove * 1e3
        << " mm)";
    warnings_.push_back(msg.str());
  }
  if (s.model.skippedSewingEdges > 0)
    warnings_.push_back(std::to_string(s.model.skippedSewingEdges) +
                        " seam edge pairs lie on no boundary triangle and got no sewing springs");
  s.startGap = s.meanGap();
  for (int i = 0; i < s.model.springs.structuralEnd; ++i)
    s.edges.push_back({s.model.springs.a[i], s.model.springs.b[i], s.model.springs.params[i].rest});
  auto first = std::make_shared<SimFrame>();
  first->positions = s.state.x;
  first->phase = s.model.seamPairs.empty() ? SimPhase::Draping : SimPhase::Sewing;
  first->measures = s.measure(s.state.x);
  first->measures.movingFraction = 1.0;
  first->sewingEfficiencySteps = s.startGap <= 0.0 ? 0 : -1;
  frame_ = first;
}

Solver::~Solver() = default;

const SimSetup& Solver::setup() const { return state_->setup; }
const std::vector<Solver::EdgeRest>& Solver::structuralEdges() const { return state_->edges; }

std::vector<int> Solver::weldRoot() const {
  std::vector<int> roots(static_cast<size_t>(state_->setup.vertexCount()));
  for (int v = 0; v < static_cast<int>(roots.size()); ++v) roots[v] = state_->welds.root(v);
  return roots;
}

FramePtr Solver::step() {
  if (finished()) return frame_;
  SolverState& s = *state_;
  const SimFrame& last = *frame_;
  auto next = std::make_shared<SimFrame>(last);
  const bool sewing = last.phase == SimPhase::Sewing;
  const Vec3 gravity = sewing && !s.setup.sewing.gravityWhileSewing ? Vec3::Zero() : s.setup.gravity;
  const double multiple = s.setup.sewing.schedule.stiffnessAt(sewing ? s.rampClock : s.setup.sewing.schedule.rampFrames);
  applySewingStiffness(s.model, multiple, s.setup.sewing.dampingRatio);
  for (const FlatteningSpring& f : s.model.flatteningSprings)
    if (s.welds.welded(f.pairs[0], f.pairs[1]) && s.welds.welded(f.pairs[2], f.pairs[3]))
      s.model.springs.params[f.spring] = {s.model.springs.params[f.spring].rest, f.stiffness, f.damping};

  // Keep the frame's start so a blow-up can be rolled back and retried with half the step (item 6).
  const ClothState saved = s.state;
  const ContactSet savedContacts = s.contacts;
  const SeamWelds savedWelds = s.welds;
  bool ok = false;
  while (!ok) {
    const double h = s.setup.integrator.frameTime / s.substeps;
    ok = true;
    s.paceSum = 0.0;
    long steps = next->steps;
    long efficiency = next->sewingEfficiencySteps;
    nearColliderMask(s.state, s.setup.colliders, s.setup.collision.skinOffset, s.setup.integrator.frameTime,
                     s.nearColliders, s.pool);
    const int proximityEvery = std::max(1, static_cast<int>(kProximityInterval / h + 1e-9));
    for (int k = 0; k < s.substeps; ++k) {
      s.timeStep(h, gravity, (k + 1) % proximityEvery == 0 || k + 1 == s.substeps, sewing);
      ++steps;
      if (efficiency < 0 && s.meanGap() < kEfficiencyFraction * s.startGap) efficiency = steps;
    }
    ok = s.healthy();  // once a frame: a NaN or blow-up inside the frame survives to its end, and it is rolled back
    if (ok) {
      next->steps = steps;
      next->sewingEfficiencySteps = efficiency;
      break;
    }
    s.state = saved;
    s.contacts = savedContacts;
    s.welds = savedWelds;
    next->steps = steps;  // the failed attempt's steps were spent; report them
    if (next->retries >= s.setup.integrator.maxRetries) {
      next->status = SimStatus::Failed;
      warnings_.push_back("frame " + std::to_string(last.frame + 1) + " blew up at every time step down to " +
                          std::to_string(h) + " s; stopped at the last good frame");
      frame_ = next;
      return frame_;
    }
    ++next->retries;
    s.substeps *= 2;
    warnings_.push_back("frame " + std::to_string(last.frame + 1) + " blew up; retried with " +
                        std::to_string(s.substeps) + " steps per frame");
  }

  const SewingSettings& sew = s.setup.sewing;
  if (sewing) s.rampClock += std::max(kRampPaceFloor, s.paceSum / s.substeps);
  if (sewing && sew.zipperRate > 0.0 && s.rampClock >= sew.schedule.rampFrames + sew.zipperAfterFrames) {
    s.welds.tighten(s.model.seamPairs, s.state.x, sew.zipperRate, sew.zipperReach);
  }
  next->frame = last.frame + 1;
  next->time = last.time + s.setup.integrator.frameTime;
  next->measures = s.measure(last.positions);
  next->measures.sewingStiffness = multiple;
  next->positions = s.state.x;
  if (sewing && (s.seamsClosed() || next->frame >= s.setup.sewing.sewingFrameLimit)) {
    if (!s.seamsClosed())
      warnings_.push_back(std::to_string(next->measures.openSeamPairs) + " seam pairs still open after " +
                          std::to_string(next->frame) + " frames of sewing; draping anyway");
    next->phase = SimPhase::Draping;
  } else if (!sewing) {
    ++s.drapingFrames;
    if (s.drapingFrames >= kMinDrapingFrames && next->measures.movingFraction < s.setup.stop.settleFraction)
      next->status = SimStatus::Settled;
  }
  if (next->status == SimStatus::Running && next->frame >= s.setup.stop.maxFrames) {
    next->status = SimStatus::FrameLimit;
    warnings_.push_back("did not settle within " + std::to_string(next->frame) + " frames: " +
                        std::to_string(static_cast<int>(100.0 * next->measures.movingFraction + 0.5)) +
                        " % of vertices still moved more than the settle threshold in the last frame");
  }
  frame_ = next;
  return frame_;
}

FramePtr Solver::run(const std::function<bool(const FramePtr&)>& onFrame) {
  while (!finished()) {
    step();
    if (onFrame && !onFrame(frame_)) break;
  }
  return frame_;
}

const char* toString(SimStatus status) {
  switch (status) {
    case SimStatus::Running: return "running";
    case SimStatus::Settled: return "settled";
    case SimStatus::FrameLimit: return "frame_limit";
    case SimStatus::Failed: return "failed";
  }
  return "failed";
}

const char* toString(SimPhase phase) { return phase == SimPhase::Sewing ? "sewing" : "draping"; }

}  // namespace seamster::sim
