// Live loss curves of a fold: total and VQ loss of every run against the iteration, side by side.
#pragma once

#include <QWidget>
#include <vector>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;

namespace sb {

class LossChart : public QWidget {
    Q_OBJECT

public:
    enum class Kind { Total, Vq };
    enum class RunState { Waiting, Running, Finished, Selected, Failed };

    explicit LossChart(QWidget* parent = nullptr);

    // Empties both charts and prepares `runs` curves over 0..iterations.
    void reset(int runs, int iterations);
    // `slot` picks the colour of a running curve (the job running it), so the curves of the
    // runs in progress stand out and stay apart; finished ones turn thin and grey, except the
    // one discovery selected.
    void setRunState(int run, RunState state, int slot = 0);
    void addPoint(int run, int iteration, double total, double vq);

    // The colour of a running curve in job row `slot`, for the rows to show the same colour.
    static QColor slotColor(int slot);

    QChart* chart(Kind kind) const;
    int pointCount(int run, Kind kind) const;

private:
    struct Plot {
        QChart* chart = nullptr;
        QChartView* view = nullptr;
        QValueAxis* x = nullptr;
        QValueAxis* y = nullptr;
        std::vector<QLineSeries*> series;
        double yMin = 0.0, yMax = 0.0;
        bool empty = true;
    };
    void makePlot(Plot& plot, const QString& title);
    void resetPlot(Plot& plot, int runs, int iterations);
    void add(Plot& plot, int run, int iteration, double value);
    void style(QLineSeries* series, RunState state, int slot) const;

    Plot total_, vq_;
};

}  // namespace sb
