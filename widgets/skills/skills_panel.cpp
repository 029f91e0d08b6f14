// Contents of the Skills dock.
#include "widgets/skills/skills_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeyEvent>
#include <QLabel>
#include <QMenu>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include "core/project/label_schema.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/qt_text.h"
#include "widgets/skills/label_delegate.h"
#include "widgets/skills/skill_table_model.h"

namespace sb {
namespace {

// Keys 1..9 then 0, as on the keyboard's number row.
constexpr int kNumberKeys = 10;

int schemaIndexOfKey(int key) { return key == 0 ? 9 : key - 1; }

QString userName() {
    const QString user = qEnvironmentVariable("USER");
    return user.isEmpty() ? qEnvironmentVariable("USERNAME") : user;
}

}  // namespace

SkillsPanel::SkillsPanel(QWidget* parent)
    : QWidget(parent),
      model_(new SkillTableModel(this)),
      summary_(new QLabel(this)),
      top_(new QHBoxLayout),
      table_(new QTableView(this)),
      legend_(new QLabel(this)) {
    setObjectName(QStringLiteral("skillsPanel"));
    summary_->setObjectName(QStringLiteral("skillsSummary"));
    summary_->setWordWrap(true);

    table_->setObjectName(QStringLiteral("skillTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setAlternatingRowColors(true);
    table_->setItemDelegateForColumn(SkillTableModel::kLabelColumn, new LabelDelegate(table_));
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    table_->installEventFilter(this);
    model_->setSchema(defaultLabelSchema());
    model_->setAuthor(userName());
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    QHeaderView* header = table_->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::ResizeToContents);
    header->setSectionResizeMode(SkillTableModel::kLabelColumn, QHeaderView::Stretch);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            [this] { emit skillSelected(selectedSkill()); });

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    top_->addWidget(summary_, 1);
    layout->addLayout(top_);
    layout->addWidget(table_, 1);
    legend_->setObjectName(QStringLiteral("labelLegend"));
    legend_->setWordWrap(true);
    legend_->setTextFormat(Qt::RichText);
    layout->addWidget(legend_);
    updateLegend();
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

void SkillsPanel::setLabelMenu(QMenu* menu) {
    labelButton_ = new QToolButton(this);
    labelButton_->setObjectName(QStringLiteral("labelWithButton"));
    labelButton_->setText(tr("Label with…"));
    labelButton_->setToolTip(
        tr("Propose labels with the offline labeler or a vision-language "
           "model, for the selected skill or for all"));
    labelButton_->setToolButtonStyle(Qt::ToolButtonTextOnly);
    labelButton_->setPopupMode(QToolButton::InstantPopup);
    labelButton_->setMenu(menu);
    top_->addWidget(labelButton_, 0, Qt::AlignTop);
    table_->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(table_, &QTableView::customContextMenuRequested, this, [this, menu](QPoint at) {
        const QModelIndex index = table_->indexAt(at);
        if (index.isValid()) selectSkill(index.row());
        menu->exec(table_->viewport()->mapToGlobal(at));
    });
}

void SkillsPanel::setUndoStack(QUndoStack* stack) { model_->setUndoStack(stack); }

bool SkillsPanel::assignSchemaEntry(int key) {
    const int row = selectedSkill();
    const int entry = schemaIndexOfKey(key);
    const std::vector<std::string>& schema = model_->schema();
    if (row < 0 || key < 0 || key >= kNumberKeys || entry >= static_cast<int>(schema.size()))
        return false;
    model_->requestLabel(row, toQString(schema[static_cast<size_t>(entry)]));
    return true;
}

bool SkillsPanel::selectNextUnlabeled() {
    const int next = model_->nextUnlabeled(selectedSkill());
    if (next < 0) return false;
    selectSkill(next);
    table_->scrollTo(model_->index(next, SkillTableModel::kLabelColumn));
    return true;
}

QString SkillsPanel::legendText() const { return legend_->text(); }

void SkillsPanel::updateLegend() {
    // Two columns of keys, so ten entries fit a narrow dock without scrolling.
    const std::vector<std::string>& schema = model_->schema();
    const int shown = std::min(kNumberKeys, static_cast<int>(schema.size()));
    const int half = (shown + 1) / 2;
    QString rows;
    for (int i = 0; i < half; ++i) {
        rows += QStringLiteral("<tr>");
        for (int entry : {i, i + half}) {
            if (entry >= shown) continue;
            rows += QStringLiteral("<td align=right><b>%1</b></td><td>%2&nbsp;&nbsp;</td>")
                        .arg((entry + 1) % kNumberKeys)
                        .arg(toQString(schema[static_cast<size_t>(entry)]).toHtmlEscaped());
        }
        rows += QStringLiteral("</tr>");
    }
    legend_->setText((moveOnAfterLabelSetting()
                          ? tr("<b>1</b>–<b>9</b>, <b>0</b>: label the selected skill and move on")
                          : tr("<b>1</b>–<b>9</b>, <b>0</b>: label the selected skill")) +
                     tr("<br><b>Enter</b>: next unlabeled · <b>Delete</b>: clear · double-click: "
                        "type a label") +
                     QStringLiteral("<table cellspacing=2>%1</table>").arg(rows));
}

bool SkillsPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched != table_ || event->type() != QEvent::KeyPress) {
        return QWidget::eventFilter(watched, event);
    }
    const auto* key = static_cast<QKeyEvent*>(event);
    const bool plain = (key->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier;
    if (plain && key->key() >= Qt::Key_0 && key->key() <= Qt::Key_9) {
        if (assignSchemaEntry(key->key() - Qt::Key_0) && moveOnAfterLabelSetting())
            selectNextUnlabeled();
        return true;
    }
    if (plain && (key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter)) {
        selectNextUnlabeled();
        return true;
    }
    if (plain && (key->key() == Qt::Key_Delete || key->key() == Qt::Key_Backspace)) {
        model_->requestLabel(selectedSkill(), {});
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

const std::vector<DiscoveredSkill>& SkillsPanel::skills() const { return model_->skills(); }

QString SkillsPanel::summary() const { return summary_->text(); }

}  // namespace sb
