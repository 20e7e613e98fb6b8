// seamster-cli mannequin: build the parametric mannequin for a size of the chart or for measurements,
// correct it until body/measure.h measures back the sizes asked for, and write it as OBJ.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "args.h"
#include "commands.h"
#include "seamster/body/body_topology.h"
#include "seamster/body/mannequin.h"
#include "seamster/body/size_chart.h"
#include "seamster/body/measure.h"
#include "seamster/io/atomic_file.h"
#include "seamster/io/measurements_json.h"

namespace seamster::cli {
namespace {

std::string objText(const TriMesh& mesh, const std::string& comment) {
  std::ostringstream out;
  out.precision(6);
  out << std::fixed << "# " << comment << "\n# metres, Y up, facing +Z, feet at y = 0\n";
  for (const Vec3& v : mesh.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const Triangle& t : mesh.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return out.str();
}

}  // namespace

int runMannequin(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {
      {"size", true, "a size of the women's chart, 34–48 (default 38)"},
      {"measurements", true, "a measurements file {\"measurements_mm\": {...}} instead of a size"},
      {"out", true, "the OBJ file to write (metres)"},
      {"measurements-out", true, "also write the sizes measured on the body built"},
      {"facet-size", true, "largest triangle size in mm (default 16)"},
      {"no-correct", false, "build once from the sizes, without the measure-and-correct rounds"},
  };
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("mannequin", "[--size S | --measurements m.json] --out body.obj",
                           "Builds the parametric A-pose mannequin, measures it (seamster-cli measure's definitions)\n"
                           "and corrects it until every size is within 0.5 % (at most 6 rounds), writes it as OBJ,\n"
                           "and prints the sizes wanted and measured.",
                           specs);
    return kExitOk;
  }
  if (!args.positional().empty()) throw UsageError("mannequin takes no positional arguments");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  if (args.value("size") && args.value("measurements")) throw UsageError("give --size or --measurements, not both");
  std::optional<Measurements> want;
  std::string source;
  if (const auto file = args.value("measurements")) {
    Diagnostics diag;
    want = loadMeasurements(*file, diag);
    for (const Diagnostic& d : diag.items()) std::cerr << formatDiagnostic(d, *file) << "\n";
    if (!want) return kExitInvalidInput;
    source = *file;
  } else {
    const int size = args.integer("size", kDefaultSize);
    want = measurementsForSize(size);
    if (!want) {
      std::cerr << "error: --size " << size << ": the chart has sizes 34, 36, … 48\n";
      return kExitInvalidInput;
    }
    source = "size " + std::to_string(size);
  }
  const Diagnostics check = checkMannequinMeasurements(*want);
  for (const Diagnostic& d : check.items()) std::cerr << formatDiagnostic(d, source) << "\n";
  if (check.hasErrors()) return kExitInvalidInput;

  MannequinOptions options;
  options.facet_size_mm = args.number("facet-size", options.facet_size_mm);
  if (!(options.facet_size_mm >= 4.0 && options.facet_size_mm <= 100.0))
    throw UsageError("--facet-size must be between 4 and 100 mm");
  if (!args.flag("no-correct"))
    options.measure = [](const TriMesh& mesh) -> std::optional<Measurements> {
      Diagnostics ignored;  // a failed measurement only ends the corrections
      const std::optional<BodyMeasurement> m = measureBody(mesh, ignored);
      if (!m) return std::nullopt;
      return m->sizes;
    };
  const Mannequin body = generateMannequin(*want, options);
  const std::string error =
      writeFileAtomically(*out, objText(body.mesh, "Seamster parametric mannequin, " + source), {false, {}});
  if (!error.empty()) {
    std::cerr << "error: " << *out << ": " << error << "\n";
    return kExitInvalidInput;
  }
  const EdgeTopology topo = edgeTopology(body.mesh);
  std::printf("%s: %d vertices, %d triangles, volume %.4f m³, boundary edges %d, non-manifold edges %d\n",
              out->c_str(), body.mesh.vertexCount(), body.mesh.triangleCount(), signedVolume(body.mesh),
              topo.boundaryEdges, topo.nonManifoldEdges);
  if (body.measured) {
    std::printf("%-20s %9s %9s %8s   (%d correction rounds)\n", "size", "wanted", "measured", "error_%",
                body.corrections);
    for (const NamedSize& n : kNamedSizes)
      std::printf("%-20s %9.1f %9.1f %8.2f\n", n.key, (*want).*n.value, (*body.measured).*n.value,
                  100.0 * ((*body.measured).*n.value - (*want).*n.value) / ((*want).*n.value));
    if (const auto mout = args.value("measurements-out")) {
      const std::string e = writeFileAtomically(*mout, serializeMeasurements(*body.measured), {false, {}});
      if (!e.empty()) {
        std::cerr << "error: " << *mout << ": " << e << "\n";
        return kExitInvalidInput;
      }
    }
  } else if (!args.flag("no-correct")) {
    std::cerr << "warning: " << *out << ": the body could not be measured; built from the sizes without correction\n";
  }
  return kExitOk;
}

}  // namespace seamster::cli
