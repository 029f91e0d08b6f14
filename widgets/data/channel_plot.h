// Plot of the chosen channels of the selected demonstrations over time (Qt Charts).
#pragma once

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

namespace sb {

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

    QChart* chart() const { return chart_; }
    QChartView* chartView() const { return view_; }
    QListWidget* channelList() const { return channels_; }

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void fitChannelList();
    void fillChannelList();
    void rebuild();
    // Adds one line per (demo, channel) for the first demoCount selected demos, with axes.
    void addLines(const std::vector<int>& channels, int demoCount);
    void showMessage(const QString& text);
    QLineSeries* makeSeries(const Demonstration& demo, int channel, bool seconds) const;
    void styleSeries(QLineSeries* series, const Demonstration& demo, int channel, int demoIndex,
                     bool colorByDemo) const;
    // The band's area and mean line for one plot channel; widens [yMin, yMax] to hold them.
    void addBand(int channel, double timeScale, QColor color, double& yMin, double& yMax);
    void styleLegend(bool colorByDemo);

    std::shared_ptr<const Dataset> dataset_;
    std::vector<int> demos_;
    std::optional<PlotBand> band_;
    QWidget* controls_ = nullptr;
    QListWidget* channels_;
    QComboBox* timeAxis_;
    QLabel* note_;
    QStackedWidget* stack_;
    QLabel* message_;
    QChart* chart_;
    QChartView* view_;
};

}  // namespace sb
