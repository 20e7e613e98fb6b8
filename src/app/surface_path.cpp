#include "surface_path.h"

#include "seamster/mesh/shortest_path.h"

namespace seamster::app {

SurfacePath::SurfacePath(GarmentView3D& view, QObject* parent) : QObject(parent), view_(view) {
  connect(&view_, &GarmentView3D::picked, this, &SurfacePath::add);
  connect(&view_, &GarmentView3D::surfacesChanged, this, [this] {
    if (mesh_) clear();
  });
}

TriMesh SurfacePath::surface() const {
  if (mesh_ == SurfacePick::Mesh::Body) return view_.body();
  return TriMesh{view_.garmentPositions(), view_.garmentTriangles()};
}

void SurfacePath::add(const SurfacePick& pick) {
  if (mesh_ != pick.mesh) {
    picks_.clear();
    mesh_ = pick.mesh;
  }
  if (picks_.empty() || picks_.back() != pick.vertex) picks_.push_back(pick.vertex);
  update();
}

void SurfacePath::clear() {
  mesh_.reset();
  picks_.clear();
  update();
}

void SurfacePath::update() {
  path_.clear();
  length_ = 0.0;
  std::vector<Vec3> points, marks;
  if (!picks_.empty()) {
    const TriMesh m = surface();
    for (int v : picks_) marks.push_back(m.vertices[static_cast<std::size_t>(v)]);
    path_ = shortestPathThrough(m, picks_);
    for (int v : path_) points.push_back(m.vertices[static_cast<std::size_t>(v)]);
    length_ = path_.empty() ? 0.0 : pathLength(m, path_);
    const QString on = mesh_ == SurfacePick::Mesh::Body ? tr("body") : tr("garment");
    if (picks_.size() == 1)
      emit message(tr("Picked vertex %1 on the %2; Ctrl+click more points for a path").arg(picks_[0]).arg(on), false);
    else if (path_.empty())
      emit message(tr("No path on the %1 between these picks (different panels?)").arg(on), true);
    else
      emit message(tr("Path on the %1 through %2 picks: %3 mm along the surface")
                       .arg(on)
                       .arg(picks_.size())
                       .arg(length_ * 1e3, 0, 'f', 1),
                   false);
  }
  view_.setMarkers(std::move(marks));
  view_.setOverlayPath(std::move(points));
}

}  // namespace seamster::app
