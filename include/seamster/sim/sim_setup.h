// Everything the solver needs, by value and in SI units (m, kg, s): the flat panels and their 3D start,
// fabrics, seams, colliders and every knob of the integrators, the sewing schedule and the stopping rule.
// Built from a pattern by garment_setup.h, or by hand in tests.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"
#include "seamster/pattern/document.h"
#include "seamster/pattern/fabric.h"
#include "seamster/sim/collider.h"

namespace seamster::sim {

/// Backward (implicit) Euler after Baraff & Witkin 1998: the accurate reference. XPBD with small steps
/// (Macklin et al. 2019): the fast method.
enum class IntegratorKind { ImplicitEuler, Xpbd };

struct IntegratorSettings {
  IntegratorKind kind = IntegratorKind::ImplicitEuler;
  double frameTime = 1.0 / 30.0;  ///< s; one frame of the series and of the settle test
  int substeps = 2;               ///< time steps per frame (implicit Euler) or XPBD substeps per frame
  int iterations = 100;           ///< CG iteration cap (implicit Euler) or constraint sweeps per substep (XPBD);
                                  ///< 100 keeps tight garments uncrossed, 30 did not (docs/performance.md)
  double tolerance = 1e-7;        ///< CG relative residual (implicit Euler only); looser leaks momentum
                                  ///< into stressed, static cloth (measured: a 40 % seam mismatch drifts at 1e-5)
  double airDrag = 0.2;           ///< 1/s, drag on every mass point's absolute velocity (still air)
  int maxRetries = 6;             ///< halvings of the time step tried after a blow-up before failing
};

/// The two ways to sew compared in the thesis (§4.3 and §4.4.1).
enum class SewingMethod { FiveSpring, ConstraintForce };
enum class RampShape { Linear, Smoothstep, Geometric };

/// How sewing stiffness grows (§4.6.1, §5.4.3): from `start` to `end` over `rampFrames`, as multiples of
/// the seam edge's own structural stiffness. Geometric grows by equal factors per frame, which suits a
/// ratio of several decades; rampFrames 0 means full stiffness at once.
struct SewingSchedule {
  double start = 1e-5;
  double end = 1.0;
  double rampFrames = 45.0;
  RampShape shape = RampShape::Geometric;
  /// The stiffness multiple at a (fractional) frame.
  double stiffnessAt(double frame) const;
};

struct SewingSettings {
  SewingMethod method = SewingMethod::FiveSpring;
  SewingSchedule schedule;
  double dampingRatio = 1.0;     ///< sewing springs are damped hard (§4.6.5): a multiple of critical
  double snapDistance = 1.5e-3;  ///< m; a pair closer than this is snapped together and stays welded
  bool gravityWhileSewing = false;  ///< thesis §4.4.2: sew without gravity, drape once seams are closed
  int sewingFrameLimit = 240;    ///< frames after which gravity comes on even if some pair is still open
  /// The zipper: once the ramp has held full stiffness this many frames, every pair the springs leave open
  /// (closer than zipperReach) gets a gap limit that shrinks by zipperRate per frame until the pair snaps.
  /// Springs alone stall at corners where three or four panels meet, where closing takes more than the
  /// cloth's own stiffness.
  int zipperAfterFrames = 15;
  double zipperRate = 1e-3;   ///< m per frame closed by the zipper; 0 switches it off
  double zipperReach = 0.05;  ///< m; farther pairs are left to the springs (a zipper must not drag cloth across the body)
};

struct CollisionSettings {
  double skinOffset = 3e-3;      ///< m kept between cloth and every collider surface
  bool selfCollision = true;     ///< cloth–cloth proximity between panels that can touch
  double clothThickness = 2e-3;  ///< m kept between two cloth layers
};

struct StopSettings {
  int maxFrames = 600;
  double settleMove = 0.3e-3;    ///< m; a vertex moving more than this in a frame is still moving
  double settleFraction = 0.015; ///< settled when fewer than this fraction of vertices still move
  double openGap = 1e-3;         ///< m; a seam pair farther apart than this counts as open
};

/// One seam in vertex indices: sideA[i] is sewn to sideB[i]; consecutive entries form the edge pairs.
struct SeamPairing {
  std::string name;
  SeamKind kind = SeamKind::Sewing;
  std::vector<int> sideA, sideB;
};

struct SimSetup {
  std::vector<Vec3> positions;      ///< #V start positions, m
  std::vector<Vec2> flat;           ///< #V positions in the flat panels, m (the rest shape)
  std::vector<Triangle> triangles;  ///< #T, counter-clockwise in the flat panels
  std::vector<int> panelOf;         ///< #V panel of each vertex
  std::vector<Fabric> panelFabrics; ///< per panel
  std::vector<Vec2> panelGrain;     ///< per panel, unit warp direction in the flat panel
  std::vector<SeamPairing> seams;
  std::vector<std::vector<int>> junctions;  ///< groups of vertices that become one point (§3.4)
  std::vector<ColliderPtr> colliders;
  std::vector<int> pinned;          ///< vertices held where they start
  /// Pairs of panels that may touch each other; self-collision is tested only between these (and within
  /// a panel when it is listed with itself). Empty with selfCollision on means every pair.
  std::vector<std::pair<int, int>> touchingPanels;
  Vec3 gravity = Vec3(0.0, -9.81, 0.0);

  IntegratorSettings integrator;
  SewingSettings sewing;
  CollisionSettings collision;
  StopSettings stop;
  int threads = 1;  ///< worker threads; the result is bit-identical for any count

  int vertexCount() const { return static_cast<int>(positions.size()); }
};

/// The knobs each method is meant to run with: implicit Euler 2 steps per frame and CG to 1e-7 or 100
/// iterations; XPBD 20 substeps of one sweep each.
IntegratorSettings defaultIntegratorSettings(IntegratorKind kind);

const char* toString(IntegratorKind kind);  ///< "implicit-euler", "xpbd"
const char* toString(SewingMethod method);  ///< "five-spring", "constraint"
std::optional<IntegratorKind> integratorKindFromString(const std::string& s);
std::optional<SewingMethod> sewingMethodFromString(const std::string& s);

}  // namespace seamster::sim
