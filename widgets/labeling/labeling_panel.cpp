// Contents of the Labeling dock.
#include "widgets/labeling/labeling_panel.h"

#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>

#include "core/util/diagnostic.h"
#include "widgets/labeling/labeling_task.h"
#include "widgets/labeling/proposal_table_model.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

LabelingPanel::Grid renderGrid(std::shared_ptr<const KitchenReplay> replay, GridOptions options) {
    try {
        const cv::Mat image = renderSnapshotGrid(*replay, options).image;
        return {QImage(image.data, image.cols, image.rows, static_cast<qsizetype>(image.step),
                       QImage::Format_BGR888)
                    .copy(),
                {}};
    } catch (const std::exception& e) {
        return {{}, toQString(std::string(e.what()))};  // shown in place of the grid
    }
}

QLabel* selectableLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->setWordWrap(true);
    return label;
}

}  // namespace

LabelingPanel::LabelingPanel(QWidget* parent)
    : QWidget(parent),
      model_(new ProposalTableModel(this)),
      table_(new QTableView(this)),
      accept_(new QPushButton(tr("&Accept"), this)),
      reject_(new QPushButton(tr("&Reject"), this)),
      acceptAll_(new QPushButton(tr("Accept all &at or above"), this)),
      threshold_(new QDoubleSpinBox(this)),
      progressText_(new QLabel(this)),
      progressBar_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)) {
    setObjectName(QStringLiteral("labelingPanel"));
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(createProposalList());
    splitter->addWidget(createDetails());
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(createStatusRow());
    layout->addWidget(splitter, 1);

    showSelected();
}

LabelingPanel::~LabelingPanel() { gridWork_.stopAndWait(); }

// The proposal table with Accept, Reject and Accept all under it.
QWidget* LabelingPanel::createProposalList() {
    table_->setObjectName(QStringLiteral("proposalTable"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setAlternatingRowColors(true);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
    QHeaderView* header = table_->horizontalHeader();
    header->setSectionResizeMode(QHeaderView::ResizeToContents);
    header->setSectionResizeMode(ProposalTableModel::kLabelColumn, QHeaderView::Stretch);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &LabelingPanel::showSelected);
    connect(model_, &ProposalTableModel::proposalsChanged, this, &LabelingPanel::showSelected);

    accept_->setObjectName(QStringLiteral("acceptProposalButton"));
    accept_->setToolTip(tr("Make the selected proposal the skill's label (Ctrl+Z undoes it)"));
    reject_->setObjectName(QStringLiteral("rejectProposalButton"));
    reject_->setToolTip(tr("Drop the selected proposal (Ctrl+Z brings it back)"));
    acceptAll_->setObjectName(QStringLiteral("acceptAllButton"));
    acceptAll_->setToolTip(
        tr("Accept, for every skill, its most confident proposal at or above "
           "this confidence; proposals that name no schema label are left"));
    threshold_->setObjectName(QStringLiteral("acceptThresholdSpin"));
    threshold_->setRange(0.0, 1.0);
    threshold_->setSingleStep(0.05);
    threshold_->setDecimals(2);
    threshold_->setValue(0.8);
    // After either, the next proposal is selected, so a list is worked through by clicking on.
    const auto decide = [this](bool accept) {
        const int row = selectedProposal();
        if (row < 0) return;
        if (accept) {
            emit acceptRequested(row);
        } else {
            emit rejectRequested(row);
        }
        selectProposal(std::min(row, model_->rowCount() - 1));
    };
    connect(accept_, &QPushButton::clicked, this, [decide] { decide(true); });
    connect(reject_, &QPushButton::clicked, this, [decide] { decide(false); });
    connect(acceptAll_, &QPushButton::clicked, this,
            [this] { emit acceptAllRequested(threshold_->value()); });

    auto* buttons = new QHBoxLayout;
    buttons->addWidget(accept_);
    buttons->addWidget(reject_);
    buttons->addStretch(1);
    buttons->addWidget(acceptAll_);
    buttons->addWidget(threshold_);
    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->addWidget(table_, 1);
    leftLayout->addLayout(buttons);
    return left;
}

// "Skill 3 of 10, about 20 s left", the progress bar and Cancel.
QHBoxLayout* LabelingPanel::createStatusRow() {
    progressText_->setObjectName(QStringLiteral("labelingProgressText"));
    progressText_->setText(tr("No labeling run yet: use Label with… in the Skills dock."));
    progressBar_->setObjectName(QStringLiteral("labelingProgressBar"));
    progressBar_->setMaximumWidth(240);
    progressBar_->hide();
    cancel_->setObjectName(QStringLiteral("cancelLabelingButton"));
    cancel_->hide();
    connect(cancel_, &QPushButton::clicked, this, [this] {
        cancel_->setEnabled(false);
        progressText_->setText(tr("Cancelling after the current request…"));
        emit cancelRequested();
    });
    auto* status = new QHBoxLayout;
    status->addWidget(progressText_, 1);
    status->addWidget(progressBar_);
    status->addWidget(cancel_);
    return status;
}

QWidget* LabelingPanel::createDetails() {
    auto* details = new QWidget(this);
    gridArea_ = new QScrollArea(details);
    gridArea_->setObjectName(QStringLiteral("snapshotGridArea"));
    gridArea_->setMinimumSize(200, 150);
    gridArea_->setAlignment(Qt::AlignCenter);
    gridArea_->setWidgetResizable(false);
    grid_ = new QLabel(gridArea_);
    grid_->setObjectName(QStringLiteral("snapshotGridLabel"));
    grid_->setAlignment(Qt::AlignCenter);
    grid_->setWordWrap(true);
    gridArea_->setWidget(grid_);
    grid_->installEventFilter(this);
    gridArea_->viewport()->installEventFilter(this);

    label_ = selectableLabel(details);
    label_->setObjectName(QStringLiteral("proposalLabelText"));
    confidence_ = selectableLabel(details);
    source_ = selectableLabel(details);
    source_->setObjectName(QStringLiteral("proposalSourceText"));
    time_ = selectableLabel(details);
    analysis_ = new QPlainTextEdit(details);
    analysis_->setObjectName(QStringLiteral("proposalAnalysis"));
    analysis_->setReadOnly(true);

    auto* form = new QFormLayout;
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->addRow(tr("Label:"), label_);
    form->addRow(tr("Confidence:"), confidence_);
    form->addRow(tr("Source:"), source_);
    form->addRow(tr("Proposed:"), time_);
    auto* text = new QVBoxLayout;
    text->setContentsMargins(0, 0, 0, 0);
    text->addLayout(form);
    text->addWidget(new QLabel(tr("Analysis / reason:"), details));
    text->addWidget(analysis_, 1);

    auto* layout = new QHBoxLayout(details);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(gridArea_, 3);
    layout->addLayout(text, 2);
    return details;
}

int LabelingPanel::selectedProposal() const {
    const QModelIndexList rows = table_->selectionModel()->selectedRows();
    return rows.isEmpty() ? -1 : rows.first().row();
}

void LabelingPanel::selectProposal(int row) {
    if (row < 0 || row >= model_->rowCount()) {
        table_->selectionModel()->clearSelection();
        return;
    }
    table_->selectRow(row);
}

void LabelingPanel::setGridOptions(const GridOptions& options) {
    const bool same = options.rows == gridOptions_.rows && options.cols == gridOptions_.cols &&
                      options.view == gridOptions_.view;
    gridOptions_ = options;
    if (!same) clearGrids();
}

void LabelingPanel::clearGrids() {
    gridWork_.stopAndWait();  // a grid of the old options is not kept
    renderingSkill_ = -1;
    grids_.clear();
    gridSkill_ = -1;
    showSelected();
}

void LabelingPanel::showSelected() {
    const int row = selectedProposal();
    accept_->setEnabled(false);
    reject_->setEnabled(row >= 0);
    acceptAll_->setEnabled(model_->rowCount() > 0);
    if (row < 0) {
        for (QLabel* field : {label_, confidence_, source_, time_}) field->clear();
        analysis_->clear();
        showGridText(model_->rowCount() > 0 ? tr("Select a proposal to see its snapshot grid.")
                                            : tr("No proposals."));
        wantedSkill_ = -1;
        return;
    }
    const LabelProposal& p = model_->proposals()[static_cast<size_t>(row)];
    const bool applicable = ProposalTableModel::isApplicable(p);
    accept_->setEnabled(applicable);
    label_->setText(
        applicable
            ? tr("<b>%1</b> (skill %2)").arg(toQString(p.text).toHtmlEscaped()).arg(p.skillId)
            : tr("<i>The answer names no schema label; it is applied to "
                 "nothing.</i> (skill %1)")
                  .arg(p.skillId));
    confidence_->setText(QString::number(p.confidence, 'f', 2));
    source_->setText(p.model.empty()
                         ? tr("%1 (no model)").arg(toQString(p.provider))
                         : tr("%1, model %2").arg(toQString(p.provider), toQString(p.model)));
    const QDateTime time = QDateTime::fromString(toQString(p.time), Qt::ISODate);
    time_->setText(time.isValid()
                       ? time.toLocalTime().toString(QStringLiteral("yyyy-MM-dd hh:mm:ss"))
                       : toQString(p.time));
    QString analysis = toQString(p.analysis);
    if (!p.reason.empty() && p.reason != p.analysis) {
        analysis += (analysis.isEmpty() ? QString() : QStringLiteral("\n\n")) +
                    (p.model.empty() ? QString() : tr("Whole answer:\n")) + toQString(p.reason);
    }
    analysis_->setPlainText(analysis);
    requestGrid(p.skillId);
    emit proposalSelected(p.skillId);
}

void LabelingPanel::requestGrid(int skillId) {
    wantedSkill_ = skillId;
    if (grids_.contains(skillId)) {
        showGridImage();
        return;
    }
    showGridText(tr("Rendering the snapshot grid of skill %1…").arg(skillId));
    if (gridWork_.isRunning()) return;  // finishGrid starts the wanted one
    std::shared_ptr<const KitchenReplay> replay;
    try {
        if (!replays_) throw Error("no skill replays are available");
        replay = replays_(skillId);
    } catch (const Error& e) {
        grids_.insert(skillId, {{}, toQString(std::string(e.what()))});
        showGridImage();
        return;
    }
    renderingSkill_ = skillId;
    gridWork_.start([this, replay = std::move(replay), options = gridOptions_](
                        std::stop_token, const BackgroundWork::Post& post) {
        Grid grid = renderGrid(replay, options);  // a render cannot be stopped half-way
        post.last([this, grid = std::move(grid)] { finishGrid(grid); });
    });
}

void LabelingPanel::finishGrid(const Grid& grid) {
    grids_.insert(renderingSkill_, grid);
    renderingSkill_ = -1;
    if (wantedSkill_ >= 0) requestGrid(wantedSkill_);
}

void LabelingPanel::showGridImage() {
    const Grid grid = grids_.value(wantedSkill_);
    const QImage& image = grid.image;
    gridSkill_ = wantedSkill_;
    if (image.isNull()) {
        showGridText(tr("The snapshot grid of skill %1 could not be rendered: %2")
                         .arg(gridSkill_)
                         .arg(grid.error));
    } else {
        fitGrid();
        grid_->setToolTip(tr("Skill %1: %2 × %3 cells in execution order; click to enlarge")
                              .arg(gridSkill_)
                              .arg(gridOptions_.rows)
                              .arg(gridOptions_.cols));
    }
    emit gridShown(gridSkill_);
}

bool LabelingPanel::eventFilter(QObject* watched, QEvent* event) {
    const bool shown =
        gridSkill_ >= 0 && gridSkill_ == wantedSkill_ && !grids_.value(gridSkill_).image.isNull();
    if (watched == gridArea_->viewport() && event->type() == QEvent::Resize) {
        shown ? fitGrid() : grid_->resize(gridArea_->viewport()->size());
    } else if (watched == grid_ && shown && event->type() == QEvent::MouseButtonRelease) {
        showLargeGrid();
    }
    return QWidget::eventFilter(watched, event);
}

void LabelingPanel::showGridText(const QString& text) {
    grid_->setPixmap({});
    grid_->setText(text);
    grid_->resize(gridArea_->viewport()->size());
}

void LabelingPanel::fitGrid() {
    const QImage& image = grids_.value(gridSkill_).image;
    if (image.isNull()) return;
    const int room = gridArea_->viewport()->width();
    const int width = std::max(room, kMinCellWidth * std::max(1, gridOptions_.cols));
    const QPixmap pixmap = QPixmap::fromImage(image).scaledToWidth(width, Qt::SmoothTransformation);
    grid_->setPixmap(pixmap);
    grid_->resize(pixmap.size());
}

void LabelingPanel::showLargeGrid() {
    // The dock is short; the cells are worth seeing at the size the model saw them.
    if (largeGrid_) largeGrid_->close();
    auto* dialog = new QDialog(this);
    largeGrid_ = dialog;
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Snapshot grid of skill %1").arg(gridSkill_));
    auto* image = new QLabel(dialog);
    const QSize room = screen()->availableSize() * 0.8;
    image->setPixmap(QPixmap::fromImage(grids_.value(gridSkill_).image)
                         .scaled(room, Qt::KeepAspectRatio, Qt::SmoothTransformation));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(image);
    layout->addWidget(buttons);
    dialog->show();
}

void LabelingPanel::showProgress(int index, int total, int skillId, double secondsLeft) {
    progressBar_->setRange(0, total);
    progressBar_->setValue(index);
    progressBar_->show();
    cancel_->show();
    cancel_->setEnabled(true);
    QString text = tr("Labeling skill %1 of %2 (skill %3)").arg(index + 1).arg(total).arg(skillId);
    if (secondsLeft >= 0)
        text += tr(" · about %1 left")
                    .arg(secondsLeft < 60 ? tr("%1 s").arg(qRound(secondsLeft))
                                          : tr("%1 min").arg(qRound(secondsLeft / 60)));
    progressText_->setText(text);
}

void LabelingPanel::showFinished(const QString& text) {
    progressBar_->hide();
    cancel_->hide();
    progressText_->setText(text);
}

}  // namespace sb
