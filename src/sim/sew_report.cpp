#include "seamster/sim/sew_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace seamster::sim {
namespace {

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string cell(double x) { return std::isfinite(x) ? number(x) : ""; }

}  // namespace

std::string reportJson(const SewReport& r) {
  const GarmentMeasures& m = r.measures;
  std::ostringstream o;
  o << "{\n  \"mesh\": {\"vertices\": " << r.vertices << ", \"triangles\": " << r.triangles
    << ", \"seam_pairs\": " << r.seamPairs << ", \"panels\": " << r.panels << "},\n"
    << "  \"settings\": {\"method\": " << quoted(r.method) << ", \"sewing\": " << quoted(r.sewing)
    << ", \"threads\": " << r.threads << "},\n"
    << "  \"result\": {\n"
    << "    \"status\": " << quoted(toString(r.status)) << ",\n"
    << "    \"frames\": " << r.frames << ",\n    \"steps\": " << r.steps << ",\n"
    << "    \"wall_s\": " << number(r.wall_s) << ",\n    \"cpu_s\": " << number(r.cpu_s) << ",\n"
    << "    \"seam_gap_max_mm\": " << number(m.seamGapMax * 1e3) << ",\n"
    << "    \"seam_gap_mean_mm\": " << number(m.seamGapMean * 1e3) << ",\n"
    << "    \"open_seam_pairs\": " << m.openSeamPairs << ",\n"
    << "    \"open_seams\": [";
  for (size_t i = 0; i < m.openSeams.size(); ++i) {
    const OpenSeam& seam = m.openSeams[i];
    o << (i ? ",\n      " : "\n      ") << "{\"name\": " << quoted(seam.name) << ", \"open_pairs\": " << seam.openPairs
      << ", \"gap_max_mm\": " << number(seam.gapMax * 1e3) << ", \"widest_at_mm\": [" << number(seam.widestAt.x() * 1e3)
      << ", " << number(seam.widestAt.y() * 1e3) << ", " << number(seam.widestAt.z() * 1e3) << "]}";
  }
  o << (m.openSeams.empty() ? "" : "\n    ") << "],\n"
    << "    \"body_penetrating_vertices\": " << m.penetratingVertices << ",\n"
    << "    \"body_penetration_max_mm\": " << number(m.penetrationMax * 1e3) << ",\n"
    << "    \"self_intersections\": " << m.selfIntersections << ",\n"
    << "    \"strain_mean\": " << number(m.strainMean) << ",\n"
    << "    \"strain_p95\": " << number(m.strainP95) << ",\n"
    << "    \"strain_max\": " << number(m.strainMax) << ",\n"
    << "    \"sewing_efficiency_steps\": " << r.sewingEfficiencySteps << ",\n"
    << "    \"structural_energy_J\": " << number(r.structuralEnergy) << ",\n"
    << "    \"bending_energy_J\": " << number(r.bendingEnergy) << "\n  },\n"
    << "  \"warnings\": [";
  for (size_t i = 0; i < r.warnings.size(); ++i) o << (i ? ", " : "") << quoted(r.warnings[i]);
  o << "]\n}\n";
  return o.str();
}

std::string seriesCsvHeader() {
  return "frame,steps,time_s,phase,structural_energy_J,bending_energy_J,sewing_force_mean_N,seam_gap_mean_mm,"
         "seam_gap_max_mm,open_seam_pairs,moving_fraction,sewing_stiffness,sewing_efficiency_steps\n";
}

std::string seriesCsvRow(const SimFrame& f) {
  const FrameMeasures& m = f.measures;
  std::ostringstream o;
  o << f.frame << ',' << f.steps << ',' << cell(f.time) << ',' << toString(f.phase) << ',' << cell(m.structuralEnergy)
    << ',' << cell(m.bendingEnergy) << ',' << cell(m.sewingForceMean) << ',' << cell(m.seamGapMean * 1e3) << ','
    << cell(m.seamGapMax * 1e3) << ',' << m.openSeamPairs << ',' << cell(m.movingFraction) << ','
    << cell(m.sewingStiffness) << ',' << f.sewingEfficiencySteps << '\n';
  return o.str();
}

}  // namespace seamster::sim
