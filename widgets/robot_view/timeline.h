// The replay timeline under the 3D view: play/pause, step, speed, loop, a slider over time.
#pragma once

#include <QElapsedTimer>
#include <QStringList>
#include <QTimer>
#include <QWidget>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QToolButton;

namespace sb {

class TimelineTrack;

class Timeline : public QWidget {
    Q_OBJECT

public:
    explicit Timeline(QWidget* parent = nullptr);

    // Seconds the whole replay takes at 1x, and how many samples it has (one step = one sample).
    void setLength(double seconds, int samples);
    double time() const { return time_; }  // normalized, 0 ... 1
    bool isPlaying() const { return timer_.isActive(); }
    double speed() const;
    void setSpeed(double factor);  // one of 0.25, 0.5, 1, 2, 4; others pick the nearest
    bool loops() const;
    void setLoop(bool loop);
    // Marks drawn on the track at these normalized times, labeled (a plan's steps); empty: none.
    void setMarks(std::vector<double> times, QStringList labels);
    const std::vector<double>& marks() const;
    // The track; a click on it seeks to that time.
    QWidget* track() const;

public slots:
    void setTime(double t);
    void play();
    void pause();
    void togglePlay();
    void stepForward();
    void stepBack();

signals:
    void timeChanged(double t);
    void playingChanged(bool playing);

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    void advance();
    void showTime();

    QToolButton* play_;
    TimelineTrack* slider_;
    QLabel* clock_;
    QComboBox* speed_;
    QCheckBox* loop_;
    QTimer timer_;
    QElapsedTimer sinceTick_;
    double time_ = 0.0;
    double seconds_ = 10.0;
    int samples_ = 2;
};

}  // namespace sb
