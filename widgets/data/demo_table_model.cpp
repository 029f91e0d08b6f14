// Table model of a dataset's demonstrations.
#include "widgets/data/demo_table_model.h"

#include <QLocale>

#include "core/data/summary.h"
#include "widgets/shell/qt_text.h"

namespace sb {

DemoTableModel::DemoTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void DemoTableModel::setDataset(std::shared_ptr<const Dataset> dataset) {
    beginResetModel();
    dataset_ = std::move(dataset);
    endResetModel();
}

int DemoTableModel::rowCount(const QModelIndex& parent) const {
    if (parent.isValid() || !dataset_) return 0;
    return static_cast<int>(dataset_->demos.size());
}

int DemoTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant DemoTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !dataset_ || index.row() >= rowCount()) return {};
    const Demonstration& demo = dataset_->demos[static_cast<size_t>(index.row())];
    const int column = index.column();
    if (role == Qt::DisplayRole) {
        switch (column) {
            case kIdColumn:
                return toQString(demo.id);
            case kSamplesColumn:
                return QLocale().toString(demo.samples());
            case kDurationColumn:
                return QLocale().toString(demo.duration, 'f', 2);
        }
    } else if (role == kSortRole) {
        switch (column) {
            case kIdColumn:
                return toQString(demo.id);
            case kSamplesColumn:
                return demo.samples();
            case kDurationColumn:
                return demo.duration;
        }
    } else if (role == Qt::TextAlignmentRole && column != kIdColumn) {
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    } else if (role == Qt::ToolTipRole) {
        return tr("%1\nfrom %2")
            .arg(toQString(summarizeDemonstration(*dataset_, demo)).trimmed(),
                 toQString(demo.source));
    }
    return {};
}

QVariant DemoTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
        case kIdColumn:
            return tr("Demonstration");
        case kSamplesColumn:
            return tr("Samples");
        case kDurationColumn:
            return tr("Duration (s)");
    }
    return {};
}

}  // namespace sb
