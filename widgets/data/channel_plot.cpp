// Plot of the chosen channels of the selected demonstrations, with the replay's cursor.
#include "widgets/data/channel_plot.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QListWidget>
#include <QResizeEvent>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <set>

#include "core/render/demo_palette.h"
#include "widgets/data/plot_navigator.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

// Ten colours that stay distinct from each other on white (the "tableau" set).
QColor paletteColor(int i) {
    static const QColor kColors[] = {
        {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
        {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
    return kColors[i % 10];
}

// The colour of the i-th selected demo's path in the 3D view.
QColor demoColor(int i) {
    const Rgba c = demoColour(static_cast<std::size_t>(i));
    return QColor::fromRgbF(c[0], c[1], c[2], c[3]);
}

// The replay plays a demo without a recorded duration over one second.
double replaySeconds(const Demonstration& demo) { return demo.duration > 0 ? demo.duration : 1.0; }

Qt::PenStyle penStyle(int i) {
    static const Qt::PenStyle kStyles[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine,
                                           Qt::DashDotLine, Qt::DashDotDotLine};
    return kStyles[i % 5];
}

}  // namespace

ChannelPlot::ChannelPlot(QWidget* parent)
    : QWidget(parent),
      channels_(new QListWidget(this)),
      timeAxis_(new QComboBox(this)),
      note_(new QLabel(this)),
      resetZoom_(new QToolButton(this)),
      stack_(new QStackedWidget(this)),
      message_(new QLabel(this)),
      chart_(new QChart),
      view_(new QChartView(chart_, this)),
      navigator_(new PlotNavigator(
          view_, [this](const QLineSeries& s, QPointF p) { return describePoint(s, p); }, this)) {
    setObjectName(QStringLiteral("channelPlot"));

    channels_->setObjectName(QStringLiteral("channelList"));
    channels_->setToolTip(tr("Tick the channels to plot"));
    channels_->setFlow(QListView::LeftToRight);
    channels_->setWrapping(true);
    channels_->setResizeMode(QListView::Adjust);
    channels_->setSpacing(2);
    // Another channel keeps the time zoom: it is the same stretch of the demos.
    connect(channels_, &QListWidget::itemChanged, this, &ChannelPlot::rebuild);

    note_->setObjectName(QStringLiteral("plotNote"));
    note_->setWordWrap(true);

    message_->setObjectName(QStringLiteral("plotMessage"));
    message_->setAlignment(Qt::AlignCenter);
    message_->setWordWrap(true);
    message_->setEnabled(false);  // greyed: it is a hint, not content

    chart_->setMargins(QMargins(4, 4, 4, 4));
    chart_->legend()->setAlignment(Qt::AlignBottom);
    // Line markers show the pen style, which tells the channels apart when colours are demos.
    chart_->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
    view_->setObjectName(QStringLiteral("channelChartView"));
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setMinimumHeight(180);
    view_->setToolTip(
        tr("Wheel: zoom the time around the mouse. Ctrl+wheel: zoom the values.\n"
           "Drag: pan. Double-click: the whole plot. Hover a line to read its values."));
    stack_->addWidget(message_);
    stack_->addWidget(view_);

    controls_ = makeControls();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(controls_);
    layout->addWidget(channels_);
    layout->addWidget(stack_, 1);
    layout->addWidget(note_);
    controls_->hide();
    channels_->hide();
    rebuild();
}

QWidget* ChannelPlot::makeControls() {
    timeAxis_->setObjectName(QStringLiteral("timeAxisCombo"));
    timeAxis_->addItem(tr("Time in seconds"));
    timeAxis_->addItem(tr("Normalized time"));
    connect(timeAxis_, &QComboBox::currentIndexChanged, this, &ChannelPlot::rebuildUnzoomed);

    resetZoom_->setObjectName(QStringLiteral("resetZoomButton"));
    resetZoom_->setText(tr("Reset zoom"));
    resetZoom_->setToolTip(tr("Show the whole plot again (double-clicking the plot does too)"));
    resetZoom_->setEnabled(false);
    connect(resetZoom_, &QToolButton::clicked, navigator_, &PlotNavigator::resetZoom);
    connect(navigator_, &PlotNavigator::zoomChanged, resetZoom_, &QToolButton::setEnabled);

    auto* controls = new QWidget(this);
    auto* row = new QHBoxLayout(controls);
    row->setContentsMargins(0, 0, 0, 0);
    auto* channelsLabel = new QLabel(tr("Channels:"), this);
    channelsLabel->setBuddy(channels_);
    row->addWidget(channelsLabel);
    row->addStretch(1);
    row->addWidget(resetZoom_);
    row->addWidget(timeAxis_);
    return controls;
}

void ChannelPlot::setDataset(std::shared_ptr<const Dataset> dataset) {
    dataset_ = std::move(dataset);
    demos_.clear();
    band_.reset();
    fillChannelList();
    // Nothing to pick without data: the empty picker would only look broken.
    controls_->setVisible(dataset_ != nullptr);
    channels_->setVisible(dataset_ != nullptr);
    fitChannelList();
    rebuildUnzoomed();
}

void ChannelPlot::setDemos(std::vector<int> demos) {
    demos_ = std::move(demos);
    rebuildUnzoomed();
}

void ChannelPlot::setBand(std::optional<PlotBand> band) {
    band_ = std::move(band);
    rebuildUnzoomed();
}

void ChannelPlot::setCursor(double normalizedTime) {
    cursor_ = std::clamp(normalizedTime, 0.0, 1.0);
    navigator_->setCursor(cursorTime());
}

void ChannelPlot::clearCursor() {
    cursor_.reset();
    navigator_->setCursor(std::nullopt);
}

std::optional<double> ChannelPlot::cursorTime() const {
    if (!cursor_ || !dataset_ || demos_.empty() || stack_->currentWidget() != view_)
        return std::nullopt;
    if (timeAxis() == TimeAxis::Normalized) return *cursor_;
    const Demonstration& first = dataset_->demos[static_cast<size_t>(demos_.front())];
    return *cursor_ * (band_ ? bandDuration() : replaySeconds(first));
}

double ChannelPlot::bandDuration() const {
    // Every member, as the skill's replay counts them (not only the lines drawn).
    double total = 0.0;
    for (int d : demos_) total += replaySeconds(dataset_->demos[static_cast<size_t>(d)]);
    return demos_.empty() ? 1.0 : total / static_cast<double>(demos_.size());
}

void ChannelPlot::setChannelShown(int channel, bool shown) {
    if (QListWidgetItem* item = channels_->item(channel)) {
        item->setCheckState(shown ? Qt::Checked : Qt::Unchecked);
    }
}

std::vector<int> ChannelPlot::shownChannels() const {
    std::vector<int> shown;
    for (int i = 0; i < channels_->count(); ++i) {
        if (channels_->item(i)->checkState() == Qt::Checked) shown.push_back(i);
    }
    return shown;
}

void ChannelPlot::setTimeAxis(TimeAxis axis) {
    timeAxis_->setCurrentIndex(axis == TimeAxis::Seconds ? 0 : 1);
}

ChannelPlot::TimeAxis ChannelPlot::timeAxis() const {
    return timeAxis_->currentIndex() == 0 ? TimeAxis::Seconds : TimeAxis::Normalized;
}

void ChannelPlot::fillChannelList() {
    const QSignalBlocker blocker(channels_);
    channels_->clear();
    if (!dataset_) return;
    for (int i = 0; i < dataset_->channelCount(); ++i) {
        auto* item = new QListWidgetItem(toQString(dataset_->channels[static_cast<size_t>(i)]));
        item->setFlags(Qt::ItemIsUserCheckable | Qt::ItemIsEnabled);
        item->setCheckState(i < kInitialChannels ? Qt::Checked : Qt::Unchecked);
        channels_->addItem(item);
    }
}

void ChannelPlot::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    fitChannelList();
}

void ChannelPlot::fitChannelList() {
    // As many rows as the ticks need at this width, and not one more: the plot gets the rest.
    const int spacing = channels_->spacing();
    const int width =
        channels_->viewport()->width() > 0 ? channels_->viewport()->width() : channels_->width();
    int rows = 1;
    int x = 0;
    int rowHeight = channels_->fontMetrics().height() + 2 * spacing;
    for (int i = 0; i < channels_->count(); ++i) {
        const QSize size = channels_->sizeHintForIndex(channels_->model()->index(i, 0));
        rowHeight = std::max(rowHeight, size.height() + 2 * spacing);
        const int w = size.width() + 2 * spacing;
        if (x > 0 && x + w > width) {
            ++rows;
            x = 0;
        }
        x += w;
    }
    channels_->setFixedHeight(rows * rowHeight + 2 * channels_->frameWidth() + spacing);
}

void ChannelPlot::showMessage(const QString& text) {
    message_->setText(text);
    stack_->setCurrentWidget(message_);
    note_->clear();
    note_->hide();
}

QLineSeries* ChannelPlot::makeSeries(const Demonstration& demo, int channel, bool seconds) const {
    auto* series = new QLineSeries;
    const int n = demo.samples();
    const int step = std::max(1, (n + kMaxPointsPerSeries - 1) / kMaxPointsPerSeries);
    QList<QPointF> points;
    points.reserve(n / step + 2);
    const double scale = seconds ? demo.duration : 1.0;
    for (int i = 0; i < n; i += step)
        points.append({demo.time(i) * scale, demo.values(i, channel)});
    if (n > 0 && (n - 1) % step != 0) {
        points.append({demo.time(n - 1) * scale, demo.values(n - 1, channel)});
    }
    series->replace(points);
    // What the hover read-out names (describePoint).
    series->setProperty("sbWho", toQString(demo.id));
    series->setProperty("sbChannel", channelName(channel));
    return series;
}

QString ChannelPlot::channelName(int channel) const {
    return toQString(dataset_->channels[static_cast<size_t>(channel)]);
}

QString ChannelPlot::describePoint(const QLineSeries& series, QPointF point) const {
    const QString who = series.property("sbWho").toString();
    if (who.isEmpty()) return {};  // the legend's channel key
    const QString time = timeAxis() == TimeAxis::Seconds
                             ? tr("t = %1 s").arg(point.x(), 0, 'f', 2)
                             : tr("t = %1 (normalized)").arg(point.x(), 0, 'f', 3);
    const QString value = QStringLiteral("%1 = %2")
                              .arg(series.property("sbChannel").toString())
                              .arg(point.y(), 0, 'g', 4);
    return who + '\n' + time + '\n' + value;
}

void ChannelPlot::rebuildUnzoomed() {
    navigator_->forgetZoom();
    rebuild();
}

void ChannelPlot::rebuild() {
    chart_->removeAllSeries();
    for (QAbstractAxis* axis : chart_->axes()) {
        chart_->removeAxis(axis);
        delete axis;
    }
    navigator_->setAxes(nullptr, nullptr);
    if (!dataset_ || dataset_->demos.empty()) {
        showMessage(tr("No demonstrations loaded.\nOpen a data folder to plot its channels."));
        return;
    }
    const std::vector<int> channels = shownChannels();
    if (demos_.empty()) {
        showMessage(tr("Select one or more demonstrations in the list to plot them."));
        return;
    }
    if (channels.empty()) {
        showMessage(tr("Tick at least one channel above to plot it."));
        return;
    }
    const int demoCount = std::min<int>(static_cast<int>(demos_.size()), kMaxDemos);
    addLines(channels, demoCount);
    stack_->setCurrentWidget(view_);
    navigator_->setAxes(qobject_cast<QValueAxis*>(chart_->axes(Qt::Horizontal).value(0)),
                        qobject_cast<QValueAxis*>(chart_->axes(Qt::Vertical).value(0)));
    navigator_->setCursor(cursorTime());

    const int hidden = static_cast<int>(demos_.size()) - demoCount;
    note_->setText(hidden > 0 ? tr("Showing the first %1 of %2 selected demonstrations.")
                                    .arg(demoCount)
                                    .arg(demos_.size())
                              : QString());
    note_->setVisible(hidden > 0);
}

void ChannelPlot::addLines(const std::vector<int>& channels, int demoCount) {
    const bool seconds = timeAxis() == TimeAxis::Seconds;
    // Several demos: each in the colour of its path in the 3D view, the pen style telling the
    // channels apart. One demo, or a skill's demos (grey context in the 3D view): a colour per
    // channel, and the legend lists each channel once (hover a line to see its demo).
    const bool colorByDemo = demoCount >= 2 && !band_;
    auto* x = new QValueAxis;
    auto* y = new QValueAxis;
    x->setTitleText(seconds ? tr("Time (s)") : tr("Normalized time"));
    if (channels.size() == 1) y->setTitleText(channelName(channels.front()));
    chart_->addAxis(x, Qt::AlignBottom);
    chart_->addAxis(y, Qt::AlignLeft);
    double xMax = 0.0, yMin = 0.0, yMax = 0.0;
    bool first = true;
    for (int d = 0; d < demoCount; ++d) {
        const Demonstration& demo = dataset_->demos[static_cast<size_t>(demos_[d])];
        for (size_t c = 0; c < channels.size(); ++c) {
            QLineSeries* series = makeSeries(demo, channels[c], seconds);
            styleSeries(series, demo, channels[c], static_cast<int>(c), d, colorByDemo);
            chart_->addSeries(series);
            if (demo.samples() == 0) continue;
            const auto column = demo.values.col(channels[c]);
            yMin = first ? column.minCoeff() : std::min(yMin, column.minCoeff());
            yMax = first ? column.maxCoeff() : std::max(yMax, column.maxCoeff());
            xMax = std::max(xMax, seconds ? demo.duration : 1.0);
            first = false;
        }
    }
    if (band_) {
        // Decoded in normalized time; stretched over the seconds its replay takes.
        const double scale = seconds ? bandDuration() : 1.0;
        for (int channel : channels)
            addBand(channel, scale, paletteColor(channel).darker(130), yMin, yMax);
    }
    if (colorByDemo && channels.size() > 1) addChannelKey(channels);
    for (QAbstractSeries* series : chart_->series()) {
        series->attachAxis(x);
        series->attachAxis(y);
    }
    const double pad = yMax > yMin ? 0.05 * (yMax - yMin) : 0.5;
    x->setRange(0.0, xMax > 0.0 ? xMax : 1.0);
    y->setRange(yMin - pad, yMax + pad);
    x->applyNiceNumbers();
    y->applyNiceNumbers();
    styleLegend();
}

void ChannelPlot::addChannelKey(const std::vector<int>& channels) {
    for (size_t c = 0; c < channels.size(); ++c) {
        auto* key = new QLineSeries;  // no points: only its legend marker shows
        key->setName(channelName(channels[c]));
        QPen pen(QColor(110, 110, 110));
        pen.setWidthF(1.5);
        pen.setStyle(penStyle(static_cast<int>(c)));
        key->setPen(pen);
        chart_->addSeries(key);
    }
}

// Coloured by its demo and styled by its channel, or coloured by its channel, dashed per demo.
void ChannelPlot::styleSeries(QLineSeries* series, const Demonstration& demo, int channel, int slot,
                              int demoIndex, bool colorByDemo) const {
    series->setName(colorByDemo ? toQString(demo.id) : channelName(channel));
    QColor color = colorByDemo ? demoColor(demoIndex) : paletteColor(channel);
    // Under a band the demos are context: lighter, so the band reads first.
    if (band_) color.setAlpha(150);
    QPen pen(color);
    pen.setWidthF(band_ ? 1.0 : 1.5);
    pen.setStyle(penStyle(colorByDemo ? slot : demoIndex));
    series->setPen(pen);
}

void ChannelPlot::addBand(int channel, double timeScale, QColor color, double& yMin, double& yMax) {
    const std::string& name = dataset_->channels[static_cast<size_t>(channel)];
    const auto found = std::find(band_->channels.begin(), band_->channels.end(), name);
    if (found == band_->channels.end()) return;
    const auto j = static_cast<Eigen::Index>(found - band_->channels.begin());
    const Decoding& decoded = band_->decoded;
    auto* area = new QAreaSeries;
    auto* upper = new QLineSeries(area);
    auto* lower = new QLineSeries(area);
    auto* mean = new QLineSeries;
    for (Eigen::Index t = 0; t < decoded.times.size(); ++t) {
        const double x = decoded.times(t) * timeScale;
        const double m = decoded.mean(t, j), s = decoded.sigma(t, j);
        upper->append(x, m + s);
        lower->append(x, m - s);
        mean->append(x, m);
        yMin = std::min(yMin, m - s);
        yMax = std::max(yMax, m + s);
    }
    area->setUpperSeries(upper);
    area->setLowerSeries(lower);
    QColor fill = color;
    fill.setAlpha(55);
    area->setBrush(fill);
    area->setPen(Qt::NoPen);
    area->setName(tr("%1 ± σ").arg(band_->name));
    QPen pen(color);
    pen.setWidthF(2.5);
    mean->setPen(pen);
    mean->setName(tr("%1 mean").arg(band_->name));
    mean->setProperty("sbWho", mean->name());
    mean->setProperty("sbChannel", toQString(name));
    chart_->addSeries(area);
    chart_->addSeries(mean);
}

void ChannelPlot::styleLegend() {
    // One marker per name: a demo's first line (its colour), a channel's first line, or key.
    QLegend* legend = chart_->legend();
    legend->setVisible(true);
    std::set<QString> seen;
    for (QAbstractSeries* series : chart_->series()) {
        const bool firstOfName = seen.insert(series->name()).second;
        for (QLegendMarker* marker : legend->markers(series)) marker->setVisible(firstOfName);
    }
}

}  // namespace sb
