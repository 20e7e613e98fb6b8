#include "sewing_dock.h"

#include <QFormLayout>
#include <QVBoxLayout>

#include "arrange_around_body.h"
#include "pattern_style.h"
#include "seamster/sim/fabric_presets.h"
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
      method_(new QComboBox),
      sewing_(new QComboBox),
      fabric_(new QComboBox),
      ramp_(new QDoubleSpinBox),
      parameterBox_(new QWidget),
      wireframe_(new QCheckBox(tr("Wireframe"))),
      progress_(new QProgressBar),
      status_(new QLabel),
      drapedLabel_(new QLabel(tr("Draped state: none kept"))),
      sew_(new QAction(tr("Se&w"), this)),
      pause_(new QAction(tr("&Pause"), this)),
      step_(new QAction(tr("S&tep"), this)),
      reset_(new QAction(tr("&Reset"), this)),
      stop_(new QAction(tr("St&op"), this)),
      arrange_(new QAction(tr("&Arrange Around Body"), this)),
      keep_(new QAction(tr("&Keep Draped State"), this)) {
  setObjectName("sewing-dock");
  const SewingParameters defaults;
  edge_->setRange(5.0, 60.0);
  edge_->setValue(defaults.edge_mm);
  edge_->setSuffix(" mm");
  edge_->setToolTip(tr("Particle distance: the target mesh edge length (thesis §3.3.3)"));
  for (sim::IntegratorKind k : {sim::IntegratorKind::ImplicitEuler, sim::IntegratorKind::Xpbd})
    method_->addItem(QString::fromLatin1(sim::toString(k)), static_cast<int>(k));
  method_->setToolTip(tr("implicit-euler: the accurate reference (Baraff & Witkin); xpbd: the fast method"));
  for (sim::SewingMethod m : {sim::SewingMethod::FiveSpring, sim::SewingMethod::ConstraintForce})
    sewing_->addItem(QString::fromLatin1(sim::toString(m)), static_cast<int>(m));
  sewing_->setToolTip(tr("Five sewing springs per edge pair (thesis §4.3) or constraint forces (§4.4.1)"));
  ramp_->setRange(0.0, 300.0);
  ramp_->setDecimals(0);
  ramp_->setValue(defaults.rampFrames);
  ramp_->setSuffix(tr(" frames"));
  ramp_->setToolTip(tr("Frames over which the sewing stiffness grows to full (thesis §4.6.1); 0: full at once"));
  fabric_->addItem(tr("pattern's fabrics"), QString());
  for (const Fabric& f : sim::fabricPresets())
    fabric_->addItem(QString::fromStdString(f.name), QString::fromStdString(f.name));
  fabric_->setToolTip(tr("A fabric preset for every panel, or the fabrics the pattern names"));
  // Two lines held whatever the text: a label that resized with each frame's text would lay out the
  // dock again for every frame.
  status_->setWordWrap(true);
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  status_->setFixedHeight(2 * status_->fontMetrics().lineSpacing() + 4);
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  auto* form = new QFormLayout(parameterBox_);
  form->setContentsMargins(0, 0, 0, 0);
  form->addRow(tr("Particle distance"), edge_);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Sewing"), sewing_);
  form->addRow(tr("Ramp"), ramp_);
  form->addRow(tr("Fabric"), fabric_);
  layout->addWidget(parameterBox_);
  layout->addWidget(wireframe_);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(drapedLabel_);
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
  connect(reset_, &QAction::triggered, this, [this] {
    warningPending_ = true;  // back at the start positions: check them again
    controller_->reset();
  });
  connect(stop_, &QAction::triggered, controller_, &SewingController::stop);
  arrange_->setToolTip(
      tr("Place every panel at its slot around the body (arrangement cylinders, thesis §3.5), clear of the skin; "
         "one undo step"));
  connect(arrange_, &QAction::triggered, this, &SewingDock::arrange);
  keep_->setShortcut(QKeySequence(tr("Ctrl+K")));
  keep_->setToolTip(tr("Keep the garment as sewn as the document's draped state, for export"));
  connect(keep_, &QAction::triggered, this, &SewingDock::keepDraped);
  connect(&view_, &GarmentView3D::panelMoved, this, &SewingDock::movePanel);
  // Another document: a draped state kept for the last one no longer belongs.
  connect(&session_, &DocumentSession::documentReplaced, this, [this] {
    if (!draped_) return;
    draped_.reset();
    drapedLabel_->setText(tr("Draped state: none kept"));
    emit drapedChanged();
  });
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
  connect(ramp_, &QDoubleSpinBox::valueChanged, &debounce_, qOverload<>(&QTimer::start));
  for (QComboBox* box : {method_, sewing_, fabric_})
    connect(box, &QComboBox::currentIndexChanged, &debounce_, qOverload<>(&QTimer::start));
  updateActions();
}

SewingParameters SewingDock::parameters() const {
  SewingParameters p;
  p.edge_mm = edge_->value();
  p.method = static_cast<sim::IntegratorKind>(method_->currentData().toInt());
  p.sewing = static_cast<sim::SewingMethod>(sewing_->currentData().toInt());
  p.rampFrames = ramp_->value();
  p.fabric = fabric_->currentData().toString().toStdString();
  return p;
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
  scene_ = makeSewingScene(doc, parameters(), body);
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
  // Both sides of every seam, in the seam's colour of the 2D editor.
  std::vector<std::vector<int>> chains;
  std::vector<QColor> colours;
  for (std::size_t s = 0; s < scene_.mesh.seams.size(); ++s)
    for (const std::vector<int>* side : {&scene_.mesh.seams[s].sideA, &scene_.mesh.seams[s].sideB}) {
      chains.push_back(*side);
      colours.push_back(style::seamColour(static_cast<int>(s)));
    }
  view_.setSeams(std::move(chains), std::move(colours));
  startWarning_.clear();
  warningPending_ = true;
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
  status_->setText(startWarning_.isEmpty() || s != SewingController::State::Ready ? text : startWarning_);
  if (s == SewingController::State::Ready && warningPending_) {
    warningPending_ = false;
    showStartWarning();
  }
  if (s != shownState_ && s == SewingController::State::Running && !startWarning_.isEmpty()) {
    startWarning_.clear();
    view_.setWarning({}, {});
  }
  if (s != shownState_ && s == SewingController::State::Finished)
    for (const std::string& w : controller_->warnings()) emit message(QString::fromStdString(w), false);
  shownState_ = s;
  updateActions();
  if (f) emit frameShown(f);
}

void SewingDock::showStartWarning() {
  // Cloth placed inside the body: the solver would push it out before the first step (with a warning),
  // often onto the wrong side of the body; say where, while the user can still move the panel.
  const std::vector<int> inside = controller_->startInsideBody();
  std::map<int, int> perPanel;
  for (int v : inside) ++perPanel[scene_.mesh.panelOf[static_cast<std::size_t>(v)]];
  QStringList panels;
  for (const auto& [panel, count] : perPanel) {
    const std::string& name = scene_.mesh.panels[static_cast<std::size_t>(panel)].name;
    panels << tr("%1 (%2 vertices)").arg(QString::fromStdString(name)).arg(count);
  }
  startWarning_ = panels.isEmpty() ? QString()
                                   : tr("Inside the body: %1. Move the panels out or use Arrange Around Body.")
                                         .arg(panels.join(", "));
  view_.setWarning(inside, startWarning_);
  if (!startWarning_.isEmpty()) {
    status_->setText(startWarning_);
    emit message(startWarning_, true);
  }
}

void SewingDock::arrange() {
  const sim::ColliderPtr collider = controller_->bodyCollider();
  if (!shownBody_ || !collider || controller_->state() != SewingController::State::Ready) {
    emit message(tr("Arrange Around Body needs a body and the garment placed around it (wait for \"ready\")"), true);
    return;
  }
  Arrangement a = arrangeAroundBody(session_.document(), scene_.mesh, *shownBody_, *collider);
  for (const Diagnostic& d : a.diagnostics.items())
    emit message(QString::fromStdString(formatDiagnostic(d, session_.displayName().toStdString())),
                 d.severity == Severity::Error);
  if (!a.document) return;
  session_.applyChange(std::move(*a.document), tr("Arrange Around Body"));
  prepare();  // at once, not after the edit's pause: the user asked for it
}

void SewingDock::movePanel(int meshPanel, const RigidMotion& motion) {
  if (meshPanel < 0 || static_cast<std::size_t>(meshPanel) >= scene_.mesh.panels.size()) return;
  const std::string& name = scene_.mesh.panels[static_cast<std::size_t>(meshPanel)].name;
  PatternDocument doc = session_.document();
  const int panel = doc.panelIndex(name);
  if (panel < 0) return;
  Placement& placement = doc.panels[static_cast<std::size_t>(panel)].placement;
  placement = movedPlacement(placement, motion);
  session_.applyChange(std::move(doc), tr("Place %1 in 3D").arg(QString::fromStdString(name)));
}

void SewingDock::keepDraped() {
  const SewingController::State s = controller_->state();
  const sim::FramePtr f = controller_->latestFrame();
  const bool held = s == SewingController::State::Finished || s == SewingController::State::Paused ||
                    s == SewingController::State::Stopped;
  if (!held || !f || f->positions.size() != scene_.mesh.points.size()) return;
  draped_ = DrapedGarment{scene_.mesh, f->positions, f->frame, f->status};
  drapedLabel_->setText(tr("Draped state: frame %1, %2, %3 vertices")
                            .arg(f->frame)
                            .arg(QString::fromLatin1(sim::toString(f->status)))
                            .arg(scene_.mesh.vertexCount()));
  emit message(drapedLabel_->text(), false);
  emit drapedChanged();
}

QString SewingDock::exportDraped(const QString& path) {
  if (!draped_) {
    const QString error = tr("No draped state kept: sew, then Sew → Keep Draped State");
    emit message(error, true);
    return error;
  }
  const QString error = exportDrapedGarment(*draped_, path);
  if (error.isEmpty())
    emit message(tr("Exported the draped garment (%1 vertices, %2 triangles) to %3")
                     .arg(draped_->mesh.vertexCount())
                     .arg(draped_->mesh.triangleCount())
                     .arg(path),
                 false);
  else
    emit message(tr("Could not export %1: %2").arg(path, error), true);
  return error;
}

void SewingDock::updateActions() {
  const SewingController::State s = controller_->state();
  const bool running = s == SewingController::State::Running;
  const bool underWay = running || s == SewingController::State::Paused;
  parameterBox_->setEnabled(!underWay);
  view_.setPanelEditing(!underWay);
  arrange_->setEnabled(s == SewingController::State::Ready && shownBody_);
  keep_->setEnabled(s == SewingController::State::Finished || s == SewingController::State::Paused ||
                    s == SewingController::State::Stopped);
  sew_->setEnabled(!running && s != SewingController::State::Finished);
  pause_->setEnabled(running);
  step_->setEnabled(!running && s != SewingController::State::Finished);
  reset_->setEnabled(loaded_ && s != SewingController::State::Preparing);
  stop_->setEnabled(running || s == SewingController::State::Paused);
}

}  // namespace seamster::app
