// Plot of the chosen channels of the selected demonstrations over time (Qt Charts), with the
// replay's time as a cursor. The mouse zooms and pans it and reads out the nearest point.
#pragma once

#include <QPointF>
#include <QWidget>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/data/demonstration.h"
#include "core/model/vq_cnmp.h"

class QAreaSeries;
class QChart;
class QChartView;
class QComboBox;
class QLabel;
class QLineSeries;
class QListWidget;
class QStackedWidget;
class QToolButton;

namespace sb {

class PlotNavigator;

// A decoded skill drawn over the demonstrations that formed it: per channel, its mean and a
// mean ± sigma band.
struct PlotBand {
    QString name;                       // legend text, e.g. "Skill 3"
    std::vector<std::string> channels;  // the decoding's channels (matched to the plot by name)
    Decoding decoded;                   // normalized time; stretched to the demos' mean duration
};

class ChannelPlot : public QWidget {
    Q_OBJECT

public:
    enum class TimeAxis { Seconds, Normalized };
    // Beyond this many demos the plot is unreadable and slow; the rest are left out, with a note.
    static constexpr int kMaxDemos = 16;
    // Long recordings are thinned to this many points per line; the eye cannot see more.
    static constexpr int kMaxPointsPerSeries = 2000;
    // Channels shown when a dataset arrives (the first ones: position for kitchen data).
    static constexpr int kInitialChannels = 3;

    explicit ChannelPlot(QWidget* parent = nullptr);

    void setDataset(std::shared_ptr<const Dataset> dataset);
    // Indices into dataset->demos, in the order they should be drawn.
    void setDemos(std::vector<int> demos);
    const std::vector<int>& demos() const { return demos_; }
    // Drawn with the demos until replaced or cleared (nullopt).
    void setBand(std::optional<PlotBand> band);
    const std::optional<PlotBand>& band() const { return band_; }

    void setChannelShown(int channel, bool shown);
    std::vector<int> shownChannels() const;
    void setTimeAxis(TimeAxis axis);
    TimeAxis timeAxis() const;

    // The replay's time (0 ... 1 of the replay) as a vertical line: the first demo's time, or
    // the band's (stretched to its demos' mean duration, as the skill is replayed).
    void setCursor(double normalizedTime);
    void clearCursor();  // no replay of what the plot shows is on screen
    // Where the cursor is drawn, in time-axis units; nullopt when none is drawn.
    std::optional<double> cursorTime() const;

    QChart* chart() const { return chart_; }
    QChartView* chartView() const { return view_; }
    QListWidget* channelList() const { return channels_; }
    PlotNavigator* navigator() const { return navigator_; }
    QToolButton* resetZoomButton() const { return resetZoom_; }

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    QWidget* makeControls();
    void fitChannelList();
    void fillChannelList();
    // New lines to look at: the zoom goes back to the full view.
    void rebuildUnzoomed();
    void rebuild();
    // Adds one line per (demo, channel) for the first demoCount selected demos, with axes.
    void addLines(const std::vector<int>& channels, int demoCount);
    // A grey line per channel in its pen style, for the legend (lines coloured by demo).
    void addChannelKey(const std::vector<int>& channels);
    void showMessage(const QString& text);
    QString channelName(int channel) const;
    QLineSeries* makeSeries(const Demonstration& demo, int channel, bool seconds) const;
    // `slot`: the channel's place among those shown.
    void styleSeries(QLineSeries* series, const Demonstration& demo, int channel, int slot,
                     int demoIndex, bool colorByDemo) const;
    // The band's area and mean line for one plot channel; widens [yMin, yMax] to hold them.
    void addBand(int channel, double timeScale, QColor color, double& yMin, double& yMax);
    void styleLegend();
    // The seconds the band's skill is replayed over: its demos' mean duration.
    double bandDuration() const;
    QString describePoint(const QLineSeries& series, QPointF point) const;

    std::shared_ptr<const Dataset> dataset_;
    std::vector<int> demos_;
    std::optional<PlotBand> band_;
    QWidget* controls_ = nullptr;
    QListWidget* channels_;
    QComboBox* timeAxis_;
    QLabel* note_;
    QToolButton* resetZoom_;
    QStackedWidget* stack_;
    QLabel* message_;
    QChart* chart_;
    QChartView* view_;
    PlotNavigator* navigator_;
    std::optional<double> cursor_;  // normalized replay time
};

}  // namespace sb
