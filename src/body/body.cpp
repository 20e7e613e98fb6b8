#include "seamster/body/body.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>

#include "seamster/body/body_frame.h"
#include "seamster/body/body_topology.h"

namespace seamster {
namespace {

struct UnitInfo {
  LengthUnit unit;
  std::string_view symbol;
  double metres;
};

constexpr std::array<UnitInfo, 5> kUnits{{{LengthUnit::Millimetre, "mm", 1e-3},
                                          {LengthUnit::Centimetre, "cm", 1e-2},
                                          {LengthUnit::Decimetre, "dm", 1e-1},
                                          {LengthUnit::Metre, "m", 1.0},
                                          {LengthUnit::Inch, "in", 0.0254}}};

// The range of adult standing heights a file's height is matched against (issue #4).
constexpr double kMinBodyHeight = 1.4;
constexpr double kMaxBodyHeight = 2.1;
// A standing person is much shallower (front to back) than tall, even with the feet forward; a
// shape deeper than this is not a standing body (a cube, a seated figure).
constexpr double kMaxDepthOverHeight = 0.6;

const UnitInfo& info(LengthUnit unit) {
  return *std::find_if(kUnits.begin(), kUnits.end(), [&](const UnitInfo& u) { return u.unit == unit; });
}

std::string formatPoint(const Vec3& p) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.4g, %.4g, %.4g)", p.x(), p.y(), p.z());
  return buffer;
}

std::string number(double value, const char* format = "%.4g") {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

void bounds(const TriMesh& mesh, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(std::numeric_limits<double>::max());
  hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (const Vec3& p : mesh.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
}

}  // namespace

double metresPerUnit(LengthUnit unit) { return info(unit).metres; }

std::string_view unitSymbol(LengthUnit unit) { return info(unit).symbol; }

std::optional<LengthUnit> parseLengthUnit(std::string_view symbol) {
  for (const UnitInfo& u : kUnits)
    if (u.symbol == symbol) return u.unit;
  return std::nullopt;
}

std::optional<LengthUnit> detectLengthUnit(double height) {
  for (const UnitInfo& u : kUnits) {
    const double metres = height * u.metres;
    if (metres >= kMinBodyHeight && metres <= kMaxBodyHeight) return u.unit;
  }
  return std::nullopt;
}

std::optional<PreparedBody> prepareBody(TriMesh mesh, const BodyPreparationOptions& options, Diagnostics& diag) {
  const int degenerate = removeDegenerateTriangles(mesh);
  if (mesh.triangles.empty()) {
    diag.error("", "the file has no triangles (empty mesh, or only points and lines)");
    return std::nullopt;
  }
  if (degenerate > 0) diag.warning("", "removed " + std::to_string(degenerate) + " degenerate triangle(s)");
  const int components = keepLargestComponent(mesh);
  if (components > 1)
    diag.warning("", "the mesh has " + std::to_string(components) +
                         " separate parts; kept the largest by area (" +
                         std::to_string(mesh.triangleCount()) + " triangles) as the body");

  // Messages give positions in file units: that is where the user will look for the fault.
  const EdgeTopology topo = edgeTopology(mesh);
  if (topo.nonManifoldEdges > 0)
    diag.error("", std::to_string(topo.nonManifoldEdges) +
                       " non-manifold edge(s) (shared by three or more triangles), one near " +
                       formatPoint(topo.firstNonManifoldPoint) + " in file units");
  if (topo.boundaryEdges > 0)
    diag.error("", "the body is not watertight: " + std::to_string(topo.holes) + " hole(s) bounded by " +
                       std::to_string(topo.boundaryEdges) + " open edge(s), one near " +
                       formatPoint(topo.firstBoundaryPoint) + " in file units; close the mesh first");
  if (diag.hasErrors()) return std::nullopt;

  const int pinched = splitPinchedVertices(mesh);
  if (pinched > 0)
    diag.warning("", "split " + std::to_string(pinched) +
                         " pinched vertex(es) where separate parts of the surface touch at one point");
  const int flipped = orientOutward(mesh);
  if (flipped < 0) {
    diag.error("", "the surface cannot be oriented consistently (it has no inside)");
    return std::nullopt;
  }
  if (flipped > 0)
    diag.warning("", "fixed " + std::to_string(flipped) + " triangle(s) with flipped normals (now facing outward)");

  PreparedBody body;
  if (options.normaliseAxes) {
    const Mat3 rotation = uprightRotation(mesh);
    if (!rotation.isIdentity()) {
      rotate(mesh, rotation);
      diag.warning("", "turned the body upright (Y up) facing +Z: the file used other axes");
    }
  }
  Vec3 lo, hi;
  bounds(mesh, lo, hi);
  const double height = hi.y() - lo.y();
  if (options.unit) {
    body.unit = *options.unit;
  } else if (const auto detected = detectLengthUnit(height)) {
    body.unit = *detected;
    body.unitDetected = true;
  } else {
    diag.error("", "cannot tell the unit: the body is " + number(height) +
                       " units tall, which is not 1.4-2.1 m in mm, cm, dm, m or inches; give the unit");
    return std::nullopt;
  }
  const double scale = metresPerUnit(body.unit);
  const double heightM = height * scale;
  const double depthM = (hi.z() - lo.z()) * scale;
  if (depthM > kMaxDepthOverHeight * heightM) {
    diag.error("", "this is not a standing body: it is " + number(depthM * 1e3, "%.0f") + " mm deep for " +
                       number(heightM * 1e3, "%.0f") + " mm of height (a standing body is less than " +
                       number(kMaxDepthOverHeight * 100, "%.0f") + " % as deep as tall)");
    return std::nullopt;
  }
  for (Vec3& p : mesh.vertices) {
    p *= scale;
    p.y() -= lo.y() * scale;
  }
  body.mesh = std::move(mesh);
  return body;
}

}  // namespace seamster
