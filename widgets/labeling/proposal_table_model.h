// Table model of the label proposals of the offline labeler and VLMs (skill, proposed label,
// confidence, source, time) for the Labeling dock. Accept and Reject change it through undoable
// commands (widgets/label_commands.h); the window keeps Project::proposals equal to it.
#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "core/project/labels.h"

namespace sb {

class ProposalTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { kSkillColumn, kLabelColumn, kConfidenceColumn, kSourceColumn, kColumnCount };

    explicit ProposalTableModel(QObject* parent = nullptr);

    void setProposals(std::vector<LabelProposal> proposals);
    const std::vector<LabelProposal>& proposals() const { return proposals_; }
    // `row` in [0, rowCount()]; commands and new proposals call these.
    void insertProposal(int row, LabelProposal proposal);
    void removeProposal(int row);
    // In place, so the rows commands on the undo stack refer to stay where they are.
    void replaceProposal(int row, LabelProposal proposal);
    // The row of the proposal for skillId from the same provider and model, -1 when none.
    int rowOf(int skillId, const std::string& provider, const std::string& model) const;
    // Whether Accept can apply the proposal: its answer named a schema entry.
    static bool isApplicable(const LabelProposal& proposal) { return !proposal.action.empty(); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

signals:
    // A proposal was added or removed, or the whole list replaced.
    void proposalsChanged();

private:
    std::vector<LabelProposal> proposals_;
};

}  // namespace sb
