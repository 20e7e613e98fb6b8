#include "recovery_store.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include "seamster/io/atomic_file.h"
#include "seamster/io/pattern_json.h"

namespace seamster::app {

namespace {

QString lockPathFor(const QString& documentPath) {
  return documentPath.left(documentPath.size() - int(QStringLiteral(".json").size())) + ".lock";
}
QString sourcePathFor(const QString& documentPath) {
  return documentPath.left(documentPath.size() - int(QStringLiteral(".json").size())) + ".source";
}

}  // namespace

RecoveryStore::RecoveryStore(QString folder) : folder_(std::move(folder)) {
  if (folder_.isEmpty())
    folder_ = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + "/recovery";
  QDir().mkpath(folder_);
  stem_ = QStringLiteral("session-%1").arg(QCoreApplication::applicationPid());
  lock_ = std::make_unique<QLockFile>(folder_ + "/" + stem_ + ".lock");
  lock_->setStaleLockTime(0);  // a lock is stale only when its process is gone, however old it is
  lock_->tryLock(0);
}

RecoveryStore::~RecoveryStore() {
  discard();
  lock_->unlock();
}

QString RecoveryStore::write(const PatternDocument& doc, const QString& sourcePath) {
  const QString base = folder_ + "/" + stem_;
  AtomicWriteOptions noBackup;
  noBackup.keepBackup = false;
  std::string error = writeFileAtomically((base + ".source").toStdString(), sourcePath.toStdString(), noBackup);
  if (error.empty()) error = writeFileAtomically((base + ".json").toStdString(), serializePattern(doc), noBackup);
  return QString::fromStdString(error);
}

void RecoveryStore::discard() {
  QFile::remove(folder_ + "/" + stem_ + ".json");
  QFile::remove(folder_ + "/" + stem_ + ".source");
}

std::vector<RecoveryFile> RecoveryStore::orphans() const {
  std::vector<RecoveryFile> found;
  const QDir dir(folder_);
  for (const QFileInfo& info : dir.entryInfoList({"session-*.json"}, QDir::Files, QDir::Time)) {
    if (info.completeBaseName() == stem_) continue;
    QLockFile owner(lockPathFor(info.absoluteFilePath()));
    owner.setStaleLockTime(0);
    if (!owner.tryLock(0)) continue;  // that session is still running
    owner.unlock();
    QFile source(sourcePathFor(info.absoluteFilePath()));
    QString sourcePath;
    if (source.open(QIODevice::ReadOnly)) sourcePath = QString::fromUtf8(source.readAll());
    found.push_back({info.absoluteFilePath(), sourcePath, info.lastModified()});
  }
  return found;
}

std::optional<PatternDocument> RecoveryStore::read(const RecoveryFile& file, Diagnostics& diagnostics) {
  PatternLoad load = loadPattern(file.documentPath.toStdString());
  diagnostics = load.diagnostics;
  return load.document;
}

void RecoveryStore::remove(const RecoveryFile& file) {
  QFile::remove(file.documentPath);
  QFile::remove(sourcePathFor(file.documentPath));
  QFile::remove(lockPathFor(file.documentPath));
}

}  // namespace seamster::app
