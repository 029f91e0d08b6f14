// Table model of the discovered skills (id, demos, label, source, confidence) for the Skills dock.
// Label edits go through the window's QUndoStack, so every one of them can be undone. A skill
// with a pending machine proposal and no label shows the proposal, greyed.
#pragma once

#include <QAbstractTableModel>
#include <optional>
#include <string>
#include <vector>

#include "core/discovery/discovery.h"
#include "core/project/labels.h"

class QUndoStack;

namespace sb {

class SkillTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column {
        kIdColumn,
        kDemosColumn,
        kLabelColumn,
        kSourceColumn,
        kConfidenceColumn,
        kColumnCount
    };

    explicit SkillTableModel(QObject* parent = nullptr);

    // Drops all labels, and clears the undo stack: its commands name rows of the old skills.
    void setSkills(std::vector<DiscoveredSkill> skills);
    const std::vector<DiscoveredSkill>& skills() const { return skills_; }

    void setUndoStack(QUndoStack* stack) { undoStack_ = stack; }
    QUndoStack* undoStack() const { return undoStack_; }
    void setSchema(std::vector<std::string> schema) { schema_ = std::move(schema); }
    const std::vector<std::string>& schema() const { return schema_; }
    // Who labels, and the discovery folder name stamped on new labels.
    void setAuthor(const QString& author) { author_ = author; }
    void setDiscoveryName(const std::string& name) { discoveryName_ = name; }

    // The user labels a row: an undoable command; empty text clears the label. False for a bad
    // row or when the label would not change.
    bool requestLabel(int row, const QString& text);
    // Sets a row's label without the undo stack (commands and restoring a project call this).
    void setLabel(int row, std::optional<SkillLabel> label);
    std::optional<SkillLabel> label(int row) const;
    // The label a row gets when its proposal is accepted: the proposal's text, the provider (and
    // model) as the source, the skill's members, and the user who accepted it as the author.
    SkillLabel labelFromProposal(int row, const LabelProposal& proposal) const;
    // The pending proposals shown; the last one for a skill wins.
    void setProposals(const std::vector<LabelProposal>& proposals);
    // The row of a skill id, -1 when no skill has it.
    int rowOfSkill(int skillId) const;
    // The labels set, in row order.
    std::vector<SkillLabel> labels() const;
    // Row of the first unlabeled skill after `row` (wrapping around), -1 when all are labeled.
    int nextUnlabeled(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

signals:
    // A label was set, replaced or cleared (by the user, undo or redo).
    void labelsChanged();

private:
    std::vector<DiscoveredSkill> skills_;
    std::vector<std::optional<SkillLabel>> labels_;      // one per skill
    std::vector<std::optional<LabelProposal>> pending_;  // one per skill
    std::vector<std::string> schema_;
    QUndoStack* undoStack_ = nullptr;
    QString author_;
    std::string discoveryName_;
};

}  // namespace sb
