#include "plots_dock.h"

#include <QFileDialog>
#include <QGridLayout>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "pattern_style.h"
#include "throttle.h"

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
  // Four redraws a second are plenty for curves that grow a point per frame; each redraw lays out the
  // four charts again, which would otherwise keep the GUI thread busy for every frame published.
  auto* throttle = new Throttle(250, [this] { refresh(); }, this);
  connect(&controller_, &SewingController::updated, throttle, &Throttle::request);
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
  Chart c{new QChartView(chart), {}, 0.0, 0.0};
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

namespace {

// The smallest 1, 2 or 5 × 10ᵏ at least `v`: axis ends that change only when a curve outgrows them.
double roundUp(double v) {
  if (v <= 0.0) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double step : {1.0, 2.0, 5.0})
    if (step * decade >= v) return step * decade;
  return 10.0 * decade;
}

}  // namespace

void PlotsDock::refresh() {
  std::size_t total = 0;
  std::vector<SewingController::MeasurePoint> points = controller_.historySince(shown_, &total);
  if (total < shown_) {
    // A new run: start the plots over.
    for (Chart& c : charts_) {
      for (QLineSeries* s : c.series) s->clear();
      c.yMax = 0.0;
      c.yEnd = 0.0;
    }
    shown_ = 0;
    xMax_ = 1;
    xEnd_ = 0.0;
    points = controller_.historySince(0, &total);
  }
  if (points.empty()) return;
  // Each series gets all new points in one call: appending them one by one updates the chart for
  // every point.
  for (std::size_t c = 0; c < charts_.size(); ++c)
    for (std::size_t s = 0; s < charts_[c].series.size(); ++s) {
      QList<QPointF> curve = charts_[c].series[s]->points();
      for (const SewingController::MeasurePoint& p : points) {
        const sim::FrameMeasures& m = p.measures;
        const double values[4][2] = {{m.structuralEnergy, m.bendingEnergy},
                                     {m.sewingForceMean, 0.0},
                                     {m.seamGapMean * 1e3, m.seamGapMax * 1e3},
                                     {m.movingFraction * 100.0, 0.0}};
        curve.append(QPointF(p.frame, values[c][s]));
        charts_[c].yMax = std::max(charts_[c].yMax, values[c][s]);
      }
      charts_[c].series[s]->replace(curve);
    }
  xMax_ = std::max(xMax_, points.back().frame);
  shown_ = total;
  // The axes only change when a curve outgrows them, to the next round number: re-laying out the
  // labels is what a chart redraw spends most on.
  const double xEnd = roundUp(xMax_);
  for (Chart& c : charts_) {
    QChart* chart = c.view->chart();
    if (xEnd != xEnd_) chart->axes(Qt::Horizontal).front()->setRange(0, xEnd);
    const double yEnd = roundUp(1.05 * c.yMax);
    if (yEnd != c.yEnd) chart->axes(Qt::Vertical).front()->setRange(0, yEnd);
    c.yEnd = yEnd;
  }
  xEnd_ = xEnd;
}

bool PlotsDock::exportImage(const QString& path) { return grid_->grab().save(path); }

}  // namespace seamster::app
