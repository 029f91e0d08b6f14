// The Channels step under a real display: Baxter-style logs (padded headers, a 55..96 gripper,
// a data frame that is not the robot's base) open with the detected map shown as a form and the
// first demo previewed on the robot; an edited gripper range and frame import again, are shown
// by the preview, and are saved in the project and read back when it is reopened. The channel
// plot under the mouse: the wheel zooms, a drag pans, a double-click shows it all, hovering reads
// out the nearest point; the replay's time is its cursor, and several demos take the colours of
// their paths in the 3D view.
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGraphicsLineItem>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPushButton>
#include <QSet>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>

#include "core/render/demo_palette.h"
#include "core/render/kitchen_replay.h"
#include "tests/support/foreign_demos.h"
#include "tests/widgets/quiet_prompts.h"
#include "widgets/data/channel_plot.h"
#include "widgets/data/channels_dialog.h"
#include "widgets/data/data_controller.h"
#include "widgets/data/demonstrations_panel.h"
#include "widgets/data/plot_navigator.h"
#include "widgets/robot_view/robot_view_controller.h"
#include "widgets/robot_view/robot_view_panel.h"
#include "widgets/robot_view/timeline.h"
#include "widgets/shell/app_settings.h"
#include "widgets/shell/main_window.h"
#include "widgets/shell/project_session.h"

namespace {

constexpr int kImportTimeoutMs = 60000;

bool waitForImport(sb::MainWindow& window, const std::function<void()>& start) {
    QSignalSpy spy(window.data(), &sb::DataController::importFinished);
    start();
    if (!spy.wait(kImportTimeoutMs)) return false;
    return spy.first().first().toBool();
}

// The window at a size that shows every dock, with `path` imported.
bool showAndImport(sb::MainWindow& window, const QString& path) {
    window.resize(1500, 950);
    window.show();
    return QTest::qWaitForWindowExposed(&window) &&
           waitForImport(window, [&] { window.data()->importPath(path); });
}

// Two demos of x, y, z whose x lines lie apart: demo_a over 4 s, demo_b over 6 s.
std::shared_ptr<const sb::Dataset> twoDemos() {
    auto dataset = std::make_shared<sb::Dataset>();
    dataset->channels = {"x", "y", "z"};
    const auto demo = [](std::string id, double duration, double xStart) {
        sb::Demonstration d;
        d.id = std::move(id);
        d.duration = duration;
        d.time = Eigen::VectorXd::LinSpaced(41, 0.0, 1.0);
        d.values.resize(41, 3);
        for (int i = 0; i < 41; ++i) {
            const double t = d.time(i);
            d.values.row(i) << xStart + t, 2.0 + t, 4.0 - t;
        }
        return d;
    };
    dataset->demos = {demo("demo_a", 4.0, 0.0), demo("demo_b", 6.0, -1.0)};
    return dataset;
}

QValueAxis* timeAxis(const sb::ChannelPlot& plot) {
    return qobject_cast<QValueAxis*>(plot.chart()->axes(Qt::Horizontal).value(0));
}

QValueAxis* valueAxis(const sb::ChannelPlot& plot) {
    return qobject_cast<QValueAxis*>(plot.chart()->axes(Qt::Vertical).value(0));
}

double width(const QValueAxis* axis) { return axis->max() - axis->min(); }

// The viewport pixel at this share of the plot area's width and height (from the bottom left).
QPoint plotAreaPoint(const sb::ChannelPlot& plot, double u, double v) {
    const QRectF area = plot.chart()->plotArea();
    const QPointF inChart(area.left() + u * area.width(), area.bottom() - v * area.height());
    return plot.chartView()->mapFromScene(plot.chart()->mapToScene(inChart));
}

// The viewport pixel where Qt Charts draws this (time, value).
QPoint pixelOf(const sb::ChannelPlot& plot, QPointF value) {
    QChart* chart = plot.chart();
    const QPointF inChart = chart->mapToPosition(value, chart->series().value(0));
    return plot.chartView()->mapFromScene(chart->mapToScene(inChart));
}

void wheel(sb::ChannelPlot& plot, QPoint at, int delta, Qt::KeyboardModifiers modifiers = {}) {
    QWidget* viewport = plot.chartView()->viewport();
    QWheelEvent event(at, viewport->mapToGlobal(at), QPoint(), QPoint(0, delta), Qt::NoButton,
                      modifiers, Qt::NoScrollPhase, false);
    QApplication::sendEvent(viewport, &event);
}

QStringList visibleMarkers(const QChart* chart) {
    QStringList labels;
    for (QLegendMarker* marker : chart->legend()->markers()) {
        if (marker->isVisible()) labels << marker->label();
    }
    return labels;
}

QColor demoQColor(std::size_t i) {
    const sb::Rgba c = sb::demoColour(i);
    return QColor::fromRgbF(c[0], c[1], c[2], c[3]);
}

// A plot of both demos, shown and laid out.
bool showTwoDemos(sb::ChannelPlot& plot, QSize size = {900, 520}) {
    plot.resize(size);
    plot.setDataset(twoDemos());
    plot.setDemos({0, 1});
    plot.show();
    if (!QTest::qWaitForWindowExposed(&plot)) return false;
    QTest::qWait(100);  // the chart lays out its plot area and legend on the next passes
    return !plot.chart()->plotArea().isEmpty();
}

QString shotDir() {
    QString dir = qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = QStringLiteral("/tmp/plotshots");
    QDir().mkpath(dir);
    return dir;
}

// A mouse move handed straight to the widget and handled at once: the X server's pointer, which
// the other GUI tests sharing the display move and cover, plays no part.
void hover(QWidget* widget, QPoint at) {
    QMouseEvent move(QEvent::MouseMove, at, widget->mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                     Qt::NoModifier);
    QApplication::sendEvent(widget, &move);
}

}  // namespace

class ChannelsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void detectedMapIsAFormWhoseEditsImportAgainAndAreSaved();
    void plotZoomsWithTheWheelPansByDragAndResetsOnDoubleClick();
    void plotReadsOutTheNearestPointUnderTheMouse();
    void plotCursorIsTheReplayTimeOnItsTimeAxis();
    void twoDemosTakeTheColoursOfTheirPathsAndTheLegendNamesThem();
    void plotCursorFollowsTheTimelineOfTheDemosReplayed();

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
    QVERIFY(showAndImport(window, logs_));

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

void ChannelsTest::plotZoomsWithTheWheelPansByDragAndResetsOnDoubleClick() {
    sb::ChannelPlot plot;
    QVERIFY(showTwoDemos(plot));
    QWidget* viewport = plot.chartView()->viewport();
    QValueAxis* time = timeAxis(plot);
    const double fullMin = time->min(), fullMax = time->max();
    QCOMPARE(fullMin, 0.0);
    QCOMPARE(fullMax, 6.0);  // demo_b's 6 s
    QVERIFY(!plot.resetZoomButton()->isEnabled());

    // A notch a quarter of the way in: 0.8 of the time shown, the time under the mouse kept.
    const QPoint quarter = plotAreaPoint(plot, 0.25, 0.5);
    wheel(plot, quarter, 120);
    QVERIFY(std::abs(width(time) - 0.8 * 6.0) < 1e-9);
    QVERIFY2(std::abs(time->min() + 0.25 * width(time) - 1.5) < 0.02,
             qPrintable(QStringLiteral("%1 .. %2").arg(time->min()).arg(time->max())));
    QVERIFY(plot.resetZoomButton()->isEnabled());

    // Ctrl+wheel zooms the values and leaves the time alone.
    QValueAxis* value = valueAxis(plot);
    const double valueWidth = width(value);
    const double zoomedMin = time->min();
    wheel(plot, plotAreaPoint(plot, 0.5, 0.5), 120, Qt::ControlModifier);
    QVERIFY(std::abs(width(value) - 0.8 * valueWidth) < 1e-9);
    QCOMPARE(time->min(), zoomedMin);

    // Dragging left by a tenth of the plot shows a tenth of the range later.
    wheel(plot, plotAreaPoint(plot, 0.5, 0.5), 240);
    const double before = time->min(), shown = width(time);
    const QPoint from = plotAreaPoint(plot, 0.5, 0.5);
    const int dx = static_cast<int>(plot.chart()->plotArea().width() / 10);
    QTest::mousePress(viewport, Qt::LeftButton, {}, from);
    QTest::mouseMove(viewport, from - QPoint(dx / 2, 0));
    QTest::mouseMove(viewport, from - QPoint(dx, 0));
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, from - QPoint(dx, 0));
    const double shift = dx / plot.chart()->plotArea().width() * shown;
    QVERIFY2(std::abs(time->min() - (before + shift)) < 1e-6,
             qPrintable(QStringLiteral("%1 -> %2").arg(before).arg(time->min())));
    QVERIFY(std::abs(width(time) - shown) < 1e-9);

    // Another channel ticked is the same stretch of time: the zoom stays.
    const double panned = time->min();
    plot.setChannelShown(2, false);
    time = timeAxis(plot);
    QVERIFY(std::abs(time->min() - panned) < 1e-9);
    QVERIFY(std::abs(width(time) - shown) < 1e-9);
    QTest::qWait(50);

    // A double-click shows the whole plot.
    QTest::mouseDClick(viewport, Qt::LeftButton, {}, plotAreaPoint(plot, 0.5, 0.5));
    QCOMPARE(time->min(), fullMin);
    QCOMPARE(time->max(), fullMax);
    QVERIFY(!plot.resetZoomButton()->isEnabled());

    // So does the button; and another selection starts from the whole plot.
    wheel(plot, plotAreaPoint(plot, 0.5, 0.5), 360);
    QVERIFY(width(time) < 3.5);
    plot.resetZoomButton()->click();
    QCOMPARE(width(time), 6.0);
    wheel(plot, plotAreaPoint(plot, 0.5, 0.5), 360);
    plot.setDemos({1, 0});
    QCOMPARE(timeAxis(plot)->min(), 0.0);
    QCOMPARE(timeAxis(plot)->max(), 6.0);
    QVERIFY(!plot.resetZoomButton()->isEnabled());
}

void ChannelsTest::plotReadsOutTheNearestPointUnderTheMouse() {
    sb::ChannelPlot plot;
    QVERIFY(showTwoDemos(plot));
    QWidget* viewport = plot.chartView()->viewport();
    QLabel* readout = plot.navigator()->readout();
    QVERIFY(!readout->isVisible());

    // Half way through demo_b (3 s) its x is -0.5; demo_a's x there is 0.75, far off.
    hover(viewport, pixelOf(plot, {3.0, -0.5}) + QPoint(4, -3));
    QVERIFY(readout->isVisible());
    const QStringList lines = readout->text().split('\n');
    QCOMPARE(lines.size(), 3);
    QCOMPARE(lines[0], QStringLiteral("demo_b"));
    QCOMPARE(lines[1], QStringLiteral("t = 3.00 s"));
    QVERIFY2(lines[2].startsWith(QStringLiteral("x = ")), qPrintable(lines[2]));
    QVERIFY2(std::abs(lines[2].mid(4).toDouble() + 0.5) < 0.03, qPrintable(lines[2]));

    // demo_a's x half way (2 s) is 0.5: another line, another demo.
    hover(viewport, pixelOf(plot, {2.0, 0.5}));
    QCOMPARE(readout->text(), QStringLiteral("demo_a\nt = 2.00 s\nx = 0.5"));

    // Far from every line, and outside the plot: nothing to read.
    hover(viewport, pixelOf(plot, {5.4, 1.0}));
    QVERIFY(!readout->isVisible());
    hover(viewport, pixelOf(plot, {3.0, -0.5}));
    QVERIFY(readout->isVisible());
    hover(viewport, QPoint(2, 2));
    QVERIFY(!readout->isVisible());
}

void ChannelsTest::plotCursorIsTheReplayTimeOnItsTimeAxis() {
    sb::ChannelPlot plot;
    QVERIFY(showTwoDemos(plot));
    QGraphicsLineItem* line = plot.navigator()->cursorLine();
    QVERIFY(!plot.cursorTime());  // nothing replayed yet
    QVERIFY(!line->isVisible());

    // The 3D view replays the first demo: half its replay is half of demo_a's 4 s.
    plot.setCursor(0.5);
    QCOMPARE(plot.cursorTime().value_or(-1.0), 2.0);
    QVERIFY(line->isVisible());
    const QRectF area = plot.chart()->plotArea();
    const QPointF at = plot.chart()->mapToPosition({2.0, 0.0}, plot.chart()->series().value(0));
    QVERIFY(std::abs(line->line().x1() - at.x()) < 0.5);
    QVERIFY(std::abs(line->line().x2() - at.x()) < 0.5);
    QCOMPARE(line->line().y1(), area.top());
    QCOMPARE(line->line().y2(), area.bottom());

    // On the normalized axis, the same share of it.
    plot.setTimeAxis(sb::ChannelPlot::TimeAxis::Normalized);
    QCOMPARE(plot.cursorTime().value_or(-1.0), 0.5);
    plot.setTimeAxis(sb::ChannelPlot::TimeAxis::Seconds);

    // A skill is replayed over its demos' mean duration: 5 s, so half is 2.5 s.
    sb::Decoding decoded;
    decoded.times = Eigen::VectorXd::LinSpaced(11, 0.0, 1.0);
    decoded.mean = Eigen::MatrixXd::Constant(11, 3, 1.0);
    decoded.sigma = Eigen::MatrixXd::Constant(11, 3, 0.1);
    plot.setBand(sb::PlotBand{QStringLiteral("Skill 1"), {"x", "y", "z"}, decoded});
    QCOMPARE(plot.cursorTime().value_or(-1.0), 2.5);
    QVERIFY(line->isVisible());
    plot.setBand(std::nullopt);

    // Zoomed away from the cursor, no line is drawn at the plot's edge.
    wheel(plot, plotAreaPoint(plot, 0.95, 0.5), 600);
    QVERIFY(timeAxis(plot)->min() > 2.0);
    QVERIFY(!line->isVisible());
    // Nothing plotted, no cursor.
    plot.setDemos({});
    QVERIFY(!plot.cursorTime());
    QVERIFY(!line->isVisible());
}

void ChannelsTest::twoDemosTakeTheColoursOfTheirPathsAndTheLegendNamesThem() {
    sb::ChannelPlot plot;
    QVERIFY(showTwoDemos(plot, {460, 480}));  // about the Demonstrations dock's size
    QChart* chart = plot.chart();
    // Demo-major, channel-minor: demo_a's x, y, z, demo_b's, then the channels' legend key.
    const QList<QAbstractSeries*> series = chart->series();
    QCOMPARE(series.size(), 9);
    const Qt::PenStyle styles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    for (int d = 0; d < 2; ++d) {
        for (int c = 0; c < 3; ++c) {
            auto* line = qobject_cast<QLineSeries*>(series[d * 3 + c]);
            QVERIFY(line);
            QCOMPARE(line->name(), d == 0 ? QStringLiteral("demo_a") : QStringLiteral("demo_b"));
            // The colour of the demo's path in the 3D view; the style says the channel.
            QCOMPARE(line->pen().color(), demoQColor(static_cast<std::size_t>(d)));
            QCOMPARE(line->pen().style(), styles[c]);
        }
    }
    for (int c = 0; c < 3; ++c) {
        auto* key = qobject_cast<QLineSeries*>(series[6 + c]);
        QCOMPARE(key->name(), QString::fromStdString(std::string(1, char('x' + c))));
        QCOMPARE(key->count(), 0);
        QCOMPARE(key->pen().style(), styles[c]);
    }
    QTRY_COMPARE(visibleMarkers(chart), (QStringList{"demo_a", "demo_b", "x", "y", "z"}));
    QCOMPARE(chart->legend()->markerShape(), QLegend::MarkerShapeFromSeries);

    // Zoomed in, with the replay half way: what the user sees in the dock.
    plot.setCursor(0.5);
    wheel(plot, plotAreaPoint(plot, 0.4, 0.5), 240);
    hover(plot.chartView()->viewport(), pixelOf(plot, {3.0, -0.5}));
    QVERIFY(plot.navigator()->readout()->isVisible());
    QVERIFY(plot.grab().save(shotDir() + "/channel_plot_two_demos.png"));

    // One demo: a colour per channel again, and the legend names the channels.
    plot.setDemos({1});
    QCOMPARE(chart->series().size(), 3);
    QSet<QRgb> colours;
    for (QAbstractSeries* s : chart->series())
        colours.insert(qobject_cast<QLineSeries*>(s)->pen().color().rgba());
    QCOMPARE(colours.size(), 3);
    QTRY_COMPARE(visibleMarkers(chart), (QStringList{"x", "y", "z"}));
}

void ChannelsTest::plotCursorFollowsTheTimelineOfTheDemosReplayed() {
    sb::MainWindow window;
    sb::test::quietPrompts(window);
    QVERIFY(showAndImport(window, logs_));
    if (sb::ChannelsDialog* dialog = window.data()->channels()) dialog->close();
    sb::DemonstrationsPanel* panel = window.data()->panel();
    sb::ChannelPlot* plot = panel->plot();
    panel->selectDemos({0, 1});
    // The arm's IK runs on a worker thread: the replay of both demos comes a moment later.
    const auto showsBoth = [&] {
        const sb::RobotViewPanel* v = window.robotView()->panel();
        if (!v || !v->replay()) return false;
        const auto lines = v->replay()->describe(0.0).polylines;
        return std::any_of(lines.begin(), lines.end(),
                           [](const auto& l) { return l.id == "demo/1"; });
    };
    QTRY_VERIFY_WITH_TIMEOUT(showsBoth(), 20000);
    sb::RobotViewPanel* view = window.robotView()->panel();

    // The robot plays the first demo; the plot's cursor is at its time.
    const sb::Dataset& dataset = *window.session()->dataset();
    view->timeline()->setTime(0.5);
    QVERIFY(plot->cursorTime().has_value());
    QVERIFY(std::abs(*plot->cursorTime() - 0.5 * dataset.demos[0].duration) < 1e-9);
    view->timeline()->setTime(1.0);
    QVERIFY(std::abs(*plot->cursorTime() - dataset.demos[0].duration) < 1e-9);

    // Each demo's lines have the colour of its path in the 3D view.
    const sb::SceneDescription scene = view->replay()->describe(0.0);
    for (std::size_t d = 0; d < 2; ++d) {
        const std::string id = "demo/" + std::to_string(d);
        const auto path = std::find_if(scene.polylines.begin(), scene.polylines.end(),
                                       [&](const sb::Polyline& p) { return p.id == id; });
        QVERIFY(path != scene.polylines.end());
        QVERIFY(path->color == sb::demoColour(d));
        const QString name = QString::fromStdString(dataset.demos[d].id);
        bool found = false;
        for (QAbstractSeries* s : plot->chart()->series()) {
            auto* line = qobject_cast<QLineSeries*>(s);
            if (!line || line->name() != name) continue;
            found = true;
            const sb::Rgba c = path->color;
            QCOMPARE(line->pen().color(), QColor::fromRgbF(c[0], c[1], c[2], c[3]));
        }
        QVERIFY2(found, qPrintable(name));
    }
    wheel(*plot, plotAreaPoint(*plot, 0.5, 0.5), 120);
    view->timeline()->setTime(0.4);
    QTest::qWait(300);
    QVERIFY(window.grab().save(shotDir() + "/channel_plot_window.png"));
}

QTEST_MAIN(ChannelsTest)
#include "channels_test.moc"
