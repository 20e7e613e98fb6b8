#include "sewing_dock.h"

#include <QFormLayout>
#include <QVBoxLayout>

#include "throttle.h"

namespace seamster::app {

namespace {

QString stateText(SewingController::State s) {
  switch (s) {
    case SewingController::State::Empty: return QObject::tr("nothing loaded");
    case SewingController::State::Preparing: return QObject::tr("building the body's distance field…");
    case SewingController::State::Ready: return QObject::tr("ready");
    case SewingController::State::Running: return QObject::tr("sewing");
    case SewingController::State::Paused: return QObject::tr("paused");
    case SewingController::State::Finished: return QObject::tr("finished");
    case SewingController::State::Stopped: return QObject::tr("stopped");
  }
  return {};
}

}  // namespace

SewingDock::SewingDock(DocumentSession& session, GarmentView3D& view, QWidget* parent)
    : QDockWidget(tr("Sewing"), parent),
      session_(session),
      view_(view),
      controller_(new SewingController(this)),
      edge_(new QDoubleSpinBox),
      wireframe_(new QCheckBox(tr("Wireframe"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      sew_(new QAction(tr("Se&w"), this)),
      pause_(new QAction(tr("&Pause"), this)),
      step_(new QAction(tr("S&tep"), this)),
      reset_(new QAction(tr("&Reset"), this)),
      stop_(new QAction(tr("St&op"), this)) {
  setObjectName("sewing-dock");
  edge_->setRange(5.0, 60.0);
  edge_->setValue(20.0);
  edge_->setSuffix(" mm");
  edge_->setToolTip(tr("Particle distance: the target mesh edge length (thesis §3.3.3)"));
  // Two lines held whatever the text: a label that resized with each frame's text would lay out the
  // dock again for every frame.
  status_->setWordWrap(true);
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  status_->setFixedHeight(2 * status_->fontMetrics().lineSpacing() + 4);
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  auto* form = new QFormLayout;
  form->addRow(tr("Particle distance"), edge_);
  layout->addLayout(form);
  layout->addWidget(wireframe_);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addStretch();
  setWidget(body);

  sew_->setShortcut(QKeySequence(tr("F5")));
  pause_->setShortcut(QKeySequence(tr("F6")));
  step_->setShortcut(QKeySequence(tr("F7")));
  reset_->setShortcut(QKeySequence(tr("F8")));
  stop_->setShortcut(QKeySequence(tr("Shift+F5")));
  connect(sew_, &QAction::triggered, this, [this] {
    if (loaded_ || prepare()) controller_->sew();
  });
  connect(pause_, &QAction::triggered, controller_, &SewingController::pause);
  connect(step_, &QAction::triggered, this, [this] {
    if (loaded_ || prepare()) controller_->step();
  });
  connect(reset_, &QAction::triggered, controller_, &SewingController::reset);
  connect(stop_, &QAction::triggered, controller_, &SewingController::stop);
  connect(wireframe_, &QCheckBox::toggled, &view_, &GarmentView3D::setWireframe);
  // Frames are shown at display rate (about 30 per second) however fast the solver publishes them;
  // a change of state (paused, finished, ready after Reset) at once, so the actions follow it.
  auto* show = new Throttle(33, [this] { onUpdated(); }, this);
  connect(controller_, &SewingController::updated, this, [this, show] {
    if (controller_->state() != shownState_) onUpdated();
    else show->request();
  });

  // Edits and a new particle distance re-place the garment, unless a run is under way (Reset then does).
  debounce_.setSingleShot(true);
  debounce_.setInterval(400);
  connect(&debounce_, &QTimer::timeout, this, [this] {
    const auto s = controller_->state();
    if (loaded_ && s != SewingController::State::Running && s != SewingController::State::Paused) prepare();
  });
  connect(&session_, &DocumentSession::documentChanged, &debounce_, qOverload<>(&QTimer::start));
  connect(edge_, &QDoubleSpinBox::valueChanged, &debounce_, qOverload<>(&QTimer::start));
  updateActions();
}

bool SewingDock::prepare() {
  debounce_.stop();
  const PatternDocument& doc = session_.document();
  QString bodyPath = bodyPathFor(doc, session_.filePath());
  std::shared_ptr<const TriMesh> body;
  if (chosenBody_) {
    body = chosenBody_;
    bodyPath = chosenName_;
  } else if (!bodyPath.isEmpty()) {
    auto& cached = bodies_[bodyPath];
    if (!cached) {
      Diagnostics diag;
      cached = loadBodyMesh(bodyPath, diag);
      for (const Diagnostic& d : diag.items())
        emit message(QString::fromStdString(formatDiagnostic(d, bodyPath.toStdString())), d.severity == Severity::Error);
    }
    body = cached;
    if (!body) emit message(tr("Sewing without a body: %1 could not be used").arg(bodyPath), true);
  }
  scene_ = makeSewingScene(doc, edge_->value(), body);
  for (const Diagnostic& d : scene_.diagnostics.items())
    emit message(QString::fromStdString(formatDiagnostic(d, session_.displayName().toStdString())),
                 d.severity == Severity::Error);
  if (!scene_.ok()) {
    emit message(tr("Nothing to sew: the document does not mesh"), true);
    return false;
  }
  if (body != shownBody_) {
    view_.setBody(body ? *body : TriMesh{});
    shownBody_ = body;
    emit bodyShown(body, bodyPath);
  }
  view_.setGarment(scene_.mesh.triangles, scene_.mesh.panelOf, scene_.setup.positions, scene_.setup.flat);
  controller_->load(scene_.setup, body);
  loaded_ = true;
  emit message(tr("Placed %1 vertices, %2 triangles around %3")
                   .arg(scene_.mesh.vertexCount())
                   .arg(scene_.mesh.triangleCount())
                   .arg(bodyPath.isEmpty() ? tr("no body") : bodyPath),
               false);
  updateActions();
  return true;
}

void SewingDock::useBody(std::shared_ptr<const TriMesh> body, const QString& name) {
  chosenBody_ = std::move(body);
  chosenName_ = name;
  const auto s = controller_->state();
  if (loaded_ && s != SewingController::State::Running && s != SewingController::State::Paused) prepare();
}

void SewingDock::onUpdated() {
  const sim::FramePtr f = controller_->latestFrame();
  const SewingController::State s = controller_->state();
  const int maxFrames = controller_->maxFrames();
  progress_->setRange(0, std::max(1, maxFrames));
  QString text = stateText(s);
  if (f) {
    view_.setFrame(f);
    progress_->setValue(f->frame);
    text = tr("frame %1 · %2 · %3 · seam gap %4 mm")
               .arg(f->frame)
               .arg(QString::fromLatin1(sim::toString(f->phase)))
               .arg(s == SewingController::State::Finished ? QString::fromLatin1(sim::toString(f->status)) : stateText(s))
               .arg(f->measures.seamGapMean * 1e3, 0, 'f', 1);
    // The solver stops at the frame limit at the latest and usually settles well before it.
    const double perFrame = controller_->secondsPerFrame();
    if (s == SewingController::State::Running && perFrame > 0.0)
      text += tr(" · at most %1 s left").arg(perFrame * (maxFrames - f->frame), 0, 'f', 0);
  }
  status_->setText(text);
  if (s != shownState_ && s == SewingController::State::Finished)
    for (const std::string& w : controller_->warnings()) emit message(QString::fromStdString(w), false);
  shownState_ = s;
  updateActions();
  if (f) emit frameShown(f);
}

void SewingDock::updateActions() {
  const SewingController::State s = controller_->state();
  const bool running = s == SewingController::State::Running;
  sew_->setEnabled(!running && s != SewingController::State::Finished);
  pause_->setEnabled(running);
  step_->setEnabled(!running && s != SewingController::State::Finished);
  reset_->setEnabled(loaded_ && s != SewingController::State::Preparing);
  stop_->setEnabled(running || s == SewingController::State::Paused);
}

}  // namespace seamster::app
