// seamster-cli measure BODY: import a body mesh and take the thesis's eight control sizes (§3.2).
#include <cstdio>
#include <iostream>

#include "args.h"
#include "commands.h"
#include "seamster/body/measure.h"
#include "seamster/io/atomic_file.h"
#include "seamster/io/body_import.h"
#include "seamster/io/measurements_json.h"

namespace seamster::cli {
namespace {

void printPoint(const char* name, const Vec3& p) {
  std::printf("  %-18s %8.1f %8.1f %8.1f\n", name, p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
}

}  // namespace

int runMeasure(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {
      {"unit", true, "length unit of the file: auto (from the height), mm, cm, dm, m or in (default auto)"},
      {"report", true, "write the measurements and landmarks as JSON to this file"},
      {"keep-axes", false, "trust the file's axes (Y up, facing +Z) instead of finding them from the shape"},
  };
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("measure", "BODY [--unit auto|mm|cm|dm|m|in] [--report report.json]",
                           "Imports a body (OBJ, FBX, glTF/GLB, PLY, STL), checks it and measures bust, waist,\n"
                           "hip and neck-base girths, back waist length, inside leg length, arm length and\n"
                           "height in mm; definitions in docs/bodies.md.",
                           specs);
    return kExitOk;
  }
  if (args.positional().size() != 1) throw UsageError("measure takes exactly one body file");
  const std::string& file = args.positional().front();
  BodyPreparationOptions options;
  const std::string unit = args.valueOr("unit", "auto");
  if (unit != "auto") {
    options.unit = parseLengthUnit(unit);
    if (!options.unit) throw UsageError("unknown unit '" + unit + "' (auto, mm, cm, dm, m or in)");
  }
  options.normaliseAxes = !args.flag("keep-axes");

  const BodyLoad load = loadBody(file, options);
  for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
  if (!load.body) return kExitInvalidInput;
  Diagnostics diag;
  const std::optional<BodyMeasurement> measurement = measureBody(load.body->mesh, diag);
  for (const Diagnostic& d : diag.items()) std::cerr << formatDiagnostic(d, file) << "\n";
  if (!measurement) return kExitInvalidInput;

  std::printf("%s: %d vertices, %d triangles, unit %s (%s)\n\n", file.c_str(), load.body->mesh.vertexCount(),
              load.body->mesh.triangleCount(), std::string(unitSymbol(load.body->unit)).c_str(),
              load.body->unitDetected ? "detected from the height" : "given");
  std::printf("%-20s %9s\n", "size", "mm");
  for (const NamedSize& size : kNamedSizes) std::printf("%-20s %9.1f\n", size.key, measurement->sizes.*size.value);
  const BodyLandmarks& lm = measurement->landmarks;
  std::printf("\nlandmarks (mm)            x        y        z\n");
  printPoint("crotch", lm.crotch);
  printPoint("neck_centre", lm.neckCentre);
  printPoint("nape", lm.nape);
  printPoint("shoulder_left", lm.shoulderLeft);
  printPoint("shoulder_right", lm.shoulderRight);
  printPoint("armpit_left", lm.armpitLeft);
  printPoint("armpit_right", lm.armpitRight);
  printPoint("bust_point_left", lm.bustPointLeft);
  printPoint("bust_point_right", lm.bustPointRight);
  printPoint("wrist_left", lm.wristLeft);
  printPoint("wrist_right", lm.wristRight);
  printPoint("ankle_left", lm.ankleLeft);
  printPoint("ankle_right", lm.ankleRight);

  if (const auto report = args.value("report")) {
    const std::string error = writeFileAtomically(
        *report, serializeMeasurementReport(*measurement, load.body->unit, load.body->unitDetected), {false, {}});
    if (!error.empty()) {
      std::cerr << "error: " << *report << ": " << error << "\n";
      return kExitInvalidInput;
    }
  }
  return kExitOk;
}

}  // namespace seamster::cli
