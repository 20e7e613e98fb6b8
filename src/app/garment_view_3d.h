// The 3D view: the body and the garment shaded with OpenGL 3.3 core shaders, each panel in its 2D
// editor colour, orbited, panned and zoomed with the mouse. The garment's triangles are set once per
// sewing setup; its positions follow the sewing frames, uploaded when the view paints (the latest frame
// only, so a slow display never holds the solver back). GL resources are freed when the context goes.
#pragma once

#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <QOpenGLWidget>
#include <QVector3D>
#include <memory>
#include <vector>

#include "seamster/mesh/tri_mesh.h"
#include "seamster/sim/sim_frame.h"

namespace seamster::app {

enum class ViewDirection { Front, Side, Back };

class GarmentView3D : public QOpenGLWidget, protected QOpenGLFunctions_3_3_Core {
  Q_OBJECT

 public:
  explicit GarmentView3D(QWidget* parent = nullptr);
  ~GarmentView3D() override;

  /// The body in metres (Y up, facing +Z); an empty mesh shows none.
  void setBody(const TriMesh& body);
  /// The garment's triangles, the panel of each vertex and its start positions (m).
  void setGarment(std::vector<Triangle> triangles, std::vector<int> panelOf, std::vector<Vec3> positions);
  /// New positions for the garment's vertices; drawn at the next paint.
  void setFrame(sim::FramePtr frame);
  sim::FramePtr frame() const { return frame_; }

  void setView(ViewDirection direction);
  /// Frames the body and garment so both fill the view.
  void fit();
  void setWireframe(bool on);

  /// Whether OpenGL 3.3 core came up; false means the view draws nothing.
  bool glReady() const { return glReady_; }
  QSize sizeHint() const override { return {520, 640}; }

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  struct GpuMesh {
    QOpenGLVertexArrayObject vao;
    QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
    QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
    int indexCount = 0;
    bool dirty = true;
  };
  void cleanup();
  void upload(GpuMesh& gpu, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
              const std::vector<QVector3D>& colours);
  void draw(GpuMesh& gpu);
  QMatrix4x4 viewMatrix() const;

  std::unique_ptr<QOpenGLShaderProgram> program_;
  GpuMesh body_, garment_;
  bool glReady_ = false;
  bool wireframe_ = false;

  TriMesh bodyMesh_;
  std::vector<Triangle> garmentTriangles_;
  std::vector<QVector3D> garmentColours_;
  std::vector<Vec3> garmentPositions_;
  sim::FramePtr frame_, uploadedFrame_;

  // Orbit camera: looks at target_ from `distance_` along the direction given by yaw and pitch (radians).
  QVector3D target_{0.0f, 1.0f, 0.0f};
  float distance_ = 3.0f, yaw_ = 0.0f, pitch_ = 0.1f;
  QPoint lastMouse_;
};

}  // namespace seamster::app
