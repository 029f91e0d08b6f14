// The Plan panel: a typed goal with a parse error shown inline, the symbolic planner's
// two steps, undoable edits re-validated (an invalid step marked with its reason), Run disabled
// until skills are labeled, then Run on a trained model marking both steps done and handing a
// replay to the 3D view, and the plan saved to JSON and restored; then a project's several
// plans: switching, a new plan, deleting, a broken entry named. Runs under xvfb-run; with
// SKILLBENCH_SHOTS=<dir> it also saves screenshots of the panel there.
#include <QApplication>
#include <QComboBox>
#include <QCompleter>
#include <QDir>
#include <QFont>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <memory>

#include "core/data/importer.h"
#include "core/model/trainer.h"
#include "core/plan/plan_file.h"
#include "core/sim/demonstrator.h"
#include "core/util/diagnostic.h"
#include "tests/support/temp_dir.h"
#include "widgets/planning/goal_edit.h"
#include "widgets/planning/plan_panel.h"
#include "widgets/planning/plan_step_model.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"

namespace {

constexpr int kTimeoutMs = 60000;

// A model of the ten kitchen skills (the default size: a latent of 16 learns a decoder that
// ignores time), trained with code k = skill k of kitchenSkills (as the
// self-supervised retraining assigns demos to codes), and the labels naming them.
std::shared_ptr<const sb::VqCnmp> trainKitchenSkills(const sb::KitchenScene& scene,
                                                     std::vector<sb::SkillLabel>& labels) {
    const std::vector<sb::SkillSpec> skills = sb::kitchenSkills(scene);
    sb::DemoOptions demo;
    demo.samples = 100;
    demo.rate = 10.0;
    constexpr int kPerSkill = 4;
    const std::vector<sb::GeneratedDemo> demos =
        sb::generateDemos(scene, skills, kPerSkill, 5, demo);
    sb::test::TempDir dir;
    const std::vector<std::string> stems = sb::writeDemoDataset(dir.path() / "demos", scene, demos, 5);
    const sb::Dataset data = sb::importDataset(dir.path() / "demos").dataset;
    sb::TrainConfig train;
    train.iterations = 6000;
    for (const sb::Demonstration& d : data.demos) {
        const auto it = std::find(stems.begin(), stems.end(), d.id);
        train.assignment.push_back(static_cast<int>(it - stems.begin()) / kPerSkill);
    }
    sb::ModelConfig config;
    config.codes = static_cast<int>(skills.size());
    sb::usePlanningModel(config, train);
    for (int k = 0; k < config.codes; ++k) {
        sb::SkillLabel label;
        label.skillId = k;
        label.text = sb::skillLabel(scene, skills[static_cast<std::size_t>(k)]);
        labels.push_back(label);
    }
    return std::make_shared<const sb::VqCnmp>(sb::train(data, config, train, 1).model);
}

// The default kitchen without the lemon, the tomato standing at the middle of the area its
// pick was demonstrated in: the panel's flow is under test here, not how far a model trained
// in seconds reaches beyond its demonstrations (that is core/plan's and `eval`'s business).
sb::KitchenScene tomatoInTheMiddle() {
    sb::KitchenScene scene = sb::loadDefaultScene();
    const int lemon = scene.findObject("lemon");
    scene.objects.erase(scene.objects.begin() + lemon);
    scene.initial.erase(scene.initial.begin() + lemon);
    for (sb::Placement& p : scene.initial) {
        if (p.object > lemon) --p.object;
    }
    const sb::Region& r =
        scene.regions[static_cast<std::size_t>(scene.findRegion("left of stove"))];
    sb::Placement& tomato = scene.initial[static_cast<std::size_t>(scene.findObject("tomato"))];
    tomato.pose.position.head<2>() = r.demoCenter;
    return scene;
}

QString cell(const sb::PlanStepModel& model, int row, int column) {
    return model.data(model.index(row, column), Qt::DisplayRole).toString();
}

void shoot(QWidget& widget, const char* name) {
    const QString dir = qEnvironmentVariable("SKILLBENCH_SHOTS");
    if (dir.isEmpty()) return;
    QDir().mkpath(dir);
    QTest::qWait(50);
    widget.grab().save(dir + '/' + QString::fromLatin1(name) + ".png");
}

// The text of the InputError setPlansJson throws for `plans`; empty when it takes them.
QString restoreError(sb::PlanPanel& panel, const nlohmann::json& plans) {
    try {
        panel.setPlansJson(plans, "p.sbproj");
    } catch (const sb::InputError& e) {
        return QString::fromStdString(e.diagnostic().text());
    }
    return {};
}

}  // namespace

class PlanPanelTest : public QObject {
    Q_OBJECT

private slots:
    void goalErrorsShowInline();
    void planEditUndoRun();
    void sideEffectsAreSaidBeforeRun();
    void severalPlansInTheProject();
};

void PlanPanelTest::goalErrorsShowInline() {
    sb::PlanPanel panel;
    panel.resize(900, 420);
    panel.show();
    QTest::keyClicks(panel.goalEdit(), "in(tomato, pan)");
    QVERIFY(panel.goalError()->isVisible());
    QVERIFY2(panel.goalError()->text().startsWith("Column 12:"),
             qPrintable(panel.goalError()->text()));
    QVERIFY(panel.goalError()->text().contains("pan"));
    QVERIFY(!panel.planButton()->isEnabled());
    shoot(panel, "plan-goal-error");
    // A goal over several lines: the error names the line and the column in it.
    panel.goalEdit()->setText("in(tomato, pot) and\nin(salt, pan)");
    QVERIFY2(panel.goalError()->text().startsWith("Line 2, column 10:"),
             qPrintable(panel.goalError()->text()));
    // Shift+Enter starts a new line; Enter plans.
    panel.goalEdit()->setText("in(tomato, pot)");
    QTest::keyClick(panel.goalEdit(), Qt::Key_Return, Qt::ShiftModifier);
    QTest::keyClicks(panel.goalEdit(), "and in(potato, pot)");
    QCOMPARE(panel.goalEdit()->text(), QString("in(tomato, pot)\nand in(potato, pot)"));
    QVERIFY(panel.goalError()->isHidden());
    QTest::keyClick(panel.goalEdit(), Qt::Key_Return);
    QVERIFY(panel.isRunning() || panel.statusText().contains("planned"));
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), kTimeoutMs);
    QVERIFY2(panel.stepModel()->rowCount() >= 4, qPrintable(panel.statusText()));

    // Completion: the tail of a location name being typed.
    panel.goalEdit()->clear();
    QTest::keyClicks(panel.goalEdit(), "at(salt, right cu");
    QCOMPARE(panel.completer()->completionPrefix(), QString("right cu"));
    QCOMPARE(panel.completer()->currentCompletion(), QString("right cupboard"));
    shoot(panel, "plan-goal-completion");
    panel.completer()->popup()->hide();
    QTest::keyClicks(panel.goalEdit(), "pboard)");
    QVERIFY(!panel.goalError()->isVisible());
    QVERIFY(panel.planButton()->isEnabled());
}

void PlanPanelTest::planEditUndoRun() {
    QUndoStack stack;
    sb::PlanPanel panel;
    panel.setUndoStack(&stack);
    panel.setScene(tomatoInTheMiddle());
    panel.resize(900, 420);
    panel.show();
    sb::PlanStepModel& steps = *panel.stepModel();

    panel.goalEdit()->setText("in(tomato, pot)");
    QVERIFY(panel.goalError()->isHidden());
    QSignalSpy planned(&panel, &sb::PlanPanel::plansChanged);
    QVERIFY(panel.plan());
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), kTimeoutMs);
    QCOMPARE(steps.rowCount(), 2);
    QCOMPARE(cell(steps, 0, sb::PlanStepModel::Action), QString("pick"));
    QCOMPARE(cell(steps, 0, sb::PlanStepModel::Object), QString("tomato"));
    QCOMPARE(cell(steps, 0, sb::PlanStepModel::Location), QString("left of stove"));
    QCOMPARE(cell(steps, 1, sb::PlanStepModel::Action), QString("place"));
    QCOMPARE(cell(steps, 1, sb::PlanStepModel::Location), QString("pot"));
    QCOMPARE(steps.invalidRow(), -1);
    QVERIFY(!planned.isEmpty());
    QVERIFY2(panel.statusText().contains("with no side effects"), qPrintable(panel.statusText()));

    // No model, no labels: Run says why it is disabled.
    QVERIFY(!panel.runButton()->isEnabled());
    QVERIFY2(panel.runButton()->toolTip().contains("skill"),
             qPrintable(panel.runButton()->toolTip()));
    shoot(panel, "plan-planned");

    // An edit that breaks the plan: salt is not left of the stove. Marked, then undone.
    const int before = stack.count();
    QVERIFY(steps.setData(steps.index(0, sb::PlanStepModel::Object), "salt", Qt::EditRole));
    QCOMPARE(stack.count(), before + 1);
    QCOMPARE(steps.invalidRow(), 0);
    QVERIFY2(steps.problem().contains("salt"), qPrintable(steps.problem()));
    QVERIFY(panel.problemLabel()->isVisible());
    QVERIFY(steps.data(steps.index(0, 1), Qt::BackgroundRole).isValid());
    shoot(panel, "plan-invalid-edit");
    stack.undo();
    QCOMPARE(cell(steps, 0, sb::PlanStepModel::Object), QString("tomato"));
    QCOMPARE(steps.invalidRow(), -1);
    QVERIFY(panel.problemLabel()->isHidden());

    // Reordering puts the place first: invalid, and undoable.
    steps.moveStep(1, 0);
    QCOMPARE(cell(steps, 0, sb::PlanStepModel::Action), QString("place"));
    QCOMPARE(steps.invalidRow(), 0);
    stack.undo();
    QCOMPARE(cell(steps, 0, sb::PlanStepModel::Action), QString("pick"));
    // Switching a step to pour takes it to the pot, the only place one can pour into.
    QVERIFY(steps.setData(steps.index(1, sb::PlanStepModel::Action), "pour", Qt::EditRole));
    QCOMPARE(cell(steps, 1, sb::PlanStepModel::Location), QString("pot"));
    QCOMPARE(steps.invalidRow(), 1);  // a tomato cannot be poured
    stack.undo();
    QCOMPARE(steps.invalidRow(), -1);

    std::vector<sb::SkillLabel> labels;
    const auto model = trainKitchenSkills(panel.kitchen(), labels);
    panel.setSkillModel(model);
    QVERIFY(!panel.runButton()->isEnabled());
    QVERIFY2(panel.runButton()->toolTip().contains("Label the skills first"),
             qPrintable(panel.runButton()->toolTip()));
    panel.setLabels(labels);
    QVERIFY2(panel.runButton()->isEnabled(), qPrintable(panel.runButton()->toolTip()));

    std::shared_ptr<const sb::KitchenReplay> replay;
    connect(&panel, &sb::PlanPanel::replayReady, this,
            [&](std::shared_ptr<const sb::KitchenReplay> r) { replay = std::move(r); });
    QVERIFY(panel.run());
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), kTimeoutMs);
    shoot(panel, "plan-ran");
    QVERIFY2(cell(steps, 0, sb::PlanStepModel::Result).startsWith("✓"),
             qPrintable(cell(steps, 0, sb::PlanStepModel::Result) + " / " + panel.statusText()));
    QVERIFY2(cell(steps, 1, sb::PlanStepModel::Result).startsWith("✓"),
             qPrintable(cell(steps, 1, sb::PlanStepModel::Result) + " / " + panel.statusText()));
    QVERIFY(cell(steps, 0, sb::PlanStepModel::Residual).endsWith(" cm"));
    QCOMPARE(steps.results().size(), std::size_t(2));
    for (const sb::StepSummary& s : steps.results()) QVERIFY(s.residual <= 0.02);
    QVERIFY(panel.statusText().startsWith("✓"));
    QVERIFY(replay);
    QVERIFY(replay->samples() > 100);  // both steps, one after the other
    QVERIFY(replay->duration() > 0);

    // The replay and the step list are one: the timeline carries a mark per step, and the step
    // being played is highlighted, until another replay takes the view.
    sb::RobotViewPanel view;
    view.setReplay(replay);
    const std::vector<double> marks = view.timeline()->marks();
    QCOMPARE(marks.size(), std::size_t(2));
    QCOMPARE(marks[0], 0.0);
    QVERIFY(marks[1] > 0.2 && marks[1] < 0.8);
    panel.showReplayTime(replay.get(), 0.0);
    QCOMPARE(steps.playedRow(), 0);
    panel.showReplayTime(replay.get(), marks[1] + 0.02);
    QCOMPARE(steps.playedRow(), 1);
    QVERIFY(steps.data(steps.index(1, 0), Qt::BackgroundRole).isValid());
    QVERIFY(steps.data(steps.index(1, 0), Qt::FontRole).value<QFont>().bold());
    QVERIFY(!steps.data(steps.index(0, 0), Qt::BackgroundRole).isValid());
    shoot(panel, "plan-replay-step-2");
    panel.showReplayTime(nullptr, 0.5);
    QCOMPARE(steps.playedRow(), -1);

    // Saved and restored with the last run's results.
    const nlohmann::json saved = panel.plansJson();
    QCOMPARE(saved.size(), std::size_t(1));
    QCOMPARE(saved[0]["lastRun"]["success"].get<bool>(), true);
    sb::PlanPanel reopened;
    reopened.setPlansJson(saved, "p.sbproj");
    QCOMPARE(reopened.goalEdit()->text(), QString("in(tomato, pot)"));
    QCOMPARE(reopened.stepModel()->plan(), steps.plan());
    QVERIFY(cell(*reopened.stepModel(), 1, sb::PlanStepModel::Result).startsWith("✓"));
    QVERIFY(reopened.plansJson() == saved);
    // The status tells of the plan shown: the reopened run, then a new empty plan.
    QVERIFY2(reopened.statusText().startsWith("✓"), qPrintable(reopened.statusText()));
    reopened.newPlan();
    QVERIFY2(!reopened.statusText().contains("Done"), qPrintable(reopened.statusText()));
    reopened.deletePlan();

    nlohmann::json bad = saved;
    bad[0]["steps"][0]["object"] = "banana";
    QVERIFY(restoreError(reopened, bad).contains("plans[0].steps[0].object"));
    QCOMPARE(reopened.stepModel()->plan(), steps.plan());
}

// In the full default kitchen the oil bottle can reach the right cupboard only if two objects go
// into the pot (no other place is free): the status says so before Run.
void PlanPanelTest::sideEffectsAreSaidBeforeRun() {
    sb::PlanPanel panel;
    panel.setScene(sb::loadDefaultScene());
    panel.resize(900, 420);
    panel.show();
    panel.goalEdit()->setText("at(oil bottle, right cupboard)");
    QVERIFY(panel.plan());
    QTRY_VERIFY_WITH_TIMEOUT(!panel.isRunning(), kTimeoutMs);
    const QString status = panel.statusText();
    QVERIFY2(status.contains("the plan also changes what the goal did not ask for"),
             qPrintable(status));
    QVERIFY2(status.contains("put into the pot"), qPrintable(status));
    shoot(panel, "plan-side-effects");
}

void PlanPanelTest::severalPlansInTheProject() {
    // Two saved plans: a typed goal in the project's kitchen that ran, and a suite task's
    // kitchen 4 never run.
    const sb::KitchenScene kitchen = sb::loadDefaultScene();
    auto step = [&](const char* label, const char* object) {
        return sb::PlanStep{*sb::parseSkillLabel(kitchen, label), kitchen.findObject(object)};
    };
    sb::PlanRecord typed;
    typed.goal = "holding(salt)";
    typed.planner = "symbolic";
    typed.steps = {step("pick(right cupboard)", "salt")};
    typed.ran = true;
    typed.success = true;
    typed.results = {{true, "", 0.004, 17, 2, 3}};
    sb::PlanRecord task;
    task.source = {"09_tomato_into_pot", 3};
    task.goal = "in(tomato, pot)";
    task.planner = "edited";
    task.steps = {step("pick(left of stove)", "tomato"), step("place(pot)", "tomato")};
    const nlohmann::json plans = {sb::planToJson(kitchen, typed), sb::planToJson(kitchen, task)};

    sb::PlanPanel panel;
    panel.resize(900, 420);
    panel.show();
    QCOMPARE(panel.planCombo()->count(), 1);
    QCOMPARE(panel.planCombo()->itemText(0), QString("1. (new plan)"));
    panel.setPlansJson(plans, "p.sbproj");
    QCOMPARE(panel.planCombo()->count(), 2);
    QCOMPARE(panel.planCombo()->itemText(0), QString("1. holding(salt)"));
    // A plan of a task is named after the task.
    QCOMPARE(panel.planCombo()->itemText(1), QString("2. Place a tomato into the pot"));
    QCOMPARE(panel.goalEdit()->text(), QString("holding(salt)"));
    QVERIFY(cell(*panel.stepModel(), 0, sb::PlanStepModel::Result).contains("candidate plan 4"));
    const nlohmann::json saved = panel.plansJson();
    QCOMPARE(saved.size(), std::size_t(2));
    QCOMPARE(saved[0]["lastRun"]["steps"][0]["candidate"].get<int>(), 3);

    // Switching shows the other plan in its own kitchen and keeps the first as it was.
    QSignalSpy changed(&panel, &sb::PlanPanel::plansChanged);
    panel.selectPlan(1);
    QCOMPARE(panel.goalEdit()->text(), QString("in(tomato, pot)"));
    QCOMPARE(panel.taskCombo()->currentData().toString(), QString("09_tomato_into_pot"));
    QCOMPARE(panel.variationSpin()->value(), 4);
    QCOMPARE(panel.stepModel()->plan(), task.steps);
    shoot(panel, "plan-list");
    panel.selectPlan(0);
    QCOMPARE(panel.stepModel()->plan(), typed.steps);
    QVERIFY(panel.plansJson() == saved);
    QCOMPARE(changed.count(), 0);  // showing a plan is not an edit

    // A new plan is left out until it has a goal or steps; Delete removes the shown one.
    panel.newPlan();
    QCOMPARE(panel.planCombo()->count(), 3);
    QCOMPARE(panel.planCombo()->currentText(), QString("3. (new plan)"));
    QVERIFY(panel.deletePlanButton()->isEnabled());  // three in the list
    QVERIFY(panel.goalEdit()->text().isEmpty());
    QCOMPARE(panel.plansJson().size(), std::size_t(2));
    QTest::keyClicks(panel.goalEdit(), "holding(milk)");
    QCOMPARE(panel.planCombo()->currentText(), QString("3. holding(milk)"));
    QCOMPARE(panel.plansJson().size(), std::size_t(3));
    QVERIFY(changed.count() > 0);  // typing a goal is an edit
    changed.clear();
    panel.deletePlan();
    QCOMPARE(changed.count(), 1);
    QCOMPARE(panel.planCombo()->count(), 2);
    QCOMPARE(panel.goalEdit()->text(), QString("in(tomato, pot)"));
    QVERIFY(panel.plansJson() == saved);

    // A broken entry is named, and nothing changes.
    nlohmann::json bad = saved;
    bad[1]["steps"][0]["object"] = "banana";
    QVERIFY(restoreError(panel, bad).contains("plans[1].steps[0].object"));
    QCOMPARE(panel.planCombo()->count(), 2);
    QVERIFY(panel.plansJson() == saved);

    // Names: a long goal is named by its first atoms; a name of the user's is kept in the
    // project, and an empty one brings the automatic name back.
    panel.newPlan();
    QVERIFY(!panel.renamePlanButton()->isEnabled());  // nothing to name yet
    panel.goalEdit()->setText("in(tomato, pot) and in(salt, pot) and in(milk, pot)");
    QCOMPARE(panel.planCombo()->currentText(), QString("3. in(tomato, pot) and in(salt, pot) …"));
    QVERIFY(panel.renamePlanButton()->isEnabled());
    panel.renamePlan("  Stew ");
    QCOMPARE(panel.planCombo()->currentText(), QString("3. Stew"));
    QCOMPARE(panel.plansJson()[2]["name"].get<std::string>(), "Stew");
    panel.selectPlan(0);
    QCOMPARE(panel.planCombo()->itemText(2), QString("3. Stew"));
    panel.selectPlan(2);
    panel.renamePlan("");
    QVERIFY(!panel.plansJson()[2].contains("name"));
    QCOMPARE(panel.planCombo()->currentText(), QString("3. in(tomato, pot) and in(salt, pot) …"));
    shoot(panel, "plan-names");
    panel.deletePlan();

    // Nothing to delete in an empty list.
    panel.setPlansJson(nlohmann::json::array(), "p.sbproj");
    QCOMPARE(panel.planCombo()->count(), 1);
    QVERIFY(!panel.deletePlanButton()->isEnabled());
}

QTEST_MAIN(PlanPanelTest)
#include "plan_panel_test.moc"
