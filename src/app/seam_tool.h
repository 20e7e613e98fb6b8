// The seam tool. A seam side is picked on a panel's outline with a start click and an end click (Shift+
// click in between adds intermediate picks that say which way round a curved outline to go); the
// boundary path previews live as the pointer moves. Side A first, then side B on the same or another
// panel; the seam is then added, or refused with the validator's reason (e.g. an overlap).
#pragma once

#include <optional>
#include <vector>

#include "pattern_tool.h"

namespace seamster::app {

class SeamTool : public PatternTool {
 public:
  using PatternTool::PatternTool;

  void setKind(SeamKind kind) { kind_ = kind; }
  void press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  bool key(int key) override;
  void cancel() override;
  void paintOverlay(QPainter& painter, const ViewTransform& view) const override;
  QString hint() const override;

 private:
  struct Pick {
    int panel = -1;
    BoundaryPosition at = 0.0;
  };
  std::optional<Pick> pickAt(const ToolEvent& e) const;
  std::optional<SeamSide> previewSide() const;

  SeamKind kind_ = SeamKind::Sewing;
  std::optional<SeamSide> sideA_;
  std::optional<Pick> start_;
  std::vector<BoundaryPosition> via_;
  std::optional<Pick> hover_;
};

}  // namespace seamster::app
