// seamster-cli mannequin: build the parametric mannequin for a size of the chart and write it as OBJ.
#include <cstdio>
#include <iostream>
#include <sstream>

#include "args.h"
#include "commands.h"
#include "seamster/body/body_topology.h"
#include "seamster/body/mannequin.h"
#include "seamster/body/size_chart.h"
#include "seamster/io/atomic_file.h"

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
      {"out", true, "the OBJ file to write (metres)"},
      {"facet-size", true, "largest triangle size in mm (default 16)"},
  };
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("mannequin", "[--size S] --out body.obj",
                           "Builds the parametric A-pose mannequin for a size of the chart and writes it as OBJ,\n"
                           "then prints its triangle count, volume and the sizes it was built for.",
                           specs);
    return kExitOk;
  }
  if (!args.positional().empty()) throw UsageError("mannequin takes no positional arguments");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  const int size = args.integer("size", kDefaultSize);
  const std::optional<Measurements> m = measurementsForSize(size);
  if (!m) {
    std::cerr << "error: --size " << size << ": the chart has sizes 34, 36, … 48\n";
    return kExitInvalidInput;
  }
  const Diagnostics diag = checkMannequinMeasurements(*m);
  for (const Diagnostic& d : diag.items()) std::cerr << formatDiagnostic(d, "size " + std::to_string(size)) << "\n";
  if (diag.hasErrors()) return kExitInvalidInput;

  MannequinOptions options;
  options.facet_size_mm = args.number("facet-size", options.facet_size_mm);
  if (!(options.facet_size_mm >= 4.0 && options.facet_size_mm <= 100.0))
    throw UsageError("--facet-size must be between 4 and 100 mm");
  const Mannequin body = generateMannequin(*m, options);
  const std::string error =
      writeFileAtomically(*out, objText(body.mesh, "Seamster parametric mannequin, size " + std::to_string(size)));
  if (!error.empty()) {
    std::cerr << "error: " << *out << ": " << error << "\n";
    return kExitInvalidInput;
  }
  const EdgeTopology topo = edgeTopology(body.mesh);
  std::printf("%s: %d vertices, %d triangles, volume %.4f m³, boundary edges %d, non-manifold edges %d\n",
              out->c_str(), body.mesh.vertexCount(), body.mesh.triangleCount(), signedVolume(body.mesh),
              topo.boundaryEdges, topo.nonManifoldEdges);
  return kExitOk;
}

}  // namespace seamster::cli
