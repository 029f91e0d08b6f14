// The Author dock's widgets and its keyboard.
#include "widgets/authoring/author_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QFrame>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "widgets/authoring/key_table_model.h"

namespace sb {
namespace {

QPushButton* button(const QString& text, const char* name, const QString& tip, QWidget* parent) {
    auto* b = new QPushButton(text, parent);
    b->setObjectName(QString::fromLatin1(name));
    b->setToolTip(tip);
    return b;
}

}  // namespace

AuthorPanel::AuthorPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    auto* left = new QVBoxLayout;
    left->addWidget(createSetup());
    left->addWidget(createTarget(), 1);
    layout->addLayout(left, 2);
    layout->addWidget(createKeys(), 3);
}

QWidget* AuthorPanel::createSetup() {
    auto* box = new QGroupBox(tr("Kitchen"), this);
    auto* form = new QFormLayout(box);
    object_ = new QComboBox(box);
    object_->setObjectName(QStringLiteral("authorObject"));
    region_ = new QComboBox(box);
    region_->setObjectName(QStringLiteral("authorRegion"));
    place_ = button(tr("&Place"), "authorPlace",
                    tr("Put the object at a free spot in the region (or in the gripper)"), box);
    auto* row = new QHBoxLayout;
    row->addWidget(object_, 1);
    row->addWidget(new QLabel(tr("in"), box));
    row->addWidget(region_, 1);
    row->addWidget(place_);
    form->addRow(tr("Object:"), row);
    label_ = new QComboBox(box);
    label_->setObjectName(QStringLiteral("authorLabel"));
    label_->setToolTip(tr("The skill the demonstration shows; Preview then checks its effect"));
    auto* fresh = button(tr("&New"), "authorNew", tr("Start a new demonstration"), box);
    auto* fromDemo =
        button(tr("From &demo"), "authorFromDemo",
               tr("Keys from the demonstration selected in the Demonstrations dock, in its own "
                  "kitchen, to edit it or make variations of it"),
               box);
    auto* labelRow = new QHBoxLayout;
    labelRow->addWidget(label_, 1);
    labelRow->addWidget(fresh);
    labelRow->addWidget(fromDemo);
    form->addRow(tr("Label:"), labelRow);
    connect(place_, &QPushButton::clicked, this,
            [this] { emit placeRequested(object_->currentIndex(), region_->currentIndex() - 1); });
    connect(label_, &QComboBox::currentIndexChanged, this, [this] { emit labelChanged(label()); });
    connect(fresh, &QPushButton::clicked, this, &AuthorPanel::newRequested);
    connect(fromDemo, &QPushButton::clicked, this, &AuthorPanel::fromDemoRequested);
    return box;
}

QWidget* AuthorPanel::createTarget() {
    auto* box = new QGroupBox(tr("Gripper target"), this);
    auto* v = new QVBoxLayout(box);
    auto* pad = new QFrame(box);
    pad->setObjectName(QStringLiteral("authorPad"));
    pad->setFrameShape(QFrame::StyledPanel);
    pad->setFocusPolicy(Qt::StrongFocus);
    pad->setToolTip(tr("Click here, then move the gripper with the keys"));
    pad->installEventFilter(this);
    auto* pv = new QVBoxLayout(pad);
    pose_ = new QLabel(pad);
    pose_->setObjectName(QStringLiteral("authorPose"));
    pv->addWidget(pose_);
    auto* keys = new QLabel(
        tr("Arrows: x, y · Page Up/Down: z · R/F, T/G, Y/H: roll, pitch, yaw · Space: open or "
           "close · Enter: add key · Delete: delete key. Steps of 1 cm or 5°, with Shift 1 mm "
           "or 1°. Or drag the handles on the gripper in the 3D view."),
        pad);
    keys->setWordWrap(true);
    keys->setStyleSheet(QStringLiteral("color: #555;"));
    pv->addWidget(keys);
    pad_ = pad;
    v->addWidget(pad);
    status_ = new QLabel(box);
    status_->setObjectName(QStringLiteral("authorStatus"));
    status_->setWordWrap(true);
    v->addWidget(status_);
    result_ = new QLabel(box);
    result_->setObjectName(QStringLiteral("authorResult"));
    result_->setWordWrap(true);
    result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    v->addWidget(result_);
    return box;
}

QWidget* AuthorPanel::createKeys() {
    auto* box = new QGroupBox(tr("Keys"), this);
    auto* v = new QVBoxLayout(box);
    keys_ = new KeyTableModel(this);
    table_ = new QTableView(box);
    table_->setObjectName(QStringLiteral("authorKeys"));
    table_->setModel(keys_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->verticalHeader()->hide();
    for (int c = 0; c < KeyTableModel::RelativeTo; ++c)
        table_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setMinimumHeight(5 * table_->verticalHeader()->defaultSectionSize());
    v->addWidget(table_, 1);
    auto* row = new QHBoxLayout;
    auto* add = button(tr("&Add key"), "authorAddKey", tr("A key at the target (Enter)"), box);
    auto* remove = button(tr("&Delete"), "authorDeleteKey", tr("Delete the chosen key"), box);
    auto* up = button(tr("Up"), "authorKeyUp", tr("Swap the chosen key with the one before"), box);
    auto* down = button(tr("Down"), "authorKeyDown", tr("Swap the chosen key with the next"), box);
    for (QPushButton* b : {add, remove, up, down}) row->addWidget(b);
    row->addSpacing(12);
    row->addWidget(createActions(), 1);
    v->addLayout(row);
    connect(add, &QPushButton::clicked, this, &AuthorPanel::addKeyRequested);
    connect(remove, &QPushButton::clicked, this, &AuthorPanel::deleteKeyRequested);
    connect(up, &QPushButton::clicked, this, [this] { emit moveKeyRequested(-1); });
    connect(down, &QPushButton::clicked, this, [this] { emit moveKeyRequested(1); });
    return box;
}

QWidget* AuthorPanel::createActions() {
    auto* w = new QWidget(this);
    auto* row = new QHBoxLayout(w);
    row->setContentsMargins(0, 0, 0, 0);
    preview_ =
        button(tr("Pre&view"), "authorPreview",
               tr("Play the motion in the kitchen simulator, its events on the timeline"), w);
    save_ = button(tr("&Save as demonstration"), "authorSave",
                   tr("Add it and its kitchen to the data folder"), w);
    count_ = new QSpinBox(w);
    count_->setObjectName(QStringLiteral("authorVariationCount"));
    count_->setRange(1, 1000);
    count_->setValue(10);
    variations_ = button(tr("&Make variations"), "authorVariations",
                         tr("Move the objects the keys follow, run each in the simulator and add "
                            "those that still have the effect"),
                         w);
    cancel_ = button(tr("Cancel"), "authorCancel", tr("Stop making variations"), w);
    cancel_->hide();
    for (QWidget* b :
         std::initializer_list<QWidget*>{preview_, save_, count_, variations_, cancel_})
        row->addWidget(b);
    row->addStretch(1);
    connect(preview_, &QPushButton::clicked, this, &AuthorPanel::previewRequested);
    connect(save_, &QPushButton::clicked, this, &AuthorPanel::saveRequested);
    connect(variations_, &QPushButton::clicked, this,
            [this] { emit variationsRequested(count_->value()); });
    connect(cancel_, &QPushButton::clicked, this, &AuthorPanel::cancelRequested);
    return w;
}

void AuthorPanel::setChoices(const QStringList& objects, const QStringList& regions,
                             const QStringList& skills) {
    // The same kitchen again keeps what the user chose.
    const QString object = object_->currentText(), region = region_->currentText();
    object_->clear();
    object_->addItems(objects);
    object_->setCurrentIndex(std::max(0, object_->findText(object)));
    region_->clear();
    region_->addItem(tr("the gripper"));
    region_->addItems(regions);
    const int kept = region_->findText(region);
    region_->setCurrentIndex(kept >= 0 ? kept : (regions.isEmpty() ? 0 : 1));
    const QSignalBlocker block(label_);
    label_->clear();
    label_->addItem(tr("(no label)"));
    label_->addItems(skills);
}

void AuthorPanel::showTarget(const QString& pose, bool follows, const QString& why) {
    pose_->setText(pose);
    status_->setText(follows ? tr("The arm follows the target.")
                             : tr("The arm cannot follow: %1. It stays at the last pose it "
                                  "reached.")
                                   .arg(why));
    status_->setStyleSheet(follows ? QString() : QStringLiteral("color: #b3261e;"));
}

void AuthorPanel::showResult(const QString& text, bool ok) {
    result_->setText(text);
    result_->setStyleSheet(ok ? QString() : QStringLiteral("color: #b3261e;"));
}

void AuthorPanel::setLabel(const QString& label) {
    const QSignalBlocker block(label_);
    const int i = label_->findText(label);
    label_->setCurrentIndex(i < 0 ? 0 : i);
}

QString AuthorPanel::label() const {
    return label_->currentIndex() <= 0 ? QString() : label_->currentText();
}

void AuthorPanel::setRunning(bool running, const QString& progress) {
    for (QWidget* w : std::initializer_list<QWidget*>{preview_, save_, count_, variations_})
        w->setEnabled(!running);
    cancel_->setVisible(running);
    if (!progress.isEmpty()) showResult(progress, true);
}

bool AuthorPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == pad_ && event->type() == QEvent::KeyPress) {
        const auto* key = static_cast<QKeyEvent*>(event);
        return handleKey(key->key(), key->modifiers());
    }
    return QWidget::eventFilter(watched, event);
}

bool AuthorPanel::handleKey(int key, Qt::KeyboardModifiers modifiers) {
    const bool fine = modifiers.testFlag(Qt::ShiftModifier);
    switch (key) {
        case Qt::Key_Up:
            emit moveRequested(0, 1, fine);  // forward, away from the robot
            return true;
        case Qt::Key_Down:
            emit moveRequested(0, -1, fine);
            return true;
        case Qt::Key_Left:
            emit moveRequested(1, 1, fine);  // the robot's left
            return true;
        case Qt::Key_Right:
            emit moveRequested(1, -1, fine);
            return true;
        case Qt::Key_PageUp:
            emit moveRequested(2, 1, fine);
            return true;
        case Qt::Key_PageDown:
            emit moveRequested(2, -1, fine);
            return true;
        case Qt::Key_R:
        case Qt::Key_F:
            emit turnRequested(0, key == Qt::Key_R ? 1 : -1, fine);
            return true;
        case Qt::Key_T:
        case Qt::Key_G:
            emit turnRequested(1, key == Qt::Key_T ? 1 : -1, fine);
            return true;
        case Qt::Key_Y:
        case Qt::Key_H:
            emit turnRequested(2, key == Qt::Key_Y ? 1 : -1, fine);
            return true;
        case Qt::Key_Space:
            emit gripperToggled();
            return true;
        case Qt::Key_Return:
        case Qt::Key_Enter:
            emit addKeyRequested();
            return true;
        case Qt::Key_Delete:
            emit deleteKeyRequested();
            return true;
        default:
            return false;
    }
}

}  // namespace sb
