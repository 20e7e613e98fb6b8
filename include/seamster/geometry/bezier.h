// Bezier curves of degree 1..5 in the plane (thesis §3.3.2): P(u) = Σ C(n,i) u^i (1-u)^(n-i) V_i.
// A straight panel side is a degree-1 curve. Evaluation is by de Casteljau, which is stable for any degree.
#pragma once

#include <utility>
#include <vector>

#include "seamster/core/types.h"

namespace seamster {

inline constexpr int kMaxBezierDegree = 5;

struct Bezier {
  std::vector<Vec2> controls;  ///< degree + 1 control points, first and last on the curve

  int degree() const { return static_cast<int>(controls.size()) - 1; }
  const Vec2& start() const { return controls.front(); }
  const Vec2& end() const { return controls.back(); }
};

/// Point at parameter u ∈ [0, 1].
Vec2 evaluate(const Bezier& curve, double u);
/// First derivative dP/du at u.
Vec2 derivative(const Bezier& curve, double u);
/// Second derivative d²P/du² at u (zero for degree < 2).
Vec2 secondDerivative(const Bezier& curve, double u);
/// de Casteljau split at u: two curves of the same degree that together trace the original.
std::pair<Bezier, Bezier> split(const Bezier& curve, double u);
/// The piece of the curve between parameters u0 < u1, as a curve of the same degree.
Bezier subCurve(const Bezier& curve, double u0, double u1);
/// Same curve, one degree higher (exact degree elevation).
Bezier elevateDegree(const Bezier& curve);
/// The curve traced backwards.
Bezier reversed(const Bezier& curve);

/// Arc length from u0 to u1 by adaptive Gauss–Legendre quadrature of |P'(u)|, to `relTol` relative.
double arcLength(const Bezier& curve, double u0 = 0.0, double u1 = 1.0, double relTol = 1e-9);
/// Parameter u at which the arc length from 0 equals `s` (clamped to [0, length]), by Newton + bisection.
double parameterAtLength(const Bezier& curve, double s, double totalLength);

/// Parameters of `n + 1` points spaced equally by arc length, from u = 0 to u = 1 inclusive (n ≥ 1).
std::vector<double> parametersByArcLength(const Bezier& curve, int n);

/// A polyline that stays within `tolerance` (same units as the controls) of the curve, end points included.
std::vector<Vec2> flatten(const Bezier& curve, double tolerance);

}  // namespace seamster
