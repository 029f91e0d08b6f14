// The Channels step under a real display: Baxter-style logs (padded headers, a 55..96 gripper,
// a data frame that is not the robot's base) open with the detected map shown as a form and the
// first demo previewed on the robot; an edited gripper range and frame import again, are shown
// by the preview, and are saved in the project and read back when it is reopened.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/foreign_demos.h"
#include "widgets/shell/app_settings.h"
#include "widgets/data/channels_dialog.h"
#include "widgets/shell/main_window.h"
#include "widgets/data/data_controller.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/shell/project_session.h"

namespace {

constexpr int kImportTimeoutMs = 60000;

bool waitForImport(sb::MainWindow& window, const std::function<void()>& start) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    start();
    if (!spy.wait(kImportTimeoutMs)) return false;
    return spy.first().first().toBool();
}

}  // namespace

class ChannelsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void detectedMapIsAFormWhoseEditsImportAgainAndAreSaved();

private:
    QTemporaryDir temp_;
    QString logs_;
};

void ChannelsTest::initTestCase() {
    QVERIFY(temp_.isValid());
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, temp_.filePath("settings"));
    sb::configureApplication();
    sb::setLanguageSetting("en");
    sb::installTranslations(*QCoreApplication::instance());
    logs_ = temp_.filePath("logs");
    sb::test::writeForeignDemos(logs_.toStdString(), sb::test::ForeignStyle::Baxter, 2, 1,
                                {"pick(left of stove)", "pour(pot)"});
}

void ChannelsTest::detectedMapIsAFormWhoseEditsImportAgainAndAreSaved() {
    sb::MainWindow window;
    sb::test::quietPrompts(window);
    window.resize(1500, 950);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(waitForImport(window, [&] { window.data()->importPath(logs_); }));

    // The detected map, shown without being asked for: these are not the demonstrator's columns.
    sb::ChannelsDialog* dialog = window.data()->channels();
    QVERIFY(dialog);
    QVERIFY(dialog->isVisible());
    QCOMPARE(dialog->positionColumn(0)->currentText(), QStringLiteral("________p_x________"));
    QCOMPARE(dialog->positionColumn(2)->currentText(), QStringLiteral("________p_z________"));
    QCOMPARE(dialog->gripperColumn()->currentText(), QStringLiteral("gripper_position"));
    QVERIFY(std::abs(dialog->gripperOpen()->value() - 96.0) < 2.0);
    QVERIFY(std::abs(dialog->gripperClosed()->value() - 55.0) < 2.0);
    QVERIFY(dialog->summaryText().contains(QStringLiteral("detected")));
    // In its own frame, 0.93 m off and turned, the log leaves the UR10's workspace.
    QVERIFY2(
        dialog->previewText().contains(QStringLiteral("Check the position unit and the frame")),
        qPrintable(dialog->previewText()));

    // The user gives the frame and a wider gripper range, and applies.
    const sb::test::DataFrame frame = sb::test::baxterFrame();
    const double values[] = {frame.translation.x(), frame.translation.y(), frame.translation.z(),
                             frame.rotation.x(),    frame.rotation.y(),    frame.rotation.z(),
                             frame.rotation.w()};
    for (int i = 0; i < 7; ++i) dialog->frameValue(i)->setValue(values[i]);
    dialog->gripperOpen()->setValue(100.0);
    dialog->gripperClosed()->setValue(50.0);
    QVERIFY(dialog->applyButton()->isEnabled());
    QVERIFY(waitForImport(window, [&] { dialog->applyButton()->click(); }));
    const sb::PoseMap& map = window.session()->dataset()->poseMap;
    QCOMPARE(map.gripperOpen, 100.0);
    QCOMPARE(map.gripperClosed, 50.0);
    QVERIFY(std::abs(map.frameTranslation.z() + 0.93) < 1e-9);
    // In the right frame the log is within reach; where its spline dips to 2.5 cm above the
    // counter the UR10's wrist would be inside it, and the preview says so rather than blame
    // the frame.
    QVERIFY2(!dialog->previewText().contains(QStringLiteral("Check the position unit")),
             qPrintable(dialog->previewText()));
    QVERIFY2(dialog->previewText().contains(QStringLiteral("on the robot in the 3D view")),
             qPrintable(dialog->previewText()));
    QVERIFY(window.session()->isModified());

    // A rotation that is not a unit quaternion cannot be applied.
    dialog->frameValue(6)->setValue(0.1);
    QVERIFY(!dialog->applyButton()->isEnabled());
    dialog->frameValue(6)->setValue(frame.rotation.w());
    QVERIFY(dialog->applyButton()->isEnabled());

    QString shots = qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR");
    if (shots.isEmpty()) shots = temp_.path();
    QTest::qWait(300);
    QVERIFY(dialog->grab().save(shots + "/channels_dialog.png"));
    QVERIFY(window.grab().save(shots + "/channels_window.png"));

    const QString file = temp_.filePath("p.sbproj");
    QVERIFY(window.session()->saveProjectTo(file));
    sb::MainWindow reopened;
    reopened.show();
    QVERIFY(QTest::qWaitForWindowExposed(&reopened));
    QVERIFY(waitForImport(reopened, [&] { QVERIFY(reopened.session()->openProject(file)); }));
    QCOMPARE(reopened.session()->dataset()->poseMap.gripperOpen, 100.0);
    QVERIFY(std::abs(reopened.session()->dataset()->poseMap.frameTranslation.z() + 0.93) < 1e-9);
    // Reopening reads the saved map; the form is not pushed on the user again.
    QVERIFY(!reopened.data()->channels());
}

QTEST_MAIN(ChannelsTest)
#include "channels_test.moc"
