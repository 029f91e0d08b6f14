// The key list model.
#include "widgets/authoring/key_table_model.h"

#include "widgets/shell/qt_text.h"

namespace sb {

KeyTableModel::KeyTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void KeyTableModel::setKeys(const std::vector<Keyframe>& keys) {
    beginResetModel();
    keys_ = keys;
    endResetModel();
}

void KeyTableModel::setEditors(std::function<void(int, double)> time,
                               std::function<void(int, double)> grip) {
    editTime_ = std::move(time);
    editGripper_ = std::move(grip);
}

int KeyTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(keys_.size());
}

int KeyTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant KeyTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid()) return {};
    const Keyframe& k = keys_[static_cast<std::size_t>(index.row())];
    const bool closed = k.gripper < 0.5;
    if (role == Qt::CheckStateRole && index.column() == Gripper) {
        return closed ? Qt::Checked : Qt::Unchecked;
    }
    if (role == Qt::EditRole && index.column() == Time) return k.time;
    if (role != Qt::DisplayRole) return {};
    switch (index.column()) {
        case Number:
            return index.row() + 1;
        case Time:
            return QString::number(k.time, 'f', 2);
        case Gripper:
            return closed ? tr("closed") : tr("open");
        case Position:
            return QStringLiteral("%1, %2, %3")
                .arg(k.position.x(), 0, 'f', 3)
                .arg(k.position.y(), 0, 'f', 3)
                .arg(k.position.z(), 0, 'f', 3);
        case RelativeTo:
            return k.object.empty() ? tr("kitchen") : toQString(k.object);
        default:
            return {};
    }
}

bool KeyTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid()) return false;
    if (index.column() == Time && role == Qt::EditRole && editTime_) {
        bool ok = false;
        const double t = value.toDouble(&ok);
        if (ok) editTime_(index.row(), t);
        return ok;
    }
    if (index.column() == Gripper && role == Qt::CheckStateRole && editGripper_) {
        editGripper_(index.row(), value.toInt() == Qt::Checked ? 0.0 : 1.0);
        return true;
    }
    return false;
}

QVariant KeyTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Number:
            return QStringLiteral("#");
        case Time:
            return tr("Time (s)");
        case Gripper:
            return tr("Gripper");
        case Position:
            return tr("Position (m)");
        case RelativeTo:
            return tr("Relative to");
        default:
            return {};
    }
}

Qt::ItemFlags KeyTableModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.column() == Time && index.row() > 0) f |= Qt::ItemIsEditable;
    if (index.column() == Gripper) f |= Qt::ItemIsUserCheckable;
    return f;
}

}  // namespace sb
