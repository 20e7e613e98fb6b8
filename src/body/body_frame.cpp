#include "seamster/body/body_frame.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace seamster {
namespace {

// Below this fraction of the height, a difference is noise and the file's own direction is kept.
constexpr double kClearFraction = 0.01;

/// Centre of the enclosed volume (signed tetrahedra from the origin, divergence theorem).
Vec3 volumeCentroid(const TriMesh& body) {
  Vec3 weighted = Vec3::Zero();
  double sixV = 0.0;
  for (const Triangle& t : body.triangles) {
    const Vec3& a = body.vertices[t[0]];
    const Vec3& b = body.vertices[t[1]];
    const Vec3& c = body.vertices[t[2]];
    const double v = a.dot(b.cross(c));
    sixV += v;
    weighted += v * (a + b + c) / 4.0;
  }
  return sixV != 0.0 ? Vec3(weighted / sixV) : Vec3::Zero();
}

/// Mean of `axis` over the vertices whose height above the lowest point lies in [lo, hi)·height.
double meanInSlab(const TriMesh& body, const Vec3& up, const Vec3& axis, double floor, double height, double lo,
                  double hi) {
  double sum = 0.0;
  int count = 0;
  for (const Vec3& p : body.vertices) {
    const double h = (p.dot(up) - floor) / height;
    if (h >= lo && h < hi) {
      sum += p.dot(axis);
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

}  // namespace

Mat3 uprightRotation(const TriMesh& body) {
  if (body.vertices.empty()) return Mat3::Identity();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(std::numeric_limits<double>::lowest());
  for (const Vec3& p : body.vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 extent = hi - lo;
  int upAxis = 1;  // ties keep the file's Y
  for (int a : {0, 2})
    if (extent[a] > extent[upAxis]) upAxis = a;
  Vec3 up = Vec3::Unit(upAxis);
  // Mid-height of the file's extent vs the centre of volume: a person's lies at about 55-58 % of the
  // height, so it is on the head's side. Shapes without a clear answer keep the file's direction.
  const double height = extent[upAxis];
  const double mid = 0.5 * (lo[upAxis] + hi[upAxis]);
  if (volumeCentroid(body)[upAxis] < mid - kClearFraction * height) up = -up;

  const int a1 = (upAxis + 1) % 3;
  const int a2 = (upAxis + 2) % 3;
  const int depthAxis = extent[a1] <= extent[a2] ? a1 : a2;
  Vec3 front = Vec3::Unit(depthAxis);
  double floor = std::numeric_limits<double>::max();
  for (const Vec3& p : body.vertices) floor = std::min(floor, p.dot(up));
  const double feet = meanInSlab(body, up, front, floor, height, 0.0, 0.04);
  const double shins = meanInSlab(body, up, front, floor, height, 0.10, 0.20);
  if (feet < shins - kClearFraction * height) front = -front;

  Mat3 rotation;  // rows: the new x, y, z axes in old coordinates; x = y × z keeps it proper
  rotation.row(0) = up.cross(front).transpose();
  rotation.row(1) = up.transpose();
  rotation.row(2) = front.transpose();
  return rotation;
}

void rotate(TriMesh& mesh, const Mat3& rotation) {
  for (Vec3& p : mesh.vertices) p = rotation * p;
}

}  // namespace seamster
