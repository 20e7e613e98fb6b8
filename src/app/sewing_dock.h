// The Sewing dock: the solver parameters (particle distance, method, sewing springs, ramp, fabric), the
// Sew / Pause / Step / Reset / Stop actions (also in the Sew menu and toolbar), Arrange Around Body and
// Keep Draped State, a progress bar with frame, phase, status and the time left, and the wireframe
// toggle of the 3D view. It turns the document into a sewing scene (sewing_scene.h) when the 3D view is
// first shown, when Sew is pressed with nothing loaded, and after edits or a parameter change while no
// run is under way; the parameters are locked while one is. Before a run it warns of cloth placed inside
// the body, in the view and the status line.
#pragma once

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QProgressBar>
#include <QTimer>
#include <map>
#include <optional>

#include "document_session.h"
#include "draped_garment.h"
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
  QAction* arrangeAction() { return arrange_; }
  QAction* keepAction() { return keep_; }
  QDoubleSpinBox& edgeLength() { return *edge_; }
  QComboBox& method() { return *method_; }
  QComboBox& sewingMethod() { return *sewing_; }
  QDoubleSpinBox& rampFrames() { return *ramp_; }
  QComboBox& fabric() { return *fabric_; }
  /// The parameters as the controls show them.
  SewingParameters parameters() const;
  /// The result kept by Keep Draped State, if any.
  const std::optional<DrapedGarment>& draped() const { return draped_; }
  /// Writes the draped state to `path` (.glb or .obj); an empty string or what went wrong (also logged).
  QString exportDraped(const QString& path);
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
  /// A draped state was kept or dropped.
  void drapedChanged();
  /// A frame arrived from the solver (after the 3D view was given it).
  void frameShown(const sim::FramePtr& frame);
  /// The garment was placed around a body other than the last one (null: none).
  void bodyShown(std::shared_ptr<const TriMesh> body, const QString& name);

 private:
  void onUpdated();
  void updateActions();
  void showStartWarning();
  void arrange();
  void keepDraped();
  void movePanel(int meshPanel, const RigidMotion& motion);

  DocumentSession& session_;
  GarmentView3D& view_;
  SewingController* controller_;
  QDoubleSpinBox* edge_;
  QComboBox *method_, *sewing_, *fabric_;
  QDoubleSpinBox* ramp_;
  QWidget* parameterBox_;
  QCheckBox* wireframe_;
  QProgressBar* progress_;
  QLabel* status_;
  QLabel* drapedLabel_;
  QAction *sew_, *pause_, *step_, *reset_, *stop_, *arrange_, *keep_;
  QTimer debounce_;
  SewingScene scene_;
  bool loaded_ = false;
  SewingController::State shownState_ = SewingController::State::Empty;
  std::map<QString, std::shared_ptr<const TriMesh>> bodies_;  // by file, loaded once
  std::shared_ptr<const TriMesh> chosenBody_;  // from the Body dock; null: the pattern's own
  QString chosenName_;
  std::shared_ptr<const TriMesh> shownBody_;
  std::optional<DrapedGarment> draped_;
  QString startWarning_;
  bool warningPending_ = false;  // a new garment was loaded: check it once it is ready
};

}  // namespace seamster::app
