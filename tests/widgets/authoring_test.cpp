// The Author dock as an author uses it, in the main window under xvfb-run: the tomato placed,
// the gripper moved by keys (the arm following, red with the reason where it cannot), keys
// added by Enter, the gripper closed by Space, a handle dragged in the 3D view, Preview with its
// events on the timeline, Save as demonstration (the table shows it), variations, undo and redo.
// With SKILLBENCH_SHOTS=<dir> it saves a screenshot of every step there.
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMouseEvent>
#include <QPushButton>
#include <QScreen>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>
#include <cmath>

#include "core/render/offscreen_renderer.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/authoring/author_panel.h"
#include "widgets/authoring/key_table_model.h"
#include "widgets/data/data_controller.h"
#include "widgets/data/demo_table_model.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/robot_view/robot_view.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"

namespace {

constexpr int kImportTimeoutMs = 60000;

class AuthoringTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void authorAPickByKeyboardPreviewSaveAndUndo();
    void anUnreachableTargetTurnsTheArmRedAndKeepsItsLastPose();
    void draggingAHandleMovesTheTargetAlongItsAxis();
    void variationsAreAddedToTheData();
    void keysFromAKitchenDemoPreviewAndUndo();
    void cleanupTestCase() { window_.reset(); }

private:
    void shoot(const QString& name);
    void press(int key, int times = 1, Qt::KeyboardModifiers modifiers = Qt::NoModifier);
    // Presses the arrow keys until the target is within 1 mm of `world` (1 cm, then 1 mm steps).
    void moveTargetTo(const Eigen::Vector3d& world);
    Eigen::Vector3d target() const { return authoring()->state().target.translation(); }
    sb::AuthoringController* authoring() const { return window_->authoring(); }
    sb::AuthorPanel* panel() const { return authoring()->panel(); }
    int demos() const { return window_->data()->panel()->model()->rowCount(); }

    QTemporaryDir temp_;
    std::unique_ptr<sb::MainWindow> window_;
};

void AuthoringTest::initTestCase() {
    window_ = std::make_unique<sb::MainWindow>();
    sb::test::quietPrompts(*window_);
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QSignalSpy imported(window_->data(), &sb::DataController::importFinished);
    window_->session()->newFromKitchen(temp_.filePath("kitchen"));
    QVERIFY(imported.wait(kImportTimeoutMs));
    QCOMPARE(demos(), 40);
    QTRY_VERIFY(!window_->robotView()->isLoading());
    auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("authorDock"));
    QVERIFY(dock);
    dock->raise();
}

void AuthoringTest::shoot(const QString& name) {
    const QString dir = qEnvironmentVariable("SKILLBENCH_SHOTS");
    if (dir.isEmpty()) return;
    QTest::qWait(400);  // llvmpipe draws the 3D view a few frames late
    // The screen, not grab(): grab() leaves the 3D view's own window out.
    const QRect r = window_->frameGeometry();
    const QPixmap shot = window_->screen()->grabWindow(0, r.x(), r.y(), r.width(), r.height());
    QVERIFY(shot.save(dir + "/" + name + ".png"));
}

void AuthoringTest::press(int key, int times, Qt::KeyboardModifiers modifiers) {
    for (int i = 0; i < times; ++i)
        QTest::keyClick(panel()->pad(), static_cast<Qt::Key>(key), modifiers);
}

void AuthoringTest::moveTargetTo(const Eigen::Vector3d& world) {
    const int keys[3][2] = {{Qt::Key_Up, Qt::Key_Down},
                            {Qt::Key_Left, Qt::Key_Right},
                            {Qt::Key_PageUp, Qt::Key_PageDown}};
    for (int axis = 0; axis < 3; ++axis) {
        for (const auto& [step, modifiers] :
             {std::pair{0.01, Qt::KeyboardModifiers()},
              std::pair{0.001, Qt::KeyboardModifiers(Qt::ShiftModifier)}}) {
            const double d = world[axis] - target()[axis];
            const int n = static_cast<int>(std::floor(std::abs(d) / step + 1e-6));
            press(keys[axis][d > 0 ? 0 : 1], n, modifiers);
        }
    }
}

void AuthoringTest::authorAPickByKeyboardPreviewSaveAndUndo() {
    // The scene: the tomato in the middle of "left of stove".
    panel()->objectChoice()->setCurrentText(QStringLiteral("tomato"));
    panel()->regionChoice()->setCurrentText(QStringLiteral("left of stove"));
    QTest::mouseClick(panel()->placeButton(), Qt::LeftButton);
    const sb::KitchenScene& scene = authoring()->state().scene;
    const int tomato = scene.findObject("tomato");
    const sb::Region& region = scene.regions[scene.findRegion("left of stove")];
    const Eigen::Vector3d at = scene.initial[tomato].pose.position;
    QCOMPARE(at.head<2>(), region.demoCenter);
    const Eigen::Vector3d grasp = at + scene.objects[tomato].grasp;
    QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Place tomato in left of stove"));
    shoot(QStringLiteral("author_1_scene"));

    // Four keys (and a fifth) by keyboard: home, above the tomato, at its grasp point, closed
    // there, lifted.
    panel()->pad()->setFocus();
    press(Qt::Key_Return);
    moveTargetTo(grasp + Eigen::Vector3d(0.0, 0.0, 0.1));
    QVERIFY2(authoring()->follows(), qPrintable(authoring()->why()));
    press(Qt::Key_Return);
    press(Qt::Key_PageDown, 10);
    QVERIFY((target() - grasp).norm() < 0.002);
    press(Qt::Key_Return);
    press(Qt::Key_Space);
    press(Qt::Key_Return);
    press(Qt::Key_PageUp, 10);
    press(Qt::Key_Return);
    const std::vector<sb::Keyframe>& keys = authoring()->state().keys;
    QCOMPARE(keys.size(), std::size_t{5});
    QCOMPARE(panel()->keys()->rowCount(), 5);
    QCOMPARE(keys[0].object, std::string());
    QCOMPARE(keys[2].object, std::string("tomato"));  // near it: relative, so variations carry it
    QCOMPARE(keys[2].gripper, 1.0);
    QCOMPARE(keys[3].gripper, 0.0);
    QCOMPARE(keys[4].time, 8.0);
    QVERIFY(panel()->keys()->data(panel()->keys()->index(3, sb::KeyTableModel::Gripper),
                                  Qt::DisplayRole) == QStringLiteral("closed"));
    panel()->setLabel(QStringLiteral("pick(left of stove)"));
    emit panel()->labelChanged(panel()->label());
    QCOMPARE(authoring()->state().label, std::string("pick(left of stove)"));
    shoot(QStringLiteral("author_2_keys"));

    // Preview: the motion in the simulator, its grasp marked on the timeline.
    QTest::mouseClick(panel()->previewButton(), Qt::LeftButton);
    QVERIFY2(panel()->result()->text().startsWith("Preview: it works"),
             qPrintable(panel()->result()->text()));
    QVERIFY(panel()->result()->text().contains("grasp tomato"));
    sb::RobotViewPanel* view = window_->robotView()->panel();
    QVERIFY(view->replay());
    // A mark per key at 0, 2, 4, 6 and 8 s, and the grasp as the gripper closes (5 s of 8).
    const std::vector<double>& marks = view->timeline()->marks();
    QCOMPARE(marks.size(), std::size_t{6});
    QVERIFY(std::abs(marks[3] - 5.0 / 8.0) < 0.05);
    QCOMPARE(marks[4], 6.0 / 8.0);
    shoot(QStringLiteral("author_3_preview"));

    // Undo takes the label and then the last key back, redo brings them again.
    QUndoStack* undo = window_->undoStack();
    QCOMPARE(undo->undoText(), QStringLiteral("Label the demonstration"));
    undo->undo();
    QCOMPARE(authoring()->state().label, std::string());
    QCOMPARE(panel()->label(), QString());
    QCOMPARE(undo->undoText(), QStringLiteral("Add key 5"));
    undo->undo();
    QCOMPARE(authoring()->state().keys.size(), std::size_t{4});
    QCOMPARE(panel()->keys()->rowCount(), 4);
    QCOMPARE(undo->undoText(), QStringLiteral("Move the gripper"));  // ten presses, one step
    for (int i = 0; i < 2; ++i) undo->redo();
    QCOMPARE(authoring()->state().keys.size(), std::size_t{5});
    QCOMPARE(authoring()->state().label, std::string("pick(left of stove)"));

    // Save: a CSV and its scene in the data folder, the table shows 41 demos.
    QSignalSpy imported(window_->data(), &sb::DataController::importFinished);
    QTest::mouseClick(panel()->saveButton(), Qt::LeftButton);
    QVERIFY(imported.wait(kImportTimeoutMs));
    QCOMPARE(demos(), 41);
    QVERIFY(QFileInfo::exists(temp_.filePath("kitchen/demo_040.csv")));
    QVERIFY(QFileInfo::exists(temp_.filePath("kitchen/demo_040.scene.json")));
    QVERIFY(authoring()->confirmDiscard());  // saved: nothing to ask
    shoot(QStringLiteral("author_4_saved"));
}

void AuthoringTest::anUnreachableTargetTurnsTheArmRedAndKeepsItsLastPose() {
    const int before = window_->undoStack()->index();
    const Eigen::Vector3d start = target();
    // Down into the counter: the arm stops where it last could go and is drawn red.
    const auto wrist = [&]() -> Eigen::Vector3d {
        for (const sb::Drawable& d : window_->robotView()->panel()->shownScene().drawables)
            if (d.id.rfind("robot/wrist_3_link", 0) == 0) return d.pose.translation();
        return Eigen::Vector3d::Zero();
    };
    press(Qt::Key_PageDown, 25);
    QVERIFY(!authoring()->follows());
    QVERIFY2(authoring()->why().contains("inside the"), qPrintable(authoring()->why()));
    QVERIFY(panel()->status()->text().startsWith("The arm cannot follow"));
    QCOMPARE(target().z(), start.z() - 0.25);  // the target went where it was asked
    const Eigen::Vector3d stuck = wrist();
    press(Qt::Key_PageDown);
    QCOMPARE(wrist(), stuck);  // the arm stays put
    bool red = false;
    for (const sb::Drawable& d : window_->robotView()->panel()->shownScene().drawables)
        red = red || (d.id.rfind("robot/", 0) == 0 && d.color[0] > 0.8F && d.color[1] < 0.2F);
    QVERIFY(red);
    press(Qt::Key_Return);
    QCOMPARE(authoring()->state().keys.size(), std::size_t{5});  // no key where it cannot go
    QVERIFY(panel()->result()->text().startsWith("No key added"));
    shoot(QStringLiteral("author_5_unreachable"));
    // The presses in a row are one undo step.
    QCOMPARE(window_->undoStack()->index(), before + 1);
    window_->undoStack()->undo();
    QVERIFY((target() - start).norm() < 1e-12);
    QVERIFY(authoring()->follows());
}

void AuthoringTest::draggingAHandleMovesTheTargetAlongItsAxis() {
    sb::RobotView* view = window_->robotView()->panel()->view();
    QWindow* surface = view->surface();
    const QSize size = surface->size();
    const Eigen::Isometry3d from = authoring()->state().target;
    const sb::Camera camera = view->camera();
    const auto tip = sb::projectToPixel(camera, size.width(), size.height(),
                                        from.translation() + Eigen::Vector3d(0.1, 0, 0));
    const auto further = sb::projectToPixel(camera, size.width(), size.height(),
                                            from.translation() + Eigen::Vector3d(0.15, 0, 0));
    QVERIFY(tip && further);
    const QPointF a(tip->x(), tip->y()), b(further->x(), further->y());
    QVERIFY2(view->rayAt(a).direction.norm() > 0.99, "a ray through the pixel");
    const auto send = [&](QEvent::Type type, const QPointF& p, Qt::MouseButtons buttons) {
        QMouseEvent e(type, p, surface->mapToGlobal(p.toPoint()), Qt::LeftButton, buttons,
                      Qt::NoModifier);
        QApplication::sendEvent(surface, &e);
    };
    send(QEvent::MouseButtonPress, a, Qt::LeftButton);
    send(QEvent::MouseMove, b, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, b, Qt::NoButton);
    const Eigen::Vector3d moved = authoring()->state().target.translation() - from.translation();
    QVERIFY2(std::abs(moved.x() - 0.05) < 0.01, qPrintable(QString::number(moved.x())));
    QVERIFY(std::abs(moved.y()) < 1e-12 && std::abs(moved.z()) < 1e-12);
    QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Drag the gripper"));
    QVERIFY((view->camera().eye - camera.eye).norm() < 1e-6);  // the camera did not move
    shoot(QStringLiteral("author_6_dragged"));
    window_->undoStack()->undo();
    QVERIFY((authoring()->state().target.translation() - from.translation()).norm() < 1e-12);
}

void AuthoringTest::variationsAreAddedToTheData() {
    QSignalSpy finished(authoring(), &sb::AuthoringController::variationsFinished);
    QSignalSpy imported(window_->data(), &sb::DataController::importFinished);
    panel()->variationCount()->setValue(3);
    QTest::mouseClick(panel()->variationsButton(), Qt::LeftButton);
    QVERIFY(finished.wait(kImportTimeoutMs));
    QVERIFY2(finished.first().first().toString().startsWith("kept 3 of"),
             qPrintable(finished.first().first().toString()));
    QVERIFY(imported.wait(kImportTimeoutMs));
    QCOMPARE(demos(), 44);
    shoot(QStringLiteral("author_7_variations"));
}

void AuthoringTest::keysFromAKitchenDemoPreviewAndUndo() {
    window_->data()->panel()->selectDemos({0});
    auto* from = panel()->findChild<QPushButton*>(QStringLiteral("authorFromDemo"));
    QVERIFY(from);
    const std::size_t before = authoring()->state().keys.size();
    QTest::mouseClick(from, Qt::LeftButton);
    const std::vector<sb::Keyframe>& keys = authoring()->state().keys;
    QVERIFY2(keys.size() >= 5, qPrintable(panel()->result()->text()));
    // Its label from labels.json beside it, its kitchen from demo_000.scene.json.
    QVERIFY(!authoring()->state().label.empty());
    QCOMPARE(panel()->label(), QString::fromStdString(authoring()->state().label));
    QTest::mouseClick(panel()->previewButton(), Qt::LeftButton);
    QVERIFY2(panel()->result()->text().startsWith("Preview: it works"),
             qPrintable(panel()->result()->text()));
    shoot(QStringLiteral("author_8_from_demo"));
    QCOMPARE(window_->undoStack()->undoText(), QStringLiteral("Keys from demo_000"));
    window_->undoStack()->undo();
    QCOMPARE(authoring()->state().keys.size(), before);
}

}  // namespace

QTEST_MAIN(AuthoringTest)
#include "authoring_test.moc"
