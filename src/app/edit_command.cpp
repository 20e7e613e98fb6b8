#include "edit_command.h"

#include "document_session.h"

namespace seamster::app {

namespace {
constexpr int kDragCommandId = 1;  // every mergeable command; the gesture number decides
}

EditCommand::EditCommand(DocumentSession& session, PatternDocument before, PatternDocument after, const QString& text,
                         int gesture)
    : QUndoCommand(text), session_(session), before_(std::move(before)), after_(std::move(after)), gesture_(gesture) {}

void EditCommand::undo() { session_.replaceDocument(before_); }

void EditCommand::redo() { session_.replaceDocument(after_); }

int EditCommand::id() const { return gesture_ > 0 ? kDragCommandId : -1; }

bool EditCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const EditCommand*>(other);
  if (!next || next->gesture_ != gesture_) return false;
  after_ = next->after_;
  return true;
}

}  // namespace seamster::app
