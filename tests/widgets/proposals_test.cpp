// Machine labeling in the main window: offline Label all fills the Labeling panel and
// the Skills dock, Accept and Reject are undoable, proposals are saved and restored; a VLM run
// against a loopback server; Cancel mid-run; the Vision-language model settings page and its
// key. Runs under xvfb-run; SKILLBENCH_SCREENSHOT_DIR keeps the screenshots.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFont>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/sim/demonstrator.h"
#include "tests/support/http_test_server.h"
#include "tests/support/vlm_replies.h"
#include "tests/widgets/gui_test_setup.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/data/data_controller.h"
#include "widgets/labeling/labeling_controller.h"
#include "widgets/labeling/labeling_panel.h"
#include "widgets/labeling/proposal_table_model.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"
#include "widgets/shell/settings_dialog.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/training/training_controller.h"
#include "widgets/training/training_panel.h"

namespace {

constexpr int kTimeoutMs = 120000;

bool openAndWait(sb::MainWindow& window, const QString& file) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    return window.session()->openProject(file) && spy.wait(kTimeoutMs) &&
           spy.first().first().toBool();
}

// Starts a run and waits for its end; nullopt when it did not start or did not end in time.
std::optional<sb::LabelingOutcome> labelAndWait(sb::MainWindow& window, bool all, bool vlm) {
    std::optional<sb::LabelingOutcome> outcome;
    const auto connection =
        QObject::connect(window.labeling(), &sb::LabelingController::finished,
                         [&outcome](const sb::LabelingOutcome& o) { outcome = o; });
    const bool ended = window.labeling()->labelSkills(all, vlm) &&
                       QTest::qWaitFor([&] { return outcome.has_value(); }, kTimeoutMs);
    QObject::disconnect(connection);
    return ended ? outcome : std::nullopt;
}

QString shotDir(const QTemporaryDir& temp) {
    return qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR", temp.path());
}

void useVlmServer(const sb::test::HttpTestServer& server) {
    sb::VlmSettings settings;
    settings.provider = "openai";
    settings.baseUrl = QString::fromStdString(server.url() + "/v1");
    settings.model = "asked";
    settings.timeoutSeconds = 30;
    settings.gridRows = 1;
    settings.gridCols = 2;
    sb::setVlmSettings(settings);
}

}  // namespace

class ProposalsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void offlineLabelAllAcceptRejectUndo();
    void vlmProposalNamesProviderAndModel();
    void cancelMidRunLeavesProjectConsistent();
    void settingsPageRoundTripsAndKeepsKeyInMemory();

private:
    void openWindow(sb::MainWindow& window);

    QTemporaryDir temp_;
    QString project_;
};

void ProposalsTest::initTestCase() {
    QVERIFY(temp_.isValid());
    sb::test::setUpTestApplication(temp_.filePath("settings"));
    qputenv("USER", "labeler");
    qunsetenv("OPENAI_API_KEY");
    sb::setVlmSettings({});

    // A tiny discovery (one size, one seed) of the kitchen's 10 skills x 2 demos.
    const QString data = temp_.filePath("kitchen");
    sb::writeKitchenDataset(data.toStdString(), 2, 1);
    project_ = temp_.filePath("proposals.sbproj");
    sb::MainWindow window;
    QSignalSpy imported(window.data(), &sb::DataController::importFinished);
    window.data()->importPath(data);
    QVERIFY(imported.wait(kTimeoutMs));
    QVERIFY(window.session()->saveProjectTo(project_));
    sb::TrainingPanel* panel = window.training()->panel();
    // Enough training that the decoded skills are clear actions the offline labeler can name.
    panel->sizesEdit()->setText("10");
    panel->seedsSpin()->setValue(1);
    panel->iterationsSpin()->setValue(1500);
    panel->latentSpin()->setValue(16);
    panel->jobsSpin()->setValue(1);
    QVERIFY(panel->start());
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning(), kTimeoutMs);
    QVERIFY(window.skills()->panel()->model()->rowCount() >= 2);
    QVERIFY(window.session()->saveProjectTo(project_));
}

void ProposalsTest::openWindow(sb::MainWindow& window) {
    sb::test::quietPrompts(window);
    window.resize(1500, 950);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(openAndWait(window, project_));
}

void ProposalsTest::offlineLabelAllAcceptRejectUndo() {
    sb::MainWindow window;
    openWindow(window);
    sb::SkillTableModel* skills = window.skills()->panel()->model();
    sb::LabelingPanel* panel = window.labeling()->panel();
    sb::ProposalTableModel* proposals = panel->model();
    QUndoStack* stack = window.undoStack();
    const int n = skills->rowCount();
    QCOMPARE(proposals->rowCount(), 0);

    // The VLM entries are off while no provider is set; the offline ones are on.
    window.skills()->panel()->selectSkill(0);
    QVERIFY(window.findChild<QAction*>("labelAllOfflineAction")->isEnabled());
    QVERIFY(!window.findChild<QAction*>("labelAllVlmAction")->isEnabled());

    const auto outcome = labelAndWait(window, true, false);
    QVERIFY(outcome);
    QVERIFY2(outcome->error.isEmpty(), qPrintable(outcome->error));
    QVERIFY(!outcome->stopped);
    QCOMPARE(outcome->proposed, n);
    QCOMPARE(proposals->rowCount(), n);
    QCOMPARE(window.session()->project().proposals, proposals->proposals());
    QVERIFY(window.session()->isModified());
    // "proposal(s)" until the lead's lupdate adds the English plural forms.
    const QString done = panel->progressLabel()->text();
    QVERIFY2(done.startsWith(QString::number(n) + " proposal") && done.contains("made"),
             qPrintable(done));
    for (const sb::LabelProposal& p : proposals->proposals()) {
        QCOMPARE(p.provider, std::string("offline"));
        QVERIFY(!p.reason.empty());
    }

    // The Skills dock shows the pending proposal greyed and italic, with source and confidence.
    // The first one that names a schema label (a model this small may leave some skills vague).
    int a = 0;
    while (a < n && proposals->proposals()[size_t(a)].action.empty()) ++a;
    QVERIFY2(a < n, qPrintable("no proposal names a schema label; the first says: " +
                               QString::fromStdString(proposals->proposals()[0].reason)));
    const sb::LabelProposal first = proposals->proposals()[size_t(a)];
    const int row = skills->rowOfSkill(first.skillId);
    const QModelIndex label = skills->index(row, sb::SkillTableModel::kLabelColumn);
    QCOMPARE(label.data().toString(), "proposed: " + QString::fromStdString(first.text));
    QVERIFY(label.data(Qt::FontRole).value<QFont>().italic());
    QCOMPARE(skills->index(row, sb::SkillTableModel::kSourceColumn).data().toString(), "offline");
    QCOMPARE(skills->index(row, sb::SkillTableModel::kConfidenceColumn).data().toString(),
             QString::number(first.confidence, 'f', 2));

    // The selected proposal's grid is rendered and shown with its reason.
    panel->selectProposal(a);
    QTRY_COMPARE_WITH_TIMEOUT(panel->gridSkill(), first.skillId, kTimeoutMs);
    QVERIFY(!panel->gridLabel()->pixmap().isNull());
    // Readable in the dock: cells at least 160 px wide, the whole grid within the scroll range.
    const QPixmap shown = panel->gridLabel()->pixmap();
    QVERIFY2(shown.width() >= sb::LabelingPanel::kMinCellWidth * 4,
             qPrintable(QString::number(shown.width())));
    QScrollArea* area = panel->gridArea();
    QCOMPARE(panel->gridLabel()->size(), shown.size());
    QVERIFY(area->verticalScrollBar()->maximum() + area->viewport()->height() >= shown.height());
    // A click enlarges it; the enlarged view closes with its Close button.
    QTest::mouseClick(panel->gridLabel(), Qt::LeftButton);
    QTRY_VERIFY(panel->largeGrid() && panel->largeGrid()->isVisible());
    auto* close =
        panel->largeGrid()->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Close);
    QVERIFY(close);
    QTest::mouseClick(close, Qt::LeftButton);
    QTRY_VERIFY(!panel->largeGrid());
    QCOMPARE(window.skills()->panel()->selectedSkill(), row);  // the skill judged is the one shown
    QVERIFY(panel->findChild<QLabel*>("proposalSourceText")->text().contains("offline"));
    QCOMPARE(panel->findChild<QPlainTextEdit*>("proposalAnalysis")->toPlainText(),
             QString::fromStdString(first.reason));
    auto* dock = window.findChild<QDockWidget*>("labelingDock");
    QVERIFY(dock);
    dock->raise();
    QTest::qWait(100);
    QVERIFY(dock->grab().save(QDir(shotDir(temp_)).filePath("labeling_panel.png")));
    QVERIFY(window.grab().save(QDir(shotDir(temp_)).filePath("window_proposals.png")));

    // Accept: the skill gets the label with the provider as its source; undo restores both.
    const int before = stack->count();
    QVERIFY(panel->acceptButton()->isEnabled());
    QTest::mouseClick(panel->acceptButton(), Qt::LeftButton);
    QCOMPARE(stack->count(), before + 1);
    QVERIFY(skills->label(row));
    QCOMPARE(skills->label(row)->text, first.text);
    QCOMPARE(skills->label(row)->source, std::string("offline"));
    QCOMPARE(skills->label(row)->author, std::string("labeler"));
    QCOMPARE(skills->label(row)->members, skills->skills()[size_t(row)].members);
    QCOMPARE(proposals->rowCount(), n - 1);
    QCOMPARE(label.data().toString(), QString::fromStdString(first.text));
    // The accepted label keeps the labeler's confidence, in the table and in the project.
    QCOMPARE(skills->label(row)->confidence, std::optional<double>(first.confidence));
    QCOMPARE(skills->index(row, sb::SkillTableModel::kConfidenceColumn).data().toString(),
             QString::number(first.confidence, 'f', 2));
    QCOMPARE(window.session()->project().labels.size(), size_t(1));
    QCOMPARE(window.session()->project().labels[0]["confidence"].get<double>(), first.confidence);
    stack->undo();
    QVERIFY(!skills->label(row));
    QCOMPARE(proposals->rowCount(), n);
    QCOMPARE(proposals->proposals()[size_t(a)], first);
    QVERIFY(window.session()->project().labels.empty());
    QCOMPARE(window.session()->project().proposals.size(), size_t(n));
    stack->redo();
    QCOMPARE(skills->label(row)->text, first.text);
    stack->undo();

    // Reject: gone from the panel and the dock; undo brings it back at its place.
    const int r = a == 0 ? 1 : 0;
    panel->selectProposal(r);
    const sb::LabelProposal second = proposals->proposals()[size_t(r)];
    QTest::mouseClick(panel->rejectButton(), Qt::LeftButton);
    QCOMPARE(proposals->rowCount(), n - 1);
    QCOMPARE(window.session()->project().proposals.size(), size_t(n - 1));
    const QModelIndex secondLabel =
        skills->index(skills->rowOfSkill(second.skillId), sb::SkillTableModel::kLabelColumn);
    QVERIFY(secondLabel.data().toString().isEmpty());
    QTest::keyClick(&window, Qt::Key_Z, Qt::ControlModifier);  // the Edit menu's shortcut
    if (proposals->rowCount() != n) stack->undo();  // Xvfb without a window manager: no focus
    QCOMPARE(proposals->rowCount(), n);
    QCOMPARE(proposals->proposals()[size_t(r)], second);

    // Accept all at or above a confidence: one undo step.
    const double threshold = 0.5;
    int expected = 0;
    for (const sb::LabelProposal& p : proposals->proposals())
        expected += !p.action.empty() && p.confidence >= threshold ? 1 : 0;
    const int accepted = window.labeling()->acceptProposalsAbove(threshold);
    QCOMPARE(accepted, expected);
    QCOMPARE(static_cast<int>(skills->labels().size()), expected);
    // The status counts what still waits, not what was once proposed.
    const QString status = window.labeling()->panel()->progressLabel()->text();
    QVERIFY2(n - accepted == 0 ? status == "No proposal is waiting."
                               : status.startsWith(QString("%1 proposal").arg(n - accepted)),
             qPrintable(status));
    stack->undo();
    QVERIFY(skills->labels().empty());
    QCOMPARE(proposals->rowCount(), n);

    // The export keeps the pending proposals apart from the (here: no) human labels.
    const QString exported = temp_.filePath("proposals.labels.json");
    QVERIFY(window.skills()->exportLabelsTo(exported));
    QFile exportFile(exported);
    QVERIFY(exportFile.open(QIODevice::ReadOnly));
    const nlohmann::json out = nlohmann::json::parse(exportFile.readAll().toStdString());
    QVERIFY(out["human"].empty());
    QCOMPARE(out["proposals"].size(), size_t(n));
    QCOMPARE(out["proposals"][0]["provider"].get<std::string>(), std::string("offline"));

    // Saved and reopened: the proposals come back, nothing modified.
    QVERIFY(window.session()->saveProjectTo(project_));
    sb::MainWindow reopened;
    sb::test::quietPrompts(reopened);
    QVERIFY(openAndWait(reopened, project_));
    QCOMPARE(reopened.labeling()->panel()->model()->proposals(), proposals->proposals());
    QCOMPARE(reopened.session()->project().proposals, proposals->proposals());
    QVERIFY(!reopened.session()->isModified());
    QVERIFY2(reopened.labeling()->panel()->progressLabel()->text().contains("waiting"),
             qPrintable(reopened.labeling()->panel()->progressLabel()->text()));
    QVERIFY(reopened.skills()
                ->panel()
                ->model()
                ->index(row, sb::SkillTableModel::kLabelColumn)
                .data()
                .toString()
                .startsWith("proposed: "));
}

void ProposalsTest::vlmProposalNamesProviderAndModel() {
    sb::test::HttpTestServer server([](const sb::test::ReceivedRequest& request) {
        const bool skill = request.body.find("<skill>") != std::string::npos;
        const std::string text = skill ? "<analysis>The gripper closes inside the left "
                                         "cupboard.</analysis><skill>pick(left cupboard)</skill>"
                                         "<confidence>High</confidence>"
                                       : "<analysis>A kitchen.</analysis>"
                                         "<environment>A kitchen.</environment>";
        return sb::test::jsonReply(200, sb::test::chatCompletion(text, "vlm-x"));
    });
    useVlmServer(server);
    sb::setVlmApiKey("sk-session", false);
    sb::MainWindow window;
    openWindow(window);
    window.skills()->panel()->selectSkill(1);
    const int skillId = window.skills()->panel()->skills()[1].id;
    QVERIFY(window.findChild<QAction*>("labelSelectedVlmAction")->isEnabled());
    const int before = window.labeling()->panel()->model()->rowCount();

    const auto outcome = labelAndWait(window, false, true);
    QVERIFY(outcome);
    QVERIFY2(outcome->error.isEmpty(), qPrintable(outcome->error));
    QCOMPARE(outcome->proposed, 1);
    sb::ProposalTableModel* proposals = window.labeling()->panel()->model();
    QCOMPARE(proposals->rowCount(), before + 1);
    const sb::LabelProposal p = proposals->proposals().back();
    QCOMPARE(p.skillId, skillId);
    QCOMPARE(p.provider, std::string("openai"));
    QCOMPARE(p.model, std::string("vlm-x"));
    QCOMPARE(p.text, std::string("pick(left cupboard)"));
    QCOMPARE(p.analysis, std::string("The gripper closes inside the left cupboard."));
    QVERIFY(p.confidence > 0.5);
    const auto requests = server.requests();
    QCOMPARE(requests.size(), size_t(2));
    QCOMPARE(requests[1].target, std::string("/v1/chat/completions"));
    QCOMPARE(requests[1].headers.at("authorization"), std::string("Bearer sk-session"));
    QVERIFY(requests[1].body.find("\"model\":\"asked\"") != std::string::npos);

    // Accepted, the label keeps the machine's name apart from human labels.
    QVERIFY(window.labeling()->acceptProposal(proposals->rowCount() - 1));
    const auto label = window.skills()->panel()->model()->label(1);
    QVERIFY(label);
    QCOMPARE(label->source, std::string("openai:vlm-x"));
    QCOMPARE(label->action, std::string("pick"));
    QVERIFY(window.session()->saveProjectTo(project_ + ".vlm"));
    QFile saved(project_ + ".vlm");
    QVERIFY(saved.open(QIODevice::ReadOnly));
    QVERIFY(!saved.readAll().contains("sk-session"));  // a key never goes into a project

    // All skills, while the panel renders the grid of each new proposal beside the worker's
    // own rendering (two OSMesa contexts on two threads).
    sb::LabelingPanel* panel = window.labeling()->panel();
    const auto follow =
        connect(proposals, &sb::ProposalTableModel::proposalsChanged, panel,
                [panel, proposals] { panel->selectProposal(proposals->rowCount() - 1); });
    const auto all = labelAndWait(window, true, true);
    disconnect(follow);
    QVERIFY(all);
    QVERIFY2(all->error.isEmpty(), qPrintable(all->error));
    const int skills = window.skills()->panel()->model()->rowCount();
    QCOMPARE(all->proposed, skills);
    int fromVlm = 0;
    for (const sb::LabelProposal& q : proposals->proposals()) fromVlm += q.model == "vlm-x" ? 1 : 0;
    QCOMPARE(fromVlm, skills);  // one per skill (the one accepted above left the list)
    QTRY_COMPARE_WITH_TIMEOUT(panel->gridSkill(), proposals->proposals().back().skillId,
                              kTimeoutMs);
    QVERIFY(!panel->gridLabel()->pixmap().isNull());
    sb::setVlmSettings({});
    sb::setVlmApiKey({}, false);
}

void ProposalsTest::cancelMidRunLeavesProjectConsistent() {
    sb::test::HttpTestServer server([](const sb::test::ReceivedRequest&) {
        sb::test::Reply reply;
        reply.hang = true;  // the model never answers: only Cancel ends the run
        return reply;
    });
    useVlmServer(server);
    sb::MainWindow window;
    openWindow(window);
    const std::vector<sb::LabelProposal> before = window.labeling()->panel()->model()->proposals();
    std::optional<sb::LabelingOutcome> outcome;
    connect(window.labeling(), &sb::LabelingController::finished,
            [&outcome](const sb::LabelingOutcome& o) { outcome = o; });
    QVERIFY(window.labeling()->labelSkills(true, true));
    QVERIFY(window.labeling()->isLabeling());
    QVERIFY(!window.labeling()->labelSkills(true, false));  // one run at a time
    QTRY_VERIFY_WITH_TIMEOUT(!server.requests().empty(), kTimeoutMs);
    // The window answers while the worker waits for the server.
    QVERIFY(window.labeling()->panel()->cancelButton()->isVisible());
    QVERIFY(window.labeling()->panel()->progressLabel()->text().contains("Labeling skill 1 of"));
    QTest::mouseClick(window.labeling()->panel()->cancelButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(outcome.has_value(), 10000);
    QVERIFY(outcome->stopped);
    QVERIFY(outcome->error.isEmpty());
    QCOMPARE(outcome->proposed, 0);
    QVERIFY(!window.labeling()->isLabeling());
    QCOMPARE(window.labeling()->panel()->model()->proposals(), before);
    QCOMPARE(window.session()->project().proposals, before);
    QVERIFY(!window.session()->isModified());
    QVERIFY(window.labeling()->panel()->progressLabel()->text().contains("cancelled"));
    sb::setVlmSettings({});
}

void ProposalsTest::settingsPageRoundTripsAndKeepsKeyInMemory() {
    const QString ini = QSettings().fileName();
    {
        sb::SettingsDialog dialog;
        dialog.resize(620, 560);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.tabs()->setCurrentIndex(1);
        auto* provider = dialog.findChild<QComboBox*>("vlmProviderCombo");
        auto* key = dialog.findChild<QLineEdit*>("vlmApiKeyEdit");
        QVERIFY(provider && key);
        QVERIFY(!key->isEnabled());  // offline needs no key
        provider->setCurrentIndex(provider->findData("gemini"));
        QVERIFY(key->isEnabled());
        QCOMPARE(key->echoMode(), QLineEdit::Password);
        QCOMPARE(dialog.findChild<QLineEdit*>("vlmBaseUrlEdit")->placeholderText(),
                 "https://generativelanguage.googleapis.com/v1beta");
        dialog.findChild<QLineEdit*>("vlmModelEdit")->setText("gemini-1.5-flash");
        key->setText("sk-secret-123");
        dialog.findChild<QDoubleSpinBox*>("vlmTimeoutSpin")->setValue(45);
        dialog.findChild<QSpinBox*>("gridRowsSpin")->setValue(2);
        dialog.findChild<QSpinBox*>("gridColsSpin")->setValue(3);
        auto* view = dialog.findChild<QComboBox*>("gridViewCombo");
        view->setCurrentIndex(view->findData("top"));
        QVERIFY(dialog.grab().save(QDir(shotDir(temp_)).filePath("settings_vlm.png")));
        dialog.apply();
    }
    sb::VlmSettings stored = sb::vlmSettings();
    QCOMPARE(stored.provider, "gemini");
    QCOMPARE(stored.model, "gemini-1.5-flash");
    QCOMPARE(stored.timeoutSeconds, 45.0);
    QCOMPARE(stored.gridRows, 2);
    QCOMPARE(stored.gridCols, 3);
    QCOMPARE(stored.view, "top");
    // Not remembered: the session has the key, the settings file does not.
    QCOMPARE(sb::vlmApiKey(), "sk-secret-123");
    QSettings().sync();
    QFile file(ini);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(!file.readAll().contains("sk-secret-123"));
    file.close();

    {
        sb::SettingsDialog dialog;  // shows what was stored, and the session's key
        QCOMPARE(dialog.vlm(), stored);
        QCOMPARE(dialog.apiKey(), "sk-secret-123");
        QVERIFY(!dialog.rememberKey());
        dialog.findChild<QCheckBox*>("vlmRememberKeyCheck")->setChecked(true);
        dialog.apply();
    }
    QSettings().sync();
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.readAll().contains("sk-secret-123"));
    file.close();
    {
        sb::SettingsDialog dialog;  // unticked again: the stored key is erased
        QVERIFY(dialog.rememberKey());
        dialog.findChild<QCheckBox*>("vlmRememberKeyCheck")->setChecked(false);
        dialog.apply();
    }
    QSettings().sync();
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(!file.readAll().contains("sk-secret-123"));
    QCOMPARE(sb::vlmApiKey(), "sk-secret-123");
    sb::setVlmSettings({});
    sb::setVlmApiKey({}, false);
}

QTEST_MAIN(ProposalsTest)
#include "proposals_test.moc"
