// Editor of the Label column: an editable combo box offering the schema entries, so a label is
// picked from the list or typed as free text.
#pragma once

#include <QStyledItemDelegate>

namespace sb {

class LabelDelegate : public QStyledItemDelegate {
    Q_OBJECT

public:
    explicit LabelDelegate(QObject* parent = nullptr);

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override;
};

}  // namespace sb
