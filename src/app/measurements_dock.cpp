#include "measurements_dock.h"

#include <QFormLayout>
#include <QHeaderView>
#include <QVBoxLayout>

#include "pattern_painter.h"
#include "seamster/blocks/block_kind.h"
#include "seamster/body/size_chart.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster::app {

BlockGuide blockGuide(const PatternDocument& block) {
  BlockGuide guide;
  double nextX = 0.0;
  for (const Panel& panel : block.panels) {
    const Polygon poly = outlinePolygon(panel, 0.5);
    if (poly.empty()) continue;
    Vec2 lo = poly.front();
    double hiX = lo.x();
    for (const Vec2& q : poly) {
      lo = lo.cwiseMin(q);
      hiX = std::max(hiX, q.x());
    }
    const Vec2 shift(nextX - lo.x(), -lo.y());
    nextX += hiX - lo.x() + 50.0;
    std::vector<Vec2> outline;
    for (const Vec2& q : poly) outline.push_back(q + shift);
    outline.push_back(outline.front());
    guide.outlines.push_back(std::move(outline));
    for (const Bezier& b : panel.outline) guide.keyPoints.push_back(b.start() + shift);
    for (const InternalLine& line : panel.internalLines)
      for (const Vec2& c : {line.curve.start(), line.curve.end()}) guide.keyPoints.push_back(c + shift);
  }
  return guide;
}

MeasurementsDock::MeasurementsDock(PatternView& view, QWidget* parent)
    : QDockWidget(tr("Measurements"), parent), view_(view) {
  setObjectName("measurements");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* form = new QFormLayout;
  size_ = new QComboBox(body);
  for (const SizeChartEntry& e : womenSizeChart()) size_->addItem(tr("size %1").arg(e.size), e.size);
  size_->setCurrentIndex(size_->findData(kDefaultSize));
  form->addRow(tr("Body"), size_);
  layout->addLayout(form);
  table_ = new QTableWidget(8, 2, body);
  table_->setHorizontalHeaderLabels({tr("Measure"), tr("Value")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  layout->addWidget(table_);
  auto* blockRow = new QFormLayout;
  showBlock_ = new QCheckBox(tr("Show basic block"), body);
  block_ = new QComboBox(body);
  for (BlockKind k : {BlockKind::Skirt, BlockKind::Bodice, BlockKind::Sleeve, BlockKind::Dress, BlockKind::Trousers})
    block_->addItem(toString(k), static_cast<int>(k));
  blockRow->addRow(showBlock_, block_);
  layout->addLayout(blockRow);
  setWidget(body);
  connect(size_, &QComboBox::currentIndexChanged, this, &MeasurementsDock::refresh);
  connect(block_, &QComboBox::currentIndexChanged, this, &MeasurementsDock::refresh);
  connect(showBlock_, &QCheckBox::toggled, this, &MeasurementsDock::refresh);
  refresh();
}

Measurements MeasurementsDock::measurements() const {
  return measurementsForSize(size_->currentData().toInt()).value_or(defaultMeasurements());
}

void MeasurementsDock::refresh() {
  const Measurements m = measurements();
  const std::pair<QString, double> rows[8] = {
      {tr("Bust girth"), m.bust_girth},           {tr("Waist girth"), m.waist_girth},
      {tr("Hip girth"), m.hip_girth},             {tr("Neck base girth"), m.neck_base_girth},
      {tr("Back waist length"), m.back_waist_length}, {tr("Inside leg"), m.inside_leg_length},
      {tr("Arm length"), m.arm_length},           {tr("Height"), m.height}};
  for (int r = 0; r < 8; ++r) {
    table_->setItem(r, 0, new QTableWidgetItem(rows[r].first));
    table_->setItem(r, 1, new QTableWidgetItem(formatLength(rows[r].second)));
  }
  if (!showBlock_->isChecked()) {
    view_.setGuide({}, {});
    return;
  }
  BlockGuide guide = blockGuide(draftBlock(static_cast<BlockKind>(block_->currentData().toInt()), m));
  view_.setGuide(std::move(guide.outlines), std::move(guide.keyPoints));
}

}  // namespace seamster::app
