// Contents of the Demonstrations dock.
#include "widgets/data/demonstrations_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/data/channel_plot.h"
#include "widgets/data/demo_table_model.h"

namespace sb {

DemonstrationsPanel::DemonstrationsPanel(QWidget* parent)
    : QWidget(parent),
      model_(new DemoTableModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      filter_(new QLineEdit(this)),
      count_(new QLabel(this)),
      table_(new QTableView(this)),
      plot_(new ChannelPlot(this)) {
    setObjectName(QStringLiteral("demonstrationsPanel"));
    proxy_->setSourceModel(model_);
    proxy_->setFilterKeyColumn(DemoTableModel::kIdColumn);
    proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    proxy_->setSortRole(DemoTableModel::kSortRole);

    filter_->setObjectName(QStringLiteral("demoFilter"));
    filter_->setPlaceholderText(tr("Filter by id…"));
    filter_->setClearButtonEnabled(true);
    connect(filter_, &QLineEdit::textChanged, this, [this](const QString& text) {
        proxy_->setFilterFixedString(text);
        updateCount();
    });
    count_->setObjectName(QStringLiteral("demoCount"));

    table_->setObjectName(QStringLiteral("demoTable"));
    table_->setModel(proxy_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    table_->setSortingEnabled(true);
    table_->sortByColumn(DemoTableModel::kIdColumn, Qt::AscendingOrder);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    table_->horizontalHeader()->setSectionResizeMode(DemoTableModel::kIdColumn,
                                                     QHeaderView::Stretch);
    table_->horizontalHeader()->setSectionResizeMode(DemoTableModel::kSamplesColumn,
                                                     QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(DemoTableModel::kDurationColumn,
                                                     QHeaderView::ResizeToContents);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &DemonstrationsPanel::onSelectionChanged);
    connect(this, &DemonstrationsPanel::selectionChanged, plot_, &ChannelPlot::setDemos);

    auto* top = new QWidget(this);
    auto* filterRow = new QHBoxLayout;
    filterRow->addWidget(filter_, 1);
    filterRow->addWidget(count_);
    auto* topLayout = new QVBoxLayout(top);
    topLayout->setContentsMargins(0, 0, 0, 0);
    topLayout->addLayout(filterRow);
    topLayout->addWidget(table_, 1);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->setObjectName(QStringLiteral("demonstrationsSplitter"));
    splitter->setChildrenCollapsible(false);
    splitter->addWidget(top);
    splitter->addWidget(plot_);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(splitter);
    updateCount();
}

void DemonstrationsPanel::setDataset(std::shared_ptr<const Dataset> dataset) {
    plot_->setDataset(dataset);
    model_->setDataset(std::move(dataset));
    updateCount();
    if (model_->rowCount() > 0) {
        selectDemos({0});
    } else {
        onSelectionChanged();
    }
}

std::vector<int> DemonstrationsPanel::selectedDemos() const {
    std::vector<int> demos;
    for (const QModelIndex& index : table_->selectionModel()->selectedRows()) {
        demos.push_back(proxy_->mapToSource(index).row());
    }
    std::sort(demos.begin(), demos.end());
    return demos;
}

void DemonstrationsPanel::selectDemos(const std::vector<int>& demos) {
    QItemSelection selection;
    for (int demo : demos) {
        const QModelIndex index = proxy_->mapFromSource(model_->index(demo, 0));
        if (index.isValid()) selection.select(index, index);
    }
    table_->selectionModel()->select(
        selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    if (!selection.isEmpty()) table_->scrollTo(selection.indexes().first());
}

void DemonstrationsPanel::setFilterText(const QString& text) { filter_->setText(text); }

void DemonstrationsPanel::updateCount() {
    const int total = model_->rowCount();
    const int shown = proxy_->rowCount();
    count_->setText(shown == total ? tr("%n demo(s)", nullptr, total)
                                   : tr("%1 of %2").arg(shown).arg(total));
}

void DemonstrationsPanel::onSelectionChanged() { emit selectionChanged(selectedDemos()); }

}  // namespace sb
