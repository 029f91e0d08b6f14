// The strip over the 3D view that says which robot is drawn and whether all its links loaded,
// as RViz2's RobotModel status does, with a Details list of every link's errors and warnings.
#pragma once

#include <QWidget>

#include "core/robot/robot_model.h"

class QDialog;
class QLabel;
class QToolButton;
class QTreeWidget;

namespace sb {

class RobotStatusStrip : public QWidget {
    Q_OBJECT

public:
    explicit RobotStatusStrip(QWidget* parent = nullptr);

    void showLoading(const QString& file);
    // The robot drawn (null: none yet). `failure`: why a later load failed (the robot stays).
    void showRobot(std::shared_ptr<const RobotModel> robot, bool bundled,
                   const QString& failure = {});

    QString text() const;
    int linksWithErrors() const { return linksWithErrors_; }
    // The link -> error/warning list Details opens; filled whenever the robot changes.
    QDialog* detailsDialog() const { return details_; }
    QTreeWidget* detailsTree() const { return tree_; }

private:
    void fillDetails(const QString& failure);

    std::shared_ptr<const RobotModel> robot_;
    int linksWithErrors_ = 0;
    QLabel* icon_;
    QLabel* text_;
    QToolButton* detailsButton_;
    QDialog* details_;
    QLabel* detailsHeader_;
    QTreeWidget* tree_;
};

// Why the robot cannot follow a trajectory (no chain from the root to its tip, or no joint to
// move on it), "" when it can. The replays then draw the gripper marker in its place.
QString robotChainProblem(const RobotModel& robot);

}  // namespace sb
