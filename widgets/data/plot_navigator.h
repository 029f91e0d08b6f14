// Zoom, pan, a hover read-out and a vertical cursor over a Qt Charts view with one horizontal
// (time) and one vertical (value) QValueAxis: the mouse side of the channel plot.
#pragma once

#include <QObject>
#include <QPointF>
#include <QPointer>
#include <functional>
#include <optional>

class QChart;
class QChartView;
class QGraphicsEllipseItem;
class QGraphicsLineItem;
class QGraphicsPolygonItem;
class QLabel;
class QLineSeries;
class QMouseEvent;
class QValueAxis;
class QWheelEvent;

namespace sb {

// An axis range, min < max.
struct AxisRange {
    double min = 0.0;
    double max = 1.0;
    double width() const { return max - min; }
    bool operator==(const AxisRange&) const = default;
};

class PlotNavigator : public QObject {
    Q_OBJECT

public:
    // What the read-out says of a point of a line series (empty: that series is not read out).
    using Describe = std::function<QString(const QLineSeries& series, QPointF point)>;
    // A point further than this from the mouse is not read out.
    static constexpr double kReadoutPixels = 30.0;
    // One wheel notch shows this share of the range (Ctrl+wheel: of the value range).
    static constexpr double kZoomPerNotch = 0.8;

    PlotNavigator(QChartView* view, Describe describe, QObject* parent = nullptr);

    // The chart's new axes, their ranges now the full view. The time range shown before is kept
    // (within the new full range) unless forgetZoom() was called since; the values start full.
    void setAxes(QValueAxis* time, QValueAxis* value);
    // The next setAxes shows the full view (new data or another selection).
    void forgetZoom();
    void resetZoom();
    bool isZoomed() const;
    AxisRange fullTime() const { return fullTime_; }
    AxisRange fullValue() const { return fullValue_; }

    // A vertical line at this time (axis units); nullopt hides it.
    void setCursor(std::optional<double> time);
    std::optional<double> cursor() const { return cursor_; }
    QGraphicsLineItem* cursorLine() const { return cursorLine_; }
    QLabel* readout() const { return readout_; }

signals:
    void zoomChanged(bool zoomed);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    bool onMouse(QMouseEvent* event);
    bool onWheel(QWheelEvent* event);
    void pan(QPointF viewportPos);
    void showRange(QValueAxis* axis, AxisRange range, AxisRange full);
    // Viewport pixels to chart coordinates, and the plot area in them.
    QPointF chartPos(QPointF viewportPos) const;
    QPointF valueAt(QPointF chartPos) const;
    QPointF positionOf(QPointF value) const;
    void updateReadout(QPointF viewportPos);
    void hideReadout();
    void updateCursorLine();
    void updateTicks();
    void notifyZoom();

    QChartView* view_;
    QWidget* viewport_ = nullptr;  // view_->viewport(), watched by the event filter
    QChart* chart_;
    Describe describe_;
    QPointer<QValueAxis> time_;
    QPointer<QValueAxis> value_;
    AxisRange fullTime_;
    AxisRange fullValue_;
    std::optional<AxisRange> keptTime_;  // the time zoom to show again after setAxes
    bool zoomed_ = false;
    std::optional<double> cursor_;
    QGraphicsLineItem* cursorLine_;
    QGraphicsPolygonItem* cursorHead_;  // a playhead's triangle: not one more line of data
    QGraphicsEllipseItem* dot_;
    QLabel* readout_;
    // Dragging: where the press was and the ranges then.
    std::optional<QPointF> dragFrom_;
    AxisRange dragTime_;
    AxisRange dragValue_;
};

}  // namespace sb
