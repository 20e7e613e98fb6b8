#include "sewing_scene.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <algorithm>

#include "seamster/io/body_import.h"
#include "seamster/mesh/mesh_pattern.h"
#include "seamster/sim/fabric_presets.h"
#include "seamster/sim/garment_setup.h"

namespace seamster::app {

QString defaultBodyPath() {
  const QString installed = QCoreApplication::applicationDirPath() + "/../share/seamster/bodies/mannequin_size38.obj";
  if (QFileInfo::exists(installed)) return QDir::cleanPath(installed);
  return QStringLiteral(SEAMSTER_APP_BODIES "/mannequin_size38.obj");
}

QString bodyPathFor(const PatternDocument& doc, const QString& documentPath) {
  const QString body = QString::fromStdString(doc.scene.body);
  if (body == "none") return {};
  if (body.isEmpty() || body == "default") return defaultBodyPath();
  return QFileInfo(documentPath).absoluteDir().filePath(body);
}

std::shared_ptr<const TriMesh> loadBodyMesh(const QString& path, Diagnostics& diag) {
  BodyLoad load = loadBody(path.toStdString());
  for (const Diagnostic& d : load.diagnostics.items()) {
    if (d.severity == Severity::Error) diag.error(d.location, d.message);
    else diag.warning(d.location, d.message);
  }
  if (!load.body) return nullptr;
  return std::make_shared<const TriMesh>(std::move(load.body->mesh));
}

SewingScene makeSewingScene(const PatternDocument& doc, const SewingParameters& parameters,
                            std::shared_ptr<const TriMesh> body) {
  SewingScene scene;
  std::optional<Fabric> preset;
  if (!parameters.fabric.empty() && !(preset = sim::fabricPreset(parameters.fabric))) {
    scene.diagnostics.error("", "no fabric preset named '" + parameters.fabric + "'");
    return scene;
  }
  MeshOptions options;
  options.edgeLength_mm = parameters.edge_mm;
  scene.mesh = meshPattern(doc, options, &scene.diagnostics);
  if (!scene.ok()) return scene;
  scene.setup = sim::makeGarmentSetup(doc, scene.mesh, &scene.diagnostics);
  scene.setup.integrator = sim::defaultIntegratorSettings(parameters.method);
  scene.setup.sewing.method = parameters.sewing;
  scene.setup.sewing.schedule.rampFrames = parameters.rampFrames;
  if (preset) std::fill(scene.setup.panelFabrics.begin(), scene.setup.panelFabrics.end(), *preset);
  scene.body = std::move(body);
  return scene;
}

}  // namespace seamster::app
