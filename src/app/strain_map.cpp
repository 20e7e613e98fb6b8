#include "strain_map.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <utility>

#include "pattern_style.h"

namespace seamster::app {

namespace {

// Moreland's cool-warm map sampled at nine equal steps (sRGB); linear between samples stays close to
// his Msh interpolation at this spacing.
constexpr int kRamp[9][3] = {{59, 76, 192},   {98, 130, 234},  {141, 176, 254}, {184, 208, 249}, {221, 221, 221},
                             {245, 196, 173}, {244, 154, 123}, {222, 96, 77},   {180, 4, 38}};

}  // namespace

StrainMap::StrainMap(const std::vector<Triangle>& triangles, const std::vector<Vec2>& flat) : vertexCount_(flat.size()) {
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(triangles.size() * 3);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) pairs.emplace_back(std::minmax(t[k], t[(k + 1) % 3]));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  for (const auto& [a, b] : pairs) {
    const double rest = (flat[static_cast<std::size_t>(a)] - flat[static_cast<std::size_t>(b)]).norm();
    if (rest > 0.0) edges_.push_back({a, b, rest});
  }
}

std::vector<double> StrainMap::vertexStrain(const std::vector<Vec3>& positions) const {
  std::vector<double> sum(vertexCount_, 0.0);
  std::vector<int> count(vertexCount_, 0);
  if (positions.size() != vertexCount_) return sum;
  for (const Edge& e : edges_) {
    const double strain =
        (positions[static_cast<std::size_t>(e.a)] - positions[static_cast<std::size_t>(e.b)]).norm() / e.rest - 1.0;
    for (int v : {e.a, e.b}) {
      sum[static_cast<std::size_t>(v)] += strain;
      ++count[static_cast<std::size_t>(v)];
    }
  }
  for (std::size_t i = 0; i < sum.size(); ++i)
    if (count[i] > 0) sum[i] /= count[i];
  return sum;
}

double strainRange(const std::vector<double>& strain) {
  std::vector<double> magnitude;
  magnitude.reserve(strain.size());
  for (double s : strain) magnitude.push_back(std::abs(s));
  double top = 0.0;
  if (!magnitude.empty()) {
    const auto at =
        magnitude.begin() + static_cast<std::ptrdiff_t>(std::ceil(0.98 * static_cast<double>(magnitude.size() - 1)));
    std::nth_element(magnitude.begin(), at, magnitude.end());
    top = *at;
  }
  top = std::max(top, 0.005);
  const double decade = std::pow(10.0, std::floor(std::log10(top)));
  for (double step : {1.0, 2.0, 5.0, 10.0})
    if (step * decade >= top * (1.0 - 1e-12)) return step * decade;
  return 10.0 * decade;
}

QColor strainColour(double strain, double range) {
  const double u = std::clamp(0.5 + 0.5 * strain / range, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(u));
  const double f = u - i;
  const auto mix = [&](int c) { return static_cast<int>(std::lround((1.0 - f) * kRamp[i][c] + f * kRamp[i + 1][c])); };
  return {mix(0), mix(1), mix(2)};
}

void paintStrainLegend(QPainter& p, const QRect& area, double range) {
  p.save();
  QFont font = p.font();
  font.setPointSizeF(9.0);
  p.setFont(font);
  const QFontMetrics fm(font);
  const int barWidth = 16, barHeight = std::min(260, area.height() - 60);
  const int labelWidth = fm.horizontalAdvance("+00.0 %");
  const QRect bar(area.right() - 14 - labelWidth - 6 - barWidth, area.top() + 36, barWidth, barHeight);
  // A pale card behind the legend keeps it readable over the cloth.
  const QRect card = bar.adjusted(-10, -28, labelWidth + 16, 12);
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 225));
  p.drawRoundedRect(card, 6, 6);
  for (int y = 0; y < bar.height(); ++y) {
    const double strain = range * (1.0 - 2.0 * (y + 0.5) / bar.height());
    p.fillRect(QRect(bar.left(), bar.top() + y, bar.width(), 1), strainColour(strain, range));
  }
  p.setPen(style::kText);
  p.setBrush(Qt::NoBrush);
  p.drawRect(bar.adjusted(0, 0, -1, -1));
  p.drawText(QRect(card.left(), card.top() + 4, card.width(), fm.height()), Qt::AlignHCenter, QCoreApplication::translate("StrainMap", "strain"));
  for (int k = 0; k <= 4; ++k) {
    const double strain = range * (1.0 - 0.5 * k);
    const int y = bar.top() + static_cast<int>(std::lround(0.25 * k * (bar.height() - 1)));
    p.drawLine(bar.right() + 1, y, bar.right() + 4, y);
    const QString text = QString("%1%2 %").arg(strain > 0 ? "+" : "").arg(QString::number(strain * 100.0, 'g', 3));
    p.drawText(QRect(bar.right() + 7, y - fm.height() / 2, labelWidth + 6, fm.height()), Qt::AlignLeft | Qt::AlignVCenter,
               text);
  }
  p.restore();
}

}  // namespace seamster::app
