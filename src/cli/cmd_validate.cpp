// seamster-cli validate FILE...: every problem of every file, one line each, on stderr.
#include <iostream>

#include "args.h"
#include "commands.h"
#include "seamster/io/pattern_json.h"

namespace seamster::cli {

int runValidate(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {{"quiet", false, "print nothing for valid files"}};
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("validate", "FILE...",
                           "Checks Seamster pattern documents (JSON, docs/file-format.md). Prints one line per\n"
                           "problem on stderr as 'error:' or 'warning:' with the JSON pointer of the problem.\n"
                           "Exits 1 when any file has an error.",
                           specs);
    return kExitOk;
  }
  if (args.positional().empty()) throw UsageError("no file given");
  int status = kExitOk;
  for (const std::string& file : args.positional()) {
    const PatternLoad load = loadPattern(file);
    for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
    if (!load.document) {
      status = kExitInvalidInput;
    } else if (!args.flag("quiet")) {
      std::cout << file << ": ok (" << load.document->panels.size() << " panels, " << load.document->seams.size()
                << " seams)\n";
    }
  }
  return status;
}

}  // namespace seamster::cli
