// Table model of import diagnostics (kind, file, line:column, message) for the problems dialog.
#pragma once

#include <QAbstractTableModel>
#include <filesystem>
#include <vector>

#include "core/util/diagnostic.h"

namespace sb {

class ProblemTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { kKindColumn, kFileColumn, kPlaceColumn, kMessageColumn, kColumnCount };

    explicit ProblemTableModel(QObject* parent = nullptr);

    // Files under root are shown relative to it: the full path is in the tooltip.
    void setProblems(std::filesystem::path root, std::vector<Diagnostic> problems);
    const std::vector<Diagnostic>& problems() const { return problems_; }
    int errorCount() const;
    int warningCount() const;

    // "line:column", "line" or "" for a diagnostic.
    static QString placeText(const Diagnostic& problem);
    // The message with the field it concerns, as the table shows it.
    static QString messageText(const Diagnostic& problem);
    // "file:line:column: message (field 'x')" without the severity, for the log.
    static QString lineText(const Diagnostic& problem);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

private:
    QString fileText(const Diagnostic& problem) const;

    std::filesystem::path root_;
    std::vector<Diagnostic> problems_;
};

}  // namespace sb
