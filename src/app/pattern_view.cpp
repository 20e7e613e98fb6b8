#include "pattern_view.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

#include "dart_tool.h"
#include "draw_panel_tool.h"
#include "internal_line_tool.h"
#include "pattern_painter.h"
#include "pattern_style.h"
#include "seam_tool.h"
#include "select_tool.h"

namespace seamster::app {

PatternView::PatternView(DocumentSession& session, QWidget* parent)
    : QWidget(parent),
      session_(session),
      context_{session, selection_, [this] { emit selectionChanged(); update(); }, [this] { update(); },
               [this](const QString& text) { emit statusMessage(text); }} {
  tools_[ToolKind::Select] = std::make_unique<SelectTool>(context_);
  tools_[ToolKind::DrawPanel] = std::make_unique<DrawPanelTool>(context_);
  tools_[ToolKind::Seam] = std::make_unique<SeamTool>(context_);
  tools_[ToolKind::Dart] = std::make_unique<DartTool>(context_);
  tools_[ToolKind::InternalLine] = std::make_unique<InternalLineTool>(context_);
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(400, 300);
  connect(&session_, &DocumentSession::documentChanged, this, &PatternView::documentChanged);
}

PatternView::~PatternView() = default;

void PatternView::setTool(ToolKind kind) {
  tools_.at(toolKind_)->cancel();
  toolKind_ = kind;
  setCursor(kind == ToolKind::Select ? Qt::ArrowCursor : Qt::CrossCursor);
  emit statusMessage(tools_.at(kind)->hint());
  update();
}

void PatternView::setSelection(const Selection& selection) {
  if (selection_ == selection) return;
  selection_ = selection;
  emit selectionChanged();
  update();
}

void PatternView::setGuide(std::vector<std::vector<Vec2>> outlines, std::vector<Vec2> keyPoints) {
  guideOutlines_ = std::move(outlines);
  guidePoints_ = std::move(keyPoints);
  update();
}

void PatternView::setMeshOverlay(std::vector<std::array<Vec2, 3>> triangles) {
  mesh_ = std::move(triangles);
  update();
}

void PatternView::documentChanged() {
  // Keep the selection only while it still names something that exists.
  const PatternDocument& doc = session_.document();
  Selection s = selection_;
  if (s.panel >= static_cast<int>(doc.panels.size())) s = Selection{};
  if (s.panel >= 0 && s.segment >= static_cast<int>(doc.panels[static_cast<std::size_t>(s.panel)].outline.size()))
    s.segment = s.control = -1;
  if (s.seam >= static_cast<int>(doc.seams.size())) s.seam = -1;
  if (!(s == selection_)) {
    selection_ = s;
    emit selectionChanged();
  }
  update();
}

void PatternView::zoomIn() { view_.zoomAt(rect().center(), 1.25); update(); }
void PatternView::zoomOut() { view_.zoomAt(rect().center(), 0.8); update(); }

void PatternView::zoomToFit() {
  const PatternDocument& doc = session_.document();
  Vec2 lo(0, 0), hi(600, 400);  // an empty document shows a 60 × 40 cm table
  bool first = true;
  const auto include = [&](const Vec2& c) {
    lo = first ? c : lo.cwiseMin(c);
    hi = first ? c : hi.cwiseMax(c);
    first = false;
  };
  for (const Panel& p : doc.panels)
    for (const Bezier& b : p.outline)
      for (const Vec2& c : b.controls) include(c);
  for (const auto& outline : guideOutlines_)
    for (const Vec2& c : outline) include(c);
  view_.fit(lo, hi, QRectF(rect()));
  update();
}

ToolEvent PatternView::toolEvent(const QPointF& pos, Qt::KeyboardModifiers modifiers) const {
  ToolEvent e;
  e.raw = view_.toPattern(pos);
  e.modifiers = modifiers;
  e.pickRadius_mm = style::kPickRadiusPx * view_.mmPerPixel();
  SnapSettings s = snap_;
  s.tolerance_mm = e.pickRadius_mm;
  // Alt held suspends snapping, as in most drawing programs.
  if (modifiers & Qt::AltModifier) s.toGrid = s.toPoints = false;
  std::vector<Vec2> targets = snapTargets(session_.document(), selection_.panel);
  targets.insert(targets.end(), guidePoints_.begin(), guidePoints_.end());
  e.snapped = snapPoint(e.raw, targets, s).point;
  return e;
}

void PatternView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  PatternPainter draw(painter, view_, QRectF(rect()));
  draw.grid();
  // The basic-block guide: a faint fill under a dashed outline, key points as rings to snap to.
  QColor guideFill = style::kBlock;
  guideFill.setAlpha(28);
  for (const auto& outline : guideOutlines_) {
    QPolygonF poly;
    for (const Vec2& q : outline) poly << view_.toScreen(q);
    painter.setPen(QPen(style::kBlock.darker(120), 1.3, Qt::DashLine));
    painter.setBrush(guideFill);
    painter.drawPolygon(poly);
  }
  painter.setPen(QPen(style::kBlock.darker(140), 1.3));
  painter.setBrush(Qt::white);
  for (const Vec2& k : guidePoints_) painter.drawEllipse(view_.toScreen(k), 3.5, 3.5);
  painter.setBrush(Qt::NoBrush);
  const PatternDocument& doc = session_.document();
  draw.panels(doc, selection_);
  if (!mesh_.empty()) {
    painter.setPen(QPen(QColor(60, 60, 60, 80), 0.5));
    for (const auto& t : mesh_) {
      const QPointF pts[3] = {view_.toScreen(t[0]), view_.toScreen(t[1]), view_.toScreen(t[2])};
      painter.drawPolygon(pts, 3);
    }
  }
  draw.panelLabels(doc);
  draw.seams(doc, selection_);
  draw.handles(doc, selection_);
  tools_.at(toolKind_)->paintOverlay(painter, view_);
}

void PatternView::mousePressEvent(QMouseEvent* e) {
  setFocus();
  if (e->button() == Qt::MiddleButton || (e->button() == Qt::LeftButton && spaceHeld_)) {
    panning_ = true;
    lastPan_ = e->position();
    return;
  }
  if (e->button() != Qt::LeftButton) return;
  toolDragging_ = true;
  tools_.at(toolKind_)->press(toolEvent(e->position(), e->modifiers()));
}

void PatternView::mouseMoveEvent(QMouseEvent* e) {
  if (panning_) {
    view_.pan(e->position() - lastPan_);
    lastPan_ = e->position();
    update();
    return;
  }
  const ToolEvent te = toolEvent(e->position(), e->modifiers());
  emit cursorMoved(te.snapped.x(), te.snapped.y());
  tools_.at(toolKind_)->move(te);
}

void PatternView::mouseReleaseEvent(QMouseEvent* e) {
  if (panning_) {
    panning_ = false;
    return;
  }
  if (e->button() != Qt::LeftButton || !toolDragging_) return;
  toolDragging_ = false;
  tools_.at(toolKind_)->release(toolEvent(e->position(), e->modifiers()));
}

void PatternView::mouseDoubleClickEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) tools_.at(toolKind_)->doubleClick(toolEvent(e->position(), e->modifiers()));
}

void PatternView::wheelEvent(QWheelEvent* e) {
  view_.zoomAt(e->position(), std::pow(1.0015, e->angleDelta().y()));
  update();
}

void PatternView::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) {
    spaceHeld_ = true;
    return;
  }
  if (!tools_.at(toolKind_)->key(e->key())) QWidget::keyPressEvent(e);
}

void PatternView::keyReleaseEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Space && !e->isAutoRepeat()) spaceHeld_ = false;
  QWidget::keyReleaseEvent(e);
}

}  // namespace seamster::app
