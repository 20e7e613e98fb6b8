// seamster-cli info FILE: the numbers a pattern maker checks first.
#include <cstdio>
#include <iostream>

#include "args.h"
#include "commands.h"
#include "seamster/core/units.h"
#include "seamster/io/pattern_json.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

namespace seamster::cli {

int runInfo(const CommandArgs& argv) {
  Args args(argv, {});
  if (args.help()) {
    std::cout << usageText("info", "FILE",
                           "Prints a pattern's panels (area in cm², perimeter in mm, segments) and its seams\n"
                           "(kind, both side lengths in mm and their mismatch in %).",
                           {});
    return kExitOk;
  }
  if (args.positional().size() != 1) throw UsageError("info takes exactly one file");
  const std::string& file = args.positional().front();
  const PatternLoad load = loadPattern(file);
  for (const Diagnostic& d : load.diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
  if (!load.document) return kExitInvalidInput;
  const PatternDocument& doc = *load.document;

  std::printf("%s: %s\n", file.c_str(), doc.metadata.title.empty() ? "(untitled)" : doc.metadata.title.c_str());
  std::printf("\n%-20s %-14s %9s %10s %9s\n", "panel", "fabric", "segments", "area_cm2", "perim_mm");
  double totalArea = 0.0;
  for (const Panel& p : doc.panels) {
    const double area = panelArea(p) / units::kSquareMillimetresPerSquareCentimetre;
    totalArea += area;
    std::printf("%-20s %-14s %9zu %10.2f %9.1f\n", p.name.c_str(), p.fabric.c_str(), p.outline.size(), area,
                outlineLength(p));
  }
  std::printf("%-20s %-14s %9s %10.2f\n", "total", "", "", totalArea);
  std::printf("\n%-20s %-10s %10s %10s %12s\n", "seam", "kind", "a_mm", "b_mm", "mismatch_%");
  for (const Seam& s : doc.seams) {
    const double la = boundaryLength(*doc.findPanel(s.a.panel), s.a);
    const double lb = boundaryLength(*doc.findPanel(s.b.panel), s.b);
    std::printf("%-20s %-10s %10.1f %10.1f %12.2f\n", s.name.c_str(), toString(s.kind), la, lb,
                100.0 * seamMismatch(doc, s));
  }
  return kExitOk;
}

}  // namespace seamster::cli
