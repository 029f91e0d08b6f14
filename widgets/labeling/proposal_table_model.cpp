// Table model of the label proposals.
#include "widgets/labeling/proposal_table_model.h"

#include <QDateTime>
#include <QFont>
#include <algorithm>

#include "widgets/labeling/labeling_task.h"
#include "widgets/shell/qt_text.h"

namespace sb {

ProposalTableModel::ProposalTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ProposalTableModel::setProposals(std::vector<LabelProposal> proposals) {
    beginResetModel();
    proposals_ = std::move(proposals);
    endResetModel();
    emit proposalsChanged();
}

void ProposalTableModel::insertProposal(int row, LabelProposal proposal) {
    row = std::clamp(row, 0, rowCount());
    beginInsertRows({}, row, row);
    proposals_.insert(proposals_.begin() + row, std::move(proposal));
    endInsertRows();
    emit proposalsChanged();
}

void ProposalTableModel::removeProposal(int row) {
    if (row < 0 || row >= rowCount()) return;
    beginRemoveRows({}, row, row);
    proposals_.erase(proposals_.begin() + row);
    endRemoveRows();
    emit proposalsChanged();
}

void ProposalTableModel::replaceProposal(int row, LabelProposal proposal) {
    if (row < 0 || row >= rowCount()) return;
    proposals_[static_cast<size_t>(row)] = std::move(proposal);
    emit dataChanged(index(row, 0), index(row, kColumnCount - 1));
    emit proposalsChanged();
}

int ProposalTableModel::rowOf(int skillId, const std::string& provider,
                              const std::string& model) const {
    for (size_t row = 0; row < proposals_.size(); ++row) {
        const LabelProposal& p = proposals_[row];
        if (p.skillId == skillId && p.provider == provider && p.model == model)
            return static_cast<int>(row);
    }
    return -1;
}

int ProposalTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(proposals_.size());
}

int ProposalTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant ProposalTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const LabelProposal& p = proposals_[static_cast<size_t>(index.row())];
    const bool applicable = isApplicable(p);
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case kSkillColumn:
                return p.skillId;
            case kLabelColumn:
                // The raw answer can be long; the detail view shows all of it.
                // The offline labeler leaves the text empty and says why in the reason.
                return applicable ? toQString(p.text)
                                  : tr("no schema label: %1")
                                        .arg(toQString(p.text.empty() ? p.reason : p.text)
                                                 .simplified()
                                                 .left(60));
            case kConfidenceColumn:
                return QString::number(p.confidence, 'f', 2);
            case kSourceColumn:
                return proposalSource(p);
        }
    } else if (role == Qt::TextAlignmentRole &&
               (index.column() == kSkillColumn || index.column() == kConfidenceColumn)) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    } else if (role == Qt::FontRole && !applicable && index.column() == kLabelColumn) {
        QFont font;
        font.setItalic(true);
        return font;
    } else if (role == Qt::ToolTipRole) {
        const QDateTime time = QDateTime::fromString(toQString(p.time), Qt::ISODate);
        return tr("Proposed by %1 on %2")
            .arg(proposalSource(p),
                 time.isValid() ? time.toLocalTime().toString(Qt::ISODate) : toQString(p.time));
    }
    return {};
}

QVariant ProposalTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
        case kSkillColumn:
            return tr("Skill");
        case kLabelColumn:
            return tr("Proposed label");
        case kConfidenceColumn:
            return tr("Confidence");
        case kSourceColumn:
            return tr("Source");
    }
    return {};
}

}  // namespace sb
