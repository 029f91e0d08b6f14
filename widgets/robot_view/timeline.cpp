// Timeline: wall-clock playback of a normalized time, with keyboard control.
#include "widgets/robot_view/timeline.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <cmath>

namespace sb {
namespace {

constexpr int kSliderSteps = 1000;
constexpr int kTickMs = 15;  // a little faster than 60 Hz, so the view is never the one waiting
const double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};

}  // namespace

Timeline::Timeline(QWidget* parent)
    : QWidget(parent),
      play_(new QToolButton(this)),
      slider_(new QSlider(Qt::Horizontal, this)),
      clock_(new QLabel(this)),
      speed_(new QComboBox(this)),
      loop_(new QCheckBox(tr("Loop"), this)) {
    setFocusPolicy(Qt::StrongFocus);
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    play_->setToolTip(tr("Play / pause (Space)"));
    play_->setFocusPolicy(Qt::NoFocus);
    slider_->setRange(0, kSliderSteps);
    slider_->setToolTip(tr("Time (Left / Right: one sample)"));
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
