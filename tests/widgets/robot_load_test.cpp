// GUI test of the user's own robot: File > Load robot with package search paths from
// the settings, per-link mesh errors in the status strip and its details, the robot drawn in the
// kitchen and reloaded at the next start. Runs under xvfb-run (label gui).
#include <QDialog>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <algorithm>

#include "tests/core/robot/mesh_fixtures.h"
#include "tests/support/temp_dir.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/log_view.h"
#include "widgets/shell/main_window.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_status.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/shell/settings_dialog.h"

namespace {

constexpr int kLoadTimeoutMs = 20000;

std::string meshLink(const std::string& name, const std::string& uri) {
    return "  <link name=\"" + name + "\"><visual><geometry><mesh filename=\"" + uri +
           "\"/></geometry></visual></link>\n";
}

std::string fixedJoint(const std::string& child) {
    return "  <joint name=\"to_" + child +
           "\" type=\"fixed\"><parent link=\"base\"/><child link=\"" + child +
           "\"/><origin xyz=\"0 0 0.2\"/></joint>\n";
}

// One good box link, a mesh file that is missing, a package nobody knows, and a package found
// through the search path in the settings.
std::filesystem::path writeRobot(const std::filesystem::path& dir) {
    sb::test::writeFile(dir / "ws/mypkg/m.stl", sb::test::asciiStl());
    const std::filesystem::path urdf = dir / "robot/mine.urdf";
    sb::test::writeFile(
        urdf,
        "<?xml version=\"1.0\"?>\n<robot name=\"mine\">\n"
        "  <link name=\"base\"><visual><geometry><box size=\"0.2 0.2 0.1\"/></geometry></visual>"
        "</link>\n" +
            meshLink("missing_mesh", "meshes/nothing.stl") +
            meshLink("nopkg_link", "package://nopkg/x.stl") +
            meshLink("mypkg_link", "package://mypkg/m.stl") + fixedJoint("missing_mesh") +
            fixedJoint("nopkg_link") + fixedJoint("mypkg_link") + "</robot>\n");
    return urdf;
}

bool loadAndWait(sb::MainWindow& window, const QString& file) {
    QSignalSpy spy(window.robotView(), &sb::RobotViewController::robotLoaded);
    window.robotView()->loadRobot(file, true);
    if (!spy.wait(kLoadTimeoutMs)) return false;
    return spy.first().first().toBool();
}

QTreeWidgetItem* linkItem(QTreeWidget* tree, const QString& link) {
    for (int i = 0; i < tree->topLevelItemCount(); ++i) {
        if (tree->topLevelItem(i)->text(0) == link) return tree->topLevelItem(i);
    }
    return nullptr;
}

QString childTexts(const QTreeWidgetItem* item) {
    QStringList texts;
    for (int i = 0; i < item->childCount(); ++i) texts << item->child(i)->text(0);
    return texts.join('\n');
}

}  // namespace

class RobotLoadTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void loadsOwnRobotWithPerLinkErrors();
    void brokenFileKeepsTheRobotAndSaysWhy();
    void bundledRobotIsChosenBack();
    void settingsDialogEditsPackagePaths();

private:
    void waitForStartLoad(sb::MainWindow& window);
    QString screenshotDir() const { return qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR"); }

    QTemporaryDir temp_;
    sb::test::TempDir files_;
    std::filesystem::path urdf_;
};

void RobotLoadTest::initTestCase() {
    QVERIFY(temp_.isValid());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, temp_.filePath("settings"));
    sb::configureApplication();
    sb::setLanguageSetting("en");
    sb::installTranslations(*QCoreApplication::instance());
    urdf_ = writeRobot(files_.path());
    sb::setPackagePathsSetting({QString::fromStdString((files_.path() / "ws").string())});
}

void RobotLoadTest::waitForStartLoad(sb::MainWindow& window) {
    QTRY_VERIFY_WITH_TIMEOUT(!window.robotView()->isLoading(), kLoadTimeoutMs);
}

void RobotLoadTest::loadsOwnRobotWithPerLinkErrors() {
    sb::MainWindow window;
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    waitForStartLoad(window);
    QVERIFY(!window.robotView()->panel());  // no data yet: the start view

    QVERIFY(loadAndWait(window, QString::fromStdString(urdf_.string())));
    QVERIFY(window.robotView()->robot());
    QCOMPARE(QString::fromStdString(window.robotView()->robot()->name), QString("mine"));
    sb::RobotViewPanel* panel = window.robotView()->panel();
    QVERIFY(panel);  // loading a robot shows it in the kitchen
    sb::RobotStatusStrip* status = panel->robotStatus();
    QCOMPARE(status->linksWithErrors(), 2);
    // "link(s)" until the English plural forms are generated: only the number is checked.
    QVERIFY2(status->text().startsWith("Robot: mine — 2 link"), qPrintable(status->text()));
    QVERIFY2(status->text().contains("with errors"), qPrintable(status->text()));
    // Only fixed joints: nothing to move, the replays draw the marker instead (said in the strip).
    QVERIFY2(status->text().contains("gripper marker stands in"), qPrintable(status->text()));

    QTreeWidget* tree = status->detailsTree();
    QCOMPARE(tree->topLevelItemCount(), 4);
    QTreeWidgetItem* missing = linkItem(tree, "missing_mesh");
    QTreeWidgetItem* nopkg = linkItem(tree, "nopkg_link");
    QVERIFY(missing && nopkg);
    QVERIFY2(childTexts(missing).contains("nothing.stl"), qPrintable(childTexts(missing)));
    QVERIFY2(childTexts(nopkg).contains("unknown package 'nopkg'"), qPrintable(childTexts(nopkg)));
    // The first error is selected and shown whole under the tree.
    const auto* message = status->detailsDialog()->findChild<QLabel*>("robotDetailsMessage");
    QVERIFY(message);
    QVERIFY2(message->text().contains("nothing.stl"), qPrintable(message->text()));
    QCOMPARE(linkItem(tree, "base")->text(1), QString("OK"));
    QCOMPARE(linkItem(tree, "mypkg_link")->text(1), QString("OK"));  // found through the setting

    // The view got every link, the failed ones as their stand-in boxes.
    std::vector<std::string> ids;
    for (const sb::Drawable& d : panel->shownScene().drawables) ids.push_back(d.id);
    for (const char* link : {"base", "missing_mesh", "nopkg_link", "mypkg_link"}) {
        const std::string id = std::string("robot/") + link + "/0";
        QVERIFY2(std::find(ids.begin(), ids.end(), id) != ids.end(), id.c_str());
    }
    QCOMPARE(sb::robotFileSetting(), QString::fromStdString(urdf_.string()));

    if (!screenshotDir().isEmpty()) {
        QTest::qWait(300);
        QVERIFY(window.grab().save(screenshotDir() + "/robot_status.png"));
        status->detailsDialog()->show();
        QVERIFY(QTest::qWaitForWindowExposed(status->detailsDialog()));
        QVERIFY(status->detailsDialog()->grab().save(screenshotDir() + "/robot_details.png"));
        status->detailsDialog()->hide();
    }

    // The next start loads the same robot again and tells about its broken links again.
    sb::MainWindow next;
    waitForStartLoad(next);
    QVERIFY(next.robotView()->robot());
    QCOMPARE(QString::fromStdString(next.robotView()->robot()->name), QString("mine"));
    QVERIFY(next.logView()->toPlainText().contains("unknown package 'nopkg'"));
}

void RobotLoadTest::brokenFileKeepsTheRobotAndSaysWhy() {
    sb::setRobotFileSetting(QString::fromStdString(urdf_.string()));
    sb::MainWindow window;
    waitForStartLoad(window);
    const auto broken = files_.write("broken.urdf", "<robot name=\"x\"><link");
    QVERIFY(!loadAndWait(window, QString::fromStdString(broken.string())));
    QCOMPARE(QString::fromStdString(window.robotView()->robot()->name), QString("mine"));
    QVERIFY(window.robotView()->panel());
    const sb::RobotStatusStrip* status = window.robotView()->panel()->robotStatus();
    QVERIFY2(status->text().contains("could not be loaded"), qPrintable(status->text()));
    QVERIFY(window.logView()->toPlainText().contains("broken.urdf"));
    QCOMPARE(sb::robotFileSetting(), QString::fromStdString(urdf_.string()));  // not forgotten
}

void RobotLoadTest::bundledRobotIsChosenBack() {
    sb::setRobotFileSetting(QString::fromStdString(urdf_.string()));
    sb::MainWindow window;
    waitForStartLoad(window);
    QVERIFY(loadAndWait(window, {}));
    QCOMPARE(QString::fromStdString(window.robotView()->robot()->name), QString("ur10"));
    const sb::RobotStatusStrip* status = window.robotView()->panel()->robotStatus();
    QVERIFY2(status->text().startsWith("Robot: ur10 (bundled) — all"), qPrintable(status->text()));
    QCOMPARE(status->linksWithErrors(), 0);
    QVERIFY(sb::robotFileSetting().isEmpty());
    bool arm = false;
    for (const sb::Drawable& d : window.robotView()->panel()->shownScene().drawables)
        arm = arm || d.id.starts_with("robot/");
    QVERIFY(arm);
}

void RobotLoadTest::settingsDialogEditsPackagePaths() {
    const QStringList before = sb::packagePathsSetting();
    sb::setPackagePathsSetting(before + QStringList{"extra=/opt/extra"});
    sb::SettingsDialog dialog;
    auto* list = dialog.findChild<QListWidget*>("packagePathList");
    QVERIFY(list);
    QCOMPARE(list->count(), 2);
    QCOMPARE(list->item(1)->text(), QString("extra=/opt/extra"));
    if (!screenshotDir().isEmpty()) {
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.grab().save(screenshotDir() + "/settings_dialog.png"));
    }
    list->setCurrentRow(1);
    dialog.findChild<QPushButton*>("removePackagePathButton")->click();
    QVERIFY(dialog.packagePathsChanged());
    dialog.apply();
    QCOMPARE(sb::packagePathsSetting(), before);
}

QTEST_MAIN(RobotLoadTest)
#include "robot_load_test.moc"
