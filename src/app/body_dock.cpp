#include "body_dock.h"

#include <QCoreApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QVBoxLayout>

#include "seamster/body/mannequin.h"
#include "seamster/body/measure.h"
#include "seamster/body/size_chart.h"
#include "sewing_scene.h"

namespace seamster::app {

namespace {

struct Size {
  const char* name;
  double Measurements::*field;
};
constexpr Size kSizes[8] = {{QT_TRANSLATE_NOOP("BodyDock", "Bust girth"), &Measurements::bust_girth},
                            {QT_TRANSLATE_NOOP("BodyDock", "Waist girth"), &Measurements::waist_girth},
                            {QT_TRANSLATE_NOOP("BodyDock", "Hip girth"), &Measurements::hip_girth},
                            {QT_TRANSLATE_NOOP("BodyDock", "Neck base girth"), &Measurements::neck_base_girth},
                            {QT_TRANSLATE_NOOP("BodyDock", "Back waist length"), &Measurements::back_waist_length},
                            {QT_TRANSLATE_NOOP("BodyDock", "Inside leg length"), &Measurements::inside_leg_length},
                            {QT_TRANSLATE_NOOP("BodyDock", "Arm length"), &Measurements::arm_length},
                            {QT_TRANSLATE_NOOP("BodyDock", "Height"), &Measurements::height}};

std::optional<Measurements> measure(const TriMesh& body, QStringList& messages) {
  Diagnostics diag;
  const std::optional<BodyMeasurement> m = measureBody(body, diag);
  for (const Diagnostic& d : diag.items()) messages << QString::fromStdString(d.message);
  if (!m) return std::nullopt;
  return m->sizes;
}

}  // namespace

BodyDock::BodyDock(QWidget* parent)
    : QDockWidget(tr("Body"), parent),
      status_(new QLabel),
      load_(new QPushButton(tr("Load Body File…"))),
      generate_(new QPushButton(tr("Build Mannequin"))),
      pattern_(new QPushButton(tr("Pattern's Body"))) {
  setObjectName("body-dock");
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  auto* grid = new QGridLayout;
  grid->addWidget(new QLabel(tr("<b>mm</b>")), 0, 0);
  grid->addWidget(new QLabel(tr("<b>measured</b>")), 0, 1);
  grid->addWidget(new QLabel(tr("<b>mannequin</b>")), 0, 2);
  for (int i = 0; i < 8; ++i) {
    measuredLabels_[static_cast<std::size_t>(i)] = new QLabel(QStringLiteral("–"));
    auto* box = new QDoubleSpinBox;
    box->setRange(100.0, 2500.0);
    box->setDecimals(1);
    box->setSingleStep(5.0);
    designBoxes_[static_cast<std::size_t>(i)] = box;
    grid->addWidget(new QLabel(QCoreApplication::translate("BodyDock", kSizes[i].name)), i + 1, 0);
    grid->addWidget(measuredLabels_[static_cast<std::size_t>(i)], i + 1, 1, Qt::AlignRight);
    grid->addWidget(box, i + 1, 2);
  }
  layout->addLayout(grid);
  for (QPushButton* b : {load_, generate_, pattern_}) layout->addWidget(b);
  status_->setWordWrap(true);
  layout->addWidget(status_);
  layout->addStretch();
  setWidget(body);
  setDesign(defaultMeasurements());
  generate_->setToolTip(tr("Build the parametric mannequin for these sizes and sew onto it"));

  connect(load_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load body"), QString(),
                                                      tr("Bodies (*.obj *.fbx *.gltf *.glb *.ply *.stl)"));
    if (!path.isEmpty()) loadBodyFile(path);
  });
  connect(generate_, &QPushButton::clicked, this, &BodyDock::generateMannequin);
  connect(pattern_, &QPushButton::clicked, this, &BodyDock::usePatternBody);
  updateButtons();
}

BodyDock::~BodyDock() {
  // Loading or building cannot be interrupted; a closing window waits for it (seconds at most).
  if (job_.joinable()) job_.join();
}

Measurements BodyDock::design() const {
  Measurements m;
  for (int i = 0; i < 8; ++i) m.*kSizes[i].field = designBoxes_[static_cast<std::size_t>(i)]->value();
  return m;
}

void BodyDock::setDesign(const Measurements& m) {
  for (int i = 0; i < 8; ++i) designBoxes_[static_cast<std::size_t>(i)]->setValue(m.*kSizes[i].field);
}

void BodyDock::loadBodyFile(const QString& path) {
  start(tr("loading %1").arg(QFileInfo(path).fileName()),
        [path] {
          Result r;
          Diagnostics diag;
          r.body = loadBodyMesh(path, diag);
          for (const Diagnostic& d : diag.items())
            r.messages << QString::fromStdString(formatDiagnostic(d, path.toStdString()));
          r.failed = !r.body;
          if (r.body) r.sizes = measure(*r.body, r.messages);
          return r;
        },
        QFileInfo(path).fileName(), true);
}

void BodyDock::generateMannequin() {
  const Measurements wanted = design();
  const Diagnostics check = checkMannequinMeasurements(wanted);
  if (check.hasErrors()) {
    for (const Diagnostic& d : check.items()) emit message(QString::fromStdString(d.message), true);
    status_->setText(tr("These sizes make no body: see the log"));
    return;
  }
  // Built once from the sizes, without the measure-and-correct rounds: a few seconds instead of tens;
  // the measured column shows how close it came (docs/app.md).
  start(tr("building the mannequin"),
        [wanted] {
          Result r;
          Mannequin m = seamster::generateMannequin(wanted);
          r.body = std::make_shared<const TriMesh>(std::move(m.mesh));
          r.sizes = measure(*r.body, r.messages);
          return r;
        },
        tr("mannequin (bust %1 mm)").arg(wanted.bust_girth, 0, 'f', 0), true);
}

void BodyDock::usePatternBody() {
  name_.clear();
  emit bodyChosen(nullptr, {});
}

void BodyDock::showMeasurements(std::shared_ptr<const TriMesh> body, const QString& name) {
  if (!body || body == shown_ || busy()) return;
  start(tr("measuring %1").arg(name),
        [body] {
          Result r;
          r.body = body;
          r.sizes = measure(*body, r.messages);
          return r;
        },
        name, false);
}

void BodyDock::start(const QString& what, std::function<Result()> work, const QString& name, bool choose) {
  if (busy()) return;
  status_->setText(what + QStringLiteral("…"));
  job_ = std::thread([this, work = std::move(work), name, choose] {
    Result r = work();
    QMetaObject::invokeMethod(
        this, [this, r = std::move(r), name, choose]() mutable { finish(std::move(r), name, choose); },
        Qt::QueuedConnection);
  });
  updateButtons();
}

void BodyDock::finish(Result r, const QString& name, bool choose) {
  job_.join();
  for (const QString& m : r.messages) emit message(m, r.failed);
  updateButtons();
  if (r.failed) {
    status_->setText(tr("%1 could not be used: see the log").arg(name));
    return;
  }
  measured_ = r.sizes;
  shown_ = r.body;
  for (int i = 0; i < 8; ++i)
    measuredLabels_[static_cast<std::size_t>(i)]->setText(
        r.sizes ? QString::number((*r.sizes).*kSizes[i].field, 'f', 1) : QStringLiteral("–"));
  status_->setText(tr("%1: %2 vertices, %3 triangles%4")
                       .arg(name)
                       .arg(r.body->vertexCount())
                       .arg(r.body->triangleCount())
                       .arg(r.sizes ? QString() : tr("; not measurable (see the log)")));
  if (!choose) return;
  name_ = name;
  emit bodyChosen(r.body, name);
}

void BodyDock::updateButtons() {
  for (QPushButton* b : {load_, generate_, pattern_}) b->setEnabled(!busy());
}

}  // namespace seamster::app
