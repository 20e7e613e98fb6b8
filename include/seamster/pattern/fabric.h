// A fabric's physical parameters as a pattern document stores them (per unit width, SI-ish units that
// fabric testing reports: KES/FAST-style stiffness per metre of fabric).
#pragma once

#include <string>

namespace seamster {

struct Fabric {
  std::string name;
  double density_gsm = 150.0;        ///< areal density, g/m²
  double stretch_stiffness = 2000.0; ///< in-plane tensile stiffness, N/m
  double shear_stiffness = 200.0;    ///< in-plane shear stiffness, N/m
  double bend_stiffness = 1e-5;      ///< bending rigidity, N·m
  double damping = 0.02;             ///< Rayleigh-style spring damping ratio (dimensionless)
  double thickness_mm = 0.3;
  double friction = 0.3;             ///< Coulomb coefficient against body and other cloth

  bool operator==(const Fabric&) const = default;
};

}  // namespace seamster
