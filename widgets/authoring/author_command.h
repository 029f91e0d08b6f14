// An authoring edit on the window's undo stack: the state before and after. Moves of the target
// in a row (keys held down, one drag) merge into one step.
#pragma once

#include <QUndoCommand>
#include <functional>

#include "widgets/authoring/author_state.h"

namespace sb {

class AuthorCommand : public QUndoCommand {
public:
    // `apply` puts a state on screen; it must outlive the command (the stack is cleared when
    // authoring starts over). `merge`: commands with the same id in a row become one.
    AuthorCommand(std::function<void(const AuthorState&)> apply, AuthorState before,
                  AuthorState after, const QString& text, int merge = -1);

    void undo() override { apply_(before_); }
    void redo() override { apply_(after_); }
    int id() const override { return merge_; }
    bool mergeWith(const QUndoCommand* other) override;

    static constexpr int kMoveTarget = 1;

private:
    std::function<void(const AuthorState&)> apply_;
    AuthorState before_;
    AuthorState after_;
    int merge_;
};

}  // namespace sb
