#include "draw_panel_tool.h"

#include <algorithm>

#include "pattern_style.h"
#include "seamster/geometry/polygon.h"

namespace seamster::app {

void DrawPanelTool::press(const ToolEvent& e) {
  if (vertices_.size() >= 3 && (e.raw - vertices_.front()).norm() <= e.pickRadius_mm) {
    close();
    return;
  }
  if (!vertices_.empty() && (e.snapped - vertices_.back()).norm() < 1e-6) return;  // a double click's second press
  vertices_.push_back(e.snapped);
  cursor_ = e.snapped;
  ctx_.status(hint());
  ctx_.repaint();
}

void DrawPanelTool::move(const ToolEvent& e) {
  cursor_ = e.snapped;
  if (!vertices_.empty()) ctx_.repaint();
}

bool DrawPanelTool::key(int key) {
  if (key == Qt::Key_Return || key == Qt::Key_Enter) {
    if (vertices_.size() >= 3) close();
    return true;
  }
  if (key == Qt::Key_Backspace && !vertices_.empty()) {
    vertices_.pop_back();
    ctx_.repaint();
    return true;
  }
  if (key == Qt::Key_Escape && !vertices_.empty()) {
    cancel();
    return true;
  }
  return false;
}

void DrawPanelTool::cancel() {
  vertices_.clear();
  ctx_.repaint();
}

void DrawPanelTool::close() {
  std::vector<Vec2> loop = vertices_;
  vertices_.clear();
  if (signedArea(loop) < 0) std::reverse(loop.begin(), loop.end());
  Panel panel;
  for (int k = 1;; ++k) {
    panel.name = "panel " + std::to_string(k);
    if (!doc().findPanel(panel.name)) break;
  }
  for (std::size_t i = 0; i < loop.size(); ++i) panel.outline.push_back(Bezier{{loop[i], loop[(i + 1) % loop.size()]}});
  if (ctx_.session.applyEdit(AddPanel{panel, -1})) {
    ctx_.selection = Selection{static_cast<int>(doc().panels.size()) - 1, -1, -1, -1};
    ctx_.selectionChanged();
  }
  ctx_.repaint();
}

void DrawPanelTool::paintOverlay(QPainter& painter, const ViewTransform& view) const {
  if (vertices_.empty()) return;
  std::vector<QPointF> pts;
  for (const Vec2& v : vertices_) pts.push_back(view.toScreen(v));
  pts.push_back(view.toScreen(cursor_));
  painter.setPen(QPen(style::kPreview, 1.8));
  painter.drawPolyline(pts.data(), static_cast<int>(pts.size()));
  painter.setPen(QPen(style::kPreview, 1.0, Qt::DashLine));
  painter.drawLine(pts.back(), pts.front());
  painter.setBrush(Qt::white);
  painter.setPen(QPen(style::kPreview, 1.4));
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) painter.drawEllipse(pts[i], 4, 4);
  painter.setBrush(Qt::NoBrush);
}

QString DrawPanelTool::hint() const {
  if (vertices_.empty()) return QObject::tr("Click the first corner of the new panel");
  return QObject::tr("Click the next corner; click the first corner or press Enter to close (%1 so far)")
      .arg(vertices_.size());
}

}  // namespace seamster::app
