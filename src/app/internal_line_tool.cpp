#include "internal_line_tool.h"

#include "hit_test.h"
#include "pattern_style.h"

namespace seamster::app {

void InternalLineTool::press(const ToolEvent& e) {
  if (!start_) {
    panel_ = panelContaining(doc(), e.snapped);
    if (panel_ < 0) {
      ctx_.status(QObject::tr("Start the line inside a panel"));
      return;
    }
    start_ = e.snapped;
  } else {
    const Panel& panel = doc().panels[static_cast<std::size_t>(panel_)];
    const std::string name = std::string(toString(kind_)) + " " + std::to_string(panel.internalLines.size() + 1);
    ctx_.session.applyEdit(AddInternalLine{panel_, InternalLine{name, kind_, Bezier{{*start_, e.snapped}}}});
    start_.reset();
  }
  ctx_.status(hint());
  ctx_.repaint();
}

void InternalLineTool::move(const ToolEvent& e) {
  cursor_ = e.snapped;
  if (start_) ctx_.repaint();
}

bool InternalLineTool::key(int key) {
  if (key != Qt::Key_Escape || !start_) return false;
  cancel();
  return true;
}

void InternalLineTool::cancel() {
  start_.reset();
  ctx_.repaint();
}

void InternalLineTool::paintOverlay(QPainter& painter, const ViewTransform& view) const {
  if (!start_) return;
  painter.setPen(QPen(style::kPreview, 1.6, Qt::DashLine));
  painter.drawLine(view.toScreen(*start_), view.toScreen(cursor_));
}

QString InternalLineTool::hint() const {
  return start_ ? QObject::tr("Click where the %1 line ends").arg(toString(kind_))
                : QObject::tr("Click inside a panel where the %1 line starts").arg(toString(kind_));
}

}  // namespace seamster::app
