// The Plan panel (issue #8): a typed goal with a parse error shown inline, the symbolic planner's
// two steps, undoable edits re-validated (an invalid step marked with its reason), Run disabled
// until skills are labeled, then Run on a trained model marking both steps done and handing a
// replay to the 3D view, and the plan saved to JSON and restored. Runs under xvfb-run; with
// SKILLBENCH_SHOTS=<dir> it also saves screenshots of the panel there.
#include <QApplication>
#include <QCompleter>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <memory>

#include "core/data/importer.h"
#include "core/model/trainer.h"
#include "core/sim/demonstrator.h"
#include "tests/support/temp_dir.h"
#include "widgets/plan_panel.h"
#include "widgets/plan_step_model.h"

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
    const std::vector<std::string> stems = sb::writeDemoDataset(dir.path() / "demos", demos, 5);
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

}  // namespace

class PlanPanelTest : public QObject {
    Q_OBJECT

private slots:
    void goalErrorsShowInline();
    void planEditUndoRun();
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

    // Saved and restored with the last run's results.
    const nlohmann::json saved = panel.plansJson();
    QCOMPARE(saved.size(), std::size_t(1));
    QCOMPARE(saved[0]["lastRun"]["success"].get<bool>(), true);
    sb::PlanPanel reopened;
    QCOMPARE(reopened.setPlansJson(saved, "p.sbproj"), QString());
    QCOMPARE(reopened.goalEdit()->text(), QString("in(tomato, pot)"));
    QCOMPARE(reopened.stepModel()->plan(), steps.plan());
    QVERIFY(cell(*reopened.stepModel(), 1, sb::PlanStepModel::Result).startsWith("✓"));
    QVERIFY(reopened.plansJson() == saved);

    nlohmann::json bad = saved;
    bad[0]["steps"][0]["object"] = "banana";
    QVERIFY(reopened.setPlansJson(bad, "p.sbproj").contains("plans[0].steps[0].object"));
    QCOMPARE(reopened.stepModel()->plan(), steps.plan());
}

QTEST_MAIN(PlanPanelTest)
#include "plan_panel_test.moc"
