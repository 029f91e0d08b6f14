// Table model of import diagnostics.
#include "widgets/data/problem_table_model.h"

#include <QApplication>
#include <QStyle>
#include <algorithm>

#include "widgets/shell/qt_text.h"

namespace sb {

ProblemTableModel::ProblemTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void ProblemTableModel::setProblems(std::filesystem::path root, std::vector<Diagnostic> problems) {
    beginResetModel();
    root_ = std::move(root);
    problems_ = std::move(problems);
    // Errors first: they are why files are missing, warnings only inform.
    std::stable_sort(problems_.begin(), problems_.end(),
                     [](const Diagnostic& a, const Diagnostic& b) {
                         return a.severity == Severity::Error && b.severity != Severity::Error;
                     });
    endResetModel();
}

int ProblemTableModel::errorCount() const {
    return static_cast<int>(std::count_if(problems_.begin(), problems_.end(), [](const auto& p) {
        return p.severity == Severity::Error;
    }));
}

int ProblemTableModel::warningCount() const {
    return static_cast<int>(problems_.size()) - errorCount();
}

QString ProblemTableModel::placeText(const Diagnostic& problem) {
    if (problem.line <= 0) return {};
    if (problem.column <= 0) return QString::number(problem.line);
    return QStringLiteral("%1:%2").arg(problem.line).arg(problem.column);
}

QString ProblemTableModel::messageText(const Diagnostic& problem) {
    const QString message = toQString(problem.message);
    if (problem.field.empty()) return message;
    return tr("%1 (field '%2')").arg(message, toQString(problem.field));
}

QString ProblemTableModel::lineText(const Diagnostic& problem) {
    QString where = toQString(problem.file);
    const QString place = placeText(problem);
    if (!place.isEmpty()) where += QLatin1Char(':') + place;
    return where.isEmpty() ? messageText(problem)
                           : where + QStringLiteral(": ") + messageText(problem);
}

QString ProblemTableModel::fileText(const Diagnostic& problem) const {
    if (problem.file.empty()) return {};
    if (!root_.empty() && problem.file != root_) {
        const auto relative = problem.file.lexically_relative(root_);
        if (!relative.empty() && *relative.begin() != "..") return toQString(relative);
    }
    return toQString(problem.file);
}

int ProblemTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(problems_.size());
}

int ProblemTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant ProblemTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const Diagnostic& problem = problems_[static_cast<size_t>(index.row())];
    const bool error = problem.severity == Severity::Error;
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case kKindColumn:
                return error ? tr("Error") : tr("Warning");
            case kFileColumn:
                return fileText(problem);
            case kPlaceColumn:
                return placeText(problem);
            case kMessageColumn:
                return messageText(problem);
        }
    } else if (role == Qt::DecorationRole && index.column() == kKindColumn) {
        return QApplication::style()->standardIcon(error ? QStyle::SP_MessageBoxCritical
                                                         : QStyle::SP_MessageBoxWarning);
    } else if (role == Qt::ToolTipRole) {
        return toQString(problem.text());
    }
    return {};
}

QVariant ProblemTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
        case kKindColumn:
            return tr("Kind");
        case kFileColumn:
            return tr("File");
        case kPlaceColumn:
            return tr("Line:column");
        case kMessageColumn:
            return tr("Message");
    }
    return {};
}

}  // namespace sb
