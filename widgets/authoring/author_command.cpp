// Authoring edits as undo commands.
#include "widgets/authoring/author_command.h"

namespace sb {

AuthorCommand::AuthorCommand(std::function<void(const AuthorState&)> apply, AuthorState before,
                             AuthorState after, const QString& text, int merge)
    : apply_(std::move(apply)),
      before_(std::move(before)),
      after_(std::move(after)),
      merge_(merge) {
    setText(text);
}

bool AuthorCommand::mergeWith(const QUndoCommand* other) {
    if (other->id() != merge_ || merge_ < 0) return false;
    after_ = static_cast<const AuthorCommand*>(other)->after_;
    return true;
}

}  // namespace sb
