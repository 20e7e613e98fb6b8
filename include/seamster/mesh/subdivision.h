// Subdivision of triangle meshes (thesis §3.6): edge splitting 1→4 (a vertex at each edge midpoint), vertex
// insertion 1→3 (a vertex at each centroid) and the hybrid 1→6 (both). On a GarmentMesh the seam pairs,
// boundary links, internal lines and junctions follow, so a seam defined on the coarse mesh still pairs
// vertex for vertex on the fine one. Subdivision alone does not raise quality; smoothing does.
#pragma once

#include <optional>
#include <string>

#include "seamster/mesh/garment_mesh.h"
#include "seamster/mesh/tri_mesh.h"
#include "seamster/pattern/document.h"

namespace seamster {

enum class SubdivisionScheme { EdgeSplit1to4, VertexInsertion1to3, Hybrid1to6 };

/// "1to4", "1to3", "1to6".
const char* toString(SubdivisionScheme scheme);
std::optional<SubdivisionScheme> subdivisionSchemeFromString(const std::string& s);

/// A finer mesh: old vertices keep their indices within their panel (each panel's vertices stay contiguous),
/// new vertices follow them. New boundary vertices get the mean boundary position of their edge's ends;
/// given the document the mesh was made from, they are also moved onto the outline curve at that position
/// (otherwise they stay on the straight edge).
GarmentMesh subdivide(const GarmentMesh& mesh, SubdivisionScheme scheme, const PatternDocument* doc = nullptr);
/// The same for a plain mesh: old vertices keep their indices, new ones are appended.
TriMesh subdivide(const TriMesh& mesh, SubdivisionScheme scheme);

}  // namespace seamster
