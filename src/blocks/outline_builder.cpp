#include "outline_builder.h"

namespace seamster::blocks {

int OutlineBuilder::lineTo(const Vec2& p) {
  segments_.push_back(Bezier{{pen_, p}});
  pen_ = p;
  return segmentCount() - 1;
}

int OutlineBuilder::curveTo(const Vec2& c1, const Vec2& c2, const Vec2& p) {
  segments_.push_back(Bezier{{pen_, c1, c2, p}});
  pen_ = p;
  return segmentCount() - 1;
}

std::vector<Bezier> mirrorAboutCentreLine(const std::vector<Bezier>& half) {
  std::vector<Bezier> loop = half;
  for (auto it = half.rbegin(); it != half.rend(); ++it) {
    Bezier mirrored = reversed(*it);
    for (Vec2& c : mirrored.controls) c.x() = -c.x();
    loop.push_back(mirrored);
  }
  return loop;
}

std::vector<Bezier> mirrored(const std::vector<Bezier>& outline) {
  std::vector<Bezier> loop;
  for (auto it = outline.rbegin(); it != outline.rend(); ++it) {
    Bezier m = reversed(*it);
    for (Vec2& c : m.controls) c.x() = -c.x();
    loop.push_back(m);
  }
  return loop;
}

Fabric toileFabric() {
  // Medium calico: ~140 g/m², 0.3 mm; stiffnesses in the range KES tests report for plain cotton.
  Fabric f;
  f.name = "calico";
  f.density_gsm = 140.0;
  f.stretch_stiffness = 3000.0;
  f.shear_stiffness = 300.0;
  f.bend_stiffness = 3e-6;
  f.damping = 0.02;
  f.thickness_mm = 0.3;
  f.friction = 0.3;
  return f;
}

Panel makePanel(const std::string& name, std::vector<Bezier> outline, const Placement& placement,
                const GrainLine& grain) {
  Panel p;
  p.name = name;
  p.fabric = toileFabric().name;
  p.outline = std::move(outline);
  p.placement = placement;
  p.grain = grain;
  return p;
}

Seam sewing(const std::string& name, const std::string& panelA, double fromA, double toA,
            const std::string& panelB, double fromB, double toB) {
  Seam s;
  s.name = name;
  s.kind = SeamKind::Sewing;
  s.a = SeamSide{panelA, fromA, toA, SeamDirection::Forward};
  s.b = SeamSide{panelB, fromB, toB, SeamDirection::Reverse};
  return s;
}

Seam dart(const std::string& name, const std::string& panel, int legA, int legB) {
  Seam s;
  s.name = name;
  s.kind = SeamKind::Dart;
  s.a = SeamSide{panel, static_cast<double>(legA), legA + 1.0, SeamDirection::Forward};
  s.b = SeamSide{panel, static_cast<double>(legB), legB + 1.0, SeamDirection::Reverse};
  return s;
}

}  // namespace seamster::blocks
