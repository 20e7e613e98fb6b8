// One undo step: the document before and after an edit. Documents are values, so undo and redo are
// assignments and never re-run or re-parse anything. Consecutive commands of one drag gesture merge
// into a single step (Qt's undo framework pattern, QUndoCommand::mergeWith).
#pragma once

#include <QUndoCommand>

#include "seamster/pattern/document.h"

namespace seamster::app {

class DocumentSession;

class EditCommand : public QUndoCommand {
 public:
  /// `gesture` > 0 names a drag: commands with the same gesture number merge.
  EditCommand(DocumentSession& session, PatternDocument before, PatternDocument after, const QString& text,
              int gesture);

  void undo() override;
  void redo() override;
  int id() const override;
  bool mergeWith(const QUndoCommand* other) override;

 private:
  DocumentSession& session_;
  PatternDocument before_, after_;
  int gesture_;
};

}  // namespace seamster::app
