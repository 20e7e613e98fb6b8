// The 3D view: the body and the garment, each panel in its 2D editor colour (optionally with a UV checker
// from the flat panels) or in the strain colour map, its seams drawn as lines, orbited, panned and zoomed
// with the mouse; Ctrl+click picks surface points; Shift+drag moves a panel in the view plane and Alt+drag
// turns it about the body's vertical axis (each drag ends in one `panelMoved`); vertices that start inside
// the body are drawn in a warning colour with a warning text.
//
// It is a plain raster widget showing pictures drawn by a SceneRenderer on its own thread (OpenGL 3.3
// core into an offscreen framebuffer, read back). A QOpenGLWidget would be simpler, but putting one
// into a window makes Qt composite the whole window through OpenGL on every update of any widget in it
// (the progress bar, a label), and draws the scene on the GUI thread; with software OpenGL those cost
// 60–140 ms and 15–70 ms per update on the test machine and were what held up the GUI during a Sew run
// (docs/app.md). Here the GUI thread only describes the picture and paints the finished image. The
// garment follows the sewing frames, the newest frame only, so a slow display never holds the solver.
#pragma once

#include <QImage>
#include <QMatrix4x4>
#include <QVector3D>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "placement_fit.h"
#include "scene_renderer.h"
#include "seamster/mesh/tri_mesh.h"
#include "seamster/sim/sim_frame.h"

namespace seamster::app {

enum class ViewDirection { Front, Side, Back };

/// A point on a surface under the pointer: which mesh, the nearest vertex of the hit triangle and where
/// the ray met the triangle (m).
struct SurfacePick {
  enum class Mesh { Body, Garment } mesh = Mesh::Body;
  int vertex = -1;
  Vec3 point = Vec3::Zero();
};

class GarmentView3D : public QWidget {
  Q_OBJECT

 public:
  explicit GarmentView3D(QWidget* parent = nullptr);
  ~GarmentView3D() override;

  /// The body in metres (Y up, facing +Z); an empty mesh shows none.
  void setBody(const TriMesh& body);
  const TriMesh& body() const { return *body_; }
  /// The garment's triangles, the panel of each vertex, its start positions (m) and its flat rest shape
  /// (m, for the strain map).
  void setGarment(std::vector<Triangle> triangles, std::vector<int> panelOf, std::vector<Vec3> positions,
                  const std::vector<Vec2>& flat);
  /// New positions for the garment's vertices; drawn at the next paint.
  void setFrame(sim::FramePtr frame);
  sim::FramePtr frame() const { return frame_; }
  /// The garment's positions as drawn: the latest frame's, else the start positions.
  const std::vector<Vec3>& garmentPositions() const;
  const std::vector<Triangle>& garmentTriangles() const;

  void setView(ViewDirection direction);
  /// Frames the body and garment so both fill the view.
  void fit();
  void setWireframe(bool on);
  /// A checker of 5 cm squares of the flat panels over the panel colours.
  void setChecker(bool on);
  bool checker() const { return checker_; }
  /// The seams as chains of garment vertices (each side of a seam one chain), drawn in `colours` (one per
  /// chain) on the garment as it moves; `setSeamLines` shows or hides them.
  void setSeams(std::vector<std::vector<int>> chains, std::vector<QColor> colours);
  void setSeamLines(bool on);
  /// Vertices drawn in the warning colour with `text` over the view (empty: none).
  void setWarning(std::vector<int> vertices, const QString& text);
  QString warningText() const { return warningText_; }
  /// Whether Shift/Alt+drag may move panels (not while a run is under way).
  void setPanelEditing(bool on) { panelEditing_ = on; }
  /// Colours the garment by edge strain against its flat pattern, with a legend (strain_map.h).
  void setStrainMap(bool on);
  bool strainMap() const { return strainMap_; }
  /// The legend's half range (strain, not %) of the picture shown last.
  double strainRange() const;

  /// A polyline drawn on top of the surfaces (a path between picked points), m; empty removes it.
  void setOverlayPath(std::vector<Vec3> path);
  /// Marked points (picked vertices), m.
  void setMarkers(std::vector<Vec3> points);
  /// The surface under a widget pixel: the nearest hit of the ray through it, garment or body.
  std::optional<SurfacePick> pick(const QPointF& pixel) const;
  /// The widget pixel a point projects to.
  QPointF project(const Vec3& p) const;

  /// The picture as shown: the rendered scene and the overlays (legend). Renders first if needed.
  QImage grabFramebuffer();
  /// Whether OpenGL 3.3 core came up; false means the view draws only a notice.
  bool glReady() const { return renderer_->glReady(); }
  QSize sizeHint() const override { return {520, 640}; }

 signals:
  /// A click (no drag) on a surface with Ctrl held: used to pick points for measuring.
  void picked(const SurfacePick& pick);
  /// A new body or garment: picked vertex numbers no longer mean the same points.
  void surfacesChanged();
  /// A Shift or Alt drag ended: `panel` was moved by `motion` (millimetres, world coordinates).
  void panelMoved(int panel, const RigidMotion& motion);

 protected:
  void paintEvent(QPaintEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;
  void showEvent(QShowEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  void changed();  // the picture is out of date: ask for a new one (once per event-loop pass)
  SceneRequest describe();
  void ribbons(SceneRequest& r) const;
  void addRibbon(const std::vector<Vec3>& line, const QColor& colour, SceneRequest& r) const;
  std::shared_ptr<const GarmentGeometry> recoloured(std::shared_ptr<const GarmentGeometry> g) const;
  void dragPanel(const QPoint& delta);
  void paintOverlay(QPainter& p, double strainRange);
  QMatrix4x4 viewMatrix() const;
  QMatrix4x4 projectionMatrix() const;

  std::unique_ptr<SceneRenderer> renderer_;
  long requested_ = 0;
  bool requestQueued_ = false;
  bool wireframe_ = false, strainMap_ = false, checker_ = false, seamLines_ = true, panelEditing_ = true;
  std::shared_ptr<const TriMesh> body_ = std::make_shared<const TriMesh>();
  std::shared_ptr<const GarmentGeometry> garment_;
  std::vector<QVector3D> panelColours_;  // the garment's colours before any warning colour
  std::vector<std::vector<int>> seams_;
  std::vector<QColor> seamColours_;
  std::vector<int> warned_;
  QString warningText_;
  // A panel drag: the panel, whether it turns (Alt) or moves (Shift), the garment as it was at the press,
  // the motion so far (m) and, for a move, the picked point's depth in front of the eye.
  enum class Drag { None, Move, Turn } drag_ = Drag::None;
  int dragPanel_ = -1;
  std::shared_ptr<const GarmentGeometry> dragStart_;
  RigidMotion dragMotion_;
  double dragDepth_ = 0.0, dragAngle_ = 0.0;
  sim::FramePtr frame_;
  std::vector<Vec3> path_, markers_;

  // Orbit camera: looks at target_ from `distance_` along the direction given by yaw and pitch (radians).
  QVector3D target_{0.0f, 1.0f, 0.0f};
  float distance_ = 3.0f, yaw_ = 0.0f, pitch_ = 0.1f;
  QPoint lastMouse_, pressMouse_;
};

}  // namespace seamster::app
