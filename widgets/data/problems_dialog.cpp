// Non-modal dialog listing import problems.
#include "widgets/data/problems_dialog.h"

#include <QApplication>
#include <QClipboard>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "widgets/data/problem_table_model.h"
#include "widgets/shell/qt_text.h"

namespace sb {

ProblemsDialog::ProblemsDialog(QWidget* parent)
    : QDialog(parent),
      model_(new ProblemTableModel(this)),
      table_(new QTableView(this)),
      summary_(new QLabel(this)) {
    setObjectName(QStringLiteral("problemsDialog"));
    setWindowTitle(tr("Import problems"));
    // Non-modal: the user can keep the list open while fixing files and re-importing.
    setModal(false);
    resize(900, 420);

    summary_->setObjectName(QStringLiteral("problemsSummary"));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    table_->setObjectName(QStringLiteral("problemsTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setAlternatingRowColors(true);
    table_->setWordWrap(true);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    auto* copy = buttons->addButton(tr("Copy all"), QDialogButtonBox::ActionRole);
    copy->setObjectName(QStringLiteral("copyProblemsButton"));
    connect(copy, &QPushButton::clicked, this, &ProblemsDialog::copyToClipboard);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(summary_);
    layout->addWidget(table_, 1);
    layout->addWidget(buttons);
}

void ProblemsDialog::setProblems(const std::filesystem::path& source, int loaded,
                                 std::vector<Diagnostic> problems) {
    const auto root = std::filesystem::is_directory(source) ? source : source.parent_path();
    model_->setProblems(root, std::move(problems));
    const QString skipped = tr("%n error(s)", nullptr, model_->errorCount());
    const QString warned = tr("%n warning(s)", nullptr, model_->warningCount());
    const QString kept = tr("%n demonstration(s) loaded", nullptr, loaded);
    summary_->setText(
        tr("Importing <b>%1</b>: %2, %3, %4. Each file with an error was skipped entirely.")
            .arg(toQString(source).toHtmlEscaped(), kept, skipped, warned));
    table_->resizeColumnToContents(ProblemTableModel::kKindColumn);
    table_->resizeColumnToContents(ProblemTableModel::kFileColumn);
    table_->resizeColumnToContents(ProblemTableModel::kPlaceColumn);
    table_->resizeRowsToContents();
}

QString ProblemsDialog::summary() const { return summary_->text(); }

void ProblemsDialog::copyToClipboard() const {
    QStringList lines;
    for (const Diagnostic& problem : model_->problems()) lines << toQString(problem.text());
    QApplication::clipboard()->setText(lines.join(QLatin1Char('\n')));
}

}  // namespace sb
