// The Plots dock: the per-frame measures of the thesis's sewing figures (§4.6, Figures 4.19–4.24) against
// the frame, growing live as the solver runs: structural and bending energy, the average sewing force,
// the seam gap (mean and largest) and the fraction of vertices still moving. Exports as a PNG.
#pragma once

#include <QDockWidget>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <vector>

#include "sewing_controller.h"

namespace seamster::app {

class PlotsDock : public QDockWidget {
  Q_OBJECT

 public:
  PlotsDock(SewingController& controller, QWidget* parent = nullptr);

  /// Points plotted so far (one per frame).
  int pointCount() const { return static_cast<int>(shown_); }
  /// The four charts as one picture.
  bool exportImage(const QString& path);

 private:
  enum class Scale { Linear, Log, Percent };
  struct Chart {
    QChartView* view;
    std::vector<QLineSeries*> series;
    Scale scale = Scale::Linear;
    double floor = 0.0;  // log axes: values below are drawn here
    double yMin = 0.0, yMax = 0.0;
    double yStart = 0.0, yEnd = 0.0;  // the vertical axis as shown
  };
  Chart makeChart(const QString& title, const QString& unit, const QStringList& names, Scale scale, double floor);
  void refresh();

  SewingController& controller_;
  QWidget* grid_;
  std::vector<Chart> charts_;
  std::size_t shown_ = 0;
  int xMax_ = 1;
  double xEnd_ = 0.0;
};

}  // namespace seamster::app
