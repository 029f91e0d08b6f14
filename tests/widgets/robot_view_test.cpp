// GUI test of the 3D view and its timeline: the kitchen with a replayed pick, play,
// step, keys, camera presets, frames captured from Qt3D, and a frame for every step.
// Needs a real X display with OpenGL: run under xvfb-run (Qt3D crashes on the offscreen QPA).
#include <QDir>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QPainter>
#include <QPixmap>
#include <QSet>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>

#include "core/render/kitchen_replay.h"
#include "core/sim/demonstrator.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"

namespace {

constexpr int kCaptureTimeoutMs = 10000;

// Renders one frame and returns it; a null image when Qt3D did not deliver in time.
QImage capture(sb::RobotView* view) {
    QImage image;
    bool done = false;
    view->captureFrame([&](const QImage& frame) {
        image = frame;
        done = true;
    });
    QElapsedTimer clock;
    clock.start();
    while (!done && clock.elapsed() < kCaptureTimeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    return image;
}

int distinctColors(const QImage& image) {
    QSet<QRgb> colors;
    for (int y = 0; y < image.height(); y += 4) {
        for (int x = 0; x < image.width(); x += 4) colors.insert(image.pixel(x, y));
    }
    return static_cast<int>(colors.size());
}

// Where screenshots go: $SKILLBENCH_SCREENSHOT_DIR, or a folder in the system temp dir.
QString screenshotDir() {
    QString dir = qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = QDir::temp().filePath(QStringLiteral("skillbench-robot-view"));
    QDir().mkpath(dir);
    return dir;
}

}  // namespace

class RobotViewTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void drawsTheKitchenAndThePaths();
    void playStepAndKeysMoveTheTime();
    void keysWorkWhenThe3DWindowHasTheFocus();
    void replayMovesTheGripperAndTheObject();
    void cameraPresetsChangeTheView();
    void everyStepIsRendered();

private:
    std::shared_ptr<const sb::KitchenReplay> makeReplay(int samples) const;

    sb::KitchenScene scene_;
    std::unique_ptr<sb::RobotViewPanel> panel_;
};

void RobotViewTest::initTestCase() { scene_ = sb::loadDefaultScene(); }

void RobotViewTest::init() {
    panel_ = std::make_unique<sb::RobotViewPanel>();
    panel_->resize(800, 600);
    panel_->show();
    QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
}

void RobotViewTest::cleanup() { panel_.reset(); }

// A pick from the left of the stove with three demos of the same skill beside it.
std::shared_ptr<const sb::KitchenReplay> RobotViewTest::makeReplay(int samples) const {
    const auto skill = sb::parseSkillLabel(scene_, "pick(left of stove)");
    sb::DemoOptions options;
    options.samples = samples;
    const sb::GeneratedDemo played = sb::generateDemo(scene_, *skill, 1, options);
    sb::ReplayPaths paths;
    for (std::uint64_t seed = 2; seed < 5; ++seed) {
        paths.demos.push_back(sb::generateDemo(scene_, *skill, seed, options).trajectory);
    }
    paths.mean = played.trajectory;
    paths.sigma.assign(played.trajectory.size(), 0.015);
    return std::make_shared<sb::KitchenReplay>(scene_, played.start, played.trajectory, paths);
}

void RobotViewTest::drawsTheKitchenAndThePaths() {
    panel_->setReplay(makeReplay(200));
    const int expected = static_cast<int>(panel_->view()->drawnItems());
    QVERIFY(expected > static_cast<int>(scene_.fixtures.size() + scene_.objects.size()));
    // The first frame of a new scene can come before Qt3D has uploaded its buffers.
    QVERIFY(!capture(panel_->view()).isNull());
    const QImage frame = capture(panel_->view());
    QVERIFY(!frame.isNull());
    QVERIFY2(distinctColors(frame) > 20, "the frame is (nearly) uniform");
    const QString dir = screenshotDir();
    QVERIFY(frame.save(dir + QStringLiteral("/robot_view_frame.png")));
    // A widget grab leaves the GL container blank: paint the captured frame into it.
    QPixmap panel = panel_->grab();
    QPainter painter(&panel);
    painter.drawImage(panel_->view()->geometry().topLeft(), frame);
    painter.end();
    QVERIFY(panel.save(dir + QStringLiteral("/robot_view_panel.png")));
    qInfo("screenshots in %s", qPrintable(dir));
}

void RobotViewTest::playStepAndKeysMoveTheTime() {
    panel_->setReplay(makeReplay(200));
    sb::Timeline* timeline = panel_->timeline();
    QSignalSpy times(timeline, &sb::Timeline::timeChanged);
    timeline->setSpeed(4.0);
    timeline->play();
    QVERIFY(timeline->isPlaying());
    QTRY_VERIFY(timeline->time() > 0.05);
    timeline->pause();
    QVERIFY(!timeline->isPlaying());
    QVERIFY(times.count() > 1);

    timeline->setTime(0.5);
    timeline->stepForward();
    QCOMPARE(timeline->time(), (std::round(0.5 * 199) + 1) / 199);
    QTest::keyClick(timeline, Qt::Key_Left);
    QCOMPARE(timeline->time(), std::round(0.5 * 199) / 199);
    QTest::keyClick(timeline, Qt::Key_Space);
    QVERIFY(timeline->isPlaying());
    QTest::keyClick(timeline, Qt::Key_Space);
    QVERIFY(!timeline->isPlaying());

    // Without loop, playing stops at the end; with loop it wraps around.
    timeline->setTime(0.98);
    timeline->play();
    QTRY_VERIFY(!timeline->isPlaying());
    QCOMPARE(timeline->time(), 1.0);
    timeline->setLoop(true);
    timeline->setTime(0.98);
    timeline->play();
    QTRY_VERIFY(timeline->time() < 0.5);
    QVERIFY(timeline->isPlaying());
    timeline->pause();

    // A click on the track goes to that time at once (not one page step towards it).
    QWidget* track = timeline->track();
    timeline->setTime(0.1);
    QTest::mouseClick(track, Qt::LeftButton, {},
                      QPoint(track->width() * 3 / 4, track->height() / 2));
    QVERIFY2(std::abs(timeline->time() - 0.75) < 0.03,
             qPrintable(QString::number(timeline->time())));
    QTest::mouseClick(track, Qt::LeftButton, {}, QPoint(track->width() / 5, track->height() / 2));
    QVERIFY2(std::abs(timeline->time() - 0.2) < 0.03,
             qPrintable(QString::number(timeline->time())));
}

// Clicking into the 3D view gives the keyboard to its Qt3D window; Space and the arrows still
// drive the timeline there.
void RobotViewTest::keysWorkWhenThe3DWindowHasTheFocus() {
    panel_->setReplay(makeReplay(200));
    sb::Timeline* timeline = panel_->timeline();
    QWindow* window3d = nullptr;
    for (QWindow* w : QGuiApplication::allWindows()) {
        if (w->inherits("Qt3DExtras::Qt3DWindow") && w->isVisible()) window3d = w;
    }
    QVERIFY(window3d);
    QTest::mouseClick(window3d, Qt::LeftButton, {}, QPoint(40, 40));
    window3d->requestActivate();
    QTRY_COMPARE(QGuiApplication::focusWindow(), window3d);
    timeline->setTime(0.5);
    QTest::keyClick(window3d, Qt::Key_Right);
    QCOMPARE(timeline->time(), (std::round(0.5 * 199) + 1) / 199);
    QTest::keyClick(window3d, Qt::Key_Left);
    QCOMPARE(timeline->time(), std::round(0.5 * 199) / 199);
    QTest::keyClick(window3d, Qt::Key_Space);
    QVERIFY(timeline->isPlaying());
    QTest::keyClick(window3d, Qt::Key_Space);
    QVERIFY(!timeline->isPlaying());
}

void RobotViewTest::replayMovesTheGripperAndTheObject() {
    panel_->setReplay(makeReplay(200));
    const QImage start = capture(panel_->view());
    panel_->timeline()->setTime(1.0);  // the object has been picked and lifted
    const QImage end = capture(panel_->view());
    QVERIFY(!start.isNull() && !end.isNull());
    QVERIFY2(start != end, "moving the time changed nothing on screen");
}

void RobotViewTest::cameraPresetsChangeTheView() {
    panel_->setReplay(makeReplay(200));
    sb::RobotView* view = panel_->view();
    capture(view);
    const QImage oblique = capture(view);
    view->showPreset(sb::CameraPreset::Top);
    QVERIFY(view->camera().eye.z() > 2.0);
    const QImage top = capture(view);
    QVERIFY(top != oblique);
    QVERIFY(distinctColors(top) > 20);
    view->showPreset(sb::CameraPreset::Front);
    QVERIFY(view->camera().eye.x() < 0.0);
    QVERIFY(top.save(screenshotDir() + QStringLiteral("/robot_view_top.png")));
    view->showPreset(sb::CameraPreset::Reset);
    const QImage reset = capture(view);
    QVERIFY(reset != top);
    QVERIFY(distinctColors(reset) > 20);
}

// Every step of a replay gets its frame rendered and read back. The frame rate over a 400-step
// replay is measured by bench/robot_view_bench.cpp.
void RobotViewTest::everyStepIsRendered() {
    panel_->setReplay(makeReplay(100));
    sb::Timeline* timeline = panel_->timeline();
    QVERIFY(!capture(panel_->view()).isNull());  // first frame builds every buffer
    int frames = 0;
    for (int i = 0; i < 100; ++i) {
        timeline->setTime(i / 99.0);
        if (!capture(panel_->view()).isNull()) ++frames;
    }
    QCOMPARE(frames, 100);
}

QTEST_MAIN(RobotViewTest)
#include "robot_view_test.moc"
