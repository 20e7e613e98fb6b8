#include "seamster/sim/fabric_presets.h"

namespace seamster::sim {
namespace {

// Values and their sources are tabulated in docs/fabrics.md; keep the two in step.
Fabric make(const char* name, double gsm, double stretch, double shear, double bend, double damping,
            double thickness, double friction) {
  Fabric f;
  f.name = name;
  f.density_gsm = gsm;
  f.stretch_stiffness = stretch;
  f.shear_stiffness = shear;
  f.bend_stiffness = bend;
  f.damping = damping;
  f.thickness_mm = thickness;
  f.friction = friction;
  return f;
}

}  // namespace

const std::vector<Fabric>& fabricPresets() {
  static const std::vector<Fabric> presets = {
      //   name             g/m²   stretch N/m  shear N/m  bending N·m  damping  mm    friction
      make("cotton-shirting", 120.0, 3000.0, 100.0, 2e-6, 0.02, 0.25, 0.3),
      make("denim", 400.0, 12000.0, 400.0, 3e-5, 0.03, 0.8, 0.4),
      make("silk", 60.0, 1500.0, 40.0, 5e-7, 0.02, 0.12, 0.2),
      make("wool-suiting", 250.0, 4000.0, 90.0, 8e-6, 0.04, 0.5, 0.35),
      make("jersey", 180.0, 400.0, 40.0, 1e-6, 0.05, 0.6, 0.45),
  };
  return presets;
}

std::optional<Fabric> fabricPreset(const std::string& name) {
  for (const Fabric& f : fabricPresets())
    if (f.name == name) return f;
  return std::nullopt;
}

const Fabric& defaultFabric() { return fabricPresets().front(); }

}  // namespace seamster::sim
