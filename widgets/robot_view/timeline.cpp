// Timeline: wall-clock playback of a normalized time, with keyboard control.
#include "widgets/robot_view/timeline.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace sb {
namespace {

constexpr int kSliderSteps = 1000;
constexpr int kTickMs = 15;  // a little faster than 60 Hz, so the view is never the one waiting
const double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};

}  // namespace

// The time slider: a click anywhere on the groove seeks there (and may go on dragging), and
// each mark is a tick with its label above the groove.
class TimelineTrack : public QSlider {
public:
    explicit TimelineTrack(QWidget* parent) : QSlider(Qt::Horizontal, parent) {
        setMinimumHeight(fontMetrics().height() + 18);
    }

    void setMarks(std::vector<double> times, QStringList labels) {
        times_ = std::move(times);
        labels_ = std::move(labels);
        update();
    }
    const std::vector<double>& marks() const { return times_; }

protected:
    void mousePressEvent(QMouseEvent* event) override {
        if (event->button() == Qt::LeftButton) {
            QStyleOptionSlider option;
            initStyleOption(&option);
            const QRect handle =
                style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this);
            if (!handle.contains(event->position().toPoint()))
                setValue(valueAt(event->position().toPoint().x()));
        }
        QSlider::mousePressEvent(event);
    }

    void paintEvent(QPaintEvent* event) override {
        QSlider::paintEvent(event);
        if (times_.empty()) return;
        QPainter painter(this);
        painter.setPen(palette().color(QPalette::WindowText));
        const QFontMetrics metrics = fontMetrics();
        int lastRight = -1000;
        for (std::size_t i = 0; i < times_.size(); ++i) {
            const int x = xAt(times_[i]);
            painter.drawLine(x, height() - 6, x, height() - 1);
            const QString label = i < static_cast<std::size_t>(labels_.size())
                                      ? labels_[static_cast<int>(i)]
                                      : QString();
            const int w = metrics.horizontalAdvance(label);
            if (x - w / 2 <= lastRight + 4) continue;  // crowded: the tick alone
            painter.drawText(x - w / 2, metrics.ascent(), label);
            lastRight = x + w / 2;
        }
    }

private:
    QRect groove() const {
        QStyleOptionSlider option;
        initStyleOption(&option);
        const int handle =
            style()
                ->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, this)
                .width();
        return rect().adjusted(handle / 2, 0, -(handle - handle / 2), 0);
    }
    int xAt(double t) const {
        const QRect g = groove();
        return g.left() + static_cast<int>(std::lround(t * g.width()));
    }
    int valueAt(int x) const {
        const QRect g = groove();
        return QStyle::sliderValueFromPosition(minimum(), maximum(), x - g.left(), g.width());
    }

    std::vector<double> times_;
    QStringList labels_;
};

Timeline::Timeline(QWidget* parent)
    : QWidget(parent),
      play_(new QToolButton(this)),
      slider_(new TimelineTrack(this)),
      clock_(new QLabel(this)),
      speed_(new QComboBox(this)),
      loop_(new QCheckBox(tr("Loop"), this)) {
    setFocusPolicy(Qt::StrongFocus);
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    play_->setToolTip(tr("Play / pause (Space)"));
    play_->setFocusPolicy(Qt::NoFocus);
    slider_->setRange(0, kSliderSteps);
    slider_->setToolTip(tr("Time: click to go there (Left / Right: one sample)"));
    slider_->setFocusPolicy(Qt::NoFocus);
    for (double s : kSpeeds) speed_->addItem(QStringLiteral("%1\u00d7").arg(s), s);
    speed_->setCurrentIndex(2);
    speed_->setToolTip(tr("Playback speed"));
    speed_->setFocusPolicy(Qt::NoFocus);
    loop_->setFocusPolicy(Qt::NoFocus);
    clock_->setMinimumWidth(fontMetrics().horizontalAdvance(QStringLiteral("00.0 / 00.0 s")));

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addWidget(play_);
    layout->addWidget(slider_, 1);
    layout->addWidget(clock_);
    layout->addWidget(speed_);
    layout->addWidget(loop_);

    timer_.setInterval(kTickMs);
    connect(&timer_, &QTimer::timeout, this, &Timeline::advance);
    connect(play_, &QToolButton::clicked, this, &Timeline::togglePlay);
    connect(slider_, &QSlider::valueChanged, this,
            [this](int v) { setTime(static_cast<double>(v) / kSliderSteps); });
    showTime();
}

void Timeline::setLength(double seconds, int samples) {
    seconds_ = seconds > 0.0 ? seconds : 1.0;
    samples_ = std::max(2, samples);
    showTime();
}

void Timeline::setMarks(std::vector<double> times, QStringList labels) {
    slider_->setMarks(std::move(times), std::move(labels));
}

const std::vector<double>& Timeline::marks() const { return slider_->marks(); }

QWidget* Timeline::track() const { return slider_; }

double Timeline::speed() const { return speed_->currentData().toDouble(); }

void Timeline::setSpeed(double factor) {
    int best = 0;
    for (int i = 0; i < speed_->count(); ++i) {
        if (std::abs(speed_->itemData(i).toDouble() - factor) <
            std::abs(speed_->itemData(best).toDouble() - factor)) {
            best = i;
        }
    }
    speed_->setCurrentIndex(best);
}

bool Timeline::loops() const { return loop_->isChecked(); }
void Timeline::setLoop(bool loop) { loop_->setChecked(loop); }

void Timeline::setTime(double t) {
    t = std::clamp(t, 0.0, 1.0);
    if (t == time_) return;
    time_ = t;
    {
        const QSignalBlocker block(slider_);
        slider_->setValue(static_cast<int>(std::lround(t * kSliderSteps)));
    }
    showTime();
    emit timeChanged(time_);
}

void Timeline::play() {
    if (isPlaying()) return;
    if (time_ >= 1.0) setTime(0.0);  // playing at the end starts over
    sinceTick_.start();
    timer_.start();
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPause));
    emit playingChanged(true);
}

void Timeline::pause() {
    if (!isPlaying()) return;
    timer_.stop();
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    emit playingChanged(false);
}

void Timeline::togglePlay() { isPlaying() ? pause() : play(); }

void Timeline::stepForward() {
    pause();
    setTime((std::round(time_ * (samples_ - 1)) + 1.0) / (samples_ - 1));
}

void Timeline::stepBack() {
    pause();
    setTime((std::round(time_ * (samples_ - 1)) - 1.0) / (samples_ - 1));
}

void Timeline::keyPressEvent(QKeyEvent* event) {
    switch (event->key()) {
        case Qt::Key_Space:
            togglePlay();
            break;
        case Qt::Key_Right:
            stepForward();
            break;
        case Qt::Key_Left:
            stepBack();
            break;
        case Qt::Key_Home:
            setTime(0.0);
            break;
        case Qt::Key_End:
            setTime(1.0);
            break;
        default:
            QWidget::keyPressEvent(event);
            return;
    }
    event->accept();
}

void Timeline::advance() {
    // Wall-clock time, so a slow frame makes the replay skip ahead rather than lag behind.
    const double dt = static_cast<double>(sinceTick_.restart()) / 1000.0;
    double t = time_ + dt * speed() / seconds_;
    if (t >= 1.0) {
        if (loops()) {
            t = std::fmod(t, 1.0);
        } else {
            setTime(1.0);
            pause();
            return;
        }
    }
    setTime(t);
}

void Timeline::showTime() {
    clock_->setText(
        QStringLiteral("%1 / %2 s").arg(time_ * seconds_, 0, 'f', 1).arg(seconds_, 0, 'f', 1));
}

}  // namespace sb
