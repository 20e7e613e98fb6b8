// The dress block of the thesis (§3.3.1): bodice front and back with a sleeve sewn into each armhole.
#include "bodice_parts.h"
#include "outline_builder.h"
#include "sleeve_parts.h"

namespace seamster {
namespace {

using blocks::Arm;
using blocks::BodiceParts;
using blocks::OutlineRange;
using blocks::SleeveParts;

// Sews a sleeve's head into one armhole: the head part from the sleeve's +x underarm to the split goes
// to the armhole on that side of the arm, the rest to the other, both running underarm → shoulder.
void sewSleeve(const SleeveParts& s, const std::string& plusXPanel, const OutlineRange& plusXArmhole,
               const std::string& otherPanel, const OutlineRange& otherArmhole, const std::string& side,
               std::vector<Seam>& seams) {
  const std::string& sleeve = s.panel.name;
  auto armholeSide = [](const std::string& panel, const OutlineRange& r) {
    return SeamSide{panel, static_cast<double>(r.first_segment), static_cast<double>(r.end_segment),
                    r.runs_up ? SeamDirection::Forward : SeamDirection::Reverse};
  };
  // Every side of these seams runs from the underarm up toward the shoulder.
  Seam plusX;
  plusX.name = side + " armhole " + plusXPanel.substr(plusXPanel.find('_') + 1);
  plusX.a = SeamSide{sleeve, static_cast<double>(s.head_first), s.head_split, SeamDirection::Forward};
  plusX.b = armholeSide(plusXPanel, plusXArmhole);
  Seam other;
  other.name = side + " armhole " + otherPanel.substr(otherPanel.find('_') + 1);
  other.a = SeamSide{sleeve, s.head_split, static_cast<double>(s.head_end), SeamDirection::Reverse};
  other.b = armholeSide(otherPanel, otherArmhole);
  seams.push_back(plusX);
  seams.push_back(other);
}

}  // namespace

PatternDocument draftDressBlock(const Measurements& m, const SleeveBlockOptions& options) {
  const BodiceParts bodice = blocks::draftBodiceParts(m, options.bodice);
  PatternDocument doc;
  doc.metadata.title = "Dress block";
  doc.metadata.author = "Seamster blocks";
  doc.metadata.description = "Bodice front and back with waist darts and two set-in one-piece sleeves, after Aldrich.";
  doc.metadata.extra["method"] = "Aldrich, Metric Pattern Cutting for Women's Wear: bodice and one-piece sleeve blocks";
  doc.fabrics.push_back(blocks::toileFabric());
  doc.panels = {bodice.front, bodice.back};
  doc.seams = bodice.seams;
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const SleeveParts s = blocks::draftSleeveParts(m, bodice.front_armhole_mm, bodice.back_armhole_mm,
                                                   bodice.left_shoulder_point_mm, arm, options);
    doc.panels.push_back(s.panel);
    doc.seams.push_back(s.underarm_seam);
    if (arm == Arm::Left)
      sewSleeve(s, "bodice_back", bodice.back_armhole_left, "bodice_front", bodice.front_armhole_left, "left", doc.seams);
    else
      sewSleeve(s, "bodice_front", bodice.front_armhole_right, "bodice_back", bodice.back_armhole_right, "right",
                doc.seams);
  }
  return doc;
}

}  // namespace seamster
