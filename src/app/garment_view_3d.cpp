#include "garment_view_3d.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "pattern_style.h"
#include "ray_pick.h"
#include "seamster/core/units.h"

namespace seamster::app {

namespace {

constexpr float kFieldOfView = 35.0f;  // degrees, vertical
constexpr double kCheckerSquare = 0.05;  // m of fabric
constexpr double kTurnPerPixel = 0.01;   // radians of an Alt drag
const QColor kPathColour(0xe0, 0x7b, 0x00);
const QColor kInsideColour(0xe8, 0x10, 0x10);
const std::vector<Vec3> kNoPositions;
const std::vector<Triangle> kNoTriangles;

QVector3D toQt(const Vec3& v) { return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())}; }
Vec3 fromQt(const QVector3D& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

GarmentView3D::GarmentView3D(QWidget* parent)
    : QWidget(parent),
      renderer_(std::make_unique<SceneRenderer>([this] {
        // On the render thread: have the GUI thread paint the new picture.
        QMetaObject::invokeMethod(this, [this] { update(); }, Qt::QueuedConnection);
      })) {
  setMinimumSize(200, 200);
  setFocusPolicy(Qt::ClickFocus);
  // Every pixel comes from the rendered picture: nothing behind it needs painting first.
  setAttribute(Qt::WA_OpaquePaintEvent);
}

GarmentView3D::~GarmentView3D() { renderer_.reset(); }

void GarmentView3D::changed() {
  // Many changes in one pass of the event loop (a new garment, then fit) make one request; none while
  // hidden (showEvent asks then).
  if (requestQueued_ || !isVisible()) return;
  requestQueued_ = true;
  QMetaObject::invokeMethod(
      this,
      [this] {
        requestQueued_ = false;
        renderer_->request(describe());
      },
      Qt::QueuedConnection);
}

void GarmentView3D::showEvent(QShowEvent*) { changed(); }
void GarmentView3D::resizeEvent(QResizeEvent*) { changed(); }

SceneRequest GarmentView3D::describe() {
  SceneRequest r;
  r.id = ++requested_;
  r.devicePixelRatio = devicePixelRatioF();
  r.pixels = (QSizeF(size()) * r.devicePixelRatio).toSize();
  r.projection = projectionMatrix();
  r.view = viewMatrix();
  r.body = body_->triangles.empty() ? nullptr : body_;
  r.garment = garment_;
  r.frame = frame_;
  r.wireframe = wireframe_;
  r.strainMap = strainMap_;
  r.checker = checker_ ? kCheckerSquare : 0.0;
  ribbons(r);
  return r;
}

void GarmentView3D::setBody(const TriMesh& body) {
  body_ = std::make_shared<const TriMesh>(body);
  changed();
  emit surfacesChanged();
}

void GarmentView3D::setGarment(std::vector<Triangle> triangles, std::vector<int> panelOf, std::vector<Vec3> positions,
                               const std::vector<Vec2>& flat) {
  auto g = std::make_shared<GarmentGeometry>();
  g->strain = StrainMap(triangles, flat);
  g->triangles = std::move(triangles);
  g->start = std::move(positions);
  g->flat = flat;
  panelColours_.clear();
  for (int panel : panelOf) {
    const QColor c = style::panelFill(panel).darker(115);
    panelColours_.emplace_back(c.redF(), c.greenF(), c.blueF());
  }
  g->panelOf = std::move(panelOf);
  seams_.clear();
  seamColours_.clear();
  warned_.clear();
  warningText_.clear();
  drag_ = Drag::None;
  garment_ = recoloured(std::move(g));
  frame_.reset();
  changed();
  emit surfacesChanged();
}

void GarmentView3D::setFrame(sim::FramePtr frame) {
  if (!garment_ || !frame || frame->positions.size() != garment_->start.size() || frame == frame_) return;
  frame_ = std::move(frame);
  changed();
}

const std::vector<Vec3>& GarmentView3D::garmentPositions() const {
  if (frame_) return frame_->positions;
  return garment_ ? garment_->start : kNoPositions;
}

const std::vector<Triangle>& GarmentView3D::garmentTriangles() const {
  return garment_ ? garment_->triangles : kNoTriangles;
}

void GarmentView3D::setWireframe(bool on) {
  wireframe_ = on;
  changed();
}

void GarmentView3D::setChecker(bool on) {
  checker_ = on;
  changed();
}

void GarmentView3D::setSeams(std::vector<std::vector<int>> chains, std::vector<QColor> colours) {
  seams_ = std::move(chains);
  seamColours_ = std::move(colours);
  changed();
}

void GarmentView3D::setSeamLines(bool on) {
  seamLines_ = on;
  changed();
}

void GarmentView3D::setWarning(std::vector<int> vertices, const QString& text) {
  warned_ = std::move(vertices);
  warningText_ = text;
  if (garment_) garment_ = recoloured(garment_);
  changed();
}

std::shared_ptr<const GarmentGeometry> GarmentView3D::recoloured(std::shared_ptr<const GarmentGeometry> g) const {
  auto copy = std::make_shared<GarmentGeometry>(*g);
  copy->panelColours = panelColours_;
  const QVector3D inside(kInsideColour.redF(), kInsideColour.greenF(), kInsideColour.blueF());
  for (int v : warned_)
    if (v >= 0 && static_cast<std::size_t>(v) < copy->panelColours.size())
      copy->panelColours[static_cast<std::size_t>(v)] = inside;
  return copy;
}

void GarmentView3D::setStrainMap(bool on) {
  strainMap_ = on;
  changed();
}

double GarmentView3D::strainRange() const {
  const std::optional<RenderedScene> shown = renderer_->latest();
  return shown ? shown->strainRange : 0.0;
}

void GarmentView3D::setOverlayPath(std::vector<Vec3> path) {
  path_ = std::move(path);
  changed();
}

void GarmentView3D::setMarkers(std::vector<Vec3> points) {
  markers_ = std::move(points);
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
  grow(body_->vertices);
  grow(garmentPositions());
  if (lo.x() > hi.x()) return;
  target_ = toQt(0.5 * (lo + hi));
  // Far enough that the box's height fits the vertical field and its widest side the horizontal one,
  // measured from the box's near face, with a little margin.
  const Vec3 size = hi - lo;
  const double tanHalf = std::tan(0.5 * kFieldOfView * M_PI / 180.0);
  const double aspect = static_cast<double>(width()) / std::max(1, height());
  const double across = std::max(size.x(), size.z());
  distance_ = static_cast<float>(1.06 * std::max(0.5 * size.y() / tanHalf, 0.5 * across / (tanHalf * aspect)) +
                                 0.5 * across);
  changed();
}

QMatrix4x4 GarmentView3D::viewMatrix() const {
  const QVector3D dir(std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), std::cos(yaw_) * std::cos(pitch_));
  QMatrix4x4 m;
  m.lookAt(target_ + distance_ * dir, target_, QVector3D(0, 1, 0));
  return m;
}

QMatrix4x4 GarmentView3D::projectionMatrix() const {
  QMatrix4x4 projection;
  const float aspect = static_cast<float>(width()) / static_cast<float>(std::max(1, height()));
  projection.perspective(kFieldOfView, aspect, 0.02f * distance_, 20.0f * distance_);
  return projection;
}

std::optional<SurfacePick> GarmentView3D::pick(const QPointF& pixel) const {
  // The ray from the eye through the pixel, unprojected at the near and far planes.
  const QMatrix4x4 inverse = (projectionMatrix() * viewMatrix()).inverted();
  const float x = static_cast<float>(2.0 * pixel.x() / std::max(1, width()) - 1.0);
  const float y = static_cast<float>(1.0 - 2.0 * pixel.y() / std::max(1, height()));
  const Vec3 nearPoint = fromQt(inverse.map(QVector3D(x, y, -1.0f)));
  const Vec3 farPoint = fromQt(inverse.map(QVector3D(x, y, 1.0f)));
  const Vec3 direction = (farPoint - nearPoint).normalized();
  const std::optional<RayHit> onGarment = castRay(garmentPositions(), garmentTriangles(), nearPoint, direction);
  const std::optional<RayHit> onBody = castRay(body_->vertices, body_->triangles, nearPoint, direction);
  if (onGarment && (!onBody || onGarment->distance <= onBody->distance))
    return SurfacePick{SurfacePick::Mesh::Garment, onGarment->vertex, onGarment->point};
  if (onBody) return SurfacePick{SurfacePick::Mesh::Body, onBody->vertex, onBody->point};
  return std::nullopt;
}

QPointF GarmentView3D::project(const Vec3& p) const {
  const QVector3D ndc = (projectionMatrix() * viewMatrix()).map(toQt(p));
  return {(ndc.x() + 1.0) * 0.5 * width(), (1.0 - ndc.y()) * 0.5 * height()};
}

void GarmentView3D::addRibbon(const std::vector<Vec3>& line, const QColor& colour, SceneRequest& r) const {
  // A line as a ribbon about 3 pixels wide facing the eye (core OpenGL has no wide lines), as
  // triangle corner triples. It turns with the camera, so it is built for every picture.
  const Vec3 eye = fromQt(viewMatrix().inverted().map(QVector3D(0, 0, 0)));
  const double perPixel = 2.0 * std::tan(0.5 * kFieldOfView * M_PI / 180.0) / std::max(1, height());
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 side = (line[i + 1] - line[i]).cross(eye - line[i]);
    if (side.norm() == 0.0) continue;
    Vec3 quad[4];
    for (int k = 0; k < 2; ++k) {
      const Vec3& p = line[i + static_cast<std::size_t>(k)];
      const Vec3 offset = side.normalized() * (1.5 * perPixel * (eye - p).norm());
      quad[2 * k] = p - offset;
      quad[2 * k + 1] = p + offset;
    }
    r.ribbon.insert(r.ribbon.end(), {quad[0], quad[1], quad[2], quad[1], quad[3], quad[2]});
  }
  r.ribbonColours.resize(r.ribbon.size(), QVector3D(colour.redF(), colour.greenF(), colour.blueF()));
}

void GarmentView3D::ribbons(SceneRequest& r) const {
  if (seamLines_) {
    const std::vector<Vec3>& x = garmentPositions();
    for (std::size_t s = 0; s < seams_.size(); ++s) {
      std::vector<Vec3> line;
      for (int v : seams_[s])
        if (v >= 0 && static_cast<std::size_t>(v) < x.size()) line.push_back(x[static_cast<std::size_t>(v)]);
      addRibbon(line, seamColours_[s], r);
    }
  }
  addRibbon(path_, kPathColour, r);
}

void GarmentView3D::paintOverlay(QPainter& p, double strainRange) {
  p.setRenderHint(QPainter::Antialiasing);
  if (!renderer_->glReady()) {
    p.setPen(style::kText);
    p.drawText(rect(), Qt::AlignCenter, tr("OpenGL 3.3 is not available: no 3D view"));
    return;
  }
  // Picked points: a ring at each, in the path's colour.
  p.setPen(QPen(kPathColour, 2.0));
  p.setBrush(Qt::white);
  for (const Vec3& m : markers_) p.drawEllipse(project(m), 4.5, 4.5);
  if (strainMap_ && garment_ && strainRange > 0.0) paintStrainLegend(p, rect(), strainRange);
  if (!warningText_.isEmpty()) {
    const QRect box = p.fontMetrics().boundingRect(rect().adjusted(12, 12, -12, -12), Qt::TextWordWrap, warningText_);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 220));
    p.drawRoundedRect(box.adjusted(-6, -4, 6, 4), 4, 4);
    p.setPen(kInsideColour.darker(130));
    p.drawText(box, Qt::TextWordWrap, warningText_);
  }
}

QImage GarmentView3D::grabFramebuffer() {
  requestQueued_ = false;  // a queued request is superseded by this one
  const long id = requested_ + 1;
  renderer_->request(describe());
  const std::optional<RenderedScene> scene = renderer_->waitFor(id);
  if (!scene) return {};
  QImage image = scene->image.copy();
  QPainter p(&image);
  paintOverlay(p, scene->strainRange);
  return image;
}

void GarmentView3D::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const std::optional<RenderedScene> scene = renderer_->latest();
  if (!scene) {
    p.fillRect(rect(), style::kBackground);
    return;
  }
  // While a resize is being drawn the last picture is stretched over the new size.
  p.drawImage(QRectF(rect()), scene->image);
  paintOverlay(p, scene->strainRange);
}

void GarmentView3D::mousePressEvent(QMouseEvent* e) {
  lastMouse_ = pressMouse_ = e->position().toPoint();
  drag_ = Drag::None;
  const bool move = e->modifiers() & Qt::ShiftModifier, turn = e->modifiers() & Qt::AltModifier;
  if (e->button() != Qt::LeftButton || !(move || turn) || !panelEditing_ || !garment_) return;
  // Shift or Alt on a panel drags that panel; elsewhere the drag orbits as usual.
  const std::optional<SurfacePick> hit = pick(e->position());
  if (!hit || hit->mesh != SurfacePick::Mesh::Garment) return;
  drag_ = move ? Drag::Move : Drag::Turn;
  dragPanel_ = garment_->panelOf[static_cast<std::size_t>(hit->vertex)];
  dragDepth_ = -viewMatrix().map(toQt(hit->point)).z();  // along the view axis: the eye looks down −z
  dragAngle_ = 0.0;
  dragMotion_ = RigidMotion{};
  // The garment as drawn now (a frame's positions if one is shown) is what the drag moves.
  auto start = std::make_shared<GarmentGeometry>(*garment_);
  start->start = garmentPositions();
  dragStart_ = std::move(start);
}

void GarmentView3D::dragPanel(const QPoint& d) {
  if (drag_ == Drag::Move) {
    // In the view plane, so the picked point follows the pointer.
    const QMatrix4x4 inv = viewMatrix().inverted();
    const double perPixel = 2.0 * dragDepth_ * std::tan(0.5 * kFieldOfView * M_PI / 180.0) / std::max(1, height());
    const Vec3 right = fromQt(inv.mapVector(QVector3D(1, 0, 0))), up = fromQt(inv.mapVector(QVector3D(0, 1, 0)));
    dragMotion_.translation += perPixel * (d.x() * right - d.y() * up);
  } else {
    // About the vertical line through the body's middle (the garment's if there is no body).
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (const Vec3& p : body_->vertices.empty() ? dragStart_->start : body_->vertices) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    dragAngle_ += kTurnPerPixel * d.x();
    dragMotion_ = turnAboutVertical(0.5 * (lo + hi), dragAngle_);
  }
  auto moved = std::make_shared<GarmentGeometry>(*dragStart_);
  for (std::size_t v = 0; v < moved->start.size(); ++v)
    if (moved->panelOf[v] == dragPanel_) moved->start[v] = dragMotion_.apply(moved->start[v]);
  garment_ = std::move(moved);
  frame_.reset();
}

void GarmentView3D::mouseMoveEvent(QMouseEvent* e) {
  const QPoint d = e->position().toPoint() - lastMouse_;
  lastMouse_ = e->position().toPoint();
  if (drag_ != Drag::None && (e->buttons() & Qt::LeftButton)) {
    dragPanel(d);
  } else if (e->buttons() & Qt::LeftButton) {
    // Orbit: a full drag across the view turns the camera by about one and a half turns.
    yaw_ -= 0.01f * static_cast<float>(d.x());
    pitch_ = std::clamp(pitch_ + 0.01f * static_cast<float>(d.y()), -1.5f, 1.5f);
  } else if (e->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    // Pan in the view plane, scaled so the point under the pointer follows it.
    const QMatrix4x4 inv = viewMatrix().inverted();
    const float perPixel = 2.0f * distance_ * std::tan(0.5f * kFieldOfView * 3.1415927f / 180.0f) /
                           static_cast<float>(std::max(1, height()));
    const QVector3D right = inv.mapVector(QVector3D(1, 0, 0)), up = inv.mapVector(QVector3D(0, 1, 0));
    target_ += perPixel * (-static_cast<float>(d.x()) * right + static_cast<float>(d.y()) * up);
  } else {
    return;
  }
  changed();
}

void GarmentView3D::mouseReleaseEvent(QMouseEvent* e) {
  const QPoint moved = e->position().toPoint() - pressMouse_;
  if (drag_ != Drag::None && e->button() == Qt::LeftButton) {
    drag_ = Drag::None;
    if (moved.manhattanLength() == 0) return;
    RigidMotion mm = dragMotion_;
    mm.translation *= units::kMillimetresPerMetre;  // the document's unit
    emit panelMoved(dragPanel_, mm);
    return;
  }
  // Ctrl+click (without dragging) picks the surface point under the pointer.
  if (e->button() != Qt::LeftButton || !(e->modifiers() & Qt::ControlModifier) || moved.manhattanLength() > 3) return;
  if (const std::optional<SurfacePick> hit = pick(e->position())) emit picked(*hit);
}

void GarmentView3D::wheelEvent(QWheelEvent* e) {
  distance_ *= std::pow(0.9f, static_cast<float>(e->angleDelta().y()) / 120.0f);
  changed();
}

}  // namespace seamster::app
