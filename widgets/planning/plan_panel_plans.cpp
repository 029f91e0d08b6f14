// The Plan panel's list of plans: the project keeps several, one is shown and edited at a time.
#include <QComboBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>

#include "core/plan/plan_file.h"
#include "core/util/diagnostic.h"
#include "widgets/planning/goal_edit.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/planning/plan_step_model.h"
#include "widgets/shell/qt_text.h"

namespace sb {

struct PlanPanel::LoadedPlan {
    int task = -1;  // in tasks_; -1: the project's own kitchen
    KitchenScene kitchen;
    PlanRecord record;
};

QLayout* PlanPanel::createPlanList(QWidget* box) {
    auto* row = new QHBoxLayout;
    planCombo_ = new QComboBox(box);
    planCombo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    planCombo_->setMinimumContentsLength(30);
    planCombo_->setToolTip(tr("The plans saved in the project; each keeps its last run"));
    newPlan_ = new QPushButton(tr("&New"), box);
    newPlan_->setToolTip(tr("Start another plan; the shown one stays in the list"));
    deletePlan_ = new QPushButton(tr("Dele&te"), box);
    deletePlan_->setToolTip(tr("Remove the shown plan from the project"));
    renamePlan_ = new QPushButton(tr("Rena&me…"), box);
    renamePlan_->setToolTip(tr("Give the shown plan a name of your own"));
    row->addWidget(planCombo_, 1);
    row->addWidget(newPlan_);
    row->addWidget(renamePlan_);
    row->addWidget(deletePlan_);
    connect(renamePlan_, &QPushButton::clicked, this, [this] {
        bool ok = false;
        const QString name = QInputDialog::getText(
            this, tr("Rename plan"), tr("Name (empty: named after its task or goal):"),
            QLineEdit::Normal, name_, &ok);
        if (ok) renamePlan(name);
    });
    connect(planCombo_, &QComboBox::activated, this, &PlanPanel::selectPlan);
    connect(newPlan_, &QPushButton::clicked, this, &PlanPanel::newPlan);
    connect(deletePlan_, &QPushButton::clicked, this, &PlanPanel::deletePlan);
    return row;
}

nlohmann::json PlanPanel::shownPlanJson() const {
    if (shownPlanEmpty()) return {};
    PlanRecord record;
    const int t = taskCombo_->currentIndex() - 1;
    if (t >= 0) record.source = {tasks_[static_cast<std::size_t>(t)].id, variation_->value() - 1};
    record.name = name_.toStdString();
    record.goal = goal_->text().toStdString();
    record.planner = planner_.toStdString();
    record.steps = steps_->plan();
    record.ran = ran_;
    if (ran_) {
        record.results = steps_->results();
        record.success = runSuccess_;
        record.failure = runFailure_.toStdString();
    }
    return planToJson(kitchen(), record);
}

PlanPanel::LoadedPlan PlanPanel::readPlan(const nlohmann::json& plan,
                                          const std::filesystem::path& file,
                                          const std::string& field) const {
    const PlanSource source = planSourceFromJson(plan, file, field);
    LoadedPlan out;
    out.task = -1;
    for (std::size_t i = 0; i < tasks_.size(); ++i) {
        if (tasks_[i].id == source.task) out.task = static_cast<int>(i);
    }
    if (!source.task.empty() && out.task < 0)
        failAt(file, 0, 0, "unknown task '" + source.task + "'", field + ".task");
    out.kitchen = out.task >= 0
                      ? variationScene(base_, tasks_[std::size_t(out.task)], source.variation)
                      : base_;
    out.record = planFromJson(out.kitchen, plan, file, field);
    return out;
}

void PlanPanel::showPlan(const nlohmann::json& plan) {
    showingPlan_ = true;
    fillPlan(plan);
    showingPlan_ = false;
    updateButtons();
    showStatus(shownPlanStatus(), ran_ && !runSuccess_);
}

QString PlanPanel::shownPlanStatus() const {
    if (ran_ && runSuccess_) return tr("✓ Done: every step ran and the goal holds.");
    if (ran_) return tr("✗ %1").arg(runFailure_);
    if (steps_->plan().empty())
        return goal_->text().trimmed().isEmpty() ? tr("Type a goal or choose a task, then Plan.")
                                                 : tr("Press Plan to find the steps.");
    return tr("%n step(s), not run yet. Press Run to execute them.", nullptr,
              static_cast<int>(steps_->plan().size()));
}

void PlanPanel::fillPlan(const nlohmann::json& plan) {
    LoadedPlan loaded;
    bool usable = !plan.is_null();
    try {
        if (usable) loaded = readPlan(plan, {}, "plan");
    } catch (const InputError& e) {
        // Entries were checked when they came in (setPlansJson) or were written here.
        emit logMessage(LogView::Level::Error,
                        tr("A plan could not be shown: %1").arg(toQString(e.diagnostic().text())));
        usable = false;
    }
    if (!usable) {
        {
            const QSignalBlocker block(taskCombo_);
            taskCombo_->setCurrentIndex(0);
        }
        goal_->clear();
        name_.clear();
        chooseTask();
        steps_->setPlan({});
        planner_ = QStringLiteral("edited");
        ran_ = false;
        return;
    }
    {
        const QSignalBlocker blockTask(taskCombo_);
        const QSignalBlocker blockVariation(variation_);
        taskCombo_->setCurrentIndex(loaded.task + 1);
        variation_->setEnabled(loaded.task >= 0);
        if (loaded.task >= 0) {
            variation_->setRange(
                1, static_cast<int>(tasks_[std::size_t(loaded.task)].variations.size()));
            variation_->setValue(loaded.record.source.variation + 1);
        }
    }
    applyKitchen(std::move(loaded.kitchen));
    const PlanRecord& record = loaded.record;
    goal_->setText(toQString(record.goal));
    name_ = toQString(record.name);
    steps_->setPlan(record.steps, record.ran ? record.results : std::vector<StepSummary>{});
    planner_ = toQString(record.planner);
    ran_ = record.ran;
    runSuccess_ = record.success;
    runFailure_ = toQString(record.failure);
}

bool PlanPanel::shownPlanEmpty() const {
    return goal_->text().trimmed().isEmpty() && steps_->plan().empty();
}

QString PlanPanel::planListText(int index) const {
    // The shown plan from the widgets (no serializing per keystroke), the others as saved.
    const nlohmann::json& saved = plans_[static_cast<std::size_t>(index)];
    const bool shown = index == shown_;
    const auto field = [&saved](const char* key) {
        return saved.is_object() ? toQString(saved.value(key, std::string())) : QString();
    };
    QString name = shown ? name_ : field("name");
    if (name.isEmpty()) {
        const int t = taskCombo_->currentIndex() - 1;
        const std::string task = !shown   ? field("task").toStdString()
                                 : t >= 0 ? tasks_[static_cast<std::size_t>(t)].id
                                          : std::string();
        name = automaticName(shown ? goal_->text() : field("goal"), task);
    }
    if (name.isEmpty()) {
        const bool empty = shown ? shownPlanEmpty() : saved.is_null();
        name = empty ? tr("(new plan)") : tr("(no goal)");
    }
    return tr("%1. %2").arg(index + 1).arg(name);
}

QString PlanPanel::automaticName(const QString& goal, const std::string& taskId) const {
    const QString text = goal.simplified();
    for (const Task& t : tasks_)
        if (t.id == taskId && text == toQString(t.goal).simplified()) return toQString(t.name);
    constexpr int kLongest = 40;
    if (text.size() <= kLongest) return text;
    // Cut after a whole atom: before the last " and " that leaves it short enough.
    const int cut = static_cast<int>(text.left(kLongest).lastIndexOf(QStringLiteral(" and ")));
    return (cut > 0 ? text.left(cut) : text.left(kLongest)) + QStringLiteral(" …");
}

void PlanPanel::renamePlan(const QString& name) {
    if (name.trimmed() == name_) return;
    name_ = name.trimmed();
    emit plansChanged();  // and the list shows the name
}

void PlanPanel::refreshPlanList() {
    if (!planCombo_ || !goal_) return;
    const QSignalBlocker block(planCombo_);
    planCombo_->clear();
    for (int i = 0; i < static_cast<int>(plans_.size()); ++i) planCombo_->addItem(planListText(i));
    planCombo_->setCurrentIndex(shown_);
}

void PlanPanel::selectPlan(int index) {
    if (index < 0 || index >= static_cast<int>(plans_.size()) || isRunning()) return;
    plans_[static_cast<std::size_t>(shown_)] = shownPlanJson();
    shown_ = index;
    showPlan(plans_[static_cast<std::size_t>(index)]);
    refreshPlanList();
}

void PlanPanel::newPlan() {
    if (isRunning()) return;
    plans_[static_cast<std::size_t>(shown_)] = shownPlanJson();
    plans_.emplace_back();
    shown_ = static_cast<int>(plans_.size()) - 1;
    showPlan({});
    refreshPlanList();
}

void PlanPanel::deletePlan() {
    if (isRunning()) return;
    plans_.erase(plans_.begin() + shown_);
    if (plans_.empty()) plans_.emplace_back();
    shown_ = std::min(shown_, static_cast<int>(plans_.size()) - 1);
    showPlan(plans_[static_cast<std::size_t>(shown_)]);
    refreshPlanList();
    emit plansChanged();
}

nlohmann::json PlanPanel::plansJson() const {
    nlohmann::json out = nlohmann::json::array();
    for (int i = 0; i < static_cast<int>(plans_.size()); ++i) {
        nlohmann::json plan = i == shown_ ? shownPlanJson() : plans_[static_cast<std::size_t>(i)];
        if (!plan.is_null()) out.push_back(std::move(plan));
    }
    return out;
}

void PlanPanel::setPlansJson(const nlohmann::json& plans, const std::filesystem::path& file) {
    if (!plans.is_array()) failAt(file, 0, 0, "expected an array", "plans");
    for (std::size_t i = 0; i < plans.size(); ++i)
        readPlan(plans[i], file, "plans[" + std::to_string(i) + "]");
    plans_.assign(plans.begin(), plans.end());
    if (plans_.empty()) plans_.emplace_back();
    shown_ = 0;
    showPlan(plans_.front());
    refreshPlanList();
}

}  // namespace sb
