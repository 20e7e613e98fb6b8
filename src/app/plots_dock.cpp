#include "plots_dock.h"

#include <QFileDialog>
#include <QGridLayout>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtCharts/QLogValueAxis>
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
  // Energy and seam gap fall by decades (the first frames' spike would flatten everything after it on
  // a linear axis), so they get logarithmic axes, cut at a floor below anything that matters.
  charts_.push_back(makeChart(tr("Energy"), "J", {tr("structural"), tr("bending")}, Scale::Log, 1e-6));
  charts_.push_back(makeChart(tr("Average sewing force"), "N", {tr("sewing force")}, Scale::Linear, 0.0));
  charts_.push_back(makeChart(tr("Seam gap"), "mm", {tr("mean"), tr("largest")}, Scale::Log, 1e-3));
  charts_.push_back(makeChart(tr("Moving vertices"), "%", {tr("moving")}, Scale::Percent, 0.0));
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

PlotsDock::Chart PlotsDock::makeChart(const QString& title, const QString& unit, const QStringList& names, Scale scale,
                                      double floor) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setMargins(QMargins(2, 2, 2, 2));
  chart->legend()->setVisible(names.size() > 1);
  // Beside the plot, not above it: docked, the charts are wide and low, and a legend on top left the
  // axes too little height for their labels (Qt Charts elided them to "...").
  chart->legend()->setAlignment(Qt::AlignRight);
  auto* x = new QValueAxis;
  x->setTitleText(tr("frame"));
  x->setLabelFormat("%d");
  QAbstractAxis* y = nullptr;
  if (scale == Scale::Log) {
    auto* log = new QLogValueAxis;
    log->setLabelFormat("%.0e");
    log->setMinorTickCount(0);
    y = log;
  } else {
    auto* linear = new QValueAxis;
    linear->setLabelFormat("%.3g");
    if (scale == Scale::Percent) linear->setRange(0.0, 100.0);
    y = linear;
  }
  y->setTitleText(unit);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  Chart c{new QChartView(chart), {}, scale, floor};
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

// The next multiple of a tenth of the 1, 2 or 5 × 10ᵏ above `v` (101 → 120, 0.43 → 0.45): axis ends
// that change only when a curve outgrows them, and leave it little empty room.
double roundUp(double v) {
  if (v <= 0.0) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  double step = 10.0 * decade;
  for (double s : {1.0, 2.0, 5.0})
    if (s * decade >= v) {
      step = s * decade;
      break;
    }
  return std::ceil(v / (0.1 * step) - 1e-9) * 0.1 * step;
}

}  // namespace

void PlotsDock::refresh() {
  std::size_t total = 0;
  std::vector<SewingController::MeasurePoint> points = controller_.historySince(shown_, &total);
  if (total < shown_) {
    // A new run: start the plots over.
    for (Chart& c : charts_) {
      for (QLineSeries* s : c.series) s->clear();
      c.yMin = c.yMax = c.yStart = c.yEnd = 0.0;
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
        Chart& chart = charts_[c];
        const double v = chart.scale == Scale::Log ? std::max(values[c][s], chart.floor) : values[c][s];
        curve.append(QPointF(p.frame, v));
        chart.yMax = std::max(chart.yMax, v);
        chart.yMin = chart.yMin > 0.0 ? std::min(chart.yMin, v) : v;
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
    double yStart = 0.0, yEnd = 0.0, logBase = 10.0;
    if (c.scale == Scale::Log) {
      // A label per decade crowds a docked chart past four decades (Qt elides them all to "..."): then
      // one every hundredfold, the range widened to whole steps of it.
      const double low = std::floor(std::log10(c.yMin)), high = std::ceil(std::log10(c.yMax * 1.05));
      const double step = high - low > 4.0 ? 2.0 : 1.0;
      logBase = std::pow(10.0, step);
      yStart = std::pow(10.0, step * std::floor(low / step));
      yEnd = std::pow(10.0, step * std::ceil(high / step));
    } else if (c.scale == Scale::Linear) {
      yEnd = roundUp(1.05 * c.yMax);
    } else {
      continue;  // percent: 0 to 100 always
    }
    if (yStart != c.yStart || yEnd != c.yEnd) {
      QAbstractAxis* axis = chart->axes(Qt::Vertical).front();
      if (auto* log = qobject_cast<QLogValueAxis*>(axis)) log->setBase(c.scale == Scale::Log ? logBase : 10.0);
      axis->setRange(yStart, yEnd);
    }
    c.yStart = yStart;
    c.yEnd = yEnd;
  }
  xEnd_ = xEnd;
}

bool PlotsDock::exportImage(const QString& path) { return grid_->grab().save(path); }

}  // namespace seamster::app
