// The main window: the pattern view in the middle, docks for properties, seams, measurements and the
// log, menus and a toolbar with the standard shortcuts, recent files and remembered window state. It
// only wires things together: edits come from the tools and docks, documents from the session.
#pragma once

#include <QActionGroup>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QTabWidget>

#include "document_session.h"
#include "pattern_view.h"

namespace seamster::app {

class LogDock;
class SeamsDock;
class PropertiesDock;
class MeshPreview;
class MeasurementsDock;
class GarmentView3D;
class SewingDock;
class PlotsDock;
class BodyDock;
class SurfacePath;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(DocumentSession& session, QWidget* parent = nullptr);
  ~MainWindow() override;

  PatternView& view() { return *view_; }
  SeamsDock& seamsDock() { return *seams_; }
  LogDock& logDock() { return *log_; }
  MeshPreview& meshPreview() { return *mesh_; }
  MeasurementsDock& measurementsDock() { return *measurements_; }
  GarmentView3D& view3d() { return *view3d_; }
  SewingDock& sewingDock() { return *sewing_; }
  PlotsDock& plotsDock() { return *plots_; }
  BodyDock& bodyDock() { return *body_; }
  /// The points Ctrl+clicked in the 3D view and the shortest path through them.
  SurfacePath& surfacePath() { return *surfacePath_; }
  /// View → 3D Strain Map (checkable).
  QAction* strainMapAction() { return strainMap_; }
  /// View → 3D UV Checker and 3D Seam Lines (checkable).
  QAction* checkerAction() { return checker_; }
  QAction* seamLinesAction() { return seamLines_; }
  /// File → Export Garment… (enabled while a draped state is kept).
  QAction* exportGarmentAction() { return exportGarment_; }
  /// Writes the draped state to `path` as File → Export Garment… does after its dialog; an empty string
  /// or the error, which is also shown in the log and status bar.
  QString exportGarment(const QString& path);
  /// Shows the 2D pattern (0) or the 3D garment (1).
  void showTab(int index) { tabs_->setCurrentIndex(index); }

  /// Opens a file; on failure shows the validator's messages and keeps the current document.
  bool openFile(const QString& path);
  /// The example opened on first start: next to the executable (../share/seamster/patterns) or in the
  /// source tree it was built from.
  static QString defaultExamplePath();

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildActions();
  void buildDocks();
  void buildSewing();
  void updateTitle();
  void rememberRecent(const QString& path);
  void rebuildRecentMenu();
  bool saveAs();
  bool maybeKeepChanges();
  void deleteSelection();
  void editSelectedSegment(const std::function<std::optional<Edit>(int panel, int segment, const Bezier&)>& make);
  void transformSelectedPanel(const std::function<Edit(int panel, const Vec2& centre)>& make);

  DocumentSession& session_;
  PatternView* view_;
  PropertiesDock* properties_ = nullptr;
  SeamsDock* seams_ = nullptr;
  LogDock* log_ = nullptr;
  MeshPreview* mesh_ = nullptr;
  MeasurementsDock* measurements_ = nullptr;
  QTabWidget* tabs_;
  GarmentView3D* view3d_;
  SewingDock* sewing_ = nullptr;
  PlotsDock* plots_ = nullptr;
  BodyDock* body_ = nullptr;
  SurfacePath* surfacePath_ = nullptr;
  QAction* strainMap_ = nullptr;
  QAction *checker_ = nullptr, *seamLines_ = nullptr, *exportGarment_ = nullptr;
  QMenu* fileMenu_ = nullptr;
  QAction* beforeQuit_ = nullptr;  // the separator above Quit
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QActionGroup* tools_ = nullptr;
  QLabel* cursorLabel_;
};

}  // namespace seamster::app
