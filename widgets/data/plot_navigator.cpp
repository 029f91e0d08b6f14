// Zooming and panning by mouse, the nearest point read out on hover, and the replay's cursor.
#include "widgets/data/plot_navigator.h"

#include <QChart>
#include <QChartView>
#include <QGraphicsEllipseItem>
#include <QGraphicsLineItem>
#include <QGraphicsPolygonItem>
#include <QLabel>
#include <QLineSeries>
#include <QMouseEvent>
#include <QPen>
#include <QToolTip>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace sb {
namespace {

// Zoomed in no further than this share of the full range: the labels would all read the same.
constexpr double kMinZoom = 1e-4;

AxisRange rangeOf(const QValueAxis* axis) { return {axis->min(), axis->max()}; }

// `range` moved and shrunk to lie within `full`.
AxisRange clamped(AxisRange range, AxisRange full) {
    const double width = std::clamp(range.width(), full.width() * kMinZoom, full.width());
    double min = std::clamp(range.min, full.min, full.max - width);
    return {min, min + width};
}

// `range` scaled by `factor` about `at`, which stays where it is on screen.
AxisRange zoomedAbout(AxisRange range, double at, double factor) {
    return {at - (at - range.min) * factor, at + (range.max - at) * factor};
}

// Ticks at round numbers (1, 2 or 5 times a power of ten), about one per `spacing` pixels of
// the axis' `pixels`, labelled with the decimals they need: a zoomed axis would read 0.9, 2.1.
void roundTicks(QValueAxis* axis, double pixels, double spacing) {
    const double ticks = std::clamp(pixels / spacing, 2.0, 8.0);
    const double raw = (axis->max() - axis->min()) / ticks;
    if (!(raw > 0.0)) return;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double r = raw / magnitude;
    const double step = (r < 1.5 ? 1.0 : r < 3.0 ? 2.0 : r < 7.0 ? 5.0 : 10.0) * magnitude;
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0.0);
    axis->setTickInterval(step);
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    axis->setLabelFormat(QStringLiteral("%.%1f").arg(decimals));
}

bool sameRange(AxisRange a, AxisRange b) {
    const double tolerance = 1e-9 * std::max(1.0, b.width());
    return std::abs(a.min - b.min) <= tolerance && std::abs(a.max - b.max) <= tolerance;
}

}  // namespace

PlotNavigator::PlotNavigator(QChartView* view, Describe describe, QObject* parent)
    : QObject(parent),
      view_(view),
      chart_(view->chart()),
      describe_(std::move(describe)),
      cursorLine_(new QGraphicsLineItem(chart_)),
      cursorHead_(new QGraphicsPolygonItem(chart_)),
      dot_(new QGraphicsEllipseItem(-4.0, -4.0, 8.0, 8.0, chart_)),
      readout_(new QLabel(view->viewport())) {
    QPen cursorPen(QColor(20, 20, 20, 170));
    cursorPen.setWidthF(1.5);
    cursorLine_->setPen(cursorPen);
    cursorLine_->setZValue(1000);
    cursorLine_->hide();
    cursorHead_->setPolygon(QPolygonF({{-5.0, 0.0}, {5.0, 0.0}, {0.0, 7.0}}));
    cursorHead_->setPen(Qt::NoPen);
    cursorHead_->setBrush(cursorPen.color());
    cursorHead_->setZValue(1000);
    cursorHead_->hide();
    dot_->setZValue(1001);
    dot_->setBrush(Qt::white);
    dot_->hide();
    readout_->setObjectName(QStringLiteral("plotReadout"));
    readout_->setAttribute(Qt::WA_TransparentForMouseEvents);
    readout_->setStyleSheet(
        QStringLiteral("QLabel { background: rgba(255, 255, 255, 235); color: #202020; "
                       "border: 1px solid #a0a0a0; border-radius: 3px; padding: 2px 5px; }"));
    readout_->hide();
    viewport_ = view_->viewport();
    viewport_->setMouseTracking(true);
    viewport_->installEventFilter(this);
    connect(chart_, &QChart::plotAreaChanged, this, [this] {
        updateTicks();
        updateCursorLine();
    });
}

void PlotNavigator::setAxes(QValueAxis* time, QValueAxis* value) {
    time_ = time;
    value_ = value;
    hideReadout();
    dragFrom_.reset();
    if (!time_ || !value_) {  // nothing drawn; a zoom kept stays for the next lines
        if (zoomed_) {
            zoomed_ = false;
            emit zoomChanged(false);
        }
        updateCursorLine();
        return;
    }
    fullTime_ = rangeOf(time_);
    fullValue_ = rangeOf(value_);
    updateTicks();
    for (QValueAxis* axis : {time, value}) {
        connect(axis, &QValueAxis::rangeChanged, this, [this] {
            updateTicks();
            updateCursorLine();
        });
    }
    if (keptTime_) showRange(time_, *keptTime_, fullTime_);
    notifyZoom();
    updateCursorLine();
}

void PlotNavigator::forgetZoom() { keptTime_.reset(); }

void PlotNavigator::resetZoom() {
    keptTime_.reset();
    if (time_) time_->setRange(fullTime_.min, fullTime_.max);
    if (value_) value_->setRange(fullValue_.min, fullValue_.max);
    notifyZoom();
}

bool PlotNavigator::isZoomed() const { return zoomed_; }

void PlotNavigator::notifyZoom() {
    const bool timeZoomed = time_ && !sameRange(rangeOf(time_), fullTime_);
    const bool zoomed = timeZoomed || (value_ && !sameRange(rangeOf(value_), fullValue_));
    keptTime_ = timeZoomed ? std::optional(rangeOf(time_)) : std::nullopt;
    if (zoomed == zoomed_) return;
    zoomed_ = zoomed;
    emit zoomChanged(zoomed_);
}

void PlotNavigator::showRange(QValueAxis* axis, AxisRange range, AxisRange full) {
    const AxisRange shown = clamped(range, full);
    axis->setRange(shown.min, shown.max);
}

void PlotNavigator::updateTicks() {
    const QRectF area = chart_->plotArea();
    // Time labels are wider than they are tall: fewer of them along the same length.
    if (time_) roundTicks(time_, area.width(), 70.0);
    if (value_) roundTicks(value_, area.height(), 40.0);
}

void PlotNavigator::setCursor(std::optional<double> time) {
    cursor_ = time;
    updateCursorLine();
}

void PlotNavigator::updateCursorLine() {
    const QRectF area = chart_->plotArea();
    cursorHead_->hide();
    if (!cursor_ || !time_ || !value_ || area.isEmpty()) {
        cursorLine_->hide();
        return;
    }
    const double x = positionOf({*cursor_, value_->min()}).x();
    // Zoomed away from it: no line pinned to the edge pretending to be the replay's time.
    if (x < area.left() - 0.5 || x > area.right() + 0.5) {
        cursorLine_->hide();
        return;
    }
    cursorLine_->setLine(x, area.top(), x, area.bottom());
    cursorLine_->show();
    cursorHead_->setPos(x, area.top());
    cursorHead_->show();
}

QPointF PlotNavigator::chartPos(QPointF viewportPos) const {
    return chart_->mapFromScene(view_->mapToScene(viewportPos.toPoint()));
}

QPointF PlotNavigator::valueAt(QPointF chartPos) const {
    const QRectF area = chart_->plotArea();
    const double u = (chartPos.x() - area.left()) / area.width();
    const double v = (area.bottom() - chartPos.y()) / area.height();
    return {time_->min() + u * (time_->max() - time_->min()),
            value_->min() + v * (value_->max() - value_->min())};
}

QPointF PlotNavigator::positionOf(QPointF value) const {
    const QRectF area = chart_->plotArea();
    const double u = (value.x() - time_->min()) / (time_->max() - time_->min());
    const double v = (value.y() - value_->min()) / (value_->max() - value_->min());
    return {area.left() + u * area.width(), area.bottom() - v * area.height()};
}

bool PlotNavigator::eventFilter(QObject* watched, QEvent* event) {
    // Compared by address: the viewport's last events come while the view is being destroyed.
    if (watched != viewport_ || !time_ || !value_)
        return QObject::eventFilter(watched, event);
    switch (event->type()) {
        case QEvent::Wheel:
            return onWheel(static_cast<QWheelEvent*>(event));
        case QEvent::MouseButtonPress:
        case QEvent::MouseMove:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
            return onMouse(static_cast<QMouseEvent*>(event));
        case QEvent::Leave:
            hideReadout();
            break;
        case QEvent::ToolTip:
            // The read-out tells about a point; the view's tooltip (how to zoom) shows in empty
            // space. The scene would take the event and show nothing.
            if (readout_->isVisible() || view_->toolTip().isEmpty())
                QToolTip::hideText();
            else
                QToolTip::showText(static_cast<QHelpEvent*>(event)->globalPos(), view_->toolTip(),
                                   view_);
            return true;
        default:
            break;
    }
    return QObject::eventFilter(watched, event);
}

bool PlotNavigator::onWheel(QWheelEvent* event) {
    const QPointF at = chartPos(event->position());
    if (!chart_->plotArea().contains(at) || event->angleDelta().y() == 0) return false;
    const double factor = std::pow(kZoomPerNotch, event->angleDelta().y() / 120.0);
    const QPointF value = valueAt(at);
    if (event->modifiers() & Qt::ControlModifier)
        showRange(value_, zoomedAbout(rangeOf(value_), value.y(), factor), fullValue_);
    else
        showRange(time_, zoomedAbout(rangeOf(time_), value.x(), factor), fullTime_);
    notifyZoom();
    updateReadout(event->position());
    event->accept();
    return true;
}

bool PlotNavigator::onMouse(QMouseEvent* event) {
    const QPointF pos = event->position();
    const bool inside = chart_->plotArea().contains(chartPos(pos));
    switch (event->type()) {
        case QEvent::MouseButtonDblClick:
            if (!inside || event->button() != Qt::LeftButton) return false;
            // Not a drag: its release would pan back to the zoom of the press.
            dragFrom_.reset();
            view_->viewport()->unsetCursor();
            resetZoom();
            return true;
        case QEvent::MouseButtonPress:
            if (!inside || event->button() != Qt::LeftButton) return false;
            dragFrom_ = pos;
            dragTime_ = rangeOf(time_);
            dragValue_ = rangeOf(value_);
            view_->viewport()->setCursor(Qt::ClosedHandCursor);
            hideReadout();
            return true;
        case QEvent::MouseButtonRelease:
            if (!dragFrom_ || event->button() != Qt::LeftButton) return false;
            pan(pos);
            dragFrom_.reset();
            view_->viewport()->unsetCursor();
            return true;
        default:  // a move
            if (dragFrom_) {
                pan(pos);
                return true;
            }
            updateReadout(pos);
            return false;
    }
}

void PlotNavigator::pan(QPointF viewportPos) {
    const QRectF area = chart_->plotArea();
    const QPointF moved = viewportPos - *dragFrom_;
    // The data follows the hand: dragging right shows earlier times.
    const double dt = -moved.x() / area.width() * dragTime_.width();
    const double dv = moved.y() / area.height() * dragValue_.width();
    showRange(time_, {dragTime_.min + dt, dragTime_.max + dt}, fullTime_);
    showRange(value_, {dragValue_.min + dv, dragValue_.max + dv}, fullValue_);
    notifyZoom();
}

void PlotNavigator::updateReadout(QPointF viewportPos) {
    const QPointF at = chartPos(viewportPos);
    if (!chart_->plotArea().contains(at)) {
        hideReadout();
        return;
    }
    const AxisRange shown = rangeOf(time_);
    double best = kReadoutPixels * kReadoutPixels;
    const QLineSeries* nearest = nullptr;
    QPointF point;
    for (QAbstractSeries* abstract : chart_->series()) {
        const auto* series = qobject_cast<const QLineSeries*>(abstract);
        if (!series || !series->isVisible()) continue;
        for (const QPointF& p : series->points()) {
            if (p.x() < shown.min || p.x() > shown.max) continue;
            const QPointF d = positionOf(p) - at;
            const double distance = d.x() * d.x() + d.y() * d.y();
            if (distance < best) {
                best = distance;
                nearest = series;
                point = p;
            }
        }
    }
    const QString text = nearest ? describe_(*nearest, point) : QString();
    if (text.isEmpty()) {
        hideReadout();
        return;
    }
    dot_->setPen(QPen(nearest->pen().color(), 2.0));
    dot_->setPos(positionOf(point));
    dot_->show();
    readout_->setText(text);
    readout_->adjustSize();
    // Beside the mouse, turned back inside the plot near its right and bottom edges.
    const QSize size = readout_->size();
    const QSize room = view_->viewport()->size();
    QPoint place = viewportPos.toPoint() + QPoint(14, 14);
    if (place.x() + size.width() > room.width()) place.rx() -= size.width() + 28;
    if (place.y() + size.height() > room.height()) place.ry() -= size.height() + 28;
    readout_->move(place);
    readout_->show();
    readout_->raise();
}

void PlotNavigator::hideReadout() {
    readout_->hide();
    dot_->hide();
}

}  // namespace sb
