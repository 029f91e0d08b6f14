// Contents of the Demonstrations dock: filter box, demo table and the channel plot below it.
#pragma once

#include <QWidget>
#include <memory>
#include <vector>

#include "core/data/demonstration.h"

class QLabel;
class QLineEdit;
class QSortFilterProxyModel;
class QTableView;

namespace sb {

class ChannelPlot;
class DemoTableModel;

class DemonstrationsPanel : public QWidget {
    Q_OBJECT

public:
    explicit DemonstrationsPanel(QWidget* parent = nullptr);

    // Shows a new dataset and selects its first demonstration so the plot is never blank.
    void setDataset(std::shared_ptr<const Dataset> dataset);
    // Indices into dataset->demos of the selected rows, in dataset order.
    std::vector<int> selectedDemos() const;
    // Selects the demos with these indices (rows hidden by the filter stay unselected).
    void selectDemos(const std::vector<int>& demos);
    void setFilterText(const QString& text);

    DemoTableModel* model() const { return model_; }
    QSortFilterProxyModel* proxy() const { return proxy_; }
    QTableView* table() const { return table_; }
    ChannelPlot* plot() const { return plot_; }

signals:
    void selectionChanged(const std::vector<int>& demos);

private:
    void updateCount();
    void onSelectionChanged();

    DemoTableModel* model_;
    QSortFilterProxyModel* proxy_;
    QLineEdit* filter_;
    QLabel* count_;
    QTableView* table_;
    ChannelPlot* plot_;
};

}  // namespace sb
