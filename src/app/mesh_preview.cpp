#include "mesh_preview.h"

#include <QApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QVBoxLayout>

#include "seamster/mesh/mesh_pattern.h"
#include "seamster/mesh/mesh_report.h"
#include "seamster/mesh/smoothing.h"
#include "seamster/mesh/subdivision.h"

namespace seamster::app {

MeshPreview::MeshPreview(DocumentSession& session, PatternView& view, QWidget* parent)
    : QDockWidget(tr("Mesh"), parent), session_(session), view_(view) {
  setObjectName("mesh");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  auto* row = new QHBoxLayout;
  show_ = new QCheckBox(tr("Show triangulation"), body);
  distance_ = new QDoubleSpinBox(body);
  distance_->setRange(2.0, 100.0);
  distance_->setValue(15.0);
  distance_->setSuffix(" mm");
  distance_->setToolTip(tr("Particle distance: the target edge length of the mesh"));
  row->addWidget(show_);
  row->addWidget(distance_);
  layout->addLayout(row);
  auto* actions = new QHBoxLayout;
  auto* smoothButton = new QPushButton(tr("Smooth"), body);
  smoothButton->setToolTip(tr("Five Laplacian passes over the inner vertices (λ = 0.5)"));
  auto* subdivideButton = new QPushButton(tr("Subdivide 1→4"), body);
  actions->addWidget(smoothButton);
  actions->addWidget(subdivideButton);
  layout->addLayout(actions);
  table_ = new QTableWidget(0, 4, body);
  table_->setHorizontalHeaderLabels({tr("Panel"), tr("Triangles"), tr("Q"), tr("Min angle")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(table_);
  setWidget(body);

  debounce_.setSingleShot(true);
  debounce_.setInterval(250);
  connect(&debounce_, &QTimer::timeout, this, &MeshPreview::remesh);
  connect(show_, &QCheckBox::toggled, this, &MeshPreview::remesh);
  connect(distance_, &QDoubleSpinBox::valueChanged, this, [this] { debounce_.start(); });
  connect(&session_, &DocumentSession::documentChanged, this, [this] {
    if (show_->isChecked()) debounce_.start();
  });
  connect(smoothButton, &QPushButton::clicked, this, &MeshPreview::smooth);
  connect(subdivideButton, &QPushButton::clicked, this, &MeshPreview::subdivideMesh);
}

void MeshPreview::remesh() {
  mesh_ = GarmentMesh{};
  if (show_->isChecked() && !session_.document().panels.empty()) {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    MeshOptions options;
    options.edgeLength_mm = distance_->value();
    Diagnostics problems;
    mesh_ = meshPattern(session_.document(), options, &problems);
    QApplication::restoreOverrideCursor();
    for (const Diagnostic& d : problems.items())
      emit message(tr("mesh: %1: %2").arg(QString::fromStdString(d.location), QString::fromStdString(d.message)),
                   d.severity == Severity::Error);
  }
  publish();
}

void MeshPreview::smooth() {
  if (mesh_.points.empty()) return;
  // Boundary and internal-line vertices stay put: they carry the seams and folds.
  std::vector<bool> fixed(mesh_.points.size(), false);
  for (const PanelMeshInfo& p : mesh_.panels) {
    for (const BoundaryVertex& b : p.boundary) fixed[static_cast<std::size_t>(b.vertex)] = true;
    for (const auto& line : p.internalLines)
      for (int v : line) fixed[static_cast<std::size_t>(v)] = true;
  }
  smoothLaplacian(mesh_.points, mesh_.triangles, fixed, 0.5, 5);
  publish();
}

void MeshPreview::subdivideMesh() {
  if (mesh_.points.empty()) return;
  mesh_ = subdivide(mesh_, SubdivisionScheme::EdgeSplit1to4);
  publish();
}

void MeshPreview::publish() {
  std::vector<std::array<Vec2, 3>> triangles;
  triangles.reserve(mesh_.triangles.size());
  for (const Triangle& t : mesh_.triangles)
    triangles.push_back({mesh_.points[static_cast<std::size_t>(t[0])], mesh_.points[static_cast<std::size_t>(t[1])],
                         mesh_.points[static_cast<std::size_t>(t[2])]});
  view_.setMeshOverlay(std::move(triangles));
  const MeshReport report = reportMesh(mesh_);
  table_->setRowCount(static_cast<int>(report.panels.size()));
  for (int i = 0; i < static_cast<int>(report.panels.size()); ++i) {
    const PanelReport& p = report.panels[static_cast<std::size_t>(i)];
    const QString cells[4] = {QString::fromStdString(p.name), QString::number(p.triangles),
                              QString::number(p.quality.mean, 'f', 3),
                              QString::number(p.quality.minAngle_deg, 'f', 1) + " °"};
    for (int c = 0; c < 4; ++c) table_->setItem(i, c, new QTableWidgetItem(cells[c]));
  }
}

}  // namespace seamster::app
