#include "scene_renderer.h"

#include <QOpenGLBuffer>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLShaderProgram>
#include <QOpenGLVertexArrayObject>
#include <Eigen/Geometry>

#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "pattern_style.h"

namespace seamster::app {

namespace {

// Lambert with a headlight plus a little ambient, lit from either side: cloth has no inside to hide.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
layout(location = 3) in vec2 texcoord;
uniform mat4 modelView;
uniform mat4 projection;
out vec3 viewNormal;
out vec3 viewPosition;
out vec3 baseColour;
out vec2 uv;
void main() {
  vec4 p = modelView * vec4(position, 1.0);
  viewPosition = p.xyz;
  viewNormal = mat3(modelView) * normal;
  baseColour = colour;
  uv = texcoord;
  gl_Position = projection * p;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 viewNormal;
in vec3 viewPosition;
in vec3 baseColour;
in vec2 uv;
uniform float lineShade;
uniform float checker;
out vec4 fragColour;
void main() {
  vec3 n = normalize(viewNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 toEye = normalize(-viewPosition);
  vec3 key = normalize(vec3(0.35, 0.6, 1.0));
  float diffuse = 0.6 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, toEye), 0.0);
  vec3 c = baseColour * (0.22 + diffuse);
  // The UV checker: squares of the flat pattern, so the fabric's grain and any distortion show.
  if (checker > 0.0 && mod(floor(uv.x / checker) + floor(uv.y / checker), 2.0) > 0.5) c *= 0.62;
  fragColour = vec4(lineShade > 0.0 ? baseColour * lineShade : c, 1.0);
}
)";

constexpr int kFloatsPerVertex = 11;  // position, normal, colour, texture coordinates
const QVector3D kBodyColour(0.80f, 0.77f, 0.74f);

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
  return f;
}

struct GpuMesh {
  QOpenGLVertexArrayObject vao;
  QOpenGLBuffer vertices{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer indices{QOpenGLBuffer::IndexBuffer};
  int indexCount = 0;
};

// Everything OpenGL, created, used and destroyed on the render thread.
class GlScene : protected QOpenGLFunctions_3_3_Core {
 public:
  explicit GlScene(QOffscreenSurface& surface) : surface_(surface) {
    context_.setFormat(coreFormat());
    ready_ = context_.create() && context_.makeCurrent(&surface_) && initializeOpenGLFunctions() &&
             program_.addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader) &&
             program_.addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader) && program_.link();
    if (!ready_) return;
    for (GpuMesh* gpu : {&body_, &garment_, &ribbon_}) {
      gpu->vao.create();
      gpu->vertices.create();
      gpu->indices.create();
    }
  }

  ~GlScene() {
    if (!context_.makeCurrent(&surface_)) return;
    for (GpuMesh* gpu : {&body_, &garment_, &ribbon_}) {
      gpu->vao.destroy();
      gpu->vertices.destroy();
      gpu->indices.destroy();
    }
    fbo_.reset();
    program_.removeAllShaders();
    context_.doneCurrent();
  }

  bool ready() const { return ready_; }

  RenderedScene render(const SceneRequest& r) {
    RenderedScene out{r.id, {}, 0.0};
    context_.makeCurrent(&surface_);
    if (!fbo_ || fbo_->size() != r.pixels) {
      QOpenGLFramebufferObjectFormat format;
      format.setAttachment(QOpenGLFramebufferObject::Depth);
      format.setSamples(4);
      fbo_ = std::make_unique<QOpenGLFramebufferObject>(r.pixels, format);
    }
    fbo_->bind();
    glViewport(0, 0, r.pixels.width(), r.pixels.height());
    glEnable(GL_DEPTH_TEST);
    const QColor bg = style::kBackground;
    glClearColor(bg.redF(), bg.greenF(), bg.blueF(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    program_.bind();
    uploadBody(r.body);
    out.strainRange = uploadGarment(r);
    uploadRibbon(r.ribbon, r.ribbonColours);
    program_.setUniformValue("projection", r.projection);
    program_.setUniformValue("modelView", r.view);
    program_.setUniformValue("lineShade", 0.0f);
    program_.setUniformValue("checker", 0.0f);
    draw(body_);
    program_.setUniformValue("checker", static_cast<float>(r.checker));
    draw(garment_);
    program_.setUniformValue("checker", 0.0f);
    if (r.wireframe) {
      // The edges drawn a hair in front of the shaded cloth they lie on.
      glEnable(GL_POLYGON_OFFSET_LINE);
      glPolygonOffset(-1.0f, -1.0f);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      program_.setUniformValue("lineShade", 0.45f);
      draw(garment_);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
      glDisable(GL_POLYGON_OFFSET_LINE);
    }
    if (ribbon_.indexCount > 0) {
      // The path lies on the surface it was found on: a slightly nearer depth range keeps that surface
      // from hiding it (a few millimetres at 3 m), while the far side of the body still does.
      glDepthRange(0.0, 1.0 - 3e-5);
      program_.setUniformValue("lineShade", 1.0f);
      draw(ribbon_);
      glDepthRange(0.0, 1.0);
    }
    program_.release();
    fbo_->release();
    out.image = fbo_->toImage();  // resolves the samples and turns the rows top down
    out.image.setDevicePixelRatio(r.devicePixelRatio);
    context_.doneCurrent();
    return out;
  }

 private:
  void upload(GpuMesh& gpu, const std::vector<Vec3>& positions, const std::vector<Vec3>& normals,
              const std::vector<QVector3D>& colours, const std::vector<unsigned>* index,
              const std::vector<Vec2>& uv = {}) {
    std::vector<float> interleaved;
    interleaved.reserve(positions.size() * kFloatsPerVertex);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const QVector3D c = colours.empty() ? kBodyColour : colours[i];
      for (const Vec3& v : {positions[i], normals[i]})
        for (int k = 0; k < 3; ++k) interleaved.push_back(static_cast<float>(v[k]));
      interleaved.insert(interleaved.end(), {c.x(), c.y(), c.z()});
      const Vec2 t = uv.empty() ? Vec2::Zero() : uv[i];
      interleaved.insert(interleaved.end(), {static_cast<float>(t.x()), static_cast<float>(t.y())});
    }
    QOpenGLVertexArrayObject::Binder bind(&gpu.vao);
    gpu.vertices.bind();
    gpu.vertices.allocate(interleaved.data(), static_cast<int>(interleaved.size() * sizeof(float)));
    if (!index) return;
    gpu.indices.bind();
    gpu.indices.allocate(index->data(), static_cast<int>(index->size() * sizeof(unsigned)));
    gpu.indexCount = static_cast<int>(index->size());
    const int stride = kFloatsPerVertex * static_cast<int>(sizeof(float));
    for (int attribute = 0; attribute < 4; ++attribute) {
      program_.enableAttributeArray(attribute);
      program_.setAttributeBuffer(attribute, GL_FLOAT, attribute * 3 * static_cast<int>(sizeof(float)),
                                  attribute < 3 ? 3 : 2, stride);
    }
  }

  static std::vector<unsigned> indexOf(const std::vector<Triangle>& triangles) {
    std::vector<unsigned> index;
    index.reserve(triangles.size() * 3);
    for (const Triangle& t : triangles)
      for (int k = 0; k < 3; ++k) index.push_back(static_cast<unsigned>(t[k]));
    return index;
  }

  void uploadBody(const std::shared_ptr<const TriMesh>& body) {
    if (body == body_shown_) return;
    body_shown_ = body;
    const TriMesh empty;
    const TriMesh& m = body ? *body : empty;
    const std::vector<unsigned> index = indexOf(m.triangles);
    upload(body_, m.vertices, vertexNormals(m.vertices, m.triangles), {}, &index);
  }

  // Positions (and colours) follow the frame; the triangles only change with the garment.
  double uploadGarment(const SceneRequest& r) {
    const bool newGarment = r.garment != garment_shown_;
    if (!newGarment && r.frame == frame_shown_ && r.strainMap == strain_shown_) return strainRange_;
    garment_shown_ = r.garment;
    frame_shown_ = r.frame;
    strain_shown_ = r.strainMap;
    strainRange_ = 0.0;
    if (!r.garment) {
      const std::vector<unsigned> none;
      upload(garment_, {}, {}, {}, &none);
      return 0.0;
    }
    const GarmentGeometry& g = *r.garment;
    const std::vector<Vec3>& x = r.frame && r.frame->positions.size() == g.start.size() ? r.frame->positions : g.start;
    std::vector<QVector3D> colours = g.panelColours;
    if (r.strainMap) {
      const std::vector<double> strain = g.strain.vertexStrain(x);
      strainRange_ = strainRange(strain);
      for (std::size_t i = 0; i < strain.size(); ++i) {
        const QColor c = strainColour(strain[i], strainRange_);
        colours[i] = QVector3D(c.redF(), c.greenF(), c.blueF());
      }
    }
    const std::vector<unsigned> index = newGarment ? indexOf(g.triangles) : std::vector<unsigned>{};
    upload(garment_, x, vertexNormals(x, g.triangles), colours, newGarment ? &index : nullptr, g.flat);
    return strainRange_;
  }

  void uploadRibbon(const std::vector<Vec3>& corners, const std::vector<QVector3D>& colours) {
    if (corners.empty() && ribbon_.indexCount == 0) return;
    std::vector<unsigned> index(corners.size());
    for (std::size_t i = 0; i < index.size(); ++i) index[i] = static_cast<unsigned>(i);
    upload(ribbon_, corners, std::vector<Vec3>(corners.size(), Vec3::UnitZ()), colours, &index);
  }

  void draw(GpuMesh& gpu) {
    if (gpu.indexCount == 0) return;
    QOpenGLVertexArrayObject::Binder bind(&gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.indexCount, GL_UNSIGNED_INT, nullptr);
  }

  QOffscreenSurface& surface_;
  QOpenGLContext context_;
  QOpenGLShaderProgram program_;
  std::unique_ptr<QOpenGLFramebufferObject> fbo_;
  GpuMesh body_, garment_, ribbon_;
  bool ready_ = false;
  // What the buffers hold now (held, so a pointer is never reused for something else while compared).
  std::shared_ptr<const TriMesh> body_shown_;
  std::shared_ptr<const GarmentGeometry> garment_shown_;
  sim::FramePtr frame_shown_;
  bool strain_shown_ = false;
  double strainRange_ = 0.0;
};

}  // namespace

SceneRenderer::SceneRenderer(std::function<void()> rendered)
    : rendered_(std::move(rendered)), surface_(std::make_unique<QOffscreenSurface>()) {
  surface_->setFormat(coreFormat());
  surface_->create();
  // A std::thread rather than a QThread: its join is one ThreadSanitizer sees (QThread::wait sits on
  // Qt's futex-based wait condition, invisible to it in an uninstrumented Qt).
  thread_ = std::thread([this] { renderLoop(); });
}

SceneRenderer::~SceneRenderer() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void SceneRenderer::request(SceneRequest r) {
  {
    std::lock_guard lock(mutex_);
    pending_ = std::move(r);
  }
  wake_.notify_all();
}

std::optional<RenderedScene> SceneRenderer::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

std::optional<RenderedScene> SceneRenderer::waitFor(long id, int timeoutMs) const {
  std::unique_lock lock(mutex_);
  done_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return latest_ && latest_->id >= id; });
  if (latest_ && latest_->id >= id) return latest_;
  return std::nullopt;
}

void SceneRenderer::renderLoop() {
#ifdef __linux__
  // Drawing yields to the GUI thread (nice 2: two thirds of its share), which must answer input at
  // once; software OpenGL's rasterising threads start from here and inherit it. Above the solver (5).
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 2);
#endif
  GlScene gl(*surface_);
  glReady_ = gl.ready();
  for (;;) {
    SceneRequest r;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || pending_; });
      if (quit_) return;
      r = std::move(*pending_);
      pending_.reset();
    }
    std::optional<RenderedScene> shown;
    RenderedScene scene;
    if (gl.ready() && r.pixels.width() > 0 && r.pixels.height() > 0) {
      scene = gl.render(r);
    } else {
      scene.id = r.id;
      scene.image = QImage(r.pixels.expandedTo(QSize(1, 1)), QImage::Format_RGB32);
      scene.image.fill(style::kBackground);
      scene.image.setDevicePixelRatio(r.devicePixelRatio);
    }
    {
      std::lock_guard lock(mutex_);
      shown = std::move(scene);
      std::swap(latest_, shown);
    }
    shown.reset();  // the previous picture is freed outside the lock
    done_.notify_all();
    rendered_();
  }
}

}  // namespace seamster::app
