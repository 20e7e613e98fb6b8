// The properties dock: the selected panel's name, fabric and grain line (editable, each change one undo
// step), its measures (area, perimeter, the selected segment's length and degree), and the options of
// the drawing tools (seam kind, internal line kind, dart size).
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>

#include "document_session.h"
#include "pattern_view.h"

namespace seamster::app {

class PropertiesDock : public QDockWidget {
  Q_OBJECT

 public:
  PropertiesDock(DocumentSession& session, PatternView& view, QWidget* parent = nullptr);

 public slots:
  void refresh();

 private:
  void commitPanel();
  void applyToolOptions();

  DocumentSession& session_;
  PatternView& view_;
  QLineEdit* name_;
  QComboBox* fabric_;
  QCheckBox* hasGrain_;
  QDoubleSpinBox* grainAngle_;
  QLabel* area_;
  QLabel* perimeter_;
  QLabel* segment_;
  QComboBox* seamKind_;
  QComboBox* lineKind_;
  QDoubleSpinBox* dartWidth_;
  QDoubleSpinBox* dartDepth_;
  bool refreshing_ = false;
};

}  // namespace seamster::app
