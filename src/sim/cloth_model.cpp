#include "cloth_model.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "seamster/core/units.h"

namespace seamster::sim {
namespace {

struct EdgeInfo {
  int a, b;
  std::vector<int> opposite;  ///< third vertex of each adjacent triangle
  double area = 0.0;          ///< summed flat area of the adjacent triangles, m²
};

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

double flatArea(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 e1 = b - a, e2 = c - a;
  return 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
}

double flatArea(const SimSetup& s, const Triangle& t) { return flatArea(s.flat[t[0]], s.flat[t[1]], s.flat[t[2]]); }

double criticalDamping(double stiffness, double ma, double mb, double ratio) {
  const double reduced = ma * mb / (ma + mb);
  return ratio * 2.0 * std::sqrt(std::max(stiffness, 0.0) * reduced);
}

// Edge stiffness from the fabric's 2D moduli (N/m). For an equilateral mass-spring lattice the 2D Young's
// modulus is E = 2k/√3, i.e. k = E·ΣA/L² with ΣA the two adjacent triangles' area; a woven fabric is stiff
// along warp and weft and soft on the bias, so the modulus is blended by the edge's angle θ to the grain:
// E(θ) = E_stretch cos²2θ + E_shear sin²2θ.
double structuralStiffness(const Fabric& f, const Vec2& grain, const Vec2& edge, double area) {
  const double len2 = edge.squaredNorm();
  const double c = grain.dot(edge) / std::sqrt(len2);  // cos θ
  const double cos2theta = 2.0 * c * c - 1.0;
  const double w = cos2theta * cos2theta;
  return (w * f.stretch_stiffness + (1.0 - w) * f.shear_stiffness) * area / len2;
}

// Bending spring stiffness (N/m) for rigidity B (N·m) across a hinge of length |e| between triangles of
// total area A, spanning a distance d between the opposite vertices. The discrete-shell hinge energy
// 3|e|²B/A·(θ/2)² (Grinspun et al. 2003) and the spring energy ½k(d·θ²/8)² agree at θ = 1 rad when
// k = 96 B|e|²/(A d²): a heuristic, since a spring across the hinge has no first-order bending stiffness.
double bendingStiffness(double rigidity, double hinge, double area, double span) {
  return 96.0 * rigidity * hinge * hinge / (area * span * span);
}

}  // namespace

ClothModel buildClothModel(const SimSetup& s) {
  ClothModel m;
  const int nv = s.vertexCount();
  m.mass.assign(static_cast<size_t>(nv), 0.0);
  m.friction.assign(static_cast<size_t>(nv), 0.0);
  for (int v = 0; v < nv; ++v) m.friction[v] = s.panelFabrics[s.panelOf[v]].friction;

  std::unordered_map<std::uint64_t, int> edgeIndex;
  std::vector<EdgeInfo> edges;
  for (const Triangle& t : s.triangles) {
    const double area = flatArea(s, t);
    const double density = units::gsmToKgPerM2(s.panelFabrics[s.panelOf[t[0]]].density_gsm);
    for (int k = 0; k < 3; ++k) {
      m.mass[t[k]] += density * area / 3.0;
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      auto [it, inserted] = edgeIndex.try_emplace(edgeKey(a, b), static_cast<int>(edges.size()));
      if (inserted) edges.push_back({std::min(a, b), std::max(a, b), {}, 0.0});
      edges[it->second].opposite.push_back(c);
      edges[it->second].area += area;
    }
  }
  // A vertex in no triangle (or only in needle triangles of zero area) still needs a mass to integrate.
  double meanMass = 0.0;
  for (double x : m.mass) meanMass += x;
  meanMass = nv > 0 ? meanMass / nv : 0.0;
  for (double& x : m.mass) x = std::max(x, 1e-3 * meanMass + 1e-12);

  SpringSet& sp = m.springs;
  auto addSpring = [&](int a, int b, double rest, double k, double ratio) {
    sp.a.push_back(a);
    sp.b.push_back(b);
    sp.params.push_back({rest, k, criticalDamping(k, m.mass[a], m.mass[b], ratio)});
  };
  for (const EdgeInfo& e : edges) {
    const int panel = s.panelOf[e.a];
    const Fabric& f = s.panelFabrics[panel];
    const Vec2 d = s.flat[e.b] - s.flat[e.a];
    if (d.norm() <= 0.0) continue;
    addSpring(e.a, e.b, d.norm(), structuralStiffness(f, s.panelGrain[panel], d, e.area), f.damping);
  }
  sp.structuralEnd = sp.size();
  for (const EdgeInfo& e : edges) {
    if (e.opposite.size() != 2) continue;
    const int p = e.opposite[0], q = e.opposite[1];
    const double span = (s.flat[p] - s.flat[q]).norm();
    const double hinge = (s.flat[e.b] - s.flat[e.a]).norm();
    if (span <= 0.0 || hinge <= 0.0 || e.area <= 0.0) continue;
    const Fabric& f = s.panelFabrics[s.panelOf[e.a]];
    addSpring(p, q, span, bendingStiffness(f.bend_stiffness, hinge, e.area, span), f.damping);
  }
  sp.bendingEnd = sp.size();

  // Sewing springs (§4.4.1) or the constraint-force baseline (§4.3), per seam edge pair.
  auto edgeStiffness = [&](int a, int b) {
    const auto it = edgeIndex.find(edgeKey(a, b));
    if (it == edgeIndex.end()) return 0.0;
    const EdgeInfo& e = edges[it->second];
    const int panel = s.panelOf[e.a];
    return structuralStiffness(s.panelFabrics[panel], s.panelGrain[panel], s.flat[e.b] - s.flat[e.a], e.area);
  };
  auto oppositeOf = [&](int a, int b) {
    const auto it = edgeIndex.find(edgeKey(a, b));
    return it == edgeIndex.end() || edges[it->second].opposite.size() != 1 ? -1 : edges[it->second].opposite[0];
  };
  auto addSewing = [&](int a, int b, double rest, double base) {
    if (a == b || base <= 0.0) return false;
    addSpring(a, b, rest, 0.0, 0.0);
    m.sewingBaseStiffness.push_back(base);
    return true;
  };
  for (const SeamPairing& seam : s.seams) {
    const size_t n = std::min(seam.sideA.size(), seam.sideB.size());
    for (size_t i = 0; i < n; ++i) m.seamPairs.push_back({seam.sideA[i], seam.sideB[i], seam.kind != SeamKind::Attaching});
    for (size_t i = 0; i + 1 < n; ++i) {
      const int p11 = seam.sideA[i], p12 = seam.sideA[i + 1], p21 = seam.sideB[i], p22 = seam.sideB[i + 1];
      const double base = 0.5 * (edgeStiffness(p11, p12) + edgeStiffness(p21, p22));
      if (s.sewing.method == SewingMethod::ConstraintForce) {
        addSewing(p11, p21, 0.0, base);
        if (i + 2 == n) addSewing(p12, p22, 0.0, base);
        continue;
      }
      const int p10 = oppositeOf(p11, p12), p20 = oppositeOf(p21, p22);
      if (p10 < 0 || p20 < 0) {
        ++m.skippedSewingEdges;
        continue;
      }
      const auto& f = s.flat;
      addSewing(p10, p21, (f[p10] - f[p11]).norm(), base);
      addSewing(p10, p22, (f[p10] - f[p12]).norm(), base);
      addSewing(p20, p11, (f[p20] - f[p21]).norm(), base);
      addSewing(p20, p12, (f[p20] - f[p22]).norm(), base);
      const double span = unfoldedOppositeDistance(f[p10], f[p11], f[p12], f[p20], f[p21], f[p22]);
      const bool added = addSewing(p10, p20, span, base);
      const double hinge = (f[p12] - f[p11]).norm();
      const double area = flatArea(f[p10], f[p11], f[p12]) + flatArea(f[p20], f[p21], f[p22]);
      if (added && span > 0.0 && hinge > 0.0 && area > 0.0) {
        const Fabric& fabric = s.panelFabrics[s.panelOf[p11]];
        const double k = bendingStiffness(fabric.bend_stiffness, hinge, area, span);
        m.flatteningSprings.push_back({sp.size() - 1, {p11, p21, p12, p22}, k,
                                       criticalDamping(k, m.mass[p10], m.mass[p20], fabric.damping)});
      }
    }
  }
  for (const auto& group : s.junctions)
    for (size_t i = 1; i < group.size(); ++i) m.seamPairs.push_back({group[0], group[i], true});

  m.incident.assign(static_cast<size_t>(nv), {});
  for (int i = 0; i < sp.size(); ++i) {
    m.incident[sp.a[i]].push_back(i);
    m.incident[sp.b[i]].push_back(i);
  }
  return m;
}

void applySewingStiffness(ClothModel& model, double multiple, double dampingRatio) {
  SpringSet& sp = model.springs;
  for (int i = sp.bendingEnd; i < sp.size(); ++i) {
    const double k = multiple * model.sewingBaseStiffness[i - sp.bendingEnd];
    sp.params[i].stiffness = k;
    sp.params[i].damping = criticalDamping(k, model.mass[sp.a[i]], model.mass[sp.b[i]], dampingRatio);
  }
}

}  // namespace seamster::sim
