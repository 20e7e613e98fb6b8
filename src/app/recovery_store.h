// Crash recovery. While a document has unsaved changes the session writes it, atomically, to a
// recovery file of its own in the recovery folder, next to a lock file (QLockFile) held for as long as
// the session runs. A recovery file whose lock is stale (its process is gone) is an orphan: what a
// crashed or killed session left behind, offered for restoring at the next start.
#pragma once

#include <QDateTime>
#include <QLockFile>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

#include "seamster/core/diagnostics.h"
#include "seamster/pattern/document.h"

namespace seamster::app {

struct RecoveryFile {
  QString documentPath;  ///< the recovery copy of the document
  QString sourcePath;    ///< the file the document was opened from or saved to (empty when never saved)
  QDateTime written;
};

class RecoveryStore {
 public:
  /// `folder` defaults to the application's local data location + "/recovery".
  explicit RecoveryStore(QString folder = {});
  ~RecoveryStore();

  /// Writes this session's recovery copy; returns an empty string or what went wrong.
  QString write(const PatternDocument& doc, const QString& sourcePath);
  /// Removes this session's recovery copy (after a save, or when the changes are gone).
  void discard();

  /// Recovery files of sessions that are no longer running, newest first.
  std::vector<RecoveryFile> orphans() const;
  /// Reads an orphan; std::nullopt with the reasons in `diagnostics` when it cannot be read.
  static std::optional<PatternDocument> read(const RecoveryFile& file, Diagnostics& diagnostics);
  /// Deletes an orphan once it has been restored or declined.
  static void remove(const RecoveryFile& file);

 private:
  QString folder_;
  QString stem_;  ///< "session-<pid>"
  std::unique_ptr<QLockFile> lock_;
};

}  // namespace seamster::app
