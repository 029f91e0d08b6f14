// Editor of the Label column.
#include "widgets/skills/label_delegate.h"

#include <QComboBox>
#include <QLineEdit>

#include "widgets/shell/qt_text.h"
#include "widgets/skills/skill_table_model.h"

namespace sb {

LabelDelegate::LabelDelegate(QObject* parent) : QStyledItemDelegate(parent) {}

QWidget* LabelDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem&,
                                     const QModelIndex& index) const {
    auto* combo = new QComboBox(parent);
    combo->setObjectName(QStringLiteral("labelEditor"));
    combo->setEditable(true);
    combo->setInsertPolicy(QComboBox::NoInsert);  // free text is a label, not a new entry
    combo->lineEdit()->setPlaceholderText(tr("label, or empty to clear"));
    if (const auto* model = qobject_cast<const SkillTableModel*>(index.model())) {
        for (const std::string& entry : model->schema()) combo->addItem(toQString(entry));
    }
    return combo;
}

void LabelDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    auto* combo = static_cast<QComboBox*>(editor);
    combo->setCurrentText(index.data(Qt::EditRole).toString());
}

void LabelDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                 const QModelIndex& index) const {
    model->setData(index, static_cast<QComboBox*>(editor)->currentText(), Qt::EditRole);
}

}  // namespace sb
