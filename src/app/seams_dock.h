// The seams dock: every seam with its kind, both side lengths and their mismatch; selecting a row
// highlights both sides in the pattern view; buttons flip side B's direction, change the kind, delete.
#pragma once

#include <QComboBox>
#include <QDockWidget>
#include <QPushButton>
#include <QTableWidget>

#include "document_session.h"
#include "pattern_view.h"

namespace seamster::app {

class SeamsDock : public QDockWidget {
  Q_OBJECT

 public:
  SeamsDock(DocumentSession& session, PatternView& view, QWidget* parent = nullptr);

  QTableWidget& table() { return *table_; }

 public slots:
  void refresh();

 private:
  int currentSeam() const;

  DocumentSession& session_;
  PatternView& view_;
  QTableWidget* table_;
  QComboBox* kind_;
  QPushButton* flip_;
  QPushButton* remove_;
  bool refreshing_ = false;
};

}  // namespace seamster::app
