// The dart tool: click a panel's edge where the dart's centre goes; a V dart of the set width and depth
// is cut there (AddDart), its legs joined by a dart seam. The preview shows the dart before the click.
#pragma once

#include <optional>

#include "pattern_tool.h"

namespace seamster::app {

class DartTool : public PatternTool {
 public:
  using PatternTool::PatternTool;

  void setSize(double width_mm, double depth_mm) {
    width_mm_ = width_mm;
    depth_mm_ = depth_mm;
  }
  void press(const ToolEvent& e) override;
  void move(const ToolEvent& e) override;
  void paintOverlay(QPainter& painter, const ViewTransform& view) const override;
  QString hint() const override;

 private:
  std::optional<AddDart> dartAt(const ToolEvent& e) const;

  double width_mm_ = 30.0, depth_mm_ = 100.0;
  std::optional<AddDart> hover_;
};

}  // namespace seamster::app
