// The pattern document: panels bounded by Bezier loops, internal lines, seams, fabrics and metadata,
// in millimetres (the garment industry's unit). A document is a plain value: copy it, compare it, edit it
// by pure functions. Its JSON form is described in docs/file-format.md.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "seamster/core/types.h"
#include "seamster/geometry/bezier.h"
#include "seamster/pattern/fabric.h"

namespace seamster {

/// Where a panel sits in 3D before sewing: p3 = Rz·Ry·Rx·[x, y, 0] + translation (rotation in degrees,
/// applied about X, then Y, then Z; the same convention GarmentCode uses).
struct Placement {
  Vec3 rotation_deg = Vec3::Zero();
  Vec3 translation_mm = Vec3::Zero();
  bool operator==(const Placement&) const = default;
};

/// The grain line, drawn on the panel: the warp direction of the fabric.
struct GrainLine {
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2(0.0, 100.0);
  bool operator==(const GrainLine&) const = default;
};

enum class InternalLineKind { Fold, Dart, Placement };

/// A line drawn inside a panel; the mesher keeps it as mesh edges (a fold line folds, a dart line marks
/// a dart's centre, a placement line marks where a pocket or trim goes).
struct InternalLine {
  std::string name;
  InternalLineKind kind = InternalLineKind::Fold;
  Bezier curve;
  bool operator==(const InternalLine& o) const { return name == o.name && kind == o.kind && curve.controls == o.curve.controls; }
};

struct Panel {
  std::string name;
  std::string fabric;                       ///< name of an entry of PatternDocument::fabrics
  std::vector<Bezier> outline;              ///< closed loop, counter-clockwise seen from the right side
  std::vector<InternalLine> internalLines;
  Placement placement;
  std::optional<GrainLine> grain;
  std::map<std::string, std::string> metadata;  ///< free labels (e.g. imported GarmentCode labels)

  bool operator==(const Panel& o) const;
};

/// A position on a panel's boundary: segment index plus the curve parameter on it. 2.5 is the middle
/// parameter of segment 2; n (the segment count) is the end of the loop, the same point as 0.
using BoundaryPosition = double;

enum class SeamDirection { Forward, Reverse };

/// One side of a seam: the boundary of `panel` from `from` to `to`, walked forward along the outline
/// (wrapping past the loop's end when to < from). `direction` says which way the seam runs along it.
struct SeamSide {
  std::string panel;
  BoundaryPosition from = 0.0;
  BoundaryPosition to = 1.0;
  SeamDirection direction = SeamDirection::Forward;
  bool operator==(const SeamSide&) const = default;
};

/// sewing: two panels joined and merged; dart: both sides on one panel, meeting at the tip;
/// attaching: one panel fixed onto another by springs that are never merged (pockets, overlaps) (§3.4).
enum class SeamKind { Sewing, Dart, Attaching };

/// Points at equal fractions of the two sides' sewing order are sewn together.
struct Seam {
  std::string name;
  SeamKind kind = SeamKind::Sewing;
  SeamSide a, b;
  bool operator==(const Seam&) const = default;
};

/// A point where three or more panels meet (armhole + sleeve + side seam): all its points merge into one.
struct JunctionPoint {
  std::string panel;
  BoundaryPosition at = 0.0;
  bool operator==(const JunctionPoint&) const = default;
};
struct Junction {
  std::string name;
  std::vector<JunctionPoint> points;
  bool operator==(const Junction&) const = default;
};

/// Obstacles a document may ask the simulation for instead of (or besides) a body (thesis §4.5 scenes).
enum class ObstacleKind { Cylinder, Torus, Table };
struct Obstacle {
  ObstacleKind kind = ObstacleKind::Cylinder;
  Vec3 centre_mm = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();
  double radius_mm = 100.0;      ///< cylinder/table radius, or the torus's major radius
  double minor_radius_mm = 0.0;  ///< torus tube radius
  double height_mm = 0.0;        ///< cylinder length (0 = infinite), table thickness
  bool operator==(const Obstacle&) const = default;
};

/// What the garment is sewn onto. body: "default" (the shipped mannequin), "none", or a body file path
/// relative to the document.
struct Scene {
  std::string body = "default";
  std::vector<Obstacle> obstacles;
  bool operator==(const Scene&) const = default;
};

struct DocumentMetadata {
  std::string title;
  std::string author;
  std::string description;
  std::map<std::string, std::string> extra;
  bool operator==(const DocumentMetadata&) const = default;
};

struct PatternDocument {
  DocumentMetadata metadata;
  std::vector<Fabric> fabrics;
  std::vector<Panel> panels;
  std::vector<Seam> seams;
  std::vector<Junction> junctions;
  Scene scene;

  bool operator==(const PatternDocument&) const = default;

  const Panel* findPanel(const std::string& name) const;
  int panelIndex(const std::string& name) const;  ///< -1 when absent
  const Fabric* findFabric(const std::string& name) const;
};

const char* toString(InternalLineKind kind);
const char* toString(SeamKind kind);
const char* toString(SeamDirection direction);
const char* toString(ObstacleKind kind);
std::optional<InternalLineKind> internalLineKindFromString(const std::string& s);
std::optional<SeamKind> seamKindFromString(const std::string& s);
std::optional<SeamDirection> seamDirectionFromString(const std::string& s);
std::optional<ObstacleKind> obstacleKindFromString(const std::string& s);

}  // namespace seamster
