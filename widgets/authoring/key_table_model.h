// The Author dock's key list: time, gripper, where the tool point goes and what it is relative
// to. Edits of a time or a gripper from the view are handed to the controller, which makes them
// undo steps.
#pragma once

#include <QAbstractTableModel>
#include <functional>
#include <vector>

#include "core/sim/keyframes.h"

namespace sb {

class KeyTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Number, Time, Gripper, Position, RelativeTo, ColumnCount };

    explicit KeyTableModel(QObject* parent = nullptr);

    void setKeys(const std::vector<Keyframe>& keys);
    // Called with (row, new time) and (row, new gripper value) for edits in the view.
    void setEditors(std::function<void(int, double)> time, std::function<void(int, double)> grip);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

private:
    std::vector<Keyframe> keys_;
    std::function<void(int, double)> editTime_;
    std::function<void(int, double)> editGripper_;
};

}  // namespace sb
