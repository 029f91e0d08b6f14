// Contents of the Skills dock.
#include "widgets/skills_panel.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>

#include "widgets/qt_text.h"
#include "widgets/skill_table_model.h"

namespace sb {

SkillsPanel::SkillsPanel(QWidget* parent)
    : QWidget(parent),
      model_(new SkillTableModel(this)),
      summary_(new QLabel(this)),
      table_(new QTableView(this)) {
    setObjectName(QStringLiteral("skillsPanel"));
    summary_->setObjectName(QStringLiteral("skillsSummary"));
    summary_->setWordWrap(true);

    table_->setObjectName(QStringLiteral("skillTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    QHeaderView* header = table_->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::ResizeToContents);
    header->setSectionResizeMode(SkillTableModel::kLabelColumn, QHeaderView::Stretch);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] { emit skillSelected(selectedSkill()); });

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(summary_);
    layout->addWidget(table_, 1);
    clear();
}

void SkillsPanel::setReport(const DiscoveryReport& report) {
    channels_ = report.channels;
    model_->setSkills(report.skills);
    const int skills = static_cast<int>(report.skills.size());
    const int run = report.selection.run;
    if (run >= 0 && run < static_cast<int>(report.runs.size())) {
        const RunResult& chosen = report.runs[static_cast<size_t>(run)];
        summary_->setText(tr("%n skill(s) from K = %1, seed %2 (%3 %4)", nullptr, skills)
                              .arg(chosen.size)
                              .arg(chosen.seed)
                              .arg(QString::fromLatin1(selectionRuleName(report.selection.rule)))
                              .arg(report.selection.agreement, 0, 'f', 2));
    } else {
        summary_->setText(tr("%n skill(s)", nullptr, skills));
    }
    summary_->setToolTip(toQString(report.count.reason + "\n" + report.selection.reason));
}

void SkillsPanel::clear() {
    channels_.clear();
    model_->setSkills({});
    summary_->setText(tr("No skills yet: run a discovery in the Training panel."));
    summary_->setToolTip({});
}

int SkillsPanel::selectedSkill() const {
    const QModelIndexList rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.first().row();
}

void SkillsPanel::selectSkill(int row) {
    if (row < 0 || row >= model_->rowCount()) {
        table_->selectionModel()->clearSelection();
        return;
    }
    table_->selectRow(row);
}

const std::vector<DiscoveredSkill>& SkillsPanel::skills() const { return model_->skills(); }

QString SkillsPanel::summary() const { return summary_->text(); }

}  // namespace sb
