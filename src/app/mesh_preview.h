// The mesh preview dock: the pattern triangulated at the chosen particle distance (the mesher of
// seamster::mesh, thesis §3.3.3) drawn over the panels, with the quality Q of each panel (§3.6), and
// smoothing and subdivision applied to the preview. The mesh follows the document while shown.
#pragma once

#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QTableWidget>
#include <QTimer>

#include "document_session.h"
#include "pattern_view.h"
#include "seamster/mesh/garment_mesh.h"

namespace seamster::app {

class MeshPreview : public QDockWidget {
  Q_OBJECT

 public:
  MeshPreview(DocumentSession& session, PatternView& view, QWidget* parent = nullptr);

  const GarmentMesh& mesh() const { return mesh_; }
  QCheckBox& showToggle() { return *show_; }

 public slots:
  void remesh();
  void smooth();
  void subdivideMesh();

 signals:
  void message(const QString& text, bool isError);

 private:
  void publish();

  DocumentSession& session_;
  PatternView& view_;
  QCheckBox* show_;
  QDoubleSpinBox* distance_;
  QTableWidget* table_;
  QTimer debounce_;
  GarmentMesh mesh_;
};

}  // namespace seamster::app
