// The mass-spring model built once from a SimSetup (thesis §4.2, §4.4.1): a mass at every vertex, structural
// springs on every edge, bending springs across every interior edge, sewing springs per seam edge pair, and
// the seam pairs that close and weld. Stored as flat arrays (the solver's hot data).
#pragma once

#include <array>
#include <vector>

#include "seamster/sim/sim_setup.h"
#include "seamster/sim/spring_kernels.h"

namespace seamster::sim {

/// Springs as parallel arrays, ordered structural, then bending, then sewing.
struct SpringSet {
  std::vector<int> a, b;
  std::vector<SpringParameters> params;
  int structuralEnd = 0;  ///< [0, structuralEnd) structural
  int bendingEnd = 0;     ///< [structuralEnd, bendingEnd) bending, [bendingEnd, size) sewing
  int size() const { return static_cast<int>(a.size()); }
};

/// Two points that a seam brings together; `weld` is false for attaching seams (never merged, §3.4.2).
struct SeamPair {
  int a, b;
  bool weld;
};

/// A five-spring method's fifth spring (p10–p20, across the seam edge). While the seam edge is open it is
/// as stiff as the other sewing springs, to bring the panels together flat and round (§4.4.1); once both
/// of its edge's pairs are welded the panels are one cloth there, and it is what a bending spring across
/// that hinge would be. Left at sewing stiffness it held every sewn seam flat with the strength of a
/// stretch spring, straining tight garments where seams must turn (armholes, shoulders).
struct FlatteningSpring {
  int spring;                 ///< index into SpringSet
  std::array<int, 4> pairs;   ///< p11, p21, p12, p22: the seam edge's two pairs
  double stiffness, damping;  ///< as a bending spring of the merged hinge
};

struct ClothModel {
  std::vector<double> mass;          ///< #V kg, a third of each adjacent flat triangle's mass
  std::vector<double> friction;      ///< #V Coulomb coefficient of the vertex's fabric
  SpringSet springs;
  std::vector<double> sewingBaseStiffness;  ///< per sewing spring, N/m at schedule multiple 1
  std::vector<SeamPair> seamPairs;
  std::vector<FlatteningSpring> flatteningSprings;
  std::vector<std::vector<int>> incident;   ///< #V springs touching each vertex, ascending
  int skippedSewingEdges = 0;        ///< seam edge pairs without a triangle on one side (no five springs)

  int vertexCount() const { return static_cast<int>(mass.size()); }
};

ClothModel buildClothModel(const SimSetup& setup);

/// Sets every sewing spring's stiffness to `multiple` × its base and its damping to the setup's ratio of
/// critical damping for the endpoint masses.
void applySewingStiffness(ClothModel& model, double multiple, double dampingRatio);

}  // namespace seamster::sim
