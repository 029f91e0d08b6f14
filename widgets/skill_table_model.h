// Table model of the discovered skills (id, demos, label, source, confidence) for the Skills dock.
#pragma once

#include <QAbstractTableModel>
#include <vector>

#include "core/discovery/discovery.h"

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

    void setSkills(std::vector<DiscoveredSkill> skills);
    const std::vector<DiscoveredSkill>& skills() const { return skills_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::vector<DiscoveredSkill> skills_;
};

}  // namespace sb
