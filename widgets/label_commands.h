// Undoable label edits: each change of one skill's label (set, replace or clear) is one
// command on the window's QUndoStack.
#pragma once

#include <QUndoCommand>
#include <optional>

#include "core/project/labels.h"

namespace sb {

class SkillTableModel;

class SetLabelCommand : public QUndoCommand {
public:
    // `after` empty clears the label. The model must outlive the command (the stack is cleared
    // whenever the model gets other skills).
    SetLabelCommand(SkillTableModel* model, int row, std::optional<SkillLabel> after);

    void undo() override;
    void redo() override;

private:
    SkillTableModel* model_;
    int row_;
    std::optional<SkillLabel> before_;
    std::optional<SkillLabel> after_;
};

}  // namespace sb
