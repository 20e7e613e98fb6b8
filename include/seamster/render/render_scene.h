// Rendering a body and a garment to a shaded preview picture, headless and deterministic: a software
// rasteriser with a depth buffer, supersampled, lit by a key, a fill and a rim light over a soft sky
// ambient, garment panels in distinct colours and seams drawn as thin dark lines (docs/rendering.md).
#pragma once

#include <vector>

#include "seamster/mesh/tri_mesh.h"
#include "seamster/render/camera.h"
#include "seamster/render/image.h"

namespace seamster {

/// What to draw, in metres. Either mesh may be empty.
struct RenderScene {
  TriMesh body;  ///< closed, triangles counter-clockwise outside (prepareBody())
  TriMesh garment;
  std::vector<int> garmentPanel;             ///< #garment vertices, panel index of each (colour index)
  std::vector<std::vector<Vec3>> seamLines;  ///< polylines drawn over the surfaces, depth tested
};

struct RenderOptions {
  int supersampling = 2;      ///< samples per pixel along each axis (2: 2×2 box-filtered antialiasing)
  bool wireframe = false;     ///< draw the garment's mesh edges, darkened, over its panels
  double seamWidth_px = 1.6;  ///< seam line width in output pixels
  double wireWidth_px = 1.0;
  /// How far behind the visible surface a seam point may lie and still be drawn, metres: seams lie on the
  /// surface, so this only absorbs interpolation differences; hidden seams are centimetres behind.
  double seamDepthTolerance_m = 0.006;
  bool groundShadow = true;           ///< a soft contact shadow on the floor under the figure (perspective only)
  Rgb8 backgroundTop{236, 237, 240};  ///< light neutral studio backdrop, top to bottom gradient
  Rgb8 backgroundBottom{214, 215, 219};
  Rgb8 bodyColour{196, 188, 180};  ///< matte warm grey, like a dress form
  Rgb8 seamColour{48, 44, 52};
};

/// The garment colour for a panel index: a fixed palette of soft, distinct hues, repeating after its end.
Rgb8 panelColour(int panel);
int panelPaletteSize();

/// The union of the body's and the garment's vertices (for framing).
std::vector<Vec3> scenePoints(const RenderScene& scene);

/// Renders the scene through `camera` into a camera.width × camera.height picture. Triangles with a vertex
/// at or behind the camera plane are skipped (frameView() never produces any).
Image renderScene(const RenderScene& scene, const Camera& camera, const RenderOptions& options = {});

}  // namespace seamster
