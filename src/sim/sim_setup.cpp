#include "seamster/sim/sim_setup.h"

#include <algorithm>
#include <cmath>

namespace seamster::sim {

double SewingSchedule::stiffnessAt(double frame) const {
  if (rampFrames <= 0.0 || frame >= rampFrames) return end;
  const double t = std::max(0.0, frame / rampFrames);
  switch (shape) {
    case RampShape::Linear: return start + (end - start) * t;
    case RampShape::Smoothstep: return start + (end - start) * t * t * (3.0 - 2.0 * t);
    case RampShape::Geometric:
      if (start > 0.0 && end > 0.0) return start * std::pow(end / start, t);
      return start + (end - start) * t;
  }
  return end;
}

IntegratorSettings defaultIntegratorSettings(IntegratorKind kind) {
  IntegratorSettings s;
  s.kind = kind;
  if (kind == IntegratorKind::Xpbd) {
    s.substeps = 20;
    s.iterations = 1;
  }
  return s;
}

const char* toString(IntegratorKind kind) {
  return kind == IntegratorKind::ImplicitEuler ? "implicit-euler" : "xpbd";
}

const char* toString(SewingMethod method) {
  return method == SewingMethod::FiveSpring ? "five-spring" : "constraint";
}

std::optional<IntegratorKind> integratorKindFromString(const std::string& s) {
  if (s == "implicit-euler") return IntegratorKind::ImplicitEuler;
  if (s == "xpbd") return IntegratorKind::Xpbd;
  return std::nullopt;
}

std::optional<SewingMethod> sewingMethodFromString(const std::string& s) {
  if (s == "five-spring") return SewingMethod::FiveSpring;
  if (s == "constraint") return SewingMethod::ConstraintForce;
  return std::nullopt;
}

}  // namespace seamster::sim
