// Every block for every size of the chart is a valid pattern document: closed counter-clockwise
// outlines without self-intersections, seams on real boundary ranges, and a byte-stable JSON round trip.
#include <gtest/gtest.h>

#include "seamster/blocks/block_kind.h"
#include "seamster/body/size_chart.h"
#include "seamster/io/pattern_json.h"
#include "seamster/pattern/panel_geometry.h"
#include "seamster/pattern/validation.h"

namespace seamster {
namespace {

constexpr BlockKind kAll[] = {BlockKind::Skirt, BlockKind::Bodice, BlockKind::Sleeve, BlockKind::Dress,
                              BlockKind::Trousers};

TEST(Blocks, EveryBlockOfEverySizeIsValid) {
  for (const SizeChartEntry& e : womenSizeChart())
    for (BlockKind kind : kAll) {
      const PatternDocument doc = draftBlock(kind, e.measurements);
      const std::string what = std::string(toString(kind)) + " size " + std::to_string(e.size);
      const Diagnostics diag = validateDocument(doc);
      for (const Diagnostic& d : diag.items()) ADD_FAILURE() << what << ": " << d.location << ": " << d.message;
      for (const Panel& p : doc.panels) {
        const Polygon poly = outlinePolygon(p, 0.05);
        EXPECT_GT(signedArea(poly), 0.0) << what << " " << p.name;
        EXPECT_TRUE(selfIntersections(poly).empty()) << what << " " << p.name;
        EXPECT_EQ(p.fabric, "calico");
      }
      ASSERT_FALSE(doc.seams.empty()) << what;
    }
}

TEST(Blocks, JsonRoundTripIsExact) {
  for (BlockKind kind : kAll) {
    const PatternDocument doc = draftBlock(kind, defaultMeasurements());
    const std::string text = serializePattern(doc);
    const PatternLoad load = parsePattern(text);
    ASSERT_TRUE(load.document.has_value()) << toString(kind);
    EXPECT_EQ(serializePattern(*load.document), text) << toString(kind);
  }
}

TEST(Blocks, NamesRoundTrip) {
  for (BlockKind kind : kAll) EXPECT_EQ(blockKindFromString(toString(kind)), kind);
  EXPECT_FALSE(blockKindFromString("cape").has_value());
}

TEST(Blocks, DartSeamsStayOnOnePanelAndMeetAtTheTip) {
  for (BlockKind kind : kAll) {
    const PatternDocument doc = draftBlock(kind, defaultMeasurements());
    for (const Seam& s : doc.seams) {
      if (s.kind != SeamKind::Dart) continue;
      ASSERT_EQ(s.a.panel, s.b.panel);
      const Panel& p = *doc.findPanel(s.a.panel);
      // a runs toward the tip (ends there), b runs away from it walked forward (starts there).
      EXPECT_LT((boundaryPoint(p, s.a.to) - boundaryPoint(p, s.b.from)).norm(), 1e-9) << s.name;
      EXPECT_NEAR(boundaryLength(p, s.a), boundaryLength(p, s.b), 1e-6) << s.name;
    }
  }
}

}  // namespace
}  // namespace seamster
