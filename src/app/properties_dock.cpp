#include "properties_dock.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QVBoxLayout>
#include <cmath>

#include "dart_tool.h"
#include "internal_line_tool.h"
#include "pattern_painter.h"
#include "seam_tool.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster::app {

namespace {

// The grain line through the middle of the panel's bounding box, 70 % of its height long, at `angle_deg`
// from the vertical (the usual straight-grain direction of a pattern piece).
GrainLine grainAt(const Panel& panel, double angle_deg) {
  Vec2 lo = panel.outline.front().start(), hi = lo;
  for (const Bezier& b : panel.outline)
    for (const Vec2& c : b.controls) {
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  const double a = angle_deg * M_PI / 180.0, half = 0.35 * (hi - lo).y();
  const Vec2 d(-std::sin(a), std::cos(a)), centre = 0.5 * (lo + hi);
  return GrainLine{centre - half * d, centre + half * d};
}

}  // namespace

PropertiesDock::PropertiesDock(DocumentSession& session, PatternView& view, QWidget* parent)
    : QDockWidget(tr("Properties"), parent), session_(session), view_(view) {
  setObjectName("properties");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);

  auto* panelBox = new QGroupBox(tr("Panel"), body);
  auto* form = new QFormLayout(panelBox);
  name_ = new QLineEdit(panelBox);
  name_->setObjectName("panelName");
  fabric_ = new QComboBox(panelBox);
  hasGrain_ = new QCheckBox(tr("grain line"), panelBox);
  grainAngle_ = new QDoubleSpinBox(panelBox);
  grainAngle_->setRange(-180, 180);
  grainAngle_->setSuffix(" °");
  area_ = new QLabel(panelBox);
  perimeter_ = new QLabel(panelBox);
  segment_ = new QLabel(panelBox);
  form->addRow(tr("Name"), name_);
  form->addRow(tr("Fabric"), fabric_);
  form->addRow(hasGrain_, grainAngle_);
  form->addRow(tr("Area"), area_);
  form->addRow(tr("Perimeter"), perimeter_);
  form->addRow(tr("Segment"), segment_);
  layout->addWidget(panelBox);

  auto* toolBox = new QGroupBox(tr("Tool options"), body);
  auto* tools = new QFormLayout(toolBox);
  seamKind_ = new QComboBox(toolBox);
  for (SeamKind k : {SeamKind::Sewing, SeamKind::Dart, SeamKind::Attaching}) seamKind_->addItem(toString(k), int(k));
  lineKind_ = new QComboBox(toolBox);
  for (InternalLineKind k : {InternalLineKind::Fold, InternalLineKind::Dart, InternalLineKind::Placement})
    lineKind_->addItem(toString(k), int(k));
  dartWidth_ = new QDoubleSpinBox(toolBox);
  dartDepth_ = new QDoubleSpinBox(toolBox);
  for (auto [box, value] : {std::pair{dartWidth_, 30.0}, std::pair{dartDepth_, 100.0}}) {
    box->setRange(2, 500);
    box->setSuffix(" mm");
    box->setValue(value);
  }
  tools->addRow(tr("Seam kind"), seamKind_);
  tools->addRow(tr("Line kind"), lineKind_);
  tools->addRow(tr("Dart width"), dartWidth_);
  tools->addRow(tr("Dart depth"), dartDepth_);
  layout->addWidget(toolBox);
  layout->addStretch();
  setWidget(body);

  connect(name_, &QLineEdit::editingFinished, this, &PropertiesDock::commitPanel);
  connect(fabric_, &QComboBox::activated, this, &PropertiesDock::commitPanel);
  connect(hasGrain_, &QCheckBox::toggled, this, &PropertiesDock::commitPanel);
  connect(grainAngle_, &QDoubleSpinBox::editingFinished, this, &PropertiesDock::commitPanel);
  for (QComboBox* box : {seamKind_, lineKind_}) connect(box, &QComboBox::activated, this, &PropertiesDock::applyToolOptions);
  for (QDoubleSpinBox* box : {dartWidth_, dartDepth_})
    connect(box, &QDoubleSpinBox::valueChanged, this, &PropertiesDock::applyToolOptions);
  connect(&session_, &DocumentSession::documentChanged, this, &PropertiesDock::refresh);
  connect(&view_, &PatternView::selectionChanged, this, &PropertiesDock::refresh);
  refresh();
}

void PropertiesDock::refresh() {
  refreshing_ = true;
  const PatternDocument& doc = session_.document();
  const Selection& sel = view_.selection();
  const bool has = sel.panel >= 0 && sel.panel < static_cast<int>(doc.panels.size());
  for (QWidget* w : std::initializer_list<QWidget*>{name_, fabric_, hasGrain_, grainAngle_}) w->setEnabled(has);
  fabric_->clear();
  fabric_->addItem(tr("(none)"), QString());
  for (const Fabric& f : doc.fabrics) fabric_->addItem(QString::fromStdString(f.name), QString::fromStdString(f.name));
  if (!has) {
    name_->clear();
    area_->setText("–");
    perimeter_->setText("–");
    segment_->setText("–");
  } else {
    const Panel& p = doc.panels[static_cast<std::size_t>(sel.panel)];
    name_->setText(QString::fromStdString(p.name));
    fabric_->setCurrentIndex(std::max(0, fabric_->findData(QString::fromStdString(p.fabric))));
    hasGrain_->setChecked(p.grain.has_value());
    if (p.grain) {
      const Vec2 d = p.grain->to - p.grain->from;
      grainAngle_->setValue(std::atan2(-d.x(), d.y()) * 180.0 / M_PI);
    }
    area_->setText(QString::number(panelArea(p) / 100.0, 'f', 1) + " cm²");
    perimeter_->setText(formatLength(outlineLength(p)));
    if (sel.segment >= 0 && sel.segment < static_cast<int>(p.outline.size())) {
      const Bezier& b = p.outline[static_cast<std::size_t>(sel.segment)];
      segment_->setText(tr("%1 of %2: %3, degree %4")
                            .arg(sel.segment)
                            .arg(p.outline.size())
                            .arg(formatLength(arcLength(b)))
                            .arg(b.degree()));
    } else {
      segment_->setText(tr("%1 segments").arg(p.outline.size()));
    }
  }
  refreshing_ = false;
}

void PropertiesDock::commitPanel() {
  const Selection& sel = view_.selection();
  const PatternDocument& doc = session_.document();
  if (refreshing_ || sel.panel < 0 || sel.panel >= static_cast<int>(doc.panels.size())) return;
  const Panel& p = doc.panels[static_cast<std::size_t>(sel.panel)];
  std::optional<GrainLine> grain;
  if (hasGrain_->isChecked()) grain = grainAt(p, grainAngle_->value());
  // An unchanged angle keeps the grain line exactly where it was drawn.
  if (grain && p.grain) {
    const Vec2 d = p.grain->to - p.grain->from;
    if (std::abs(std::atan2(-d.x(), d.y()) * 180.0 / M_PI - grainAngle_->value()) < 1e-6) grain = p.grain;
  }
  if (!session_.applyEdit(SetPanelProperties{sel.panel, name_->text().toStdString(),
                                             fabric_->currentData().toString().toStdString(), grain}))
    refresh();
}

void PropertiesDock::applyToolOptions() {
  static_cast<SeamTool&>(view_.tool(ToolKind::Seam)).setKind(static_cast<SeamKind>(seamKind_->currentData().toInt()));
  static_cast<InternalLineTool&>(view_.tool(ToolKind::InternalLine))
      .setKind(static_cast<InternalLineKind>(lineKind_->currentData().toInt()));
  static_cast<DartTool&>(view_.tool(ToolKind::Dart)).setSize(dartWidth_->value(), dartDepth_->value());
}

}  // namespace seamster::app
