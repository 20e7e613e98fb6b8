#include "seam_tool.h"

#include "hit_test.h"
#include "pattern_painter.h"
#include "pattern_style.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/seam_pick.h"

namespace seamster::app {

std::optional<SeamTool::Pick> SeamTool::pickAt(const ToolEvent& e) const {
  const auto edge = edgeNear(doc(), e.raw, e.pickRadius_mm);
  if (!edge) return std::nullopt;
  const Panel& panel = doc().panels[static_cast<std::size_t>(edge->panel)];
  return Pick{edge->panel, snapToVertex(panel, edge->at, e.pickRadius_mm)};
}

std::optional<SeamSide> SeamTool::previewSide() const {
  if (!start_ || !hover_ || hover_->panel != start_->panel) return std::nullopt;
  const Panel& panel = doc().panels[static_cast<std::size_t>(start_->panel)];
  return boundaryPath(panel, panel.name, start_->at, hover_->at, via_);
}

void SeamTool::press(const ToolEvent& e) {
  const auto pick = pickAt(e);
  if (!pick) {
    ctx_.status(QObject::tr("Click on a panel's edge"));
    return;
  }
  hover_ = pick;
  if (!start_) {
    start_ = pick;
  } else if (pick->panel != start_->panel) {
    ctx_.status(QObject::tr("A seam side stays on one panel: end it on the panel it started on"));
    return;
  } else if (e.modifiers & Qt::ShiftModifier) {
    via_.push_back(pick->at);
  } else if (const auto side = previewSide()) {
    start_.reset();
    via_.clear();
    if (!sideA_) {
      sideA_ = side;
    } else {
      const Seam seam{"", kind_, *sideA_, *side};
      if (ctx_.session.applyEdit(AddSeam{seam})) {
        sideA_.reset();
        ctx_.selection = Selection{-1, -1, -1, static_cast<int>(doc().seams.size()) - 1};
        ctx_.selectionChanged();
      }
    }
  }
  ctx_.status(hint());
  ctx_.repaint();
}

void SeamTool::move(const ToolEvent& e) {
  hover_ = pickAt(e);
  ctx_.repaint();
}

bool SeamTool::key(int key) {
  if (key != Qt::Key_Escape || (!sideA_ && !start_)) return false;
  cancel();
  return true;
}

void SeamTool::cancel() {
  sideA_.reset();
  start_.reset();
  via_.clear();
  ctx_.repaint();
}

void SeamTool::paintOverlay(QPainter& painter, const ViewTransform& view) const {
  PatternPainter draw(painter, view, QRectF());
  const QColor colour = style::seamColour(static_cast<int>(doc().seams.size()));
  double lengthA = 0;
  if (sideA_) {
    const Panel& panel = *doc().findPanel(sideA_->panel);
    lengthA = boundaryLength(panel, *sideA_);
    draw.seamSide(sidePolyline(panel, *sideA_), colour, "A " + formatLength(lengthA), true,
                  sideA_->direction == SeamDirection::Forward, 0.4);
  }
  if (const auto side = previewSide()) {
    const Panel& panel = *doc().findPanel(side->panel);
    const double length = boundaryLength(panel, *side);
    QString text = (sideA_ ? "B " : "A ") + formatLength(length);
    if (sideA_) text += " · Δ " + formatLength(std::abs(length - lengthA));
    draw.seamSide(sidePolyline(panel, *side), colour, text, false, side->direction == SeamDirection::Forward, 0.6);
  }
  painter.setPen(QPen(colour.darker(140), 1.5));
  painter.setBrush(Qt::white);
  if (start_) {
    const Panel& panel = doc().panels[static_cast<std::size_t>(start_->panel)];
    painter.drawEllipse(view.toScreen(boundaryPoint(panel, start_->at)), 5, 5);
    for (BoundaryPosition v : via_) painter.drawEllipse(view.toScreen(boundaryPoint(panel, v)), 3.5, 3.5);
  }
  if (hover_) {
    const Panel& panel = doc().panels[static_cast<std::size_t>(hover_->panel)];
    painter.setBrush(colour);
    painter.drawEllipse(view.toScreen(boundaryPoint(panel, hover_->at)), 4, 4);
  }
  painter.setBrush(Qt::NoBrush);
}

QString SeamTool::hint() const {
  const QString side = sideA_ ? QObject::tr("second side (B)") : QObject::tr("first side (A)");
  if (!start_) return QObject::tr("Seam: click where the %1 starts").arg(side);
  return QObject::tr("Seam: click where the %1 ends (Shift+click adds a point it must pass)").arg(side);
}

}  // namespace seamster::app
