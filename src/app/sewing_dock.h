// The Sewing dock: particle distance, the Sew / Pause / Step / Reset / Stop actions (also in the Sew
// menu and toolbar), a progress bar with frame, phase, status and the time left, and the wireframe
// toggle of the 3D view. It turns the document into a sewing scene (sewing_scene.h) when the 3D view is
// first shown, when Sew is pressed with nothing loaded, and after edits while no run is under way.
#pragma once

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QTimer>
#include <map>

#include "document_session.h"
#include "garment_view_3d.h"
#include "sewing_controller.h"
#include "sewing_scene.h"

namespace seamster::app {

class SewingDock : public QDockWidget {
  Q_OBJECT

 public:
  SewingDock(DocumentSession& session, GarmentView3D& view, QWidget* parent = nullptr);

  SewingController& controller() { return *controller_; }
  QAction* sewAction() { return sew_; }
  QAction* pauseAction() { return pause_; }
  QAction* stepAction() { return step_; }
  QAction* resetAction() { return reset_; }
  QAction* stopAction() { return stop_; }
  QDoubleSpinBox& edgeLength() { return *edge_; }
  QProgressBar& progress() { return *progress_; }
  QLabel& statusLabel() { return *status_; }
  const SewingScene& scene() const { return scene_; }

 public slots:
  /// Meshes the current document and hands its setup to the controller (shown at its start positions).
  bool prepare();
  /// Sews onto `body` from now on (null: the pattern's own body); re-places the garment unless a run is
  /// under way.
  void useBody(std::shared_ptr<const TriMesh> body, const QString& name);

 signals:
  void message(const QString& text, bool isError);
  /// A frame arrived from the solver (after the 3D view was given it).
  void frameShown(const sim::FramePtr& frame);
  /// The garment was placed around a body other than the last one (null: none).
  void bodyShown(std::shared_ptr<const TriMesh> body, const QString& name);

 private:
  void onUpdated();
  void updateActions();

  DocumentSession& session_;
  GarmentView3D& view_;
  SewingController* controller_;
  QDoubleSpinBox* edge_;
  QCheckBox* wireframe_;
  QProgressBar* progress_;
  QLabel* status_;
  QAction *sew_, *pause_, *step_, *reset_, *stop_;
  QTimer debounce_;
  SewingScene scene_;
  bool loaded_ = false;
  SewingController::State shownState_ = SewingController::State::Empty;
  std::map<QString, std::shared_ptr<const TriMesh>> bodies_;  // by file, loaded once
  std::shared_ptr<const TriMesh> chosenBody_;  // from the Body dock; null: the pattern's own
  QString chosenName_;
  std::shared_ptr<const TriMesh> shownBody_;
};

}  // namespace seamster::app
