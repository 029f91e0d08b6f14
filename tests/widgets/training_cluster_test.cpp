// GUI test of discovery on a Slurm cluster (a real one-node cluster, tests/support/slurm_cluster.h):
// the Training panel submits the fold as a job array, shows the queue, stops watching while the
// jobs wait; the project, saved and reopened, watches them again and merges the skills. What a
// cluster refusing the submission gets. Runs as root under xvfb-run.
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <filesystem>
#include <memory>

#include "core/sim/demonstrator.h"
#include "tests/support/slurm_cluster.h"
#include "tests/widgets/gui_test_setup.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/data/data_controller.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"
#include "widgets/skills/skill_table_model.h"
#include "widgets/skills/skills_controller.h"
#include "widgets/skills/skills_panel.h"
#include "widgets/training/loss_chart.h"
#include "widgets/training/training_controller.h"
#include "widgets/training/training_panel.h"

namespace {

namespace fs = std::filesystem;

constexpr int kTimeoutMs = 300000;  // a hang guard

bool waitForImport(sb::MainWindow& window, const std::function<void()>& start) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    start();
    return spy.wait(kTimeoutMs) && spy.first().first().toBool();
}

// 2 sizes x 2 seeds, small models: each task trains for about a second.
void setClusterFold(sb::TrainingPanel& panel, const QString& folder) {
    panel.sizesEdit()->setText("2,3");
    panel.seedsSpin()->setValue(2);
    panel.iterationsSpin()->setValue(300);
    panel.latentSpin()->setValue(16);
    panel.runOnBox()->setCurrentIndex(1);
    panel.arrayParallelismSpin()->setValue(2);
    panel.sharedFolderEdit()->setText(folder);
    panel.setClusterProgram(SKILLBENCH_CLI);
}

std::string firstJob(const fs::path& dir) {
    return sb::loadSlurmFold(dir).jobs().front();
}

}  // namespace

class TrainingClusterTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanupTestCase() { cluster_.reset(); }
    void submitsStopsWatchingAndMergesAfterReopen();
    void refusedSubmissionIsNamedAndWritesNothing();

private:
    std::unique_ptr<sb::MainWindow> openWindow();

    QTemporaryDir temp_;
    QString data_;
    std::unique_ptr<sb::test::SlurmCluster> cluster_;
};

void TrainingClusterTest::initTestCase() {
    QVERIFY(temp_.isValid());
    sb::test::setUpTestApplication(temp_.filePath("settings"));
    data_ = temp_.filePath("kitchen");
    sb::writeKitchenDataset(data_.toStdString(), 2, 1);  // 10 skills x 2 demos
    cluster_ = std::make_unique<sb::test::SlurmCluster>();
}

std::unique_ptr<sb::MainWindow> TrainingClusterTest::openWindow() {
    auto window = std::make_unique<sb::MainWindow>();
    sb::test::quietPrompts(*window);
    window->training()->setStopPrompt([] { return true; });
    window->resize(1500, 950);
    window->show();
    return window;
}

void TrainingClusterTest::submitsStopsWatchingAndMergesAfterReopen() {
    const QString project = temp_.filePath("cluster.sbproj");
    const fs::path folder = temp_.filePath("shared/fold").toStdString();
    {
        const auto window = openWindow();
        QVERIFY(waitForImport(*window, [&] { window->data()->importPath(data_); }));
        sb::TrainingPanel* panel = window->training()->panel();
        setClusterFold(*panel, QString::fromStdString(folder.string()));
        // Held: the tasks wait in the queue until the test releases them.
        panel->findChild<QLineEdit*>("sbatchArgsEdit")->setText("--hold");
        QVERIFY(panel->start());
        QTRY_VERIFY_WITH_TIMEOUT(!window->session()->project().clusterDiscoveryDir.empty(),
                                 kTimeoutMs);
        QCOMPARE(window->session()->project().clusterDiscoveryDir, folder);
        QTRY_VERIFY_WITH_TIMEOUT(panel->overallBar()->format().startsWith("0/4 runs done"),
                                 kTimeoutMs);
        const QString job = QString::fromStdString(firstJob(folder));
        QVERIFY2(panel->statusText().contains("Slurm job " + job),
                 qPrintable(panel->statusText()));
        const auto queueShown = [panel] {
            for (const QLabel* label : panel->findChildren<QLabel*>())
                if (label->text() == "Cluster: 0 running, 4 waiting") return true;
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(queueShown(), kTimeoutMs);
        QVERIFY(!sb::test::saveShot(*window, "training_cluster.png", temp_.path()).isEmpty());

        panel->cancel();  // stops watching; the jobs stay
        QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning(), kTimeoutMs);
        QVERIFY2(panel->statusText().contains("its jobs keep running (scancel " + job),
                 qPrintable(panel->statusText()));
        QVERIFY(!sb::queuedTasks({job.toStdString()}).empty());
        QVERIFY(window->session()->saveProjectTo(project));
    }
    // The window is gone; the cluster goes on.
    QVERIFY(sb::runProgram({"scontrol", "release", firstJob(folder)}).ok());
    const auto reopened = openWindow();
    QVERIFY(waitForImport(*reopened, [&] { reopened->session()->openProject(project); }));
    sb::TrainingPanel* panel = reopened->training()->panel();
    QVERIFY(panel->isRunning());  // watching again, without a click
    QCOMPARE(panel->runOnBox()->currentIndex(), 1);
    QCOMPARE(panel->sizesEdit()->text(), QString("2,3"));
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning(), kTimeoutMs);
    QVERIFY2(panel->statusText().startsWith("Found"), qPrintable(panel->statusText()));
    QCOMPARE(reopened->session()->project().discoveryDir, folder);
    QVERIFY(reopened->session()->project().clusterDiscoveryDir.empty());
    QVERIFY(reopened->skills()->panel()->model()->rowCount() >= 2);
    for (int run = 0; run < 4; ++run)  // the tasks' loss curves, read from their results
        QVERIFY(panel->lossChart()->pointCount(run, sb::LossChart::Kind::Total) > 0);
    QVERIFY(fs::exists(folder / "report.json") && fs::exists(folder / "skills.model"));
}

void TrainingClusterTest::refusedSubmissionIsNamedAndWritesNothing() {
    const auto window = openWindow();
    QVERIFY(waitForImport(*window, [&] { window->data()->importPath(data_); }));
    sb::TrainingPanel* panel = window->training()->panel();
    const fs::path folder = temp_.filePath("refused").toStdString();
    setClusterFold(*panel, QString::fromStdString(folder.string()));
    panel->partitionEdit()->setText("nosuch");
    QVERIFY(panel->start());
    QTRY_VERIFY_WITH_TIMEOUT(!panel->isRunning(), kTimeoutMs);
    QVERIFY2(panel->statusText().contains("sbatch refused the submission"),
             qPrintable(panel->statusText()));
    QVERIFY2(panel->statusText().contains("nvalid partition"), qPrintable(panel->statusText()));
    QVERIFY(!fs::exists(folder / "fold.json") && !fs::exists(folder / "slurm.json"));
    QVERIFY(window->session()->project().clusterDiscoveryDir.empty());

    // A bad option or a missing program is refused before anything is submitted.
    panel->partitionEdit()->clear();
    panel->findChild<QLineEdit*>("timeLimitEdit")->setText("soon");
    QVERIFY(!panel->start());
    QVERIFY2(panel->statusText().contains("time limit 'soon'"), qPrintable(panel->statusText()));
    panel->findChild<QLineEdit*>("timeLimitEdit")->clear();
    panel->setClusterProgram(temp_.filePath("nowhere/skillbench-cli").toStdString());
    QVERIFY(!panel->start());
    QVERIFY2(panel->statusText().contains("which is not at"), qPrintable(panel->statusText()));
}

QTEST_MAIN(TrainingClusterTest)
#include "training_cluster_test.moc"
