#include "main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "body_dock.h"
#include "log_dock.h"
#include "measurements_dock.h"
#include "mesh_preview.h"
#include "properties_dock.h"
#include "garment_view_3d.h"
#include "plots_dock.h"
#include "sewing_dock.h"
#include "seams_dock.h"
#include "surface_path.h"
#include "seamster/pattern/panel_geometry.h"

namespace seamster::app {

namespace {

constexpr int kMaxRecentFiles = 8;

QString diagnosticsText(const Diagnostics& d, const QString& file) {
  QStringList lines;
  for (const Diagnostic& item : d.items())
    lines << QString::fromStdString(formatDiagnostic(item, file.toStdString()));
  return lines.join('\n');
}

}  // namespace

MainWindow::MainWindow(DocumentSession& session, QWidget* parent)
    : QMainWindow(parent),
      session_(session),
      view_(new PatternView(session, this)),
      tabs_(new QTabWidget(this)),
      view3d_(new GarmentView3D(this)),
      cursorLabel_(new QLabel(this)) {
  tabs_->addTab(view_, tr("Pattern"));
  tabs_->addTab(view3d_, tr("3D"));
  setCentralWidget(tabs_);
  buildDocks();
  buildActions();
  buildSewing();
  statusBar()->addPermanentWidget(cursorLabel_);
  connect(view_, &PatternView::statusMessage, this, [this](const QString& t) { statusBar()->showMessage(t); });
  connect(view_, &PatternView::cursorMoved, this, [this](double x, double y) {
    cursorLabel_->setText(QString("x %1 cm   y %2 cm").arg(x / 10, 0, 'f', 1).arg(y / 10, 0, 'f', 1));
  });
  connect(&session_, &DocumentSession::fileChanged, this, &MainWindow::updateTitle);
  connect(&session_, &DocumentSession::message, this, [this](const QString& text, bool isError) {
    log_->append(text, isError);
    statusBar()->showMessage(text, isError ? 8000 : 4000);
  });
  QSettings settings;
  resize(1280, 820);
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
  updateTitle();
  rebuildRecentMenu();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  properties_ = new PropertiesDock(session_, *view_, this);
  seams_ = new SeamsDock(session_, *view_, this);
  log_ = new LogDock(this);
  mesh_ = new MeshPreview(session_, *view_, this);
  measurements_ = new MeasurementsDock(*view_, this);
  addDockWidget(Qt::RightDockWidgetArea, properties_);
  addDockWidget(Qt::RightDockWidgetArea, seams_);
  addDockWidget(Qt::RightDockWidgetArea, measurements_);
  addDockWidget(Qt::RightDockWidgetArea, mesh_);
  tabifyDockWidget(properties_, measurements_);
  tabifyDockWidget(properties_, mesh_);
  properties_->raise();
  addDockWidget(Qt::BottomDockWidgetArea, log_);
  resizeDocks({log_}, {90}, Qt::Vertical);
  resizeDocks({properties_}, {330}, Qt::Horizontal);
  connect(mesh_, &MeshPreview::message, log_, &LogDock::append);
}

void MainWindow::buildActions() {
  QMenu* file = fileMenu_ = menuBar()->addMenu(tr("&File"));
  QToolBar* bar = addToolBar(tr("Main"));
  bar->setObjectName("main-toolbar");
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  const auto add = [this](QMenu* menu, const QString& text, QKeySequence key, auto slot) {
    QAction* a = menu->addAction(text);
    a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };

  add(file, tr("&New"), QKeySequence::New, [this] {
    if (maybeKeepChanges()) session_.newDocument();
  });
  add(file, tr("&Open…"), QKeySequence::Open, [this] {
    if (!maybeKeepChanges()) return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open pattern"), QString(), tr("Patterns (*.json)"));
    if (!path.isEmpty()) openFile(path);
  });
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  add(file, tr("&Save"), QKeySequence::Save, [this] {
    if (session_.filePath().isEmpty()) saveAs();
    else session_.save();
  });
  add(file, tr("Save &As…"), QKeySequence::SaveAs, [this] { saveAs(); });
  add(file, tr("&Export Image…"), QKeySequence(tr("Ctrl+E")), [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export pattern image"), QString(), tr("PNG (*.png)"));
    if (!path.isEmpty() && !view_->grab().save(path)) log_->append(tr("Could not write %1").arg(path), true);
  });
  beforeQuit_ = file->addSeparator();
  add(file, tr("&Quit"), QKeySequence::Quit, [this] { close(); });

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // Fixed texts keep the toolbar still; what would be undone shows in the tooltip.
  QUndoStack& stack = session_.undoStack();
  QAction* undo = new QAction(tr("&Undo"), this);
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = new QAction(tr("&Redo"), this);
  redo->setShortcuts(QKeySequence::Redo);  // Ctrl+Shift+Z and Ctrl+Y on Linux
  connect(undo, &QAction::triggered, &stack, &QUndoStack::undo);
  connect(redo, &QAction::triggered, &stack, &QUndoStack::redo);
  const auto updateUndo = [&stack, undo, redo] {
    undo->setEnabled(stack.canUndo());
    redo->setEnabled(stack.canRedo());
    undo->setToolTip(tr("Undo %1").arg(stack.undoText()));
    redo->setToolTip(tr("Redo %1").arg(stack.redoText()));
  };
  connect(&stack, &QUndoStack::indexChanged, this, updateUndo);
  connect(&stack, &QUndoStack::cleanChanged, this, updateUndo);
  updateUndo();
  edit->addAction(undo);
  edit->addAction(redo);
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();
  edit->addSeparator();
  add(edit, tr("&Delete"), QKeySequence::Delete, [this] { deleteSelection(); });
  add(edit, tr("&Insert Point"), QKeySequence(tr("I")), [this] {
    editSelectedSegment([](int p, int s, const Bezier&) -> std::optional<Edit> { return InsertPoint{p, s, 0.5}; });
  });
  add(edit, tr("Raise &Degree"), QKeySequence(tr("Ctrl+Up")), [this] {
    editSelectedSegment([](int p, int s, const Bezier& b) -> std::optional<Edit> {
      // A straight side becomes a cubic at once, which is what one bends a side with.
      return SetSegmentDegree{p, s, b.degree() == 1 ? 3 : b.degree() + 1};
    });
  });
  add(edit, tr("Make &Straight"), QKeySequence(tr("Ctrl+Down")), [this] {
    editSelectedSegment([](int p, int s, const Bezier&) -> std::optional<Edit> { return SetSegmentDegree{p, s, 1}; });
  });

  QMenu* panel = menuBar()->addMenu(tr("&Panel"));
  add(panel, tr("Rotate 15° &Left"), QKeySequence(tr("[")), [this] {
    transformSelectedPanel([](int p, const Vec2& c) -> Edit { return RotatePanel{p, c, 15.0}; });
  });
  add(panel, tr("Rotate 15° &Right"), QKeySequence(tr("]")), [this] {
    transformSelectedPanel([](int p, const Vec2& c) -> Edit { return RotatePanel{p, c, -15.0}; });
  });
  add(panel, tr("&Mirror"), QKeySequence(tr("Ctrl+M")), [this] {
    transformSelectedPanel([](int p, const Vec2& c) -> Edit { return MirrorPanel{p, c, Vec2::UnitY()}; });
  });

  QMenu* toolMenu = menuBar()->addMenu(tr("&Tools"));
  tools_ = new QActionGroup(this);
  const std::pair<ToolKind, std::pair<QString, QString>> toolList[] = {
      {ToolKind::Select, {tr("Select"), "V"}},       {ToolKind::DrawPanel, {tr("Panel"), "P"}},
      {ToolKind::Seam, {tr("Seam"), "S"}},           {ToolKind::Dart, {tr("Dart"), "D"}},
      {ToolKind::InternalLine, {tr("Line"), "L"}}};
  for (const auto& [kind, label] : toolList) {
    QAction* a = toolMenu->addAction(label.first);
    a->setShortcut(QKeySequence(label.second));
    a->setCheckable(true);
    a->setData(static_cast<int>(kind));
    a->setChecked(kind == ToolKind::Select);
    tools_->addAction(a);
    bar->addAction(a);
    connect(a, &QAction::triggered, this, [this, kind] { view_->setTool(kind); });
  }
  bar->addSeparator();

  viewMenu_ = menuBar()->addMenu(tr("&View"));
  bar->addAction(add(viewMenu_, tr("Zoom &In"), QKeySequence::ZoomIn, [this] { view_->zoomIn(); }));
  bar->addAction(add(viewMenu_, tr("Zoom &Out"), QKeySequence::ZoomOut, [this] { view_->zoomOut(); }));
  bar->addAction(add(viewMenu_, tr("Zoom to &Fit"), QKeySequence(tr("Ctrl+0")), [this] { view_->zoomToFit(); }));
  viewMenu_->addSeparator();
  QAction* grid = viewMenu_->addAction(tr("Snap to &Grid"));
  grid->setCheckable(true);
  grid->setChecked(true);
  connect(grid, &QAction::toggled, this, [this](bool on) { view_->snapping().toGrid = on; });
  QAction* points = viewMenu_->addAction(tr("Snap to &Points"));
  points->setCheckable(true);
  points->setChecked(true);
  connect(points, &QAction::toggled, this, [this](bool on) { view_->snapping().toPoints = on; });
  viewMenu_->addSeparator();
  for (QDockWidget* dock : std::initializer_list<QDockWidget*>{properties_, seams_, measurements_, mesh_, log_})
    viewMenu_->addAction(dock->toggleViewAction());
}

void MainWindow::buildSewing() {
  sewing_ = new SewingDock(session_, *view3d_, this);
  addDockWidget(Qt::RightDockWidgetArea, sewing_);
  tabifyDockWidget(properties_, sewing_);
  properties_->raise();
  connect(sewing_, &SewingDock::message, log_, &LogDock::append);
  body_ = new BodyDock(this);
  addDockWidget(Qt::RightDockWidgetArea, body_);
  tabifyDockWidget(properties_, body_);
  properties_->raise();
  connect(body_, &BodyDock::message, log_, &LogDock::append);
  connect(body_, &BodyDock::bodyChosen, sewing_, &SewingDock::useBody);
  connect(sewing_, &SewingDock::bodyShown, body_, &BodyDock::showMeasurements);
  plots_ = new PlotsDock(sewing_->controller(), this);
  addDockWidget(Qt::BottomDockWidgetArea, plots_);
  tabifyDockWidget(log_, plots_);
  log_->raise();
  QMenu* sew = menuBar()->addMenu(tr("&Sew"));
  QToolBar* bar = addToolBar(tr("Sewing"));
  bar->setObjectName("sewing-toolbar");
  bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
  for (QAction* a : {sewing_->sewAction(), sewing_->pauseAction(), sewing_->stepAction(), sewing_->resetAction(),
                     sewing_->stopAction()}) {
    sew->addAction(a);
    bar->addAction(a);
  }
  sew->addSeparator();
  sew->addAction(sewing_->arrangeAction());
  sew->addAction(sewing_->keepAction());
  exportGarment_ = new QAction(tr("Export &Garment…"), this);
  exportGarment_->setShortcut(QKeySequence(tr("Ctrl+Shift+E")));
  exportGarment_->setToolTip(tr("Write the kept draped state as glTF binary or OBJ (UVs from the flat panels)"));
  exportGarment_->setEnabled(false);
  fileMenu_->insertAction(beforeQuit_, exportGarment_);
  connect(sewing_, &SewingDock::drapedChanged, this,
          [this] { exportGarment_->setEnabled(sewing_->draped().has_value()); });
  connect(exportGarment_, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export draped garment"), QString(),
                                                      tr("glTF binary (*.glb);;OBJ (*.obj)"));
    if (!path.isEmpty()) exportGarment(path);
  });
  // The garment is placed around the body the first time the 3D view is shown.
  connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
    if (index == 1 && sewing_->scene().mesh.vertexCount() == 0) sewing_->prepare();
  });
  connect(sewing_->sewAction(), &QAction::triggered, this, [this] { showTab(1); });
  viewMenu_->addSeparator();
  const auto add3d = [this](const QString& text, const QString& key, auto slot) {
    QAction* a = viewMenu_->addAction(text);
    a->setShortcut(QKeySequence(key));
    connect(a, &QAction::triggered, this, [this, slot] {
      showTab(1);
      slot();
    });
  };
  add3d(tr("3D &Front"), tr("Ctrl+1"), [this] { view3d_->setView(ViewDirection::Front); });
  add3d(tr("3D &Side"), tr("Ctrl+2"), [this] { view3d_->setView(ViewDirection::Side); });
  add3d(tr("3D &Back"), tr("Ctrl+3"), [this] { view3d_->setView(ViewDirection::Back); });
  add3d(tr("3D F&it"), tr("Ctrl+4"), [this] { view3d_->fit(); });
  surfacePath_ = new SurfacePath(*view3d_, this);
  connect(surfacePath_, &SurfacePath::message, this, [this](const QString& text, bool isError) {
    log_->append(text, isError);
    statusBar()->showMessage(text, 8000);
  });
  add3d(tr("3D &Clear Picks"), tr("Ctrl+6"), [this] { surfacePath_->clear(); });
  strainMap_ = viewMenu_->addAction(tr("3D S&train Map"));
  strainMap_->setCheckable(true);
  strainMap_->setShortcut(QKeySequence(tr("Ctrl+5")));
  strainMap_->setToolTip(tr("Colour the garment by how far the cloth is stretched against its pattern"));
  connect(strainMap_, &QAction::toggled, view3d_, &GarmentView3D::setStrainMap);
  checker_ = viewMenu_->addAction(tr("3D UV C&hecker"));
  checker_->setCheckable(true);
  checker_->setToolTip(tr("A checker of 5 cm squares of the flat panels over the garment"));
  connect(checker_, &QAction::toggled, view3d_, &GarmentView3D::setChecker);
  seamLines_ = viewMenu_->addAction(tr("3D Seam &Lines"));
  seamLines_->setCheckable(true);
  seamLines_->setChecked(true);
  connect(seamLines_, &QAction::toggled, view3d_, &GarmentView3D::setSeamLines);
  viewMenu_->addAction(sewing_->toggleViewAction());
  viewMenu_->addAction(body_->toggleViewAction());
  viewMenu_->addAction(plots_->toggleViewAction());
}

QString MainWindow::exportGarment(const QString& path) {
  const QString error = sewing_->exportDraped(path);
  statusBar()->showMessage(error.isEmpty() ? tr("Exported %1").arg(path) : tr("Could not export %1: %2").arg(path, error),
                           8000);
  return error;
}

void MainWindow::updateTitle() {
  setWindowTitle(session_.displayName() + "[*] — Seamster");
  setWindowModified(session_.isModified());
}

bool MainWindow::openFile(const QString& path) {
  const PatternDocument before = session_.document();
  const QString previousPath = session_.filePath();
  const Diagnostics d = session_.open(path);
  const bool opened = session_.filePath() == QFileInfo(path).absoluteFilePath() && !d.hasErrors();
  if (!d.empty()) log_->append(diagnosticsText(d, path), d.hasErrors());
  if (!opened) {
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open"),
                                tr("%1 was not opened; nothing was changed.").arg(QFileInfo(path).fileName()),
                                QMessageBox::Ok, this);
    box->setDetailedText(diagnosticsText(d, path));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return false;
  }
  rememberRecent(session_.filePath());
  view_->setSelection(Selection{});
  view_->zoomToFit();
  return true;
}

QString MainWindow::defaultExamplePath() {
  const QString installed = QCoreApplication::applicationDirPath() + "/../share/seamster/patterns/skirt_two_panel.json";
  if (QFileInfo::exists(installed)) return QDir::cleanPath(installed);
  return QStringLiteral(SEAMSTER_EXAMPLE_PATTERNS "/skirt_two_panel.json");
}

void MainWindow::rememberRecent(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value("recentFiles").toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent)
    connect(recentMenu_->addAction(QFileInfo(path).fileName()), &QAction::triggered, this, [this, path] {
      if (maybeKeepChanges()) openFile(path);
    });
  recentMenu_->setEnabled(!recent.isEmpty());
}

bool MainWindow::saveAs() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save pattern"), session_.filePath(), tr("Patterns (*.json)"));
  if (path.isEmpty() || !session_.saveAs(path).isEmpty()) return false;
  rememberRecent(session_.filePath());
  return true;
}

bool MainWindow::maybeKeepChanges() {
  if (!session_.isModified()) return true;
  const auto answer = QMessageBox::question(this, tr("Unsaved changes"),
                                            tr("Save the changes to %1?").arg(session_.displayName()),
                                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  return session_.filePath().isEmpty() ? saveAs() : session_.save().isEmpty();
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!maybeKeepChanges()) {
    e->ignore();
    return;
  }
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  e->accept();
}

void MainWindow::deleteSelection() {
  const Selection sel = view_->selection();
  if (sel.seam >= 0) {
    session_.applyEdit(RemoveSeam{sel.seam});
  } else if (sel.panel >= 0 && sel.control == 0) {
    session_.applyEdit(DeletePoint{sel.panel, sel.segment});
  } else if (sel.panel >= 0 && sel.segment < 0) {
    session_.applyEdit(RemovePanel{sel.panel});
  } else {
    return;
  }
  view_->setSelection(Selection{});
}

void MainWindow::editSelectedSegment(const std::function<std::optional<Edit>(int, int, const Bezier&)>& make) {
  const Selection sel = view_->selection();
  const PatternDocument& doc = session_.document();
  if (sel.panel < 0 || sel.segment < 0) {
    statusBar()->showMessage(tr("Select a segment first: click a panel, then one of its edges"), 5000);
    return;
  }
  const Bezier& b = doc.panels[static_cast<std::size_t>(sel.panel)].outline[static_cast<std::size_t>(sel.segment)];
  if (const auto edit = make(sel.panel, sel.segment, b)) session_.applyEdit(*edit);
}

void MainWindow::transformSelectedPanel(const std::function<Edit(int, const Vec2&)>& make) {
  const int p = view_->selection().panel;
  if (p < 0) return;
  const Polygon poly = outlinePolygon(session_.document().panels[static_cast<std::size_t>(p)], 1.0);
  Vec2 lo = poly.front(), hi = poly.front();
  for (const Vec2& q : poly) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  session_.applyEdit(make(p, 0.5 * (lo + hi)));
}

}  // namespace seamster::app
