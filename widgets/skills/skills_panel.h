// Contents of the Skills dock: a one-line summary of the discovery, the table of its skills, and
// the legend of the number keys that label the selected skill.
#pragma once

#include <QWidget>
#include <string>
#include <vector>

#include "core/discovery/discovery.h"

class QHBoxLayout;
class QLabel;
class QMenu;
class QTableView;
class QToolButton;
class QUndoStack;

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

    // The window's "Label with…" menu: a button above the table and the table's context menu.
    void setLabelMenu(QMenu* menu);
    QToolButton* labelButton() const { return labelButton_; }

    // Label edits become commands on this stack (the window's).
    void setUndoStack(QUndoStack* stack);
    // Number key n (1..9, 0 for the tenth) labels the selected skill with schema entry n; false
    // when no skill is selected or the schema has no such entry.
    bool assignSchemaEntry(int key);
    // Enter: selects the next unlabeled skill after the selected one; false when all are labeled.
    bool selectNextUnlabeled();
    QString legendText() const;

    SkillTableModel* model() const { return model_; }
    QTableView* table() const { return table_; }

signals:
    void skillSelected(int row);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void updateLegend();

    SkillTableModel* model_;
    QLabel* summary_;
    QHBoxLayout* top_;
    QToolButton* labelButton_ = nullptr;
    QTableView* table_;
    QLabel* legend_;
    std::vector<std::string> channels_;
};

}  // namespace sb
