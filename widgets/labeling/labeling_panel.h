// Contents of the Labeling dock: the machine label proposals, the selected one in detail (its
// snapshot grid, the model's analysis or the offline reason, label, confidence, source, time),
// Accept / Reject / Accept all above a confidence, and the progress of a labeling run.
#pragma once

#include <QDialog>
#include <QImage>
#include <QMap>
#include <QPointer>
#include <QWidget>
#include <functional>
#include <memory>

#include "core/render/kitchen_replay.h"
#include "core/render/snapshot_grid.h"
#include "widgets/shell/background_work.h"

class QDoubleSpinBox;
class QHBoxLayout;
class QLabel;
class QScrollArea;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTableView;

namespace sb {

class ProposalTableModel;

class LabelingPanel : public QWidget {
    Q_OBJECT

public:
    // A skill's snapshot grid, or why there is none.
    struct Grid {
        QImage image;
        QString error;
    };

    // The replay of a skill id for its grid; throws sb::Error saying why it cannot be replayed.
    using ReplayProvider = std::function<std::shared_ptr<const KitchenReplay>(int skillId)>;

    explicit LabelingPanel(QWidget* parent = nullptr);
    ~LabelingPanel() override;  // waits for a grid being rendered

    ProposalTableModel* model() const { return model_; }
    QTableView* table() const { return table_; }
    QPushButton* acceptButton() const { return accept_; }
    QPushButton* rejectButton() const { return reject_; }
    QPushButton* acceptAllButton() const { return acceptAll_; }
    QDoubleSpinBox* thresholdSpin() const { return threshold_; }
    QPushButton* cancelButton() const { return cancel_; }
    QLabel* progressLabel() const { return progressText_; }
    QLabel* gridLabel() const { return grid_; }
    QScrollArea* gridArea() const { return gridArea_; }
    // The enlarged grid (a click on the grid opens it); null while closed.
    QDialog* largeGrid() const { return largeGrid_; }
    // The narrowest a grid cell is drawn in the dock; a narrower dock scrolls instead.
    static constexpr int kMinCellWidth = 160;

    // Row of the selected proposal, -1 when none.
    int selectedProposal() const;
    void selectProposal(int row);

    // Grids are rendered on a worker thread, one at a time, and kept per skill until cleared.
    void setReplayProvider(ReplayProvider provider) { replays_ = std::move(provider); }
    void setGridOptions(const GridOptions& options);
    void clearGrids();
    // The skill whose grid is shown, -1 when none (yet).
    int gridSkill() const { return gridSkill_; }

    // A labeling run: before skill `index` of `total`; secondsLeft < 0 is not known yet.
    void showProgress(int index, int total, int skillId, double secondsLeft);
    // The run ended; `text` says how.
    void showFinished(const QString& text);

signals:
    void acceptRequested(int row);
    void rejectRequested(int row);
    void acceptAllRequested(double threshold);
    void cancelRequested();
    void gridShown(int skillId);
    // The selected proposal's skill, so the window can show that skill too.
    void proposalSelected(int skillId);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* createProposalList();
    QHBoxLayout* createStatusRow();
    QWidget* createDetails();
    void showSelected();
    void requestGrid(int skillId);
    void finishGrid(const Grid& grid);
    void showGridImage();
    void showLargeGrid();
    // The shown grid at the width of its area, cells no narrower than kMinCellWidth.
    void fitGrid();
    void showGridText(const QString& text);  // in place of the grid

    ProposalTableModel* model_;
    QTableView* table_;
    QPushButton* accept_;
    QPushButton* reject_;
    QPushButton* acceptAll_;
    QDoubleSpinBox* threshold_;
    QLabel* progressText_;
    QProgressBar* progressBar_;
    QPushButton* cancel_;
    QLabel* grid_;
    QScrollArea* gridArea_;
    QPointer<QDialog> largeGrid_;
    QLabel* label_;
    QLabel* confidence_;
    QLabel* source_;
    QLabel* time_;
    QPlainTextEdit* analysis_;

    ReplayProvider replays_;
    GridOptions gridOptions_;
    QMap<int, Grid> grids_;  // per skill id
    int renderingSkill_ = -1;
    int wantedSkill_ = -1;  // the grid to show next; rendered when the running one is done
    int gridSkill_ = -1;
    BackgroundWork gridWork_{this};  // last: stopped first when the panel goes
};

}  // namespace sb
