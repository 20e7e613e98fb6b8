// seamster-cli mesh PATTERN.json: triangulate every panel, resolve the seams, optionally smooth, subdivide and
// export, and report the quality and seam figures (docs/meshing.md).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "args.h"
#include "commands.h"
#include "seamster/io/garment_export.h"
#include "seamster/mesh/edge_flips.h"
#include "seamster/io/garmentcode.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_report.h"
#include "seamster/mesh/smoothing.h"
#include "seamster/mesh/subdivision.h"

namespace seamster::cli {
namespace {

// The report as JSON; nlohmann writes non-finite numbers as null, so no NaN reaches a file.
std::string reportJson(const MeshReport& r, const MeshOptions& o, const std::string& subdivision) {
  nlohmann::json j;
  j["options"] = {{"edge_length_mm", o.edgeLength_mm}, {"min_angle_deg", o.minAngle_deg},
                  {"relax", o.relaxIterations},         {"smooth", o.smoothIterations},
                  {"lambda", o.smoothLambda},           {"subdivide", nullptr}};
  if (!subdivision.empty()) j["options"]["subdivide"] = subdivision;
  j["panels"] = nlohmann::json::array();
  for (const PanelReport& p : r.panels)
    j["panels"].push_back({{"name", p.name},
                           {"vertices", p.vertices},
                           {"triangles", p.triangles},
                           {"quality_mean", p.quality.mean},
                           {"quality_min", p.quality.min},
                           {"min_angle_deg", p.quality.minAngle_deg}});
  j["seams"] = nlohmann::json::array();
  for (const SeamReport& m : r.seams)
    j["seams"].push_back({{"name", m.name},
                          {"kind", toString(m.kind)},
                          {"length_a_mm", m.lengthA_mm},
                          {"length_b_mm", m.lengthB_mm},
                          {"mismatch_pct", m.mismatch_pct},
                          {"vertices_a", m.verticesA},
                          {"vertices_b", m.verticesB}});
  j["totals"] = {{"vertices", r.vertices}, {"triangles", r.triangles}, {"seam_pairs", r.seamPairs},
                 {"junctions", r.junctions}};
  return j.dump(2) + "\n";
}

}  // namespace

int runMesh(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {
      {"edge-length", true, "target edge length in mm (default 10)"},
      {"min-angle", true, "refinement angle bound in degrees, at most 30 (default 25)"},
      {"relax", true, "relaxation passes of the interior vertices while meshing (default 5)"},
      {"smooth", true, "Laplacian smoothing passes, outline and internal lines fixed (default 0)"},
      {"lambda", true, "Laplacian step, 0 < lambda < 1 (default 0.5)"},
      {"subdivide", true, "1to4 (edge split), 1to3 (vertex insertion) or 1to6 (hybrid)"},
      {"out", true, "write the mesh: .obj, .glb or .gltf (panels placed in 3D unless --flat)"},
      {"flat", false, "export the flat 2D panels (z = 0) instead of their 3D placement"},
      {"report", true, "write the JSON report to this file ('-' for stdout)"},
  };
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("mesh", "PATTERN.json [OPTIONS]   (a Seamster or GarmentCode pattern)",
                           "Triangulates every panel (constrained Delaunay refinement), gives both sides of every\n"
                           "seam the same vertex count and prints per panel the vertices, triangles and quality\n"
                           "(Q = mean 4*sqrt(3)*A/(a^2+b^2+c^2), min q, min angle) and per seam both lengths.\n"
                           "A subdivided mesh is edge-flipped towards Delaunay (outline and internal lines kept),\n"
                           "then smoothed again when --smooth is given.",
                           specs);
    return kExitOk;
  }
  if (args.positional().size() != 1) throw UsageError("mesh takes exactly one pattern file");
  MeshOptions options;
  options.edgeLength_mm = args.number("edge-length", options.edgeLength_mm);
  options.minAngle_deg = args.number("min-angle", options.minAngle_deg);
  options.relaxIterations = args.integer("relax", options.relaxIterations);
  options.smoothIterations = args.integer("smooth", options.smoothIterations);
  options.smoothLambda = args.number("lambda", options.smoothLambda);
  std::optional<SubdivisionScheme> scheme;
  if (const auto s = args.value("subdivide")) {
    scheme = subdivisionSchemeFromString(*s);
    if (!scheme) throw UsageError("--subdivide must be 1to4, 1to3 or 1to6, not '" + *s + "'");
  }

  const std::string& file = args.positional().front();
  const PatternLoad load = loadAnyPattern(file);  // Seamster's own format or GarmentCode
  for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
  if (!load.document) return kExitInvalidInput;
  Diagnostics diag;
  GarmentMesh mesh = meshPattern(*load.document, options, &diag);
  // meshPattern validates again; print only what loading has not printed already.
  for (const Diagnostic& d : diag.items()) {
    bool printed = false;
    for (const Diagnostic& l : load.diagnostics.items())
      printed = printed || (l.location == d.location && l.message == d.message);
    if (!printed) std::cerr << formatDiagnostic(d, file) << "\n";
  }
  if (diag.hasErrors()) return kExitInvalidInput;
  if (scheme) {
    mesh = subdivide(mesh, *scheme, &*load.document);
    flipToDelaunay(mesh);
    smoothGarment(mesh, options.smoothLambda, options.smoothIterations);
  }

  const MeshReport report = reportMesh(mesh);
  std::printf("%-20s %9s %9s %8s %8s %9s\n", "panel", "vertices", "triangles", "Q", "min_q", "min_angle");
  for (const PanelReport& p : report.panels)
    std::printf("%-20s %9d %9d %8.4f %8.4f %9.2f\n", p.name.c_str(), p.vertices, p.triangles, p.quality.mean,
                p.quality.min, p.quality.minAngle_deg);
  std::printf("\n%-20s %-10s %10s %10s %10s %6s %6s\n", "seam", "kind", "a_mm", "b_mm", "mismatch_%", "n_a", "n_b");
  for (const SeamReport& s : report.seams)
    std::printf("%-20s %-10s %10.1f %10.1f %10.2f %6d %6d\n", s.name.c_str(), toString(s.kind), s.lengthA_mm,
                s.lengthB_mm, s.mismatch_pct, s.verticesA, s.verticesB);
  std::printf("\ntotal: %d vertices, %d triangles, %d seam pairs, %d junctions\n", report.vertices, report.triangles,
              report.seamPairs, report.junctions);

  if (const auto out = args.value("out")) {
    const std::vector<Vec3> placed = placedVertices(mesh, *load.document);
    const std::string error = exportGarmentMesh(mesh, *out, args.flag("flat") ? nullptr : &placed);
    if (!error.empty()) {
      std::cerr << "error: " << error << "\n";
      return kExitInvalidInput;
    }
  }
  if (const auto path = args.value("report")) {
    const std::string json = reportJson(report, options, scheme ? toString(*scheme) : "");
    if (*path == "-") {
      std::cout << json;
    } else {
      std::ofstream f(*path);
      f << json;
      if (!f) {
        std::cerr << "error: cannot write report '" << *path << "'\n";
        return kExitInvalidInput;
      }
    }
  }
  return kExitOk;
}

}  // namespace seamster::cli
