// The Body dock: which body the garment is placed around and sewn onto — the pattern's own (its scene
// body, else the default size-38 mannequin), a body file (OBJ, FBX, glTF, PLY, STL; io/body_import.h)
// or the parametric mannequin (body/mannequin.h) built from the eight control sizes (thesis §3.2)
// edited here. It shows what the chosen body measures (body/measure.h), next to the sizes a mannequin
// would be built for. Loading, measuring and building take seconds, so they run on a thread of their
// own, one job at a time; the result comes back to the GUI thread as a finished body.
#pragma once

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <array>
#include <memory>
#include <optional>
#include <thread>

#include "seamster/body/measurements.h"
#include "seamster/mesh/tri_mesh.h"

namespace seamster::app {

class BodyDock : public QDockWidget {
  Q_OBJECT

 public:
  explicit BodyDock(QWidget* parent = nullptr);
  ~BodyDock() override;

  /// Loads, prepares and measures a body file, then chooses it.
  void loadBodyFile(const QString& path);
  /// Builds the mannequin for the sizes in the edit boxes, measures it, then chooses it.
  void generateMannequin();
  /// Back to the pattern's own body.
  void usePatternBody();
  /// Shows what `body` measures (the pattern's body, as the sewing dock loaded it) without choosing it.
  void showMeasurements(std::shared_ptr<const TriMesh> body, const QString& name);

  bool busy() const { return job_.joinable(); }
  /// The sizes a mannequin would be built for (mm), as edited.
  Measurements design() const;
  void setDesign(const Measurements& m);
  /// What the shown body measured (mm), once measured.
  const std::optional<Measurements>& measured() const { return measured_; }
  QString bodyName() const { return name_; }

 signals:
  /// A body was chosen (null: the pattern's own).
  void bodyChosen(std::shared_ptr<const TriMesh> body, const QString& name);
  void message(const QString& text, bool isError);

 private:
  struct Result {
    std::shared_ptr<const TriMesh> body;
    std::optional<Measurements> sizes;
    QStringList messages;
    bool failed = false;
  };
  /// Runs `work` on the job thread; `choose` says whether its body becomes the chosen one.
  void start(const QString& what, std::function<Result()> work, const QString& name, bool choose);
  void finish(Result r, const QString& name, bool choose);
  void updateButtons();

  std::array<QLabel*, 8> measuredLabels_{};
  std::array<QDoubleSpinBox*, 8> designBoxes_{};
  QLabel* status_;
  QPushButton *load_, *generate_, *pattern_;
  std::optional<Measurements> measured_;
  std::shared_ptr<const TriMesh> shown_;  // the body measured_ belongs to
  QString name_;
  std::thread job_;
};

}  // namespace seamster::app
