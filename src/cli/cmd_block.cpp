// seamster-cli block KIND: draft a basic block for a size of the chart, a measurements file or a measured
// body, and save it as a pattern document.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "args.h"
#include "commands.h"
#include "seamster/blocks/block_kind.h"
#include "seamster/body/measure.h"
#include "seamster/body/size_chart.h"
#include "seamster/io/body_import.h"
#include "seamster/io/measurements_json.h"
#include "seamster/io/pattern_json.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

namespace seamster::cli {

int runBlock(const CommandArgs& argv) {
  const std::vector<OptionSpec> specs = {
      {"size", true, "a size of the women's chart, 34–48 (default 38)"},
      {"measurements", true, "a measurements file {\"measurements_mm\": {...}}"},
      {"body", true, "a body mesh (OBJ, FBX, glTF, PLY, STL) to measure and draft for"},
      {"out", true, "the pattern document to write"},
  };
  Args args(argv, specs);
  if (args.help()) {
    std::cout << usageText("block", "skirt|bodice|sleeve|dress|trousers [--size S | --measurements m.json | --body BODY] --out pattern.json",
                           "Drafts a basic block from the measurements of a size (Aldrich's method; ease and\n"
                           "sources in docs/blocks.md), with its darts, seams, placement round the body and\n"
                           "fabric, and prints each seam's two side lengths.",
                           specs);
    return kExitOk;
  }
  if (args.positional().size() != 1) throw UsageError("block takes exactly one kind: skirt, bodice, sleeve, dress or trousers");
  const std::optional<BlockKind> kind = blockKindFromString(args.positional().front());
  if (!kind) throw UsageError("unknown block '" + args.positional().front() + "' (skirt, bodice, sleeve, dress, trousers)");
  const auto out = args.value("out");
  if (!out) throw UsageError("--out is required");
  const int given = (args.value("size") ? 1 : 0) + (args.value("measurements") ? 1 : 0) + (args.value("body") ? 1 : 0);
  if (given > 1) throw UsageError("give one of --size, --measurements and --body");
  std::optional<Measurements> m;
  std::string source;
  if (const auto file = args.value("measurements")) {
    Diagnostics diag;
    m = loadMeasurements(*file, diag);
    for (const Diagnostic& d : diag.items()) std::cerr << formatDiagnostic(d, *file) << "\n";
    if (!m) return kExitInvalidInput;
    source = *file;
  } else if (const auto bodyFile = args.value("body")) {
    BodyLoad load = loadBody(*bodyFile);
    for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, *bodyFile) << "\n";
    if (!load.body) return kExitInvalidInput;
    Diagnostics diag;
    const std::optional<BodyMeasurement> measured = measureBody(load.body->mesh, diag);
    for (const Diagnostic& d : diag.items()) std::cerr << formatDiagnostic(d, *bodyFile) << "\n";
    if (!measured) return kExitInvalidInput;
    m = measured->sizes;
    source = *bodyFile;
  } else {
    const int size = args.integer("size", kDefaultSize);
    m = measurementsForSize(size);
    if (!m) {
      std::cerr << "error: --size " << size << ": the chart has sizes 34, 36, … 48\n";
      return kExitInvalidInput;
    }
    source = "size " + std::to_string(size);
  }

  PatternDocument doc = draftBlock(*kind, *m);
  doc.metadata.title += ", " + std::filesystem::path(source).filename().string();
  const Diagnostics diag = validateDocument(doc);
  for (const Diagnostic& d : diag.items()) std::cerr << formatDiagnostic(d, *out) << "\n";
  if (diag.hasErrors()) return kExitInvalidInput;
  const std::string error = savePattern(doc, *out);
  if (!error.empty()) {
    std::cerr << "error: " << *out << ": " << error << "\n";
    return kExitInvalidInput;
  }
  std::printf("%s: %s, %zu panels, %zu seams\n", out->c_str(), doc.metadata.title.c_str(), doc.panels.size(),
              doc.seams.size());
  for (const Seam& s : doc.seams)
    std::printf("  %-34s %-7s %8.1f %8.1f mm\n", s.name.c_str(), toString(s.kind),
                boundaryLength(*doc.findPanel(s.a.panel), s.a), boundaryLength(*doc.findPanel(s.b.panel), s.b));
  return kExitOk;
}

}  // namespace seamster::cli
