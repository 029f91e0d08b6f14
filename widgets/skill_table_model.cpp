// Table model of the discovered skills.
#include "widgets/skill_table_model.h"

#include <QStringList>

#include "widgets/qt_text.h"

namespace sb {

SkillTableModel::SkillTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void SkillTableModel::setSkills(std::vector<DiscoveredSkill> skills) {
    beginResetModel();
    skills_ = std::move(skills);
    endResetModel();
}

int SkillTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(skills_.size());
}

int SkillTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant SkillTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const DiscoveredSkill& skill = skills_[static_cast<size_t>(index.row())];
    // Label, source and confidence stay empty until the skills are labeled.
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case kIdColumn:
                return skill.id;
            case kDemosColumn:
                return static_cast<int>(skill.members.size());
        }
    } else if (role == Qt::TextAlignmentRole &&
               (index.column() == kIdColumn || index.column() == kDemosColumn)) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    } else if (role == Qt::ToolTipRole) {
        QStringList members;
        for (const std::string& id : skill.members) members << toQString(id);
        return tr("Skill %1 (code %2 of the selected model)\n%3")
            .arg(skill.id)
            .arg(skill.code)
            .arg(members.join(QStringLiteral(", ")));
    }
    return {};
}

QVariant SkillTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
        case kIdColumn:
            return tr("Skill");
        case kDemosColumn:
            return tr("Demos");
        case kLabelColumn:
            return tr("Label");
        case kSourceColumn:
            return tr("Source");
        case kConfidenceColumn:
            return tr("Confidence");
    }
    return {};
}

}  // namespace sb
