// The measurements dock: the current body's eight control sizes (thesis §3.2) from the size chart, and
// the basic-block overlay: the chosen block (blocks module) drafted for those measurements and drawn
// as a guide layer under the panels, its key points (neck, shoulder and side points at the outline's
// corners, dart points at the dart tips) snappable.
#pragma once

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QTableWidget>

#include "pattern_view.h"
#include "seamster/body/measurements.h"

namespace seamster::app {

class MeasurementsDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit MeasurementsDock(PatternView& view, QWidget* parent = nullptr);

  QCheckBox& blockToggle() { return *showBlock_; }
  Measurements measurements() const;

 private:
  void refresh();

  PatternView& view_;
  QComboBox* size_;
  QTableWidget* table_;
  QCheckBox* showBlock_;
  QComboBox* block_;
};

/// Outline polylines and key points of a block document laid out left to right (panels 5 cm apart,
/// hems on y = 0), for the guide layer.
struct BlockGuide {
  std::vector<std::vector<Vec2>> outlines;
  std::vector<Vec2> keyPoints;
};
BlockGuide blockGuide(const PatternDocument& block);

}  // namespace seamster::app
