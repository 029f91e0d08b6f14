// The Plan dock's goal box: task picker, goal line with completion and inline parse errors,
// planner choice (the rest of the panel is in plan_panel.cpp).
#include "widgets/planning/plan_panel.h"

#include <QAbstractItemView>
#include <QButtonGroup>
#include <QComboBox>
#include <QCompleter>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStringListModel>
#include <QVBoxLayout>
#include <algorithm>

#include "core/util/diagnostic.h"
#include "widgets/planning/goal_edit.h"
#include "widgets/planning/plan_step_model.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

// "Column 12: " on a one-line goal, "Line 2, column 5: " on a longer one.
QString errorPlace(const QString& text, const Diagnostic& d) {
    if (!text.contains('\n')) return PlanPanel::tr("Column %1: ").arg(d.column);
    return PlanPanel::tr("Line %1, column %2: ").arg(d.line).arg(d.column);
}

}  // namespace

QWidget* PlanPanel::createGoalBox() {
    auto* box = new QWidget(this);
    auto* form = new QFormLayout(box);
    form->setContentsMargins(0, 0, 0, 0);
    form->addRow(tr("Plan:"), createPlanList(box));

    taskCombo_ = new QComboBox(box);
    taskCombo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    taskCombo_->setMinimumContentsLength(30);
    variation_ = new QSpinBox(box);
    variation_->setPrefix(tr("kitchen "));
    variation_->setRange(1, 10);
    variation_->setToolTip(tr("Each task comes with ten initial kitchens"));
    auto* taskRow = new QHBoxLayout;
    taskRow->addWidget(taskCombo_, 1);
    taskRow->addWidget(variation_);
    form->addRow(tr("Task:"), taskRow);
    connect(taskCombo_, &QComboBox::currentIndexChanged, this, &PlanPanel::chooseTask);
    connect(variation_, &QSpinBox::valueChanged, this, &PlanPanel::chooseTask);

    form->addRow(tr("Goal:"), createGoalField(box));

    symbolic_ = new QRadioButton(tr("&Symbolic"), box);
    symbolic_->setToolTip(
        tr("Search over the kitchen's symbolic state: the plan that changes "
           "least beyond the goal, then the shortest"));
    symbolic_->setChecked(true);
    llm_ = new QRadioButton(tr("&LLM"), box);
    auto* group = new QButtonGroup(box);
    group->addButton(symbolic_);
    group->addButton(llm_);
    plan_ = new QPushButton(tr("&Plan"), box);
    run_ = new QPushButton(tr("&Run"), box);
    cancel_ = new QPushButton(tr("Cancel"), box);
    cancel_->setEnabled(false);
    connect(plan_, &QPushButton::clicked, this, &PlanPanel::plan);
    connect(run_, &QPushButton::clicked, this, &PlanPanel::run);
    connect(cancel_, &QPushButton::clicked, this, &PlanPanel::cancel);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(symbolic_);
    buttons->addWidget(llm_);
    buttons->addSpacing(16);
    buttons->addWidget(plan_);
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    form->addRow(tr("Planner:"), buttons);
    return box;
}

// The goal line with word completion, and the parse error under it.
QLayout* PlanPanel::createGoalField(QWidget* box) {
    goal_ = new GoalEdit(box);
    goal_->setPlaceholderText(tr("e.g. in(tomato, pot) and every sour at left of stove"));
    goal_->setToolTip(tr("Enter: plan · Shift+Enter: new line · words complete as you type"));
    completer_ = new QCompleter(new QStringListModel(this), this);
    completer_->setCaseSensitivity(Qt::CaseInsensitive);
    completer_->setCompletionMode(QCompleter::PopupCompletion);
    goal_->setCompleter(completer_);
    connect(completer_, qOverload<const QString&>(&QCompleter::activated), this,
            &PlanPanel::insertCompletion);
    connect(goal_, &GoalEdit::textEdited, this, &PlanPanel::completeWord);
    connect(goal_, &GoalEdit::textChanged, this, &PlanPanel::parseGoalText);
    connect(goal_, &GoalEdit::returnPressed, this, &PlanPanel::plan);
    goalError_ = new QLabel(box);
    goalError_->setStyleSheet(QString::fromLatin1(kPlanErrorStyle));
    goalError_->setWordWrap(true);
    goalError_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    goalError_->hide();
    auto* goalColumn = new QVBoxLayout;
    goalColumn->setSpacing(2);
    goalColumn->addWidget(goal_);
    goalColumn->addWidget(goalError_);
    return goalColumn;
}

void PlanPanel::parseGoalText() {
    goalValue_.reset();
    const QString text = goal_->text().trimmed();
    goalError_->hide();
    if (!text.isEmpty()) {
        try {
            goalValue_ = parseGoal(kitchen(), text.toStdString());
        } catch (const InputError& e) {
            const Diagnostic& d = e.diagnostic();
            goalError_->setText(errorPlace(goal_->text(), d) + toQString(d.message));
            goalError_->show();
        }
    }
    steps_->setGoal(goalValue_);
}

// The word being typed: the longest tail of the text before the cursor, since the last '(' or
// ',' and starting at a word, that some goal word starts with ("right cu" -> "right cupboard").
void PlanPanel::completeWord() {
    const QString before = goal_->text().left(goal_->cursorPosition());
    const int cut = std::max(before.lastIndexOf('('), before.lastIndexOf(',')) + 1;
    const QString segment = before.mid(cut);
    for (int i = 0; i < segment.size(); ++i) {
        if (segment[i].isSpace() || (i > 0 && !segment[i - 1].isSpace())) continue;
        const QString prefix = segment.mid(i);
        completer_->setCompletionPrefix(prefix);
        if (completer_->completionCount() == 0) continue;
        if (completer_->completionCount() == 1 &&
            completer_->currentCompletion().compare(prefix, Qt::CaseInsensitive) == 0)
            break;
        QRect at = goal_->cursorRect();
        at.setWidth(std::max(200, completer_->popup()->sizeHintForColumn(0) + 24));
        completer_->complete(at);
        return;
    }
    completer_->popup()->hide();
}

void PlanPanel::insertCompletion(const QString& word) {
    const QString prefix = completer_->completionPrefix();
    const int cursor = goal_->cursorPosition();
    QString text = goal_->text();
    text.replace(cursor - prefix.size(), prefix.size(), word);
    goal_->setText(text);
    goal_->setCursorPosition(cursor - prefix.size() + word.size());
}

}  // namespace sb
