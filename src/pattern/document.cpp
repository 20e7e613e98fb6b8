#include "seamster/pattern/document.h"

#include <algorithm>

namespace seamster {

bool Panel::operator==(const Panel& o) const {
  if (outline.size() != o.outline.size()) return false;
  for (std::size_t i = 0; i < outline.size(); ++i)
    if (outline[i].controls != o.outline[i].controls) return false;
  return name == o.name && fabric == o.fabric && internalLines == o.internalLines && placement == o.placement &&
         grain == o.grain && metadata == o.metadata;
}

const Panel* PatternDocument::findPanel(const std::string& name) const {
  auto it = std::find_if(panels.begin(), panels.end(), [&](const Panel& p) { return p.name == name; });
  return it == panels.end() ? nullptr : &*it;
}

int PatternDocument::panelIndex(const std::string& name) const {
  auto it = std::find_if(panels.begin(), panels.end(), [&](const Panel& p) { return p.name == name; });
  return it == panels.end() ? -1 : static_cast<int>(it - panels.begin());
}

const Fabric* PatternDocument::findFabric(const std::string& name) const {
  auto it = std::find_if(fabrics.begin(), fabrics.end(), [&](const Fabric& f) { return f.name == name; });
  return it == fabrics.end() ? nullptr : &*it;
}

namespace {

template <typename Enum, std::size_t N>
std::optional<Enum> lookup(const std::string& s, const Enum (&values)[N]) {
  for (Enum v : values)
    if (s == toString(v)) return v;
  return std::nullopt;
}

}  // namespace

const char* toString(InternalLineKind kind) {
  switch (kind) {
    case InternalLineKind::Fold: return "fold";
    case InternalLineKind::Dart: return "dart";
    case InternalLineKind::Placement: return "placement";
  }
  return "?";
}

const char* toString(SeamKind kind) {
  switch (kind) {
    case SeamKind::Sewing: return "sewing";
    case SeamKind::Dart: return "dart";
    case SeamKind::Attaching: return "attaching";
  }
  return "?";
}

const char* toString(SeamDirection direction) {
  return direction == SeamDirection::Forward ? "forward" : "reverse";
}

const char* toString(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::Cylinder: return "cylinder";
    case ObstacleKind::Torus: return "torus";
    case ObstacleKind::Table: return "table";
  }
  return "?";
}

std::optional<InternalLineKind> internalLineKindFromString(const std::string& s) {
  const InternalLineKind all[] = {InternalLineKind::Fold, InternalLineKind::Dart, InternalLineKind::Placement};
  return lookup(s, all);
}

std::optional<SeamKind> seamKindFromString(const std::string& s) {
  const SeamKind all[] = {SeamKind::Sewing, SeamKind::Dart, SeamKind::Attaching};
  return lookup(s, all);
}

std::optional<SeamDirection> seamDirectionFromString(const std::string& s) {
  const SeamDirection all[] = {SeamDirection::Forward, SeamDirection::Reverse};
  return lookup(s, all);
}

std::optional<ObstacleKind> obstacleKindFromString(const std::string& s) {
  const ObstacleKind all[] = {ObstacleKind::Cylinder, ObstacleKind::Torus, ObstacleKind::Table};
  return lookup(s, all);
}

}  // namespace seamster
