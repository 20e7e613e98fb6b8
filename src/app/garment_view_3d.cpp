#include "garment_view_3d.h"

#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "pattern_style.h"

namespace seamster::app {

namespace {

// Lambert with a headlight plus a little ambient, lit from either side: cloth has no inside to hide.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
uniform mat4 modelView;
uniform mat4 projection;
out vec3 viewNormal;
out vec3 viewPosition;
out vec3 baseColour;
void main() {
  vec4 p = modelView * vec4(position, 1.0);
  viewPosition = p.xyz;
  viewNormal = mat3(modelView) * normal;
  baseColour = colour;
  gl_Position = projection * p;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 viewNormal;
in vec3 viewPosition;
in vec3 baseColour;
uniform float lineShade;
out vec4 fragColour;
void main() {
  vec3 n = normalize(viewNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 toEye = normalize(-viewPosition);
  vec3 key = normalize(vec3(0.35, 0.6, 1.0));
  float diffuse = 0.6 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, toEye), 0.0);
  vec3 c = baseColour * (0.22 + diffuse);
  fragColour = vec4(lineShade > 0.0 ? baseColour * lineShade : c, 1.0);
}
)";

constexpr int kFloatsPerVertex = 9;  // position, normal, colour
const QVector3D kBodyColour(0.80f, 0.77f, 0.74f);

QVector3D toQt(const Vec3& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())}; }

// Area-weighted vertex normals: the sum of the unnormalised face normals around each vertex.
std::vector<Vec3> vertexNormals(const std::vector<Vec3>& p, const std::vector<Triangle>& triangles) {
  std::vector<Vec3> n(p.size(), Vec3::Zero());
  for (const Triangle& t : triangles) {
    const Vec3 face = (p[static_cast<std::size_t>(t[1])] - p[static_cast<std::size_t>(t[0])])
                          .cross(p[static_cast<std::size_t>(t[2])] - p[static_cast<std::size_t>(t[0])]);
    for (int k = 0; k < 3; ++k) n[static_cast<std::size_t>(t[k])] += face;
  }
  for (Vec3& v : n) v = v.norm() > 0.0 ? Vec3(v.normalized()) : Vec3(0.0, 0.0, 1.0);
  return n;
}

QSurfaceFormat coreFormat() {
  QSurfaceFormat f;
  f.setVersion(3, 3);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setSamples(4);
  return f;
}

}  // namespace

GarmentView3D::GarmentView3D(QWidget* parent) : QOpenGLWidget(parent) {
  setFormat(coreFormat());
  setMinimumSize(200, 200);
  setFocusPolicy(Qt::ClickFocus);
}

GarmentView3D::~GarmentView3D() { cleanup(); }

void GarmentView3D::setBody(const TriMesh& body) {
  bodyMesh_ = body;
  body_.dirty = true;
  update();
}

void GarmentView3D::setGarment(std::vector<Triangle> triangles, std::vector<int> panelOf, std::vector<Vec3> positions) {
  garmentTriangles_ = std::move(triangles);
  garmentPositions_ = std::move(positions);
  garmentColours_.clear();
  for (int panel : panelOf) {
    const QColor c = style::panelFill(panel).darker(115);
    garmentColours_.emplace_back(c.redF(), c.greenF(), c.blueF());
  }
  frame_.reset();
  uploadedFrame_.reset();
  garment_.dirty = true;
  update();
}

void GarmentView3D::setFrame(sim::FramePtr frame) {
  if (!frame || frame->positions.size() != garmentColours_.size()) return;
  frame_ = std::move(frame);
  update();
}

void GarmentView3D::setWireframe(bool on) {
  wireframe_ = on;
  update();
}

void GarmentView3D::setView(ViewDirection direction) {
  pitch_ = 0.08f;
  yaw_ = direction == ViewDirection::Front ? 0.0f : direction == ViewDirection::Side ? 1.5707963f : 3.1415927f;
  fit();
}

void GarmentView3D::fit() {
  Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
  const auto grow = [&](const std::vector<Vec3>& points) {
    for (const Vec3& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  };
  grow(bodyMesh_.vertices);
  grow(frame_ ? frame_->positions : garmentPositions_);
  if (lo.x() > hi.x()) return;
  target_ = toQt(0.5 * (lo + hi));
  // Far enough that the box's height fits the 35° vertical field and its widest side the horizontal one,
  // measured from the box's near face, with a little margin.
  const Vec3 size = hi - lo;
  const double tanHalf = std::tan(0.5 * 35.0 * M_PI / 180.0);
  const double aspect = static_cast<double>(width()) / std::max(1, height());
  const double across = std::max(size.x(), size.z());
  distance_ = static_cast<float>(1.06 * std::max(0.5 * size.y() / tanHalf, 0.5 * across / (tanHalf * aspect)) +
                                 0.5 * across);
  update();
}

QMatrix4x4 GarmentView3D::viewMatrix() const {
  const QVector3D dir(std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), std::cos(yaw_) * std::cos(pitch_));
  QMatrix4x4 m;
  m.lookAt(target_ + distance_ * dir, target_, QVector3D(0, 1, 0));
  return m;
}

void GarmentView3D::initializeGL() {
  // The context may be recreated (the widget moved to another window): free the old resources first.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &GarmentView3D::cleanup);
  glReady_ = initializeOpenGLFunctions();
  if (!glReady_) return;
  program_ = std::make_unique<QOpenGLShaderProgram>();
  glReady_ = program_->addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader) &&
             program_->addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader) && program_->link();
  if (!glReady_) return;
  for (GpuMesh* gpu : {&body_, &garment_}) {
    gpu->vao.create();
    gpu->vertices.create();
    gpu->indices.create();
    gpu->dirty = true;
  }
  uploadedFrame_.reset();
  glEnable(GL_DEPTH_TEST);
}

void GarmentView3D::cleanup() {
  if (!program_) return;
  makeCurrent();
  for (GpuMesh* gpu : {&body_, &garment_}) {
    gpu->vao.destroy();
    gpu->vertices.destroy();
    gpu->indices.destroy();
    gpu->indexCount = 0;
  }
  program_.reset();
  glReady_ = false;
  doneCurrent();
}

void GarmentView3D::upload(GpuMesh& gpu, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                           const std::vector<QVector3D>& colours) {
  const std::vector<Vec3> normals = vertexNormals(positions, triangles);
  std::vector<float> interleaved;
  interleaved.reserve(positions.size() * kFloatsPerVertex);
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const QVector3D c = colours.empty() ? kBodyColour : colours[i];
    for (const Vec3& v : {positions[i], normals[i]})
      for (int k = 0; k < 3; ++k) interleaved.push_back(static_cast<float>(v[k]));
    interleaved.insert(interleaved.end(), {c.x(), c.y(), c.z()});
  }
  QOpenGLVertexArrayObject::Binder bind(&gpu.vao);
  gpu.vertices.bind();
  gpu.vertices.allocate(interleaved.data(), static_cast<int>(interleaved.size() * sizeof(float)));
  if (gpu.dirty) {
    std::vector<unsigned> index;
    index.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
      for (int k = 0; k < 3; ++k) index.push_back(static_cast<unsigned>(t[k]));
    gpu.indices.bind();
    gpu.indices.allocate(index.data(), static_cast<int>(index.size() * sizeof(unsigned)));
    gpu.indexCount = static_cast<int>(index.size());
    const int stride = kFloatsPerVertex * static_cast<int>(sizeof(float));
    for (int attribute = 0; attribute < 3; ++attribute) {
      program_->enableAttributeArray(attribute);
      program_->setAttributeBuffer(attribute, GL_FLOAT, attribute * 3 * static_cast<int>(sizeof(float)), 3, stride);
    }
    gpu.dirty = false;
  }
}

void GarmentView3D::draw(GpuMesh& gpu) {
  if (gpu.indexCount == 0) return;
  QOpenGLVertexArrayObject::Binder bind(&gpu.vao);
  glDrawElements(GL_TRIANGLES, gpu.indexCount, GL_UNSIGNED_INT, nullptr);
}

void GarmentView3D::resizeGL(int, int) {}

void GarmentView3D::paintGL() {
  if (!glReady_) return;
  const QColor bg = style::kBackground;
  glClearColor(bg.redF(), bg.greenF(), bg.blueF(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  program_->bind();
  if (body_.dirty) upload(body_, bodyMesh_.vertices, bodyMesh_.triangles, {});
  if (garment_.dirty || frame_ != uploadedFrame_) {
    upload(garment_, frame_ ? frame_->positions : garmentPositions_, garmentTriangles_, garmentColours_);
    uploadedFrame_ = frame_;
  }
  QMatrix4x4 projection;
  const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(1, height()));
  projection.perspective(35.0f, aspect, 0.02f * distance_, 20.0f * distance_);
  program_->setUniformValue("projection", projection);
  program_->setUniformValue("modelView", viewMatrix());
  program_->setUniformValue("lineShade", 0.0f);
  draw(body_);
  draw(garment_);
  if (wireframe_) {
    // The edges drawn a hair in front of the shaded cloth they lie on.
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    program_->setUniformValue("lineShade", 0.45f);
    draw(garment_);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_POLYGON_OFFSET_LINE);
  }
  program_->release();
}

void GarmentView3D::mousePressEvent(QMouseEvent* e) { lastMouse_ = e->position().toPoint(); }

void GarmentView3D::mouseMoveEvent(QMouseEvent* e) {
  const QPoint d = e->position().toPoint() - lastMouse_;
  lastMouse_ = e->position().toPoint();
  if (e->buttons() & Qt::LeftButton) {
    // Orbit: a full drag across the view turns the camera by about one and a half turns.
    yaw_ -= 0.01f * static_cast<float>(d.x());
    pitch_ = std::clamp(pitch_ + 0.01f * static_cast<float>(d.y()), -1.5f, 1.5f);
  } else if (e->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    // Pan in the view plane, scaled so the point under the pointer follows it.
    const QMatrix4x4 inv = viewMatrix().inverted();
    const float perPixel = 2.0f * distance_ * std::tan(0.5f * 35.0f * 3.1415927f / 180.0f) /
                           static_cast<float>(std::max(1, height()));
    const QVector3D right = inv.mapVector(QVector3D(1, 0, 0)), up = inv.mapVector(QVector3D(0, 1, 0));
    target_ += perPixel * (-static_cast<float>(d.x()) * right + static_cast<float>(d.y()) * up);
  }
  update();
}

void GarmentView3D::wheelEvent(QWheelEvent* e) {
  distance_ *= std::pow(0.9f, static_cast<float>(e->angleDelta().y()) / 120.0f);
  update();
}

}  // namespace seamster::app
