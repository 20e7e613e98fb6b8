#include "document_session.h"

#include <QFileInfo>

#include "edit_command.h"
#include "seamster/io/pattern_json.h"

namespace seamster::app {

namespace {

constexpr int kAutosaveIntervalMs = 60 * 1000;

// Edits after which the recovery copy is written at once rather than at the next minute: the ones
// that change a document's structure, which are also the ones most work goes into.
bool isStructural(const Edit& edit) {
  return !std::holds_alternative<MovePanel>(edit) && !std::holds_alternative<MoveControlPoint>(edit) &&
         !std::holds_alternative<RotatePanel>(edit);
}

}  // namespace

DocumentSession::DocumentSession(RecoveryStore& recovery, QObject* parent) : QObject(parent), recovery_(recovery) {
  autosaveTimer_.setInterval(kAutosaveIntervalMs);
  connect(&autosaveTimer_, &QTimer::timeout, this, &DocumentSession::autosave);
  autosaveTimer_.start();
  connect(&undo_, &QUndoStack::cleanChanged, this, [this](bool clean) {
    if (clean) recovery_.discard();
    emit fileChanged();
  });
}

QString DocumentSession::displayName() const {
  return filePath_.isEmpty() ? tr("Untitled") : QFileInfo(filePath_).fileName();
}

bool DocumentSession::applyEdit(const Edit& edit, int gesture) {
  try {
    PatternDocument after = seamster::apply(document_, edit);  // qualified: ADL on std::variant finds std::apply
    if (after == document_) return true;
    undo_.push(new EditCommand(*this, document_, std::move(after), QString::fromStdString(describe(edit)), gesture));
  } catch (const EditRefused& refused) {
    emit message(QString::fromUtf8(refused.what()), true);
    return false;
  }
  if (isStructural(edit)) autosave();
  return true;
}

void DocumentSession::applyChange(PatternDocument after, const QString& text) {
  if (after == document_) return;
  undo_.push(new EditCommand(*this, document_, std::move(after), text, 0));
}

void DocumentSession::replaceDocument(const PatternDocument& doc) {
  document_ = doc;
  emit documentChanged();
}

void DocumentSession::newDocument() {
  undo_.clear();
  filePath_.clear();
  replaceDocument(PatternDocument{});
  undo_.setClean();
  emit fileChanged();
  emit documentReplaced();
}

Diagnostics DocumentSession::open(const QString& path) {
  PatternLoad load = loadPattern(path.toStdString());
  if (!load.document) return load.diagnostics;
  undo_.clear();
  filePath_ = QFileInfo(path).absoluteFilePath();
  replaceDocument(*load.document);
  undo_.setClean();
  emit fileChanged();
  emit documentReplaced();
  emit message(tr("Opened %1").arg(filePath_), false);
  return load.diagnostics;
}

QString DocumentSession::save(const AtomicWriteOptions& options) {
  if (filePath_.isEmpty()) return tr("the document has no file yet; use Save As");
  const QString error =
      QString::fromStdString(writeFileAtomically(filePath_.toStdString(), serializePattern(document_), options));
  if (!error.isEmpty()) {
    emit message(tr("Saving failed, %1 is unchanged: %2").arg(filePath_, error), true);
    return error;
  }
  undo_.setClean();
  recovery_.discard();
  emit fileChanged();
  emit message(tr("Saved %1").arg(filePath_), false);
  return {};
}

QString DocumentSession::saveAs(const QString& path, const AtomicWriteOptions& options) {
  const QString previous = filePath_;
  filePath_ = QFileInfo(path).absoluteFilePath();
  const QString error = save(options);
  if (!error.isEmpty()) filePath_ = previous;
  return error;
}

void DocumentSession::restore(const PatternDocument& doc, const QString& sourcePath) {
  // The restored work is one undoable step on top of the file as it is on disk (or of an empty
  // document), so undo shows what the crash would have lost and the clean state is the file's.
  PatternDocument onDisk;
  if (!sourcePath.isEmpty())
    if (PatternLoad load = loadPattern(sourcePath.toStdString()); load.document) onDisk = *load.document;
  undo_.clear();
  filePath_ = sourcePath;
  replaceDocument(onDisk);
  undo_.setClean();
  if (!(doc == onDisk)) undo_.push(new EditCommand(*this, onDisk, doc, tr("Restore unsaved work"), 0));
  autosave();
  emit fileChanged();
  emit documentReplaced();
}

void DocumentSession::autosave() {
  if (!isModified()) return;
  const QString error = recovery_.write(document_, filePath_);
  if (!error.isEmpty()) emit message(tr("Could not write the recovery copy: %1").arg(error), true);
}

}  // namespace seamster::app
