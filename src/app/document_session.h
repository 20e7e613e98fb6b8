// The open document and everything that keeps it from being lost: the undo stack every edit goes
// through, the file it belongs to (saved atomically, one .bak kept), and the recovery copy written
// every minute and straight after structural edits. The window and the tools talk to the document only
// through this class; it knows nothing about widgets.
#pragma once

#include <QObject>
#include <QTimer>
#include <QUndoStack>

#include "recovery_store.h"
#include "seamster/core/diagnostics.h"
#include "seamster/io/atomic_file.h"
#include "seamster/pattern/document.h"
#include "seamster/pattern/edit.h"

namespace seamster::app {

class DocumentSession : public QObject {
  Q_OBJECT

 public:
  explicit DocumentSession(RecoveryStore& recovery, QObject* parent = nullptr);

  const PatternDocument& document() const { return document_; }
  QString filePath() const { return filePath_; }
  /// "skirt_two_panel.json", or "Untitled" for a document never saved.
  QString displayName() const;
  bool isModified() const { return !undo_.isClean(); }
  QUndoStack& undoStack() { return undo_; }

  /// Applies `edit` as one undo step. Commands with the same `gesture` > 0 merge (one drag, one step).
  /// A refused edit changes nothing, reports why through message() and returns false.
  bool applyEdit(const Edit& edit, int gesture = 0);
  /// Replaces the document by `after` as one undo step named `text` (changes no Edit can express, such as
  /// the placements of every panel at once); nothing happens when it equals the current document.
  void applyChange(PatternDocument after, const QString& text);
  /// A fresh gesture number for a drag.
  int beginGesture() { return ++lastGesture_; }

  /// Starts an empty, untitled document (clears the undo history).
  void newDocument();
  /// Opens a file. An invalid or newer-version file leaves the current document as it was and
  /// returns the validator's messages with their locations.
  Diagnostics open(const QString& path);
  /// Saves to the current file (atomically, keeping path.bak); returns an empty string or the failure.
  QString save(const AtomicWriteOptions& options = {});
  QString saveAs(const QString& path, const AtomicWriteOptions& options = {});
  /// Takes a recovered document: it is shown as modified and belongs to `sourcePath` when saved.
  void restore(const PatternDocument& doc, const QString& sourcePath);
  /// Writes the recovery copy now (also done by the timer and after structural edits).
  void autosave();

  /// Used by EditCommand only: sets the document shown, as undo and redo do.
  void replaceDocument(const PatternDocument& doc);

 signals:
  void documentChanged();
  void fileChanged();  ///< the file path or the clean state changed (title, recent files)
  void documentReplaced();  ///< another document: a new one, one opened or one restored (not an edit)
  void message(const QString& text, bool isError);

 private:
  RecoveryStore& recovery_;
  PatternDocument document_;
  QString filePath_;
  QUndoStack undo_;
  QTimer autosaveTimer_;
  int lastGesture_ = 0;
};

}  // namespace seamster::app
