// seamster-cli import FILE --out pattern.json: other formats into Seamster's own.
#include <iostream>

#include "args.h"
#include "commands.h"
#include "seamster/io/garmentcode.h"

namespace seamster::cli {

int runImport(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {
      {"from", true, "source format: auto (default) or garmentcode"},
      {"out", true, "where to write the Seamster pattern (required)"},
  };
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("import", "FILE --out pattern.json [--from auto|garmentcode]",
                           "Converts a GarmentCode specification (panels, curved edges, stitches, 3D placement;\n"
                           "centimetres) into a Seamster pattern document in millimetres. Problems name the\n"
                           "panel, edge or stitch concerned.",
                           specs);
    return kExitOk;
  }
  if (args.positional().size() != 1) throw UsageError("import takes exactly one file");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  const std::string from = args.valueOr("from", "auto");
  if (from != "auto" && from != "garmentcode") throw UsageError("unknown --from '" + from + "' (auto or garmentcode)");
  const std::string& file = args.positional().front();
  const PatternLoad load = from == "garmentcode" ? importGarmentCodeFile(file) : loadAnyPattern(file);
  for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
  if (!load.document) return kExitInvalidInput;
  if (const std::string error = savePattern(*load.document, *out); !error.empty()) {
    std::cerr << "error: " << *out << ": " << error << "\n";
    return kExitInvalidInput;
  }
  std::cout << file << " -> " << *out << " (" << load.document->panels.size() << " panels, "
            << load.document->seams.size() << " seams)\n";
  return kExitOk;
}

}  // namespace seamster::cli
