// The Plan panel's step list and its undoable edits.
#include "widgets/planning/plan_step_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QMimeData>
#include <QUndoCommand>
#include <QUndoStack>

#include "core/plan/symbolic_planner.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

constexpr char kStepMime[] = "application/x-skillbench-plan-step";

const QStringList& actionNames() {
    static const QStringList names = {QStringLiteral("pick"), QStringLiteral("place"),
                                      QStringLiteral("pour")};
    return names;
}

// One edit of the steps: the whole plan before and after (plans are a few steps). Its steps
// name objects of one kitchen: once the model has another, the command drops off the stack
// rather than clearing a stack the window shares with other edits.
class SetPlanCommand : public QUndoCommand {
public:
    SetPlanCommand(PlanStepModel* model, Plan after, const QString& text)
        : QUndoCommand(text),
          model_(model),
          kitchen_(model->kitchenGeneration()),
          before_(model->plan()),
          after_(std::move(after)) {}

    void undo() override { apply(before_); }
    void redo() override { apply(after_); }

private:
    void apply(const Plan& plan) {
        if (model_->kitchenGeneration() != kitchen_) {
            setObsolete(true);
            return;
        }
        model_->setPlan(plan);
    }

    PlanStepModel* model_;
    int kitchen_;
    Plan before_;
    Plan after_;
};

}  // namespace

PlanStepModel::PlanStepModel(QObject* parent) : QAbstractTableModel(parent) {}

void PlanStepModel::setKitchen(const KitchenScene& scene, const WorldState& start,
                               std::optional<Goal> goal) {
    ++kitchenGeneration_;
    scene_ = scene;
    start_ = start;
    goal_ = std::move(goal);
    setPlan({});
}

void PlanStepModel::setGoal(std::optional<Goal> goal) {
    goal_ = std::move(goal);
    validate();
    emit planChanged();
}

void PlanStepModel::setPlan(Plan plan, std::vector<StepSummary> results) {
    beginResetModel();
    plan_ = std::move(plan);
    results_ = std::move(results);
    playedRow_ = -1;
    validate();
    endResetModel();
    emit planChanged();
}

void PlanStepModel::edit(Plan after, const QString& text) {
    if (after == plan_) return;
    if (stack_) {
        stack_->push(new SetPlanCommand(this, std::move(after), text));
    } else {
        setPlan(std::move(after));
    }
}

void PlanStepModel::addStep(int row) {
    Plan after = plan_;
    row = std::clamp(row, 0, static_cast<int>(after.size()));
    PlanStep step;
    if (row > 0) {
        step = after[static_cast<std::size_t>(row - 1)];
    } else {
        step.skill = {SkillAction::Pick, 0};
        step.object = scene_.objects.empty() ? -1 : 0;
        for (int r = 0; r < static_cast<int>(scene_.regions.size()); ++r) {
            if (!scene_.regions[static_cast<std::size_t>(r)].container) {
                step.skill.region = r;
                break;
            }
        }
    }
    if (step.object < 0 || step.skill.region < 0) return;
    after.insert(after.begin() + row, step);
    edit(std::move(after), tr("Add step %1").arg(row + 1));
}

void PlanStepModel::removeStep(int row) {
    if (row < 0 || row >= static_cast<int>(plan_.size())) return;
    Plan after = plan_;
    after.erase(after.begin() + row);
    edit(std::move(after), tr("Remove step %1").arg(row + 1));
}

void PlanStepModel::moveStep(int from, int to) {
    const int n = static_cast<int>(plan_.size());
    if (from < 0 || from >= n || to < 0 || to >= n || from == to) return;
    Plan after = plan_;
    const PlanStep step = after[static_cast<std::size_t>(from)];
    after.erase(after.begin() + from);
    after.insert(after.begin() + to, step);
    edit(std::move(after), tr("Move step %1 to %2").arg(from + 1).arg(to + 1));
}

void PlanStepModel::setResult(int row, const StepSummary& summary) {
    if (row < 0 || row >= static_cast<int>(plan_.size())) return;
    if (static_cast<int>(results_.size()) <= row)
        results_.resize(static_cast<std::size_t>(row + 1));
    results_[static_cast<std::size_t>(row)] = summary;
    emit dataChanged(index(row, 0), index(row, ColumnCount - 1));
}

void PlanStepModel::setPlayedRow(int row) {
    if (row < 0 || row >= rowCount()) row = -1;
    if (row == playedRow_) return;
    const int before = playedRow_;
    playedRow_ = row;
    for (int r : {before, row})
        if (r >= 0) emit dataChanged(index(r, 0), index(r, ColumnCount - 1));
}

void PlanStepModel::validate() {
    invalidRow_ = -1;
    problem_.clear();
    WorldState state = start_;
    for (int i = 0; i < static_cast<int>(plan_.size()); ++i) {
        const PlanStep& step = plan_[static_cast<std::size_t>(i)];
        const std::string why = preconditionFailure(scene_, state, step);
        if (!why.empty()) {
            invalidRow_ = i;
            problem_ = tr("Step %1, %2: %3")
                           .arg(i + 1)
                           .arg(toQString(stepText(scene_, step)), toQString(why));
            return;
        }
        state = applyStep(scene_, state, step);
    }
    if (goal_ && !plan_.empty()) {
        problem_ = toQString(planFailure(scene_, start_, plan_, *goal_));
    }
}

QStringList PlanStepModel::choices(int column) const {
    QStringList out;
    if (column == Action) return actionNames();
    if (column == Object) {
        for (const SceneObject& o : scene_.objects) out << toQString(o.name);
    } else if (column == Location) {
        for (const Region& r : scene_.regions) out << toQString(r.name);
    }
    return out;
}

int PlanStepModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(plan_.size());
}

int PlanStepModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant PlanStepModel::display(int row, int column) const {
    const PlanStep& step = plan_[static_cast<std::size_t>(row)];
    const StepSummary* result = row < static_cast<int>(results_.size())
                                    ? &results_[static_cast<std::size_t>(row)]
                                    : nullptr;
    switch (column) {
        case Number:
            return row + 1;
        case Action:
            return actionNames().at(static_cast<int>(step.skill.action));
        case Object:
            return toQString(scene_.objects[static_cast<std::size_t>(step.object)].name);
        case Location:
            return toQString(scene_.regions[static_cast<std::size_t>(step.skill.region)].name);
        case Result:
            if (!result) return {};
            if (!result->success) return tr("✗ %1").arg(toQString(result->reason));
            return result->candidate > 0
                       ? tr("✓ done (candidate plan %1)").arg(result->candidate + 1)
                       : tr("✓ done");
        case Residual:
            if (!result || result->iterations == 0) return {};
            return tr("%1 cm").arg(result->residual * 100.0, 0, 'f', 1);
        case Iterations:
            if (!result || result->iterations == 0) return {};
            return result->iterations;
        default:
            return {};
    }
}

QVariant PlanStepModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= static_cast<int>(plan_.size())) return {};
    const int row = index.row();
    const bool invalid = row == invalidRow_;
    const bool failed =
        row < static_cast<int>(results_.size()) && !results_[static_cast<std::size_t>(row)].success;
    switch (role) {
        case Qt::DisplayRole:
        case Qt::EditRole:
            return display(row, index.column());
        case Qt::ToolTipRole:
            if (invalid) return problem_;
            if (index.column() == Result) return display(row, Result);
            return {};
        case Qt::BackgroundRole:
            if (invalid) return QBrush(QColor(255, 220, 220));
            if (row == playedRow_) return QBrush(QColor(255, 236, 170));
            return {};
        case Qt::FontRole:
            if (row != playedRow_) return {};
            {
                QFont bold;
                bold.setBold(true);
                return bold;
            }
        case Qt::ForegroundRole:
            if (index.column() == Result && row < static_cast<int>(results_.size()))
                return QBrush(failed ? QColor(170, 0, 0) : QColor(0, 120, 0));
            return {};
        case Qt::TextAlignmentRole:
            if (index.column() == Number || index.column() == Residual ||
                index.column() == Iterations)
                return int(Qt::AlignRight | Qt::AlignVCenter);
            return {};
        default:
            return {};
    }
}

QVariant PlanStepModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
    switch (section) {
        case Number:
            return tr("#");
        case Action:
            return tr("Action");
        case Object:
            return tr("Object");
        case Location:
            return tr("Location");
        case Result:
            return tr("Result");
        case Residual:
            return tr("Residual");
        case Iterations:
            return tr("Iterations");
        default:
            return {};
    }
}

Qt::ItemFlags PlanStepModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::ItemIsDropEnabled;
    Qt::ItemFlags f =
        Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled;
    if (index.column() == Action || index.column() == Object || index.column() == Location)
        f |= Qt::ItemIsEditable;
    return f;
}

bool PlanStepModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount()) return false;
    const std::string name = value.toString().toStdString();
    PlanStep step = plan_[static_cast<std::size_t>(index.row())];
    if (index.column() == Object) {
        step.object = scene_.findObject(name);
        if (step.object < 0) return false;
    } else if (index.column() == Location || index.column() == Action) {
        std::string action = actionNames().at(static_cast<int>(step.skill.action)).toStdString();
        std::string location = scene_.regions[static_cast<std::size_t>(step.skill.region)].name;
        (index.column() == Action ? action : location) = name;
        // Pouring goes into the pot only; switching to pour takes the step there.
        if (index.column() == Action && action == "pour" && scene_.potRegion() >= 0)
            location = scene_.regions[static_cast<std::size_t>(scene_.potRegion())].name;
        const std::optional<SkillSpec> skill =
            parseSkillLabel(scene_, action + "(" + location + ")");
        if (!skill) return false;
        step.skill = *skill;
    } else {
        return false;
    }
    Plan after = plan_;
    after[static_cast<std::size_t>(index.row())] = step;
    edit(std::move(after),
         tr("Change step %1 to %2").arg(index.row() + 1).arg(toQString(stepText(scene_, step))));
    return true;
}

QStringList PlanStepModel::mimeTypes() const { return {QString::fromLatin1(kStepMime)}; }

QMimeData* PlanStepModel::mimeData(const QModelIndexList& indexes) const {
    if (indexes.isEmpty()) return nullptr;
    auto* data = new QMimeData;
    data->setData(QString::fromLatin1(kStepMime), QByteArray::number(indexes.first().row()));
    return data;
}

bool PlanStepModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int,
                                 const QModelIndex& parent) {
    if (action != Qt::MoveAction || !data->hasFormat(QString::fromLatin1(kStepMime))) return false;
    bool ok = false;
    const int from = data->data(QString::fromLatin1(kStepMime)).toInt(&ok);
    if (!ok) return false;
    // Dropped on a row: take its place; between rows: go there; below the last: the end.
    int to = parent.isValid() ? parent.row() : (row < 0 ? rowCount() : row);
    if (!parent.isValid() && to > from) --to;
    moveStep(from, std::min(to, rowCount() - 1));
    return true;
}

}  // namespace sb
