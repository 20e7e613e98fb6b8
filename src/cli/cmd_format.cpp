// seamster-cli format FILE...: rewrite pattern documents in canonical form (sorted keys, two-space
// indentation), so they diff well; --check only reports files that are not canonical.
#include <iostream>

#include "args.h"
#include "commands.h"
#include "seamster/io/atomic_file.h"
#include "seamster/io/pattern_json.h"

namespace seamster::cli {

int runFormat(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {{"check", false, "change nothing; exit 1 if a file is not canonical"}};
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("format", "FILE... [--check]",
                           "Rewrites valid Seamster pattern documents in canonical form (keys sorted, two-space\n"
                           "indentation), atomically and keeping FILE.bak. Invalid files are reported and left\n"
                           "untouched.",
                           specs);
    return kExitOk;
  }
  if (args.positional().empty()) throw UsageError("no file given");
  int status = kExitOk;
  for (const std::string& file : args.positional()) {
    std::string text, error;
    if (!readFile(file, text, error)) {
      std::cerr << "error: " << file << ": " << error << "\n";
      status = kExitInvalidInput;
      continue;
    }
    const PatternLoad load = parsePattern(text);
    for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
    if (!load.document) {
      status = kExitInvalidInput;
      continue;
    }
    const std::string canonical = serializePattern(*load.document);
    if (canonical == text) continue;
    if (args.flag("check")) {
      std::cerr << "error: " << file << ": not in canonical form (run seamster-cli format)\n";
      status = kExitInvalidInput;
    } else if (const std::string failed = writeFileAtomically(file, canonical); !failed.empty()) {
      std::cerr << "error: " << file << ": " << failed << "\n";
      status = kExitInvalidInput;
    } else {
      std::cout << file << ": formatted\n";
    }
  }
  return status;
}

}  // namespace seamster::cli
