// Undoable label edits: each change of one skill's label (set, replace or clear) is one
// command on the window's QUndoStack, and so are accepting and rejecting a label proposal.
#pragma once

#include <QUndoCommand>
#include <optional>

#include "core/project/labels.h"

namespace sb {

class ProposalTableModel;
class SkillTableModel;

class SetLabelCommand : public QUndoCommand {
public:
    // `after` empty clears the label. The model must outlive the command (the stack is cleared
    // whenever the model gets other skills).
    SetLabelCommand(SkillTableModel* model, int row, std::optional<SkillLabel> after,
                    QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;

private:
    SkillTableModel* model_;
    int row_;
    std::optional<SkillLabel> before_;
    std::optional<SkillLabel> after_;
};

// Reject: takes proposal `row` out of the list; undo puts it back at the same place.
class RemoveProposalCommand : public QUndoCommand {
public:
    RemoveProposalCommand(ProposalTableModel* model, int row, QUndoCommand* parent = nullptr);

    void undo() override;
    void redo() override;

private:
    ProposalTableModel* model_;
    int row_;
    LabelProposal proposal_;
};

// Accept: the skill at `skillRow` gets `label` (made from the proposal) and the proposal at
// `proposalRow` leaves the list, as one step.
QUndoCommand* acceptProposalCommand(SkillTableModel* skills, int skillRow, SkillLabel label,
                                    ProposalTableModel* proposals, int proposalRow);

}  // namespace sb
