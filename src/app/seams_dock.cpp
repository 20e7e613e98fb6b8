#include "seams_dock.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QVBoxLayout>

#include "pattern_painter.h"
#include "pattern_style.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

namespace seamster::app {

SeamsDock::SeamsDock(DocumentSession& session, PatternView& view, QWidget* parent)
    : QDockWidget(tr("Seams"), parent), session_(session), view_(view) {
  setObjectName("seams");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  table_ = new QTableWidget(0, 5, body);
  table_->setHorizontalHeaderLabels({tr("Seam"), tr("Kind"), tr("Side A"), tr("Side B"), tr("Mismatch")});
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_);
  auto* buttons = new QHBoxLayout;
  kind_ = new QComboBox(body);
  for (SeamKind k : {SeamKind::Sewing, SeamKind::Dart, SeamKind::Attaching}) kind_->addItem(toString(k), int(k));
  flip_ = new QPushButton(tr("Flip"), body);
  flip_->setToolTip(tr("Reverse side B's sewing direction"));
  remove_ = new QPushButton(tr("Delete"), body);
  buttons->addWidget(kind_);
  buttons->addWidget(flip_);
  buttons->addWidget(remove_);
  layout->addLayout(buttons);
  setWidget(body);

  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    if (refreshing_) return;
    Selection s;
    s.seam = currentSeam();
    view_.setSelection(s);
  });
  connect(flip_, &QPushButton::clicked, this, [this] {
    if (currentSeam() >= 0) session_.applyEdit(FlipSeam{currentSeam()});
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (currentSeam() >= 0) session_.applyEdit(RemoveSeam{currentSeam()});
  });
  connect(kind_, &QComboBox::activated, this, [this] {
    if (currentSeam() >= 0)
      if (!session_.applyEdit(SetSeamKind{currentSeam(), static_cast<SeamKind>(kind_->currentData().toInt())})) refresh();
  });
  connect(&session_, &DocumentSession::documentChanged, this, &SeamsDock::refresh);
  connect(&view_, &PatternView::selectionChanged, this, &SeamsDock::refresh);
  refresh();
}

int SeamsDock::currentSeam() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void SeamsDock::refresh() {
  refreshing_ = true;
  const PatternDocument& doc = session_.document();
  table_->setRowCount(static_cast<int>(doc.seams.size()));
  for (int i = 0; i < static_cast<int>(doc.seams.size()); ++i) {
    const Seam& s = doc.seams[static_cast<std::size_t>(i)];
    const Panel* pa = doc.findPanel(s.a.panel);
    const Panel* pb = doc.findPanel(s.b.panel);
    const auto describeSide = [](const Panel* p, const SeamSide& side) {
      return p ? QString::fromStdString(side.panel) + " " + formatLength(boundaryLength(*p, side)) : QString("?");
    };
    const QString cells[5] = {QString::fromStdString(s.name), toString(s.kind), describeSide(pa, s.a), describeSide(pb, s.b),
                              QString::number(100.0 * seamMismatch(doc, s), 'f', 1) + " %"};
    for (int c = 0; c < 5; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c == 0) item->setForeground(style::seamColour(i).darker(120));
      table_->setItem(i, c, item);
    }
  }
  const int seam = view_.selection().seam;
  if (seam >= 0 && seam < table_->rowCount()) {
    table_->selectRow(seam);
    kind_->setCurrentIndex(kind_->findData(int(doc.seams[static_cast<std::size_t>(seam)].kind)));
  } else {
    table_->clearSelection();
  }
  for (QWidget* w : std::initializer_list<QWidget*>{kind_, flip_, remove_}) w->setEnabled(seam >= 0);
  refreshing_ = false;
}

}  // namespace seamster::app
