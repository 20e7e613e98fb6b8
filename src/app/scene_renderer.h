// The 3D view's renderer on a thread of its own. The GUI thread describes a picture as an immutable
// request (camera, size, the body and garment it shows, the frame, the colouring) and posts it; the
// render thread draws the newest request with OpenGL 3.3 core into a multisampled framebuffer object on
// an offscreen surface, reads it back into an image and hands that back. Requests that arrive while one
// is drawn replace each other, so the renderer shows the newest state at the rate it can draw, and the
// GUI thread never waits for OpenGL (with software OpenGL a picture takes 15–70 ms, measured in
// docs/app.md) — except in grab(), which tests and exports use to get the picture of a given state.
#pragma once

#include <QImage>
#include <QMatrix4x4>
#include <QOffscreenSurface>
#include <QVector3D>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "seamster/mesh/tri_mesh.h"
#include "seamster/sim/sim_frame.h"
#include "strain_map.h"

namespace seamster::app {

/// What does not change while a garment is shown: its triangles, start positions, panel colours and the
/// edges the strain map measures.
struct GarmentGeometry {
  std::vector<Triangle> triangles;
  std::vector<Vec3> start;  ///< m
  std::vector<Vec2> flat;   ///< m, each vertex in its flat panel: the UVs of the checker texture
  std::vector<int> panelOf;
  std::vector<QVector3D> panelColours;  ///< per vertex
  StrainMap strain;
};

struct SceneRequest {
  long id = 0;
  QSize pixels;
  qreal devicePixelRatio = 1.0;
  QMatrix4x4 projection, view;
  std::shared_ptr<const TriMesh> body;                ///< null: no body
  std::shared_ptr<const GarmentGeometry> garment;     ///< null: no garment
  sim::FramePtr frame;                                ///< null: the garment's start positions
  bool wireframe = false, strainMap = false;
  double checker = 0.0;                               ///< m, side of the UV checker's squares; 0: none
  std::vector<Vec3> ribbon;                           ///< lines on the surfaces (path, seams) as triangles, m
  std::vector<QVector3D> ribbonColours;               ///< per ribbon corner
};

struct RenderedScene {
  long id = 0;
  QImage image;
  double strainRange = 0.0;  ///< the legend's half range, when the strain map was drawn
};

class SceneRenderer {
 public:
  /// `rendered` is called on the render thread after each picture.
  explicit SceneRenderer(std::function<void()> rendered);
  ~SceneRenderer();

  /// Replaces any request not yet started.
  void request(SceneRequest r);
  /// The newest finished picture, if any.
  std::optional<RenderedScene> latest() const;
  /// Waits (up to `timeoutMs`) for the picture of request `id` or a newer one.
  std::optional<RenderedScene> waitFor(long id, int timeoutMs = 20000) const;
  /// Whether OpenGL 3.3 core came up (false before the first picture and when it did not).
  bool glReady() const { return glReady_.load(); }

 private:
  void renderLoop();

  std::function<void()> rendered_;
  std::unique_ptr<QOffscreenSurface> surface_;  // created on the GUI thread, used on the render thread
  mutable std::mutex mutex_;
  mutable std::condition_variable wake_, done_;
  std::optional<SceneRequest> pending_;  // guarded by mutex_, as are quit_ and latest_
  bool quit_ = false;
  std::optional<RenderedScene> latest_;
  std::atomic<bool> glReady_{false};
  std::thread thread_;  // last: started once everything else exists
};

}  // namespace seamster::app
