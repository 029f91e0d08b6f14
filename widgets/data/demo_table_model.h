// Table model of a dataset's demonstrations (id, samples, duration) for the Demonstrations dock.
#pragma once

#include <QAbstractTableModel>
#include <memory>

#include "core/data/demonstration.h"

namespace sb {

class DemoTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { kIdColumn, kSamplesColumn, kDurationColumn, kColumnCount };
    // Raw numbers for sorting, so "10" sorts after "9" and durations sort by value.
    static constexpr int kSortRole = Qt::UserRole + 1;

    explicit DemoTableModel(QObject* parent = nullptr);

    void setDataset(std::shared_ptr<const Dataset> dataset);
    const Dataset* dataset() const { return dataset_.get(); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    std::shared_ptr<const Dataset> dataset_;
};

}  // namespace sb
