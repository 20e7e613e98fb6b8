// Plane sections of a closed body mesh: the loops a tape measure or a pattern maker's section sees
// (thesis §3.2: girths are cross-sections of the body by transverse planes).
#pragma once

#include <vector>

#include "seamster/core/types.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster {

/// One closed section polyline (the last point joins the first).
using SectionLoop = std::vector<Vec3>;

/// The closed loops where the plane through `point` with normal `normal` cuts a closed manifold mesh.
/// Vertices exactly on the plane count as in front of it, so every loop is simple and closed.
std::vector<SectionLoop> planeSection(const TriMesh& mesh, const Vec3& point, const Vec3& normal);

/// planeSection with the transverse (horizontal) plane y = height.
std::vector<SectionLoop> transverseSection(const TriMesh& mesh, double height);

/// Length of the closed polyline.
double loopLength(const SectionLoop& loop);

/// Perimeter of the convex hull of the loop within its plane (normal `normal`): what a tape measure
/// reads around a section, since the tape bridges every hollow.
double convexHullPerimeter(const SectionLoop& loop, const Vec3& normal);

/// Mean of the loop's points weighted by the length of the edges around them.
Vec3 loopCentroid(const SectionLoop& loop);

/// Smallest and largest x of the loop.
double loopMinX(const SectionLoop& loop);
double loopMaxX(const SectionLoop& loop);

}  // namespace seamster
