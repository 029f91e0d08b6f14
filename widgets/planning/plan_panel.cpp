// The Plan dock: goal box, planner, editable step list, Run.
#include "widgets/planning/plan_panel.h"

#include <QAbstractItemView>
#include <QComboBox>
#include <QCompleter>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStringListModel>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QUndoStack>
#include <QVBoxLayout>
#include <cmath>

#include "core/plan/plan_file.h"
#include "core/plan/skill_library.h"
#include "core/util/diagnostic.h"
#include "widgets/planning/goal_edit.h"
#include "widgets/planning/plan_step_model.h"
#include "widgets/planning/plan_task.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

constexpr int kShownStepRows = 8;

// Combos for the action, object and location of a step; a choice is one undoable edit.
class StepDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem&,
                          const QModelIndex& index) const override {
        const auto* model = qobject_cast<const PlanStepModel*>(index.model());
        auto* combo = new QComboBox(parent);
        combo->addItems(model->choices(index.column()));
        connect(combo, &QComboBox::activated, this, [this, combo] {
            auto* self = const_cast<StepDelegate*>(this);
            emit self->commitData(combo);
            emit self->closeEditor(combo);
        });
        return combo;
    }
    void setEditorData(QWidget* editor, const QModelIndex& index) const override {
        static_cast<QComboBox*>(editor)->setCurrentText(index.data(Qt::EditRole).toString());
    }
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override {
        const QString text = static_cast<QComboBox*>(editor)->currentText();
        if (text != index.data(Qt::EditRole).toString()) model->setData(index, text, Qt::EditRole);
    }
};

// The words of the goal language for this kitchen, for completion.
QStringList goalWords(const KitchenScene& scene) {
    QStringList words = {QStringLiteral("at("),      QStringLiteral("in("),
                         QStringLiteral("poured("),  QStringLiteral("empty("),
                         QStringLiteral("holding("), QStringLiteral("hand-empty"),
                         QStringLiteral("not"),      QStringLiteral("every"),
                         QStringLiteral("and"),      QStringLiteral("before")};
    for (const SceneObject& o : scene.objects) words << toQString(o.name);
    for (const Region& r : scene.regions) words << toQString(r.name);
    for (const std::string& p : knownProperties()) words << toQString(p);
    words.removeDuplicates();
    words.sort(Qt::CaseInsensitive);
    return words;
}

StepSummary summaryOf(const StepResult& r) {
    return {r.success, r.reason, r.latent.residual, r.latent.iterations, r.skillId, r.candidate};
}

}  // namespace

PlanPanel::PlanPanel(QWidget* parent)
    : QWidget(parent),
      ownStack_(new QUndoStack(this)),
      steps_(new PlanStepModel(this)),
      task_(new PlanTask(this)) {
    steps_->setUndoStack(ownStack_);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(createGoalBox());
    layout->addWidget(createSteps(), 1);

    connect(task_, &PlanTask::planned, this, &PlanPanel::onPlanned);
    connect(task_, &PlanTask::stepStarted, this, &PlanPanel::onStepStarted);
    connect(task_, &PlanTask::stepFinished, this, &PlanPanel::onStepFinished);
    connect(task_, &PlanTask::ran, this, &PlanPanel::onRan);
    connect(steps_, &PlanStepModel::planChanged, this, [this] {
        problem_->setText(steps_->problem());
        problem_->setVisible(!steps_->problem().isEmpty());
        updateButtons();
        replay_.reset();  // it played other steps
        if (showingPlan_) return;
        ran_ = false;
        planner_ = QStringLiteral("edited");
        emit plansChanged();
    });
    // The list names each plan by its goal.
    connect(goal_, &GoalEdit::textChanged, this, &PlanPanel::refreshPlanList);
    connect(this, &PlanPanel::plansChanged, this, &PlanPanel::refreshPlanList);
    refreshPlanList();
    showStatus(tr("Type a goal or pick a task, then press Plan."));
    try {
        setScene(loadDefaultScene());
    } catch (const InputError& e) {
        showStatus(toQString(e.diagnostic().text()), true);
    }
}

PlanPanel::~PlanPanel() { stopAndWait(); }

QWidget* PlanPanel::createSteps() {
    auto* box = new QWidget(this);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* row = new QHBoxLayout;
    view_ = new QTableView(box);
    view_->setModel(steps_);
    view_->setItemDelegate(new StepDelegate(view_));
    view_->setSelectionBehavior(QAbstractItemView::SelectRows);
    view_->setSelectionMode(QAbstractItemView::SingleSelection);
    view_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::SelectedClicked |
                           QAbstractItemView::EditKeyPressed);
    view_->setDragDropMode(QAbstractItemView::InternalMove);
    view_->setDragDropOverwriteMode(false);
    view_->setDefaultDropAction(Qt::MoveAction);
    view_->verticalHeader()->hide();
    view_->horizontalHeader()->setStretchLastSection(false);
    view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view_->horizontalHeader()->setSectionResizeMode(PlanStepModel::Result, QHeaderView::Stretch);
    view_->setWordWrap(false);
    view_->setToolTip(
        tr("Double-click an action, object or location to change it; drag a row "
           "to reorder"));
    // At least eight steps in view; the dock scrolls when it is smaller than that.
    view_->setMinimumHeight(view_->horizontalHeader()->sizeHint().height() +
                            kShownStepRows * view_->verticalHeader()->defaultSectionSize() +
                            2 * view_->frameWidth());
    row->addWidget(view_, 1);
    connect(view_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &PlanPanel::updateButtons);

    row->addLayout(createStepButtons(box));
    layout->addLayout(row, 1);

    problem_ = new QLabel(box);
    problem_->setStyleSheet(QString::fromLatin1(kPlanErrorStyle));
    problem_->setWordWrap(true);
    problem_->hide();
    layout->addWidget(problem_);
    auto* progressRow = new QHBoxLayout;
    status_ = new QLabel(box);
    status_->setWordWrap(true);
    progress_ = new QProgressBar(box);
    progress_->setMaximumWidth(200);
    progress_->hide();
    progressRow->addWidget(status_, 1);
    progressRow->addWidget(progress_);
    layout->addLayout(progressRow);
    return box;
}

// Add, Remove, Up and Down beside the step table, acting on its current row.
QLayout* PlanPanel::createStepButtons(QWidget* box) {
    add_ = new QPushButton(tr("&Add"), box);
    remove_ = new QPushButton(tr("Re&move"), box);
    up_ = new QPushButton(tr("&Up"), box);
    down_ = new QPushButton(tr("&Down"), box);
    auto* side = new QVBoxLayout;
    for (QPushButton* b : {add_, remove_, up_, down_}) side->addWidget(b);
    side->addStretch(1);
    const auto current = [this] {
        const QModelIndex i = view_->currentIndex();
        return i.isValid() ? i.row() : -1;
    };
    connect(add_, &QPushButton::clicked, this, [this, current] {
        const int r = current();
        steps_->addStep(r < 0 ? steps_->rowCount() : r + 1);
    });
    connect(remove_, &QPushButton::clicked, this,
            [this, current] { steps_->removeStep(current()); });
    connect(up_, &QPushButton::clicked, this, [this, current] {
        const int r = current();
        steps_->moveStep(r, r - 1);
        view_->selectRow(std::max(0, r - 1));
    });
    connect(down_, &QPushButton::clicked, this, [this, current] {
        const int r = current();
        steps_->moveStep(r, r + 1);
        view_->selectRow(std::min(steps_->rowCount() - 1, r + 1));
    });
    return side;
}

void PlanPanel::setScene(const KitchenScene& scene) {
    stopAndWait();
    base_ = scene;
    tasks_.clear();
    try {
        tasks_ = loadTaskSuite(defaultTaskDir(), base_);
    } catch (const InputError& e) {
        emit logMessage(
            LogView::Level::Warning,
            tr("No task suite for this kitchen: %1").arg(toQString(e.diagnostic().text())));
    }
    const QSignalBlocker block(taskCombo_);
    taskCombo_->clear();
    taskCombo_->addItem(tr("(typed goal in the project's kitchen)"));
    for (const Task& t : tasks_) taskCombo_->addItem(toQString(t.name), toQString(t.id));
    variation_->setEnabled(false);
    applyKitchen(base_);
}

void PlanPanel::chooseTask() {
    const int t = taskCombo_->currentIndex() - 1;
    variation_->setEnabled(t >= 0);
    if (t < 0) {
        applyKitchen(base_);
        return;
    }
    const Task& task = tasks_[static_cast<std::size_t>(t)];
    {
        const QSignalBlocker block(variation_);
        variation_->setRange(1, static_cast<int>(task.variations.size()));
    }
    try {
        applyKitchen(variationScene(base_, task, variation_->value() - 1));
    } catch (const InputError& e) {
        showStatus(toQString(e.diagnostic().text()), true);
        return;
    }
    goal_->setText(toQString(task.goal));
}

void PlanPanel::applyKitchen(KitchenScene kitchen) {
    const WorldState start = initialState(kitchen);
    steps_->setKitchen(kitchen, start, std::nullopt);
    static_cast<QStringListModel*>(completer_->model())->setStringList(goalWords(kitchen));
    parseGoalText();
    emit kitchenChanged(steps_->scene(), start);
}

const KitchenScene& PlanPanel::kitchen() const { return steps_->scene(); }

void PlanPanel::setSkillModel(std::shared_ptr<const VqCnmp> model, std::vector<int> codeOfSkill) {
    model_ = std::move(model);
    codeOfSkill_ = std::move(codeOfSkill);
    updateButtons();
}

void PlanPanel::setLabels(std::vector<SkillLabel> labels) {
    labels_ = std::move(labels);
    updateButtons();
}

void PlanPanel::setUndoStack(QUndoStack* stack) { steps_->setUndoStack(stack ? stack : ownStack_); }

void PlanPanel::setLlmProvider(std::optional<ProviderConfig> provider) {
    provider_ = std::move(provider);
    if (!provider_) symbolic_->setChecked(true);
    llm_->setToolTip(provider_ ? tr("Ask %1 for the plan, then check it against the kitchen")
                                     .arg(toQString(provider_->model))
                               : tr("Configure a language model in Tools > Settings first"));
    updateButtons();
}

bool PlanPanel::plan() {
    if (isRunning()) return false;
    if (!goalValue_) {
        showStatus(goal_->text().trimmed().isEmpty() ? tr("Type a goal first.")
                                                     : tr("Fix the goal first."),
                   true);
        return false;
    }
    PlanRequest request;
    request.scene = kitchen();
    request.start = steps_->start();
    request.goal = *goalValue_;
    const int t = taskCombo_->currentIndex() - 1;
    const bool typed = t < 0 || goal_->text() != toQString(tasks_[std::size_t(t)].goal);
    request.instruction =
        typed ? goal_->text().toStdString() : tasks_[static_cast<std::size_t>(t)].instruction;
    if (llm_->isChecked() && provider_) request.llm = provider_;
    planner_ = request.llm ? QStringLiteral("llm") : QStringLiteral("symbolic");
    updateButtons();
    showStatus(request.llm ? tr("Asking %1 …").arg(toQString(provider_->model))
                           : tr("Searching for a plan with the fewest side effects …"));
    task_->plan(std::move(request));
    return true;
}

void PlanPanel::onPlanned(const PlanOutcome& outcome) {
    updateButtons();
    if (!outcome.error.isEmpty()) {
        showStatus(tr("Planning failed: %1").arg(outcome.error), true);
        emit logMessage(LogView::Level::Error, tr("Planning failed: %1").arg(outcome.error));
        return;
    }
    if (outcome.stopped) {
        showStatus(tr("Planning cancelled."));
        return;
    }
    const QString planner = planner_;
    if (!outcome.plan.empty() || outcome.found)
        steps_->edit(outcome.plan, tr("Plan %1").arg(goal_->text()));
    planner_ = planner;  // the edit above marks the steps as planned, not hand-edited
    if (outcome.found && !outcome.sideEffects.isEmpty()) {
        // Said before Run: what else in the kitchen the plan changes.
        showStatus(tr("%n step(s) planned; the plan also changes what the goal did not ask "
                      "for: %1. Press Run to execute them.",
                      nullptr, static_cast<int>(outcome.plan.size()))
                       .arg(outcome.sideEffects.join(QStringLiteral("; "))));
    } else if (outcome.found) {
        showStatus(tr("%n step(s) planned, with no side effects. Press Run to execute them.",
                      nullptr, static_cast<int>(outcome.plan.size())));
    } else {
        showStatus(tr("No valid plan: %1").arg(outcome.reason), true);
    }
    QString effects;
    for (const QString& e : outcome.sideEffects) effects += tr("side effect: %1").arg(e) + '\n';
    emit logMessage(outcome.found ? LogView::Level::Info : LogView::Level::Warning,
                    toQString(planText(kitchen(), outcome.plan)) + effects + outcome.reason);
}

QString PlanPanel::runBlocker() const {
    if (isRunning()) return tr("Busy");
    if (steps_->plan().empty()) return tr("Plan first: there are no steps to run");
    if (steps_->invalidRow() >= 0) return tr("Fix step %1 first").arg(steps_->invalidRow() + 1);
    if (!model_) return tr("Train the skills first: there is no skill model");
    const SkillLibrary library(kitchen(), *model_, labels_, codeOfSkill_);
    if (library.skills().empty()) return tr("Label the skills first: no skill has a label yet");
    const std::string missing = library.missingSkill(kitchen(), steps_->plan());
    if (!missing.empty()) return toQString(missing);
    return {};
}

void PlanPanel::updateButtons() {
    const bool busy = isRunning();
    const QString blocker = runBlocker();
    run_->setEnabled(blocker.isEmpty());
    run_->setToolTip(blocker.isEmpty() ? tr("Execute the steps with the labeled skills") : blocker);
    plan_->setEnabled(!busy && goalValue_.has_value());
    plan_->setToolTip(goalValue_ ? tr("Find the steps that reach the goal")
                                 : tr("Type a goal the parser accepts first"));
    llm_->setEnabled(!busy && provider_.has_value());
    cancel_->setEnabled(busy);
    const bool edit = !busy;
    view_->setEnabled(edit);
    const bool selected = view_->currentIndex().isValid();
    add_->setEnabled(edit && !kitchen().objects.empty());
    remove_->setEnabled(edit && selected);
    up_->setEnabled(edit && selected && view_->currentIndex().row() > 0);
    down_->setEnabled(edit && selected && view_->currentIndex().row() + 1 < steps_->rowCount());
    taskCombo_->setEnabled(!busy);
    variation_->setEnabled(!busy && taskCombo_->currentIndex() > 0);
    goal_->setEnabled(!busy);
    planCombo_->setEnabled(!busy);
    newPlan_->setEnabled(!busy);
    renamePlan_->setEnabled(!busy && !shownPlanEmpty());
    deletePlan_->setEnabled(!busy && (plans_.size() > 1 || !shownPlanEmpty()));
}

bool PlanPanel::run() {
    if (!runBlocker().isEmpty()) return false;
    RunRequest request;
    request.scene = kitchen();
    request.start = steps_->start();
    if (goalValue_) request.goal = *goalValue_;
    request.plan = steps_->plan();
    request.model = model_;
    request.labels = labels_;
    request.codeOfSkill = codeOfSkill_;
    request.robot = robot_;
    steps_->setPlan(steps_->plan());  // drops the last run's results
    updateButtons();
    progress_->setRange(0, static_cast<int>(request.plan.size()));
    progress_->setValue(0);
    progress_->show();
    task_->run(std::move(request));
    return true;
}

void PlanPanel::onStepStarted(int index, int total, double secondsLeft) {
    progress_->setValue(index);
    QString text = tr("Running step %1 of %2 …").arg(index + 1).arg(total);
    if (secondsLeft >= 0) text += ' ' + tr("about %1 s left").arg(std::ceil(secondsLeft));
    showStatus(text);
}

void PlanPanel::onStepFinished(const StepResult& result) {
    steps_->setResult(result.index, summaryOf(result));
    progress_->setValue(result.index + 1);
}

void PlanPanel::onRan(const RunOutcome& outcome) {
    updateButtons();
    progress_->hide();
    if (!outcome.error.isEmpty()) {
        showStatus(tr("Run failed: %1").arg(outcome.error), true);
        emit logMessage(LogView::Level::Error, tr("Run failed: %1").arg(outcome.error));
        return;
    }
    const PlanRun& run = outcome.run;
    ran_ = !run.stopped;
    runSuccess_ = run.success;
    runFailure_ = toQString(run.failure);
    if (run.stopped) {
        showStatus(tr("Run cancelled before step %1.").arg(run.steps.size() + 1));
    } else if (run.success) {
        showStatus(tr("✓ Done: every step ran and the goal holds."));
    } else {
        showStatus(tr("✗ %1").arg(runFailure_), true);
    }
    emit logMessage(run.success ? LogView::Level::Info : LogView::Level::Warning,
                    toQString(planRunText(run)));
    replay_ = outcome.replay;
    if (replay_) emit replayReady(replay_);
    emit plansChanged();
}

void PlanPanel::showReplayTime(const KitchenReplay* shown, double t) {
    const int step = replay_ && shown == replay_.get() ? replay_->segmentAt(t) : -1;
    steps_->setPlayedRow(step);
    if (steps_->playedRow() >= 0) view_->scrollTo(steps_->index(step, 0));
}

void PlanPanel::cancel() {
    if (!isRunning()) return;
    task_->requestStop();
    showStatus(tr("Stopping …"));
}

void PlanPanel::stopAndWait() {
    task_->stopAndWait();
    updateButtons();
}

bool PlanPanel::isRunning() const { return task_->isRunning(); }

void PlanPanel::showStatus(const QString& text, bool error) {
    status_->setText(text);
    status_->setStyleSheet(error ? QString::fromLatin1(kPlanErrorStyle) : QString());
}

QString PlanPanel::statusText() const { return status_->text(); }

}  // namespace sb
