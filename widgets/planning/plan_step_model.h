// The Plan panel's step list: one row per plan step (action, object, location) with the result
// of the last run, re-validated against the symbolic model after every change. Edits from the
// view (combos, drag and drop) become commands on an undo stack.
#pragma once

#include <QAbstractTableModel>
#include <optional>
#include <vector>

#include "core/plan/goal.h"
#include "core/plan/plan_file.h"
#include "core/plan/plan_step.h"

class QUndoStack;

namespace sb {

class PlanStepModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { Number, Action, Object, Location, Result, Residual, Iterations, ColumnCount };

    explicit PlanStepModel(QObject* parent = nullptr);

    // The kitchen and goal the steps are checked against; clears the steps (edits of the old
    // kitchen's steps leave the undo stack when they come up).
    void setKitchen(const KitchenScene& scene, const WorldState& start, std::optional<Goal> goal);
    void setGoal(std::optional<Goal> goal);
    // Where edits go; null applies them directly (not undoable). Not owned.
    void setUndoStack(QUndoStack* stack) { stack_ = stack; }

    const KitchenScene& scene() const { return scene_; }
    const WorldState& start() const { return start_; }
    const Plan& plan() const { return plan_; }
    // Bumped by setKitchen.
    int kitchenGeneration() const { return kitchenGeneration_; }
    // Replaces the steps without a command (a new plan from the planner, undo and redo); the
    // results are dropped, unless `results` describe a run of exactly these steps.
    void setPlan(Plan plan, std::vector<StepSummary> results = {});

    // Undoable edits; `text` names the command in Edit > Undo.
    void edit(Plan after, const QString& text);
    void addStep(int row);  // a copy of the step above (or a pick of the first object)
    void removeStep(int row);
    void moveStep(int from, int to);

    // The result of the last run; cleared by any change of the steps.
    void setResult(int row, const StepSummary& summary);
    const std::vector<StepSummary>& results() const { return results_; }

    // The step the 3D replay is playing, highlighted (-1: none); kept until the next change of
    // the steps.
    void setPlayedRow(int row);
    int playedRow() const { return playedRow_; }

    // The first step whose precondition fails (-1: all can run) and why; or, when all can run,
    // what the plan misses of the goal (invalidRow() is then -1).
    int invalidRow() const { return invalidRow_; }
    const QString& problem() const { return problem_; }

    // Choices for the delegate's combos: object names, location names, actions.
    QStringList choices(int column) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

    Qt::DropActions supportedDropActions() const override { return Qt::MoveAction; }
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

signals:
    // After every change of the steps (edit, undo, new plan), once validated.
    void planChanged();

private:
    void validate();
    QVariant display(int row, int column) const;

    KitchenScene scene_;
    WorldState start_;
    std::optional<Goal> goal_;
    Plan plan_;
    std::vector<StepSummary> results_;
    QUndoStack* stack_ = nullptr;
    int kitchenGeneration_ = 0;
    int invalidRow_ = -1;
    int playedRow_ = -1;
    QString problem_;
};

}  // namespace sb
