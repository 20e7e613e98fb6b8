#include "plots_dock.h"

#include <QFileDialog>
#include <QGridLayout>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtCharts/QValueAxis>
#include <algorithm>

#include "pattern_style.h"

namespace seamster::app {

PlotsDock::PlotsDock(SewingController& controller, QWidget* parent)
    : QDockWidget(tr("Plots"), parent), controller_(controller), grid_(new QWidget) {
  setObjectName("plots-dock");
  auto* layout = new QGridLayout(grid_);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  charts_.push_back(makeChart(tr("Energy"), "J", {tr("structural"), tr("bending")}));
  charts_.push_back(makeChart(tr("Average sewing force"), "N", {tr("sewing force")}));
  charts_.push_back(makeChart(tr("Seam gap"), "mm", {tr("mean"), tr("largest")}));
  charts_.push_back(makeChart(tr("Moving vertices"), "%", {tr("moving")}));
  for (std::size_t i = 0; i < charts_.size(); ++i)
    layout->addWidget(charts_[i].view, static_cast<int>(i / 2), static_cast<int>(i % 2));
  auto* body = new QWidget;
  auto* outer = new QVBoxLayout(body);
  outer->addWidget(grid_, 1);
  auto* save = new QPushButton(tr("Export Image…"));
  outer->addWidget(save, 0, Qt::AlignRight);
  setWidget(body);
  connect(save, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plots"), QString(), tr("PNG (*.png)"));
    if (!path.isEmpty()) exportImage(path);
  });
  connect(&controller_, &SewingController::updated, this, &PlotsDock::refresh);
}

PlotsDock::Chart PlotsDock::makeChart(const QString& title, const QString& unit, const QStringList& names) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->legend()->setVisible(names.size() > 1);
  chart->legend()->setAlignment(Qt::AlignTop);
  auto* x = new QValueAxis;
  x->setTitleText(tr("frame"));
  x->setLabelFormat("%d");
  auto* y = new QValueAxis;
  y->setTitleText(unit);
  y->setLabelFormat("%.3g");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  Chart c{new QChartView(chart), {}, 0.0};
  c.view->setRenderHint(QPainter::Antialiasing);
  c.view->setMinimumSize(220, 170);
  for (int i = 0; i < names.size(); ++i) {
    auto* s = new QLineSeries;
    s->setName(names[i]);
    s->setPen(QPen(style::seamColour(static_cast<int>(charts_.size()) + i), 1.6));
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
    c.series.push_back(s);
  }
  return c;
}

void PlotsDock::refresh() {
  std::size_t total = 0;
  std::vector<SewingController::MeasurePoint> points = controller_.historySince(shown_, &total);
  if (total < shown_) {
    // A new run: start the plots over.
    for (Chart& c : charts_) {
      for (QLineSeries* s : c.series) s->clear();
      c.yMax = 0.0;
    }
    shown_ = 0;
    xMax_ = 1;
    points = controller_.historySince(0, &total);
  }
  if (points.empty()) return;
  for (const SewingController::MeasurePoint& p : points) {
    const sim::FrameMeasures& m = p.measures;
    const double values[4][2] = {{m.structuralEnergy, m.bendingEnergy},
                                 {m.sewingForceMean, 0.0},
                                 {m.seamGapMean * 1e3, m.seamGapMax * 1e3},
                                 {m.movingFraction * 100.0, 0.0}};
    for (std::size_t c = 0; c < charts_.size(); ++c)
      for (std::size_t s = 0; s < charts_[c].series.size(); ++s) {
        charts_[c].series[s]->append(p.frame, values[c][s]);
        charts_[c].yMax = std::max(charts_[c].yMax, values[c][s]);
      }
    xMax_ = std::max(xMax_, p.frame);
  }
  shown_ = total;
  for (Chart& c : charts_) {
    QChart* chart = c.view->chart();
    chart->axes(Qt::Horizontal).front()->setRange(0, xMax_);
    chart->axes(Qt::Vertical).front()->setRange(0, c.yMax > 0.0 ? 1.05 * c.yMax : 1.0);
  }
}

bool PlotsDock::exportImage(const QString& path) { return grid_->grab().save(path); }

}  // namespace seamster::app
