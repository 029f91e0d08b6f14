// Contents of the Skills dock: a one-line summary of the discovery and the table of its skills.
#pragma once

#include <QWidget>
#include <string>
#include <vector>

#include "core/discovery/discovery.h"

class QLabel;
class QTableView;

namespace sb {

class SkillTableModel;

class SkillsPanel : public QWidget {
    Q_OBJECT

public:
    explicit SkillsPanel(QWidget* parent = nullptr);

    // Shows report.skills (decoded), with the selected run in the summary line.
    void setReport(const DiscoveryReport& report);
    void clear();

    // Row (= index into skills()) of the selected skill, -1 when none.
    int selectedSkill() const;
    void selectSkill(int row);
    const std::vector<DiscoveredSkill>& skills() const;
    // Channel names of the decoded trajectories (the discovery's channels).
    const std::vector<std::string>& channels() const { return channels_; }
    QString summary() const;

    SkillTableModel* model() const { return model_; }
    QTableView* table() const { return table_; }

signals:
    void skillSelected(int row);

private:
    SkillTableModel* model_;
    QLabel* summary_;
    QTableView* table_;
    std::vector<std::string> channels_;
};

}  // namespace sb
