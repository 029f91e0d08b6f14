// Non-modal dialog listing every file an import skipped and why, plus the warnings.
#pragma once

#include <QDialog>
#include <filesystem>
#include <vector>

#include "core/util/diagnostic.h"

class QLabel;
class QTableView;

namespace sb {

class ProblemTableModel;

class ProblemsDialog : public QDialog {
    Q_OBJECT

public:
    explicit ProblemsDialog(QWidget* parent = nullptr);

    // source is the folder or file that was imported; loaded counts the demonstrations kept.
    void setProblems(const std::filesystem::path& source, int loaded,
                     std::vector<Diagnostic> problems);
    ProblemTableModel* model() const { return model_; }
    QString summary() const;

private:
    void copyToClipboard() const;

    ProblemTableModel* model_;
    QTableView* table_;
    QLabel* summary_;
};

}  // namespace sb
