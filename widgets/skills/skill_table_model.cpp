// Table model of the discovered skills.
#include "widgets/skills/skill_table_model.h"

#include <QColor>
#include <QDateTime>
#include <QFont>
#include <QStringList>
#include <QUndoStack>

#include "core/project/label_schema.h"
#include "widgets/labeling/labeling_task.h"
#include "widgets/labeling/proposal_table_model.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/label_commands.h"

namespace sb {

SkillTableModel::SkillTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void SkillTableModel::setSkills(std::vector<DiscoveredSkill> skills) {
    if (undoStack_) undoStack_->clear();
    beginResetModel();
    skills_ = std::move(skills);
    labels_.assign(skills_.size(), std::nullopt);
    pending_.assign(skills_.size(), std::nullopt);
    endResetModel();
}

bool SkillTableModel::requestLabel(int row, const QString& text) {
    if (row < 0 || row >= rowCount()) return false;
    const std::string trimmed = text.trimmed().toStdString();
    const std::optional<SkillLabel>& current = labels_[static_cast<size_t>(row)];
    if (trimmed.empty() ? !current : current && current->text == trimmed) return false;
    std::optional<SkillLabel> label;
    if (!trimmed.empty()) {
        const DiscoveredSkill& skill = skills_[static_cast<size_t>(row)];
        label = makeHumanLabel(trimmed, schema_);
        label->skillId = skill.id;
        label->members = skill.members;
        label->author = author_.toStdString();
        label->discovery = discoveryName_;
        label->time = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    }
    auto* command = new SetLabelCommand(this, row, std::move(label));
    if (undoStack_) {
        undoStack_->push(command);  // runs redo()
    } else {
        command->redo();
        delete command;
    }
    return true;
}

void SkillTableModel::setLabel(int row, std::optional<SkillLabel> label) {
    if (row < 0 || row >= rowCount()) return;
    labels_[static_cast<size_t>(row)] = std::move(label);
    emit dataChanged(index(row, kLabelColumn), index(row, kConfidenceColumn));
    emit labelsChanged();
}

SkillLabel SkillTableModel::labelFromProposal(int row, const LabelProposal& proposal) const {
    SkillLabel label;
    label.skillId = proposal.skillId;
    label.action = proposal.action;
    label.location = proposal.location;
    label.text = proposal.text;
    label.source = proposalSource(proposal).toStdString();
    label.author = author_.toStdString();
    label.time = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    label.discovery = discoveryName_;
    label.confidence = proposal.confidence;
    if (row >= 0 && row < rowCount()) label.members = skills_[static_cast<size_t>(row)].members;
    return label;
}

void SkillTableModel::setProposals(const std::vector<LabelProposal>& proposals) {
    pending_.assign(skills_.size(), std::nullopt);
    for (const LabelProposal& p : proposals) {
        const int row = rowOfSkill(p.skillId);
        if (row >= 0) pending_[static_cast<size_t>(row)] = p;
    }
    if (rowCount() > 0)
        emit dataChanged(index(0, kLabelColumn), index(rowCount() - 1, kConfidenceColumn));
}

int SkillTableModel::rowOfSkill(int skillId) const {
    for (size_t row = 0; row < skills_.size(); ++row)
        if (skills_[row].id == skillId) return static_cast<int>(row);
    return -1;
}

std::optional<SkillLabel> SkillTableModel::label(int row) const {
    if (row < 0 || row >= rowCount()) return std::nullopt;
    return labels_[static_cast<size_t>(row)];
}

std::vector<SkillLabel> SkillTableModel::labels() const {
    std::vector<SkillLabel> out;
    for (const auto& label : labels_)
        if (label) out.push_back(*label);
    return out;
}

int SkillTableModel::nextUnlabeled(int row) const {
    const int n = rowCount();
    for (int step = 1; step <= n; ++step) {
        const int r = ((row < 0 ? -1 : row) + step + n) % n;
        if (!labels_[static_cast<size_t>(r)]) return r;
    }
    return -1;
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
    const std::optional<SkillLabel>& label = labels_[static_cast<size_t>(index.row())];
    const std::optional<LabelProposal>& pending = pending_[static_cast<size_t>(index.row())];
    // A proposal shows only where no label is: once a skill is labeled, the label is what counts.
    const bool proposed = !label && pending && index.column() >= kLabelColumn;
    if (role == Qt::DisplayRole || role == Qt::EditRole) {
        switch (index.column()) {
            case kIdColumn:
                return skill.id;
            case kDemosColumn:
                return static_cast<int>(skill.members.size());
            case kLabelColumn:
                if (label) return toQString(label->text);
                if (!proposed || role == Qt::EditRole) return QString();
                return ProposalTableModel::isApplicable(*pending)
                           ? tr("proposed: %1").arg(toQString(pending->text))
                           : tr("proposed: (no schema label)");
            case kSourceColumn:
                if (label) return toQString(label->source);
                return proposed ? proposalSource(*pending) : QString();
            case kConfidenceColumn:  // an accepted proposal keeps it; a typed label has none
                if (label && label->confidence) return QString::number(*label->confidence, 'f', 2);
                return proposed ? QString::number(pending->confidence, 'f', 2) : QString();
        }
    } else if (role == Qt::TextAlignmentRole &&
               (index.column() == kIdColumn || index.column() == kDemosColumn ||
                index.column() == kConfidenceColumn)) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    } else if (role == Qt::FontRole && proposed) {
        QFont font;
        font.setItalic(true);
        return font;
    } else if (role == Qt::ForegroundRole && proposed) {
        return QColor(Qt::gray);
    } else if (role == Qt::ToolTipRole) {
        if (label && (index.column() == kLabelColumn || index.column() == kSourceColumn)) {
            const QDateTime time = QDateTime::fromString(toQString(label->time), Qt::ISODate);
            return tr("Labeled by %1 (%2) on %3")
                .arg(toQString(label->author).isEmpty() ? tr("unknown") : toQString(label->author),
                     toQString(label->source),
                     time.isValid() ? time.toLocalTime().toString(Qt::ISODate)
                                    : toQString(label->time));
        }
        if (proposed) {
            return tr("Proposed by %1 with confidence %2; accept or reject it in the Labeling "
                      "panel.")
                .arg(proposalSource(*pending))
                .arg(pending->confidence, 0, 'f', 2);
        }
        QStringList members;
        for (const std::string& id : skill.members) members << toQString(id);
        return tr("Skill %1 (code %2 of the selected model)\n%3")
            .arg(skill.id)
            .arg(skill.code)
            .arg(members.join(QStringLiteral(", ")));
    }
    return {};
}

bool SkillTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || index.column() != kLabelColumn || role != Qt::EditRole) return false;
    requestLabel(index.row(), value.toString());
    return true;
}

Qt::ItemFlags SkillTableModel::flags(const QModelIndex& index) const {
    Qt::ItemFlags f = QAbstractTableModel::flags(index);
    if (index.isValid() && index.column() == kLabelColumn) f |= Qt::ItemIsEditable;
    return f;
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
