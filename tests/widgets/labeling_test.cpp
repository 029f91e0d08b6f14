// Hand labeling in the Skills dock: number keys for the schema entries, Enter to the
// next unlabeled skill, edits through the model and the combo editor, undo/redo, labels saved in
// the project and restored on open, and the JSON export (the schema itself:
// tests/core/project/label_schema_test.cpp). Runs under xvfb-run.
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/sim/demonstrator.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/log_view.h"
#include "widgets/shell/main_window.h"
#include "widgets/data/data_controller.h"
#include "widgets/shell/project_session.h"
#include "widgets/training/training_controller.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"
#include "tests/widgets/gui_test_setup.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/training/training_panel.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kTimeoutMs = 60000;

bool openAndWait(sb::MainWindow& window, const QString& file) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    return window.session()->openProject(file) && spy.wait(kTimeoutMs) && spy.first().first().toBool();
}

json readJson(const QString& file) {
    std::ifstream in(file.toStdString());
    return json::parse(in);
}

QString labelText(const sb::SkillTableModel& model, int row) {
    const auto label = model.label(row);
    return label ? QString::fromStdString(label->text) : QString();
}

}  // namespace

class LabelingTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void labelsUndoSaveReopenExport();

private:
    QTemporaryDir temp_;
    QString project_;
};

void LabelingTest::initTestCase() {
    QVERIFY(temp_.isValid());
    sb::test::setUpTestApplication(temp_.filePath("settings"));
    qputenv("USER", "labeler");

    // Skills for the dock: a tiny discovery (one size, one seed) of 10 skills x 2 demos.
    const QString data = temp_.filePath("kitchen");
    sb::writeKitchenDataset(data.toStdString(), 2, 1);
    project_ = temp_.filePath("labels.sbproj");
    sb::MainWindow window;
    QSignalSpy imported(window.data(), &sb::DataController::importFinished);
    window.data()->importPath(data);
    QVERIFY(imported.wait(kTimeoutMs));
    QVERIFY(window.session()->saveProjectTo(project_));
    sb::TrainingPanel* panel = window.training()->panel();
    panel->sizesEdit()->setText("3");
    panel->seedsSpin()->setValue(1);
    panel->iterationsSpin()->setValue(300);
    panel->latentSpin()->setValue(16);
    panel->jobsSpin()->setValue(1);
    QVERIFY(panel->start());
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning(), kTimeoutMs);
    QVERIFY(window.skills()->panel()->model()->rowCount() >= 2);
    QVERIFY(window.session()->saveProjectTo(project_));
}

void LabelingTest::labelsUndoSaveReopenExport() {
    sb::MainWindow window;
    sb::test::quietPrompts(window);
    window.resize(1500, 950);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // Xvfb has no window manager to activate the window, and shortcuts need an active one.
    QApplication::setActiveWindow(&window);
    QTRY_COMPARE(QApplication::activeWindow(), &window);
    QVERIFY(openAndWait(window, project_));
    sb::SkillsPanel* skills = window.skills()->panel();
    sb::SkillTableModel* model = skills->model();
    QUndoStack* stack = window.undoStack();
    const std::vector<std::string>& schema = model->schema();
    QVERIFY(model->rowCount() >= 2);
    QVERIFY(!window.session()->isModified());
    QVERIFY(skills->legendText().contains("pour(pot)"));

    // Number key 1 labels the selected skill with the first schema entry.
    QTableView* table = skills->table();
    table->setFocus();
    skills->selectSkill(0);
    QTest::keyClick(table, Qt::Key_1);
    QCOMPARE(labelText(*model, 0), QString::fromStdString(schema[0]));
    QCOMPARE(model->index(0, sb::SkillTableModel::kSourceColumn).data().toString(), "human");
    const QString tip =
        model->index(0, sb::SkillTableModel::kSourceColumn).data(Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains("labeler"), qPrintable(tip));
    QCOMPARE(model->label(0)->action, std::string("pick"));
    QCOMPARE(model->label(0)->members, model->skills()[0].members);
    QVERIFY(window.session()->isModified());
    QCOMPARE(stack->count(), 1);
    // The key moved on to the next unlabeled skill (on by default, Settings turns it off).
    QCOMPARE(skills->selectedSkill(), 1);
    sb::setMoveOnAfterLabelSetting(false);
    QTest::keyClick(table, Qt::Key_2);
    QCOMPARE(skills->selectedSkill(), 1);
    QCOMPARE(labelText(*model, 1), QString::fromStdString(schema[1]));
    sb::setMoveOnAfterLabelSetting(true);
    stack->undo();
    QVERIFY(!model->label(1));

    // Enter moves to the next unlabeled skill; free text through the model.
    skills->selectSkill(0);
    QTest::keyClick(table, Qt::Key_Return);
    QCOMPARE(skills->selectedSkill(), 1);
    const QModelIndex second = model->index(1, sb::SkillTableModel::kLabelColumn);
    QVERIFY(model->setData(second, "wipe the table"));
    QCOMPARE(labelText(*model, 1), "wipe the table");
    QVERIFY(model->label(1)->action.empty());

    // The combo editor offers the schema and replaces the label.
    table->edit(second);
    auto* combo = table->findChild<QComboBox*>("labelEditor");
    QVERIFY(combo);
    QCOMPARE(combo->count(), static_cast<int>(schema.size()));
    QCOMPARE(combo->currentText(), "wipe the table");
    combo->setCurrentIndex(9);
    QTest::keyClick(combo, Qt::Key_Return);
    QTRY_VERIFY(!table->findChild<QComboBox*>("labelEditor"));
    QCOMPARE(labelText(*model, 1), "pour(pot)");
    QCOMPARE(stack->count(), 3);

    // Ctrl+Z undoes the replacement, Ctrl+Shift+Z redoes it, the Undo action undoes it again.
    table->setFocus();
    QTest::keyClick(table, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(labelText(*model, 1), "wipe the table");
    QTest::keyClick(table, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(labelText(*model, 1), "pour(pot)");
    auto* undo = window.findChild<QAction*>("undoAction");
    QVERIFY(undo);
    QCOMPARE(undo->shortcut(), QKeySequence("Ctrl+Z"));
    QCOMPARE(window.findChild<QAction*>("redoAction")->shortcut(), QKeySequence("Ctrl+Shift+Z"));
    QVERIFY(undo->text().contains("pour(pot)"));
    undo->trigger();
    QCOMPARE(labelText(*model, 1), "wipe the table");

    // Clearing is an edit too (Delete); undo brings the label back. The redo of the
    // replacement is gone: a new edit was made after the undo.
    skills->selectSkill(0);
    QTest::keyClick(table, Qt::Key_Delete);
    QVERIFY(!model->label(0));
    stack->undo();
    QCOMPARE(labelText(*model, 0), QString::fromStdString(schema[0]));
    stack->redo();
    QVERIFY(!model->label(0));
    stack->undo();
    QCOMPARE(labelText(*model, 0), QString::fromStdString(schema[0]));
    QCOMPARE(window.session()->project().labels.size(), size_t(2));

    const QString shotDir = qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR", temp_.path());
    auto* dock = window.findChild<QDockWidget*>("skillsDock");
    QVERIFY(dock);
    QVERIFY(dock->grab().save(QDir(shotDir).filePath("skills_labeled.png")));
    QVERIFY(window.grab().save(QDir(shotDir).filePath("window_labeled.png")));

    // Saved, then reopened in a new window: the labels come back, unmodified, nothing to undo.
    QVERIFY(window.session()->saveProjectTo(project_));
    const json saved = readJson(project_)["labels"];
    QCOMPARE(saved.size(), size_t(2));
    QCOMPARE(saved[0]["author"].get<std::string>(), std::string("labeler"));
    QCOMPARE(saved[0]["discovery"].get<std::string>(), std::string("labels.discovery"));
    sb::MainWindow reopened;
    sb::test::quietPrompts(reopened);
    QVERIFY(openAndWait(reopened, project_));
    sb::SkillTableModel* again = reopened.skills()->panel()->model();
    QCOMPARE(again->labels(), model->labels());
    QCOMPARE(labelText(*again, 1), "wipe the table");
    QVERIFY(!reopened.session()->isModified());
    QCOMPARE(reopened.undoStack()->count(), 0);

    // Export: human labels with their members, apart from the (empty) proposals.
    const QString exported = temp_.filePath("export/labels.json");
    QVERIFY(QDir().mkpath(temp_.filePath("export")));
    QVERIFY(reopened.skills()->exportLabelsTo(exported));
    const json out = readJson(exported);
    QVERIFY(out["proposals"].is_array() && out["proposals"].empty());
    QCOMPARE(out["human"].size(), size_t(2));
    QCOMPARE(out["human"][0]["label"].get<std::string>(), schema[0]);
    QCOMPARE(out["human"][0]["skill"].get<int>(), model->skills()[0].id);
    QCOMPARE(out["human"][0]["members"].get<std::vector<std::string>>(),
             model->skills()[0].members);
    QCOMPARE(out["human"][1]["label"].get<std::string>(), std::string("wipe the table"));
    QCOMPARE(QDir(temp_.filePath("export")).entryList(QDir::Files), QStringList{"labels.json"});

    // A label for a skill the discovery does not have is dropped with a warning, not shown.
    json doc = readJson(project_);
    doc["labels"].push_back({{"skill", 999}, {"label", "x"}, {"discovery", "labels.discovery"}});
    std::ofstream(project_.toStdString()) << doc.dump();
    sb::MainWindow stale;
    sb::test::quietPrompts(stale);
    QVERIFY(openAndWait(stale, project_));
    QCOMPARE(stale.skills()->panel()->model()->labels().size(), size_t(2));
    QVERIFY(stale.logView()->toPlainText().contains(
        "Dropped 1 label that no longer matches a discovered skill."));
}

QTEST_MAIN(LabelingTest)
#include "labeling_test.moc"
