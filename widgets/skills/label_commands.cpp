// Undoable label edits.
#include "widgets/skills/label_commands.h"

#include "widgets/labeling/proposal_table_model.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/skill_table_model.h"

namespace sb {

SetLabelCommand::SetLabelCommand(SkillTableModel* model, int row, std::optional<SkillLabel> after,
                                 QUndoCommand* parent)
    : QUndoCommand(parent),
      model_(model),
      row_(row),
      before_(model->label(row)),
      after_(std::move(after)) {
    const int id = model->skills()[static_cast<size_t>(row)].id;
    setText(after_
                ? SkillTableModel::tr("label skill %1 as %2").arg(id).arg(toQString(after_->text))
                : SkillTableModel::tr("clear the label of skill %1").arg(id));
}

void SetLabelCommand::undo() { model_->setLabel(row_, before_); }

void SetLabelCommand::redo() { model_->setLabel(row_, after_); }

RemoveProposalCommand::RemoveProposalCommand(ProposalTableModel* model, int row,
                                             QUndoCommand* parent)
    : QUndoCommand(parent),
      model_(model),
      row_(row),
      proposal_(model->proposals()[static_cast<size_t>(row)]) {
    setText(ProposalTableModel::tr("reject the proposal %1 for skill %2")
                .arg(toQString(proposal_.text).left(40))
                .arg(proposal_.skillId));
}

void RemoveProposalCommand::undo() { model_->insertProposal(row_, proposal_); }

void RemoveProposalCommand::redo() { model_->removeProposal(row_); }

QUndoCommand* acceptProposalCommand(SkillTableModel* skills, int skillRow, SkillLabel label,
                                    ProposalTableModel* proposals, int proposalRow) {
    auto* command = new QUndoCommand(ProposalTableModel::tr("accept %1 for skill %2")
                                         .arg(toQString(label.text))
                                         .arg(label.skillId));
    new SetLabelCommand(skills, skillRow, std::move(label), command);
    new RemoveProposalCommand(proposals, proposalRow, command);
    return command;
}

}  // namespace sb
