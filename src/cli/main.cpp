// seamster-cli: every capability of Seamster, scriptable and headless.
#include <cstdio>
#include <exception>
#include <iostream>

#include "args.h"
#include "commands.h"

namespace seamster::cli {
namespace {

const Command kCommands[] = {
    {"validate", "check pattern documents and report every problem with its location", runValidate},
    {"info", "summarise a pattern: panels, areas, perimeters, seams and their length mismatch", runInfo},
    {"mesh", "triangulate the panels, pair the seams, report quality; smooth, subdivide, export", runMesh},
    {"sew", "sew a pattern into a 3D garment on its body or obstacles; report, series and export", runSew},
    {"sew-batch", "sew many patterns, one folder each, with a summary table and previews", runSewBatch},
    {"render", "render a shaded preview (PNG) of a garment on a body, headless", runRender},
    {"mannequin", "build the parametric A-pose mannequin for a size and write it as OBJ", runMannequin},
    {"block", "draft a basic block (skirt, bodice, sleeve, dress, trousers) for a size", runBlock},
    {"import", "convert a GarmentCode pattern into a Seamster pattern document", runImport},
    {"format", "rewrite pattern documents in canonical form (or --check that they are)", runFormat},
    {"measure", "import a body mesh, check it and measure its eight control sizes and landmarks", runMeasure},
};

void printOverview(std::ostream& out) {
  out << "Usage: seamster-cli COMMAND [ARGS...]\n       seamster-cli --version\n\nCommands:\n";
  for (const Command& c : kCommands) {
    std::string name = "  " + std::string(c.name);
    name.resize(14, ' ');
    out << name << c.summary << "\n";
  }
  out << "\nRun 'seamster-cli COMMAND --help' for a command's options.\n"
         "Exit codes: 0 success, 1 invalid input, 2 usage error.\n";
}

int dispatch(int argc, char** argv) {
  if (argc < 2) {
    printOverview(std::cerr);
    return kExitUsage;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    printOverview(std::cout);
    return kExitOk;
  }
  if (first == "--version") {
    std::cout << "seamster-cli " SEAMSTER_VERSION "\n";
    return kExitOk;
  }
  for (const Command& c : kCommands)
    if (first == c.name) {
      try {
        return c.run(CommandArgs(argv + 2, argv + argc));
      } catch (const UsageError& e) {
        std::cerr << "error: " << e.what() << "\n(run 'seamster-cli " << c.name << " --help')\n";
        return kExitUsage;
      }
    }
  std::cerr << "error: unknown command '" << first << "'\n";
  printOverview(std::cerr);
  return kExitUsage;
}

}  // namespace
}  // namespace seamster::cli

int main(int argc, char** argv) {
  try {
    return seamster::cli::dispatch(argc, argv);
  } catch (const std::exception& e) {
    // Last line of defence: a bug must still give a message and a non-zero code, not a crash.
    std::cerr << "error: internal: " << e.what() << "\n";
    return 3;
  }
}
