// Undoable label edits.
#include "widgets/label_commands.h"

#include "widgets/qt_text.h"
#include "widgets/skill_table_model.h"

namespace sb {

SetLabelCommand::SetLabelCommand(SkillTableModel* model, int row, std::optional<SkillLabel> after)
    : model_(model), row_(row), before_(model->label(row)), after_(std::move(after)) {
    const int id = model->skills()[static_cast<size_t>(row)].id;
    setText(after_
                ? SkillTableModel::tr("label skill %1 as %2").arg(id).arg(toQString(after_->text))
                : SkillTableModel::tr("clear the label of skill %1").arg(id));
}

void SetLabelCommand::undo() { model_->setLabel(row_, before_); }

void SetLabelCommand::redo() { model_->setLabel(row_, after_); }

}  // namespace sb
