// seamster-cli sew PATTERN.json: mesh a pattern, pre-position it, sew it onto its body or obstacles with the
// solver (thesis §4), and write the garment, a JSON report and a CSV series of the per-frame measures.
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "args.h"
#include "commands.h"
#include "seamster/body/distance_field.h"
#include "seamster/body/landmarks.h"
#include "seamster/core/units.h"
#include "seamster/io/atomic_file.h"
#include "seamster/io/body_import.h"
#include "seamster/io/garment_export.h"
#include "seamster/io/garmentcode.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/sim/arrangement.h"
#include "seamster/sim/body_collider.h"
#include "seamster/sim/garment_measures.h"
#include "seamster/sim/garment_setup.h"
#include "seamster/sim/sew_report.h"
#include "seamster/sim/solver.h"

namespace seamster::cli {
namespace {

namespace fs = std::filesystem;

const std::vector<OptionSpec> kSewOptions = {
    {"body", true, "body mesh to sew onto (OBJ, glTF, FBX, PLY, STL); default: the document's scene body"},
    {"no-body", false, "sew without a body (the document's obstacles still apply)"},
    {"arrange", false,
     "place every panel on cylinders around the body's torso, arms and legs (automatic when "
     "no panel has a placement)"},
    {"out", true, "write the sewn garment (.glb, .gltf or .obj)"},
    {"report", true, "write the JSON run report"},
    {"series", true, "write the per-frame measures as CSV"},
    {"method", true, "integrator: implicit-euler (default, the reference) or xpbd (fast)"},
    {"sewing", true, "sewing springs: five-spring (default) or constraint"},
    {"edge-length", true, "mesh edge length in mm (default 10)"},
    {"max-frames", true, "frame limit (default 600; a frame is 1/30 s)"},
    {"substeps", true, "time steps per frame (default 2 implicit Euler, 20 XPBD)"},
    {"iterations", true, "CG iteration cap (implicit Euler, default 100; 15 is fast) or XPBD sweeps (default 1)"},
    {"tolerance", true, "CG relative residual (implicit Euler, default 1e-7)"},
    {"no-self-collision", false, "skip cloth–cloth proximity (faster; for single-layer drapes)"},
    {"threads", true, "worker threads (default 1); results are identical for any count"},
};

// The shipped default mannequin (size 38, the size of the blocks).
std::optional<fs::path> defaultBodyPath() {
  const fs::path path = fs::path(SEAMSTER_BODIES) / "mannequin_size38.obj";
  std::error_code ec;
  if (fs::exists(path, ec)) return path;
  return std::nullopt;
}

bool writeText(const std::string& path, const std::string& text) {
  const std::string error = writeFileAtomically(path, text, {false, {}});
  if (!error.empty()) std::cerr << "error: " << path << ": " << error << "\n";
  return error.empty();
}

}  // namespace

int runSew(const CommandArgs& argv) {
  Args args(argv, kSewOptions);
  if (args.help()) {
    std::cout << usageText("sew", "PATTERN.json [OPTIONS]",
                           "Sews a pattern into a 3D garment (five sewing springs per edge pair, ramped stiffness,\n"
                           "sewing without gravity, then draping) until it settles or reaches the frame limit.",
                           kSewOptions);
    return kExitOk;
  }
  if (args.positional().size() != 1) throw UsageError("sew takes exactly one pattern file");
  if (args.flag("body") && args.flag("no-body")) throw UsageError("--body and --no-body exclude each other");
  const std::string file = args.positional().front();

  sim::IntegratorKind method = sim::IntegratorKind::ImplicitEuler;
  if (const auto m = args.value("method")) {
    const auto parsed = sim::integratorKindFromString(*m);
    if (!parsed) throw UsageError("unknown --method '" + *m + "' (implicit-euler or xpbd)");
    method = *parsed;
  }
  sim::SewingMethod sewing = sim::SewingMethod::FiveSpring;
  if (const auto s = args.value("sewing")) {
    const auto parsed = sim::sewingMethodFromString(*s);
    if (!parsed) throw UsageError("unknown --sewing '" + *s + "' (five-spring or constraint)");
    sewing = *parsed;
  }
  MeshOptions meshOptions;
  meshOptions.edgeLength_mm = args.number("edge-length", meshOptions.edgeLength_mm);
  if (!(meshOptions.edgeLength_mm > 0.0)) throw UsageError("--edge-length must be positive");
  const int threads = args.integer("threads", 1);
  const int maxFrames = args.integer("max-frames", 600);
  if (threads < 1 || maxFrames < 1) throw UsageError("--threads and --max-frames must be at least 1");

  const PatternLoad load = loadAnyPattern(file);  // Seamster or GarmentCode (imported on the fly)
  for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
  if (!load.document) return kExitInvalidInput;
  const PatternDocument& doc = *load.document;

  Diagnostics diag;
  const GarmentMesh mesh = meshPattern(doc, meshOptions, &diag);
  sim::SimSetup setup = sim::makeGarmentSetup(doc, mesh, &diag);
  for (const Diagnostic& d : diag.items()) std::cerr << formatDiagnostic(d, file) << "\n";
  if (diag.hasErrors() || mesh.vertexCount() == 0) return kExitInvalidInput;

  std::vector<std::string> warnings;
  for (const Diagnostic& d : diag.items())
    if (d.severity == Severity::Warning) warnings.push_back(d.location + ": " + d.message);

  // The body: --body, else --no-body, else the document's choice ("default", "none" or a path beside it).
  std::optional<fs::path> bodyPath;
  if (const auto b = args.value("body")) {
    bodyPath = fs::path(*b);
  } else if (!args.flag("no-body") && doc.scene.body != "none") {
    if (doc.scene.body == "default" || doc.scene.body.empty()) {
      bodyPath = defaultBodyPath();
      if (!bodyPath) warnings.push_back("no default mannequin in " SEAMSTER_BODIES "; sewing without a body");
    } else {
      bodyPath = fs::path(file).parent_path() / doc.scene.body;
    }
  }
  if (bodyPath) {
    BodyLoad body = loadBody(*bodyPath);
    for (const Diagnostic& d : body.diagnostics.items()) std::cerr << formatDiagnostic(d, bodyPath->string()) << "\n";
    if (!body.body) return kExitInvalidInput;
    auto field = std::make_shared<const DistanceField>(DistanceField::build(body.body->mesh));
    setup.colliders.push_back(sim::makeBodyCollider(field));
    // Pre-positioning (§3.5): on request, or when the document places no panel at all.
    if (args.flag("arrange") || sim::hasNoPlacement(doc)) {
      Diagnostics arrange;
      const auto landmarks = findLandmarks(body.body->mesh, arrange);
      const auto cylinders = landmarks ? sim::arrangementCylinders(body.body->mesh, *landmarks, arrange) : std::nullopt;
      if (cylinders) sim::arrangePanels(setup, doc, *cylinders, {}, &arrange);
      // Errors are about the body: fatal when --arrange asked for it, a warning when it was only the default.
      for (const Diagnostic& d : arrange.items()) {
        if (d.severity == Severity::Warning || !args.flag("arrange"))
          warnings.push_back((d.location.empty() ? bodyPath->string() : d.location) + ": " + d.message);
        else
          std::cerr << formatDiagnostic(d, bodyPath->string()) << "\n";
      }
      if (!cylinders && args.flag("arrange")) return kExitInvalidInput;
      warnings.push_back(cylinders ? std::string("panels placed on arrangement cylinders around the body (") +
                                         (args.flag("arrange") ? "--arrange" : "the document gives no placement") + ")"
                                   : std::string("the document gives no placement and the body has no arrangement "
                                                 "cylinders; panels left where the document puts them"));
    }
  } else if (args.flag("arrange")) {
    throw UsageError("--arrange places panels around a body; it cannot be used without one");
  }

  setup.integrator = sim::defaultIntegratorSettings(method);
  setup.integrator.substeps = args.integer("substeps", setup.integrator.substeps);
  setup.integrator.iterations = args.integer("iterations", setup.integrator.iterations);
  setup.integrator.tolerance = args.number("tolerance", setup.integrator.tolerance);
  if (setup.integrator.substeps < 1 || setup.integrator.iterations < 1 || !(setup.integrator.tolerance > 0.0))
    throw UsageError("--substeps, --iterations and --tolerance must be positive");
  setup.sewing.method = sewing;
  setup.stop.maxFrames = maxFrames;
  setup.collision.selfCollision = !args.flag("no-self-collision");
  setup.threads = threads;

  const auto wallStart = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  std::string series = sim::seriesCsvHeader();
  sim::Solver solver(std::move(setup));
  const sim::FramePtr last = solver.run([&](const sim::FramePtr& f) {
    series += sim::seriesCsvRow(*f);
    return true;
  });
  sim::SewReport report;
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  report.cpu_s = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  report.vertices = mesh.vertexCount();
  report.triangles = mesh.triangleCount();
  for (const SeamMatch& s : mesh.seams) report.seamPairs += static_cast<int>(s.sideA.size());
  report.panels = static_cast<int>(mesh.panels.size());
  report.method = sim::toString(method);
  report.sewing = sim::toString(sewing);
  report.threads = threads;
  report.status = last->status;
  report.frames = last->frame;
  report.steps = last->steps;
  report.measures = sim::measureGarment(solver, *last);
  report.sewingEfficiencySteps = last->sewingEfficiencySteps;
  report.structuralEnergy = last->measures.structuralEnergy;
  report.bendingEnergy = last->measures.bendingEnergy;
  warnings.insert(warnings.end(), solver.warnings().begin(), solver.warnings().end());
  report.warnings = warnings;
  for (const std::string& w : warnings) std::cerr << "warning: " << w << "\n";

  std::cout << file << ": " << sim::toString(last->status) << " after " << last->frame << " frames (" << last->steps
            << " steps, " << report.wall_s << " s); seam gap max " << report.measures.seamGapMax * 1e3
            << " mm, strain p95 " << report.measures.strainP95 << "\n";

  bool ok = true;
  if (const auto out = args.value("out")) {
    std::vector<Vec3> positions_mm;
    for (const Vec3& p : last->positions) positions_mm.push_back(p * units::kMillimetresPerMetre);
    const std::string error = exportGarmentMesh(mesh, *out, &positions_mm);
    if (!error.empty()) {
      std::cerr << "error: " << *out << ": " << error << "\n";
      ok = false;
    }
  }
  if (const auto path = args.value("report")) ok = writeText(*path, sim::reportJson(report)) && ok;
  if (const auto path = args.value("series")) ok = writeText(*path, series) && ok;
  if (!ok) return kExitInvalidInput;
  return last->status == sim::SimStatus::Failed ? kExitInvalidInput : kExitOk;
}

}  // namespace seamster::cli
