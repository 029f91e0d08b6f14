// The Channels form: one row per part of the pose map, built from core's PoseMap and read back
// as a PoseMapSpec, so the GUI and the CLI's flags describe a map the same way.
#include "widgets/data/channels_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

const OrientationForm kForms[] = {OrientationForm::None,     OrientationForm::QuatXyzw,
                                  OrientationForm::QuatWxyz, OrientationForm::RpyRad,
                                  OrientationForm::RpyDeg,   OrientationForm::RotationVector};

QDoubleSpinBox* numberBox(double lo, double hi, int decimals) {
    auto* box = new QDoubleSpinBox;
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setMinimumWidth(80);
    return box;
}

QWidget* row(std::initializer_list<QWidget*> parts) {
    auto* w = new QWidget;
    auto* layout = new QHBoxLayout(w);
    layout->setContentsMargins(0, 0, 0, 0);
    for (QWidget* p : parts) layout->addWidget(p);
    layout->addStretch();
    return w;
}

QLabel* caption(const QString& text) { return new QLabel(text); }

void fillColumns(QComboBox* box, const QStringList& columns, const std::string& current) {
    box->clear();
    box->addItems(columns);
    box->setCurrentText(toQString(current));
}

}  // namespace

ChannelsDialog::ChannelsDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Channels"));
    setObjectName(QStringLiteral("channelsDialog"));
    auto* intro = new QLabel(
        tr("Which columns of your logs are the gripper's pose. Detected from the names and "
           "values; correct what is wrong and apply to import again."));
    intro->setWordWrap(true);
    auto* form = new QFormLayout;
    form->addRow(tr("Position"), positionRow());
    form->addRow(tr("Orientation"), orientationRow());
    form->addRow(tr("Gripper"), gripperRow());
    timeUnit_ = new QComboBox;
    for (TimeUnit u :
         {TimeUnit::Second, TimeUnit::Millisecond, TimeUnit::Microsecond, TimeUnit::Nanosecond})
        timeUnit_->addItem(toQString(nameOf(u)), int(u));
    time_ = new QLabel;
    form->addRow(tr("Time"), row({time_, caption(tr("unit")), timeUnit_}));
    form->addRow(tr("Frame"), frameRow());
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    preview_ = new QLabel;
    preview_->setWordWrap(true);
    preview_->setObjectName(QStringLiteral("channelsPreview"));
    error_ = new QLabel;
    error_->setStyleSheet(QStringLiteral("color: #b00020"));
    error_->hide();
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    apply_ = buttons->addButton(tr("Apply and import again"), QDialogButtonBox::ApplyRole);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    connect(apply_, &QPushButton::clicked, this, [this] { emit applyRequested(spec()); });

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(summary_);
    layout->addWidget(preview_);
    layout->addWidget(error_);
    layout->addWidget(buttons);
    setMinimumWidth(720);
}

QWidget* ChannelsDialog::positionRow() {
    for (auto& box : position_) box = new QComboBox;
    unit_ = new QComboBox;
    for (LengthUnit u : {LengthUnit::Metre, LengthUnit::Centimetre, LengthUnit::Millimetre})
        unit_->addItem(toQString(nameOf(u)), int(u));
    return row({caption(QStringLiteral("x")), position_[0], caption(QStringLiteral("y")),
                position_[1], caption(QStringLiteral("z")), position_[2], caption(tr("unit")),
                unit_});
}

QWidget* ChannelsDialog::orientationRow() {
    form_ = new QComboBox;
    for (OrientationForm f : kForms) form_->addItem(toQString(nameOf(f)), int(f));
    for (auto& box : orientation_) box = new QComboBox;
    connect(form_, &QComboBox::currentIndexChanged, this,
            &ChannelsDialog::updateOrientationColumns);
    return row({form_, orientation_[0], orientation_[1], orientation_[2], orientation_[3]});
}

QWidget* ChannelsDialog::gripperRow() {
    gripper_ = new QComboBox;
    open_ = numberBox(-1e9, 1e9, 4);
    closed_ = numberBox(-1e9, 1e9, 4);
    connect(open_, &QDoubleSpinBox::valueChanged, this, &ChannelsDialog::validate);
    connect(closed_, &QDoubleSpinBox::valueChanged, this, &ChannelsDialog::validate);
    connect(gripper_, &QComboBox::currentIndexChanged, this, [this] {
        const bool any = gripper_->currentIndex() > 0;
        open_->setEnabled(any);
        closed_->setEnabled(any);
        validate();
    });
    return row({gripper_, caption(tr("open")), open_, caption(tr("closed")), closed_});
}

QWidget* ChannelsDialog::frameRow() {
    const char* names[] = {"x", "y", "z", "qx", "qy", "qz", "qw"};
    auto* w = new QWidget;
    auto* layout = new QHBoxLayout(w);
    layout->setContentsMargins(0, 0, 0, 0);
    for (std::size_t i = 0; i < frame_.size(); ++i) {
        frame_[i] = numberBox(i < 3 ? -100.0 : -1.0, i < 3 ? 100.0 : 1.0, i < 3 ? 3 : 4);
        frame_[i]->setMinimumWidth(70);
        frame_[i]->setToolTip(i < 3 ? tr("The data frame's origin in the robot base frame (m)")
                                    : tr("The data frame's rotation as a unit quaternion"));
        connect(frame_[i], &QDoubleSpinBox::valueChanged, this, &ChannelsDialog::validate);
        layout->addWidget(caption(QLatin1String(names[i])));
        layout->addWidget(frame_[i]);
    }
    layout->addStretch();
    return w;
}

void ChannelsDialog::setMap(const PoseMap& map) {
    QStringList columns;
    for (const std::string& c : sourceColumns(map)) columns << toQString(c);
    for (const std::string& c : map.dropped) columns << toQString(c);
    for (std::size_t a = 0; a < 3; ++a)
        fillColumns(position_[a], columns, a < map.position.size() ? map.position[a] : "");
    unit_->setCurrentIndex(unit_->findData(int(map.positionUnit)));
    for (std::size_t k = 0; k < 4; ++k)
        fillColumns(orientation_[k], columns, k < map.orientation.size() ? map.orientation[k] : "");
    form_->setCurrentIndex(form_->findData(int(map.orientationForm)));
    updateOrientationColumns();
    fixed_ = map.fixedOrientation;
    dropped_ = map.dropped;
    gripper_->clear();
    gripper_->addItem(tr("(none)"));
    gripper_->addItems(columns);
    gripper_->setCurrentText(map.hasGripper() ? toQString(map.gripper) : tr("(none)"));
    open_->setValue(map.gripperOpen);
    closed_->setValue(map.gripperClosed);
    time_->setText(toQString(map.time));
    timeUnit_->setCurrentIndex(timeUnit_->findData(int(map.timeUnit)));
    const Eigen::Vector3d& t = map.frameTranslation;
    const Eigen::Quaterniond& q = map.frameRotation;
    const double values[] = {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
    for (std::size_t i = 0; i < frame_.size(); ++i) frame_[i]->setValue(values[i]);
    summary_->setText(toQString(describePoseMap(map)));
    validate();
}

void ChannelsDialog::updateOrientationColumns() {
    const auto form = OrientationForm(form_->currentData().toInt());
    const int width = form == OrientationForm::None                                            ? 0
                      : form == OrientationForm::QuatXyzw || form == OrientationForm::QuatWxyz ? 4
                                                                                               : 3;
    for (int k = 0; k < 4; ++k) orientation_[std::size_t(k)]->setVisible(k < width);
}

void ChannelsDialog::validate() {
    QString problem;
    const Eigen::Vector4d q(frame_[3]->value(), frame_[4]->value(), frame_[5]->value(),
                            frame_[6]->value());
    if (std::abs(q.norm() - 1.0) > 1e-3)
        problem = tr("The frame's rotation is not a unit quaternion (norm %1).").arg(q.norm());
    else if (gripper_->currentIndex() > 0 && open_->value() == closed_->value())
        problem = tr("The gripper's open and closed values must differ.");
    error_->setText(problem);
    error_->setVisible(!problem.isEmpty());
    apply_->setEnabled(problem.isEmpty());
}

PoseMapSpec ChannelsDialog::spec() const {
    PoseMapSpec spec;
    for (QComboBox* box : position_) spec.position.push_back(box->currentText().toStdString());
    spec.positionUnit = LengthUnit(unit_->currentData().toInt());
    spec.orientationForm = OrientationForm(form_->currentData().toInt());
    for (QComboBox* box : orientation_)
        if (box->isVisibleTo(this)) spec.orientation.push_back(box->currentText().toStdString());
    if (*spec.orientationForm == OrientationForm::None) spec.fixedOrientation = fixed_;
    spec.gripper = gripper_->currentIndex() > 0 ? gripper_->currentText().toStdString() : "";
    if (!spec.gripper->empty()) {
        spec.gripperOpen = open_->value();
        spec.gripperClosed = closed_->value();
    }
    spec.timeUnit = TimeUnit(timeUnit_->currentData().toInt());
    spec.frameTranslation =
        Eigen::Vector3d(frame_[0]->value(), frame_[1]->value(), frame_[2]->value());
    spec.frameRotation = Eigen::Quaterniond(frame_[6]->value(), frame_[3]->value(),
                                            frame_[4]->value(), frame_[5]->value())
                             .normalized();
    spec.drop = dropped_;
    return spec;
}

void ChannelsDialog::setPreview(const QString& text) { preview_->setText(text); }
QString ChannelsDialog::previewText() const { return preview_->text(); }
QString ChannelsDialog::summaryText() const { return summary_->text(); }

}  // namespace sb
