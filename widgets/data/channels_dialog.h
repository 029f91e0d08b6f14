// The Channels step: the pose map an import used (which columns are the position, the
// orientation, the gripper and the time, in which units, and the data frame), as a form the user
// can correct. Apply asks for a re-import with the form's map; the preview line says how the
// first demonstration reads on the robot.
#pragma once

#include <QDialog>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/data/pose_map.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace sb {

class ChannelsDialog : public QDialog {
    Q_OBJECT

public:
    explicit ChannelsDialog(QWidget* parent = nullptr);

    // Fills the form from the map an import decided; its columns are the ones to choose from.
    void setMap(const PoseMap& map);
    // What the form says, every part given (so a re-import detects nothing).
    PoseMapSpec spec() const;
    // How the first demonstration reads on the robot, or why it cannot be shown.
    void setPreview(const QString& text);
    QString previewText() const;
    QString summaryText() const;

    QComboBox* positionColumn(int axis) const { return position_[std::size_t(axis)]; }
    QComboBox* gripperColumn() const { return gripper_; }
    QDoubleSpinBox* gripperOpen() const { return open_; }
    QDoubleSpinBox* gripperClosed() const { return closed_; }
    QDoubleSpinBox* frameValue(int i) const { return frame_[std::size_t(i)]; }
    QPushButton* applyButton() const { return apply_; }

signals:
    void applyRequested(const sb::PoseMapSpec& spec);

private:
    QWidget* positionRow();
    QWidget* orientationRow();
    QWidget* gripperRow();
    QWidget* frameRow();
    void updateOrientationColumns();
    void validate();

    std::array<QComboBox*, 3> position_{};
    QComboBox* unit_;
    QComboBox* form_;
    std::array<QComboBox*, 4> orientation_{};
    QComboBox* gripper_;
    QDoubleSpinBox* open_;
    QDoubleSpinBox* closed_;
    QComboBox* timeUnit_;
    QLabel* time_;
    std::array<QDoubleSpinBox*, 7> frame_{};   // x, y, z, qx, qy, qz, qw
    std::optional<Eigen::Quaterniond> fixed_;  // kept as the map had them: the form
    std::vector<std::string> dropped_;         // shows neither
    QLabel* summary_;
    QLabel* preview_;
    QLabel* error_;
    QPushButton* apply_;
};

}  // namespace sb
