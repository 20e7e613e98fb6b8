// seamster-cli render [GARMENT] [--body BODY] --out FILE.png: the shaded preview a designer shows,
// rendered headless (docs/rendering.md).
#include <charconv>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "args.h"
#include "commands.h"
#include "seamster/core/units.h"
#include "seamster/io/body_import.h"
#include "seamster/io/garment_import.h"
#include "seamster/io/garmentcode.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_report.h"
#include "seamster/render/garment_scene.h"
#include "seamster/render/png_io.h"
#include "seamster/render/render_scene.h"

namespace seamster::cli {
namespace {

constexpr int kMaxSide = 4096;
// The sample buffer holds 13 bytes a sample: 4096² pixels at 2×2 supersampling is ~0.9 GB, the ceiling.
constexpr long long kMaxSamples = 4096LL * 4096 * 4;

const std::vector<OptionSpec> kRenderOptions = {
    {"body", true, "body mesh (OBJ, FBX, glTF/GLB, PLY, STL) to dress"},
    {"out", true, "PNG file to write (required)"},
    {"view", true, "front | side | back | three-quarter (default front)"},
    {"size", true, "picture size WxH in pixels (default 1000x1400)"},
    {"supersampling", true, "samples per pixel along each axis, 1-4 (default 2)"},
    {"edge-length", true, "mesh edge length in mm when GARMENT is a pattern (default 10)"},
    {"wireframe", false, "draw the garment's mesh edges"},
    {"orthographic", false, "orthographic instead of mild perspective"},
};

struct Size {
  int width = 1000, height = 1400;
};

Size parseSize(const std::string& text) {
  const std::size_t x = text.find('x');
  Size size;
  const auto whole = [](const std::string& part, int& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && end == part.data() + part.size();
  };
  if (x == std::string::npos || !whole(text.substr(0, x), size.width) || !whole(text.substr(x + 1), size.height))
    throw UsageError("--size expects WxH in pixels (e.g. 1000x1400), got '" + text + "'");
  if (size.width < 1 || size.height < 1 || size.width > kMaxSide || size.height > kMaxSide)
    throw UsageError("--size must be between 1x1 and " + std::to_string(kMaxSide) + "x" + std::to_string(kMaxSide) +
                     ", got '" + text + "'");
  return size;
}

void printDiagnostics(const Diagnostics& diagnostics, const std::string& file) {
  for (const Diagnostic& d : diagnostics.items()) std::cerr << formatDiagnostic(d, file) << "\n";
}

/// A pattern (Seamster or GarmentCode JSON), meshed and with every panel at its placement: the garment
/// laid out around the body before sewing.
bool loadPatternGarment(const std::string& file, double edgeLength_mm, RenderScene& scene) {
  const PatternLoad load = loadAnyPattern(file);
  printDiagnostics(load.diagnostics, file);
  if (!load.document) return false;
  MeshOptions options;
  options.edgeLength_mm = edgeLength_mm;
  Diagnostics meshing;
  const GarmentMesh garment = meshPattern(*load.document, options, &meshing);
  printDiagnostics(meshing, file);
  if (meshing.hasErrors()) return false;
  std::vector<Vec3> positions = placedVertices(garment, *load.document);
  for (Vec3& p : positions) p *= units::kMetresPerMillimetre;
  setGarment(scene, garment, positions);
  return true;
}

/// A garment mesh written by `seamster-cli mesh --export` or a sewing run (one mesh per panel, metres).
bool loadGarmentMesh(const std::string& file, RenderScene& scene) {
  GarmentImport load = importGarmentMesh(file);
  printDiagnostics(load.diagnostics, file);
  if (!load.garment) return false;
  scene.garment = std::move(load.garment->mesh);
  scene.garmentPanel = std::move(load.garment->panelOf);
  scene.seamLines = sewnEdges(scene.garment, scene.garmentPanel);
  return true;
}

}  // namespace

int runRender(const CommandArgs& argv) {
  Args args(argv, kRenderOptions);
  if (args.help()) {
    std::cout << usageText("render", "[GARMENT] [--body BODY] --out FILE.png [options]",
                           "Renders a shaded preview: the body in matte grey, garment panels in distinct colours,\n"
                           "seams as thin dark lines. GARMENT is a pattern (Seamster or GarmentCode .json, meshed\n"
                           "and shown with every panel at its placement) or a garment mesh (.obj, .glb, .gltf; one\n"
                           "mesh per panel, metres, as `mesh --export` writes). Give a garment, a body or both.",
                           kRenderOptions);
    return kExitOk;
  }
  if (args.positional().size() > 1) throw UsageError("render takes at most one garment file");
  const std::optional<std::string> out = args.value("out");
  if (!out || out->empty()) throw UsageError("render needs --out FILE.png");
  const std::optional<std::string> bodyFile = args.value("body");
  if (args.positional().empty() && !bodyFile) throw UsageError("render needs a garment file, --body BODY, or both");
  const std::string viewName = args.valueOr("view", "front");
  const std::optional<View> view = parseView(viewName);
  if (!view) throw UsageError("--view must be front, side, back or three-quarter, got '" + viewName + "'");
  const Size size = args.value("size") ? parseSize(*args.value("size")) : Size{};
  RenderOptions options;
  options.supersampling = args.integer("supersampling", 2);
  if (options.supersampling < 1 || options.supersampling > 4) throw UsageError("--supersampling must be 1 to 4");
  if (static_cast<long long>(size.width) * size.height * options.supersampling * options.supersampling > kMaxSamples)
    throw UsageError("--size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                     " at --supersampling " + std::to_string(options.supersampling) + " needs more than " +
                     std::to_string(kMaxSamples) + " samples: lower one of them");
  options.wireframe = args.flag("wireframe");
  const double edgeLength = args.number("edge-length", 10.0);
  if (!(edgeLength > 0.0)) throw UsageError("--edge-length must be positive");

  RenderScene scene;
  if (bodyFile) {
    const BodyLoad body = loadBody(*bodyFile);
    printDiagnostics(body.diagnostics, *bodyFile);
    if (!body.body) return kExitInvalidInput;
    scene.body = body.body->mesh;
  }
  if (!args.positional().empty()) {
    const std::string& garment = args.positional().front();
    const bool isPattern = std::filesystem::path(garment).extension() == ".json";
    if (!(isPattern ? loadPatternGarment(garment, edgeLength, scene) : loadGarmentMesh(garment, scene)))
      return kExitInvalidInput;
  }
  const std::vector<Vec3> points = scenePoints(scene);
  if (points.empty()) {
    std::cerr << "error: nothing to render: the body and the garment are empty\n";
    return kExitInvalidInput;
  }

  const auto start = std::chrono::steady_clock::now();
  Framing framing;
  framing.orthographic = args.flag("orthographic");
  const Camera camera = frameView(*view, points, size.width, size.height, framing);
  const Image image = renderScene(scene, camera, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string error;
  if (!writePng(image, *out, error)) {
    std::cerr << "error: " << *out << ": " << error << "\n";
    return kExitInvalidInput;
  }
  std::printf("wrote %s: %dx%d, %s view, %d body + %d garment triangles, %zu seam lines, rendered in %.3f s\n",
              out->c_str(), image.width, image.height, std::string(toString(*view)).c_str(), scene.body.triangleCount(),
              scene.garment.triangleCount(), scene.seamLines.size(), seconds);
  return kExitOk;
}

}  // namespace seamster::cli
