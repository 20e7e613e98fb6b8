#include "draped_garment.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include "seamster/core/units.h"
#include "seamster/io/atomic_file.h"
#include "seamster/io/garment_export.h"

namespace seamster::app {

QString exportDrapedGarment(const DrapedGarment& garment, const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  // .gltf would need its buffer beside it as a second file, which one atomic write cannot cover.
  if (suffix != "glb" && suffix != "obj") return QObject::tr("use a .glb or .obj file name");
  if (garment.positions.size() != garment.mesh.points.size()) return QObject::tr("no sewn garment to export");
  QTemporaryDir scratch;
  if (!scratch.isValid()) return QObject::tr("no temporary folder: %1").arg(scratch.errorString());
  const QString staged = scratch.filePath("garment." + suffix);
  std::vector<Vec3> positions_mm;
  positions_mm.reserve(garment.positions.size());
  for (const Vec3& p : garment.positions) positions_mm.push_back(p * units::kMillimetresPerMetre);
  const std::string written = exportGarmentMesh(garment.mesh, staged.toStdString(), &positions_mm);
  if (!written.empty()) return QString::fromStdString(written);
  std::string bytes, error;
  if (!readFile(staged.toStdString(), bytes, error)) return QString::fromStdString(error);
  error = writeFileAtomically(path.toStdString(), bytes, {false, {}});
  return QString::fromStdString(error);
}

}  // namespace seamster::app
