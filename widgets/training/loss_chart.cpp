// Live loss curves of a fold.
#include "widgets/training/loss_chart.h"

#include <QChart>
#include <QChartView>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>

namespace sb {

// Strong colours for the few runs in progress (one per job); everything else is grey.
QColor LossChart::slotColor(int slot) {
    static const QColor kColors[] = {{31, 119, 180}, {214, 39, 40},   {44, 160, 44},
                                     {255, 127, 14}, {148, 103, 189}, {23, 190, 207}};
    return kColors[slot % 6];
}

LossChart::LossChart(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("lossChart"));
    makePlot(total_, tr("Total loss"));
    makePlot(vq_, tr("VQ loss"));
    total_.view->setObjectName(QStringLiteral("totalLossView"));
    vq_.view->setObjectName(QStringLiteral("vqLossView"));
    auto* key = new QLabel(tr("Coloured: running (as the job rows) · black: selected · grey: "
                              "finished"),
                           this);
    key->setObjectName(QStringLiteral("lossChartKey"));
    key->setEnabled(false);  // greyed: a key, not content
    auto* charts = new QHBoxLayout;
    charts->setSpacing(4);
    charts->addWidget(total_.view);
    charts->addWidget(vq_.view);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addLayout(charts, 1);
    layout->addWidget(key, 0, Qt::AlignRight);
    reset(0, 1);
}

void LossChart::makePlot(Plot& plot, const QString& title) {
    plot.chart = new QChart;
    plot.chart->setTitle(title);
    plot.chart->legend()->hide();  // up to a hundred runs: colours say running or done instead
    plot.chart->setMargins(QMargins(2, 2, 2, 2));
    QFont font = plot.chart->titleFont();
    font.setPointSizeF(font.pointSizeF() * 0.9);
    plot.chart->setTitleFont(font);
    plot.x = new QValueAxis;
    plot.y = new QValueAxis;
    plot.x->setTitleText(tr("Iteration"));
    plot.x->setLabelFormat(QStringLiteral("%.0f"));
    plot.x->setRange(0, 1);
    plot.x->setTickCount(2);  // whole iterations only: 0 and 1 until a budget is known
    plot.y->setLabelFormat(QStringLiteral("%.2g"));
    for (QValueAxis* axis : {plot.x, plot.y}) {
        QFont labels = axis->labelsFont();
        labels.setPointSizeF(labels.pointSizeF() * 0.85);
        axis->setLabelsFont(labels);
        axis->setTitleFont(labels);
    }
    plot.chart->addAxis(plot.x, Qt::AlignBottom);
    plot.chart->addAxis(plot.y, Qt::AlignLeft);
    plot.view = new QChartView(plot.chart, this);
    plot.view->setRenderHint(QPainter::Antialiasing);
    plot.view->setMinimumSize(220, 140);
}

void LossChart::reset(int runs, int iterations) {
    resetPlot(total_, runs, iterations);
    resetPlot(vq_, runs, iterations);
}

void LossChart::resetPlot(Plot& plot, int runs, int iterations) {
    plot.chart->removeAllSeries();
    plot.series.clear();
    for (int r = 0; r < runs; ++r) {
        auto* series = new QLineSeries;
        plot.chart->addSeries(series);
        series->attachAxis(plot.x);
        series->attachAxis(plot.y);
        style(series, RunState::Waiting, 0);
        plot.series.push_back(series);
    }
    plot.x->setRange(0, std::max(1, iterations));
    plot.x->setTickCount(std::clamp(iterations + 1, 2, 5));  // no repeated whole numbers
    plot.y->setRange(0, 1);
    plot.empty = true;
}

void LossChart::style(QLineSeries* series, RunState state, int slot) const {
    const bool strong = state == RunState::Running || state == RunState::Selected;
    QPen pen(state == RunState::Running    ? slotColor(slot)
             : state == RunState::Selected ? QColor(20, 20, 20)
             : state == RunState::Failed   ? QColor(200, 40, 40, 160)  // diverged: its curve ends
                                           : QColor(150, 150, 150, 110));
    pen.setWidthF(strong ? 2.0 : 1.0);
    pen.setCosmetic(true);
    series->setPen(pen);
    series->setVisible(state != RunState::Waiting || series->count() > 0);
}

void LossChart::setRunState(int run, RunState state, int slot) {
    for (Plot* plot : {&total_, &vq_}) {
        if (run < 0 || run >= static_cast<int>(plot->series.size())) continue;
        QLineSeries* series = plot->series[size_t(run)];
        style(series, state, slot);
        if (state == RunState::Running || state == RunState::Selected) {
            // Qt Charts paints in the order series were added; re-adding brings it to the top.
            plot->chart->removeSeries(series);
            plot->chart->addSeries(series);
            series->attachAxis(plot->x);
            series->attachAxis(plot->y);
        }
    }
}

void LossChart::addPoint(int run, int iteration, double total, double vq) {
    add(total_, run, iteration, total);
    add(vq_, run, iteration, vq);
}

void LossChart::add(Plot& plot, int run, int iteration, double value) {
    if (run < 0 || run >= static_cast<int>(plot.series.size()) || !std::isfinite(value)) return;
    plot.series[size_t(run)]->append(iteration, value);
    plot.series[size_t(run)]->setVisible(true);
    const bool grows = plot.empty || value < plot.yMin || value > plot.yMax;
    plot.yMin = plot.empty ? value : std::min(plot.yMin, value);
    plot.yMax = plot.empty ? value : std::max(plot.yMax, value);
    plot.empty = false;
    if (!grows) return;
    const double pad = plot.yMax > plot.yMin ? 0.05 * (plot.yMax - plot.yMin) : 0.5;
    plot.y->setRange(plot.yMin - pad, plot.yMax + pad);
}

QChart* LossChart::chart(Kind kind) const { return kind == Kind::Total ? total_.chart : vq_.chart; }

int LossChart::pointCount(int run, Kind kind) const {
    const Plot& plot = kind == Kind::Total ? total_ : vq_;
    if (run < 0 || run >= static_cast<int>(plot.series.size())) return 0;
    return plot.series[size_t(run)]->count();
}

}  // namespace sb
