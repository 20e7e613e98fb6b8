// Points picked on the 3D surfaces (Ctrl+click in the 3D view) and the shortest path through them along
// the mesh's edges (mesh/shortest_path.h, Dijkstra), drawn on the surface with its length: how necklines
// and fold lines will be picked on the body and the draped garment. All picks of one path lie on one
// mesh, the body or the garment; a pick on the other mesh starts a new path. The garment's panels are
// separate meshes joined only by the seams, so a path on it stays within one panel.
#pragma once

#include <QObject>
#include <optional>
#include <vector>

#include "garment_view_3d.h"

namespace seamster::app {

class SurfacePath : public QObject {
  Q_OBJECT

 public:
  explicit SurfacePath(GarmentView3D& view, QObject* parent = nullptr);

  void add(const SurfacePick& pick);
  void clear();

  const std::vector<int>& picks() const { return picks_; }
  /// The vertices of the path through every pick, in order (empty when a leg cannot be found).
  const std::vector<int>& path() const { return path_; }
  std::optional<SurfacePick::Mesh> mesh() const { return mesh_; }
  /// The path's length along the surface (m).
  double length() const { return length_; }

 signals:
  void message(const QString& text, bool isError);

 private:
  TriMesh surface() const;  // the picked mesh as it is drawn now
  void update();

  GarmentView3D& view_;
  std::optional<SurfacePick::Mesh> mesh_;
  std::vector<int> picks_, path_;
  double length_ = 0.0;
};

}  // namespace seamster::app
