// The robot status strip and its details dialog.
#include "widgets/robot_view/robot_status.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "core/robot/kinematics.h"
#include "core/util/diagnostic.h"
#include "widgets/shell/qt_text.h"

namespace sb {
namespace {

// Messages name paths, so they are long: one row across both columns.
void addMessage(QTreeWidgetItem* parent, const QString& text, QStyle::StandardPixmap icon,
                QStyle* style) {
    auto* item = new QTreeWidgetItem(parent, {text});
    item->setIcon(0, style->standardIcon(icon));
    item->setToolTip(0, text);
    item->setFirstColumnSpanned(true);
}

}  // namespace

QString robotChainProblem(const RobotModel& robot) {
    const std::string tip = defaultTipLink(robot);
    try {
        if (KinematicChain(robot, robot.root, tip).dof() > 0) return {};
        return RobotStatusStrip::tr("no joint to move from %1 to %2: the gripper marker stands in")
            .arg(toQString(robot.root), toQString(tip));
    } catch (const InputError& e) {
        return RobotStatusStrip::tr("no chain to a tip (%1): the gripper marker stands in")
            .arg(toQString(e.diagnostic().message));
    }
}

RobotStatusStrip::RobotStatusStrip(QWidget* parent)
    : QWidget(parent),
      icon_(new QLabel(this)),
      text_(new QLabel(this)),
      detailsButton_(new QToolButton(this)),
      details_(new QDialog(this)),
      detailsHeader_(new QLabel(details_)),
      tree_(new QTreeWidget(details_)) {
    setObjectName(QStringLiteral("robotStatus"));
    text_->setObjectName(QStringLiteral("robotStatusText"));
    text_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    // A long status must not make the window wider; the tooltip holds all of it.
    text_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    detailsButton_->setObjectName(QStringLiteral("robotStatusDetails"));
    detailsButton_->setText(tr("Details…"));
    detailsButton_->setAutoRaise(true);
    connect(detailsButton_, &QToolButton::clicked, details_, [this] {
        details_->show();
        details_->raise();
    });
    setAutoFillBackground(true);

    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 2, 4, 2);
    layout->setSpacing(6);
    layout->addWidget(icon_);
    layout->addWidget(text_, 1);
    layout->addWidget(detailsButton_);

    details_->setObjectName(QStringLiteral("robotDetailsDialog"));
    details_->setWindowTitle(tr("Robot model status"));
    detailsHeader_->setWordWrap(true);
    detailsHeader_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    tree_->setObjectName(QStringLiteral("robotDetailsTree"));
    tree_->setHeaderLabels({tr("Link"), tr("Status")});
    tree_->setRootIsDecorated(true);
    tree_->setColumnWidth(0, 240);
    tree_->header()->setStretchLastSection(true);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, details_);
    connect(buttons, &QDialogButtonBox::rejected, details_, &QDialog::hide);
    // Messages name paths and are cut in the tree: the selected one is shown whole below it.
    auto* message = new QLabel(details_);
    message->setObjectName(QStringLiteral("robotDetailsMessage"));
    message->setWordWrap(true);
    message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    message->setMinimumHeight(3 * message->fontMetrics().lineSpacing());
    message->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    connect(tree_, &QTreeWidget::currentItemChanged, message, [message](QTreeWidgetItem* item) {
        message->setText(item && item->childCount() == 0 ? item->toolTip(0) : QString());
    });
    auto* detailsLayout = new QVBoxLayout(details_);
    detailsLayout->addWidget(detailsHeader_);
    detailsLayout->addWidget(tree_, 1);
    detailsLayout->addWidget(message);
    detailsLayout->addWidget(buttons);
    details_->resize(720, 420);
    showRobot(nullptr, true);  // hidden until there is a robot to tell about
}

void RobotStatusStrip::showLoading(const QString& file) {
    icon_->setPixmap(style()->standardIcon(QStyle::SP_BrowserReload).pixmap(16, 16));
    text_->setText(tr("Robot: loading %1…").arg(QFileInfo(file).fileName()));
    text_->setToolTip(file);
    detailsButton_->setEnabled(false);
    show();
}

void RobotStatusStrip::showRobot(std::shared_ptr<const RobotModel> robot, bool bundled,
                                 const QString& failure) {
    robot_ = std::move(robot);
    linksWithErrors_ = 0;
    int linksWithWarnings = 0;
    QStringList parts;
    if (robot_) {
        for (const Link& link : robot_->links) {
            if (!link.errors.empty())
                ++linksWithErrors_;
            else if (!link.warnings.empty())
                ++linksWithWarnings;
        }
        const int links = static_cast<int>(robot_->links.size());
        if (linksWithErrors_ > 0) parts << tr("%n link(s) with errors", nullptr, linksWithErrors_);
        if (linksWithWarnings > 0)
            parts << tr("%n link(s) with warnings", nullptr, linksWithWarnings);
        if (parts.isEmpty()) parts << tr("all %n link(s) loaded", nullptr, links);
        if (const QString chain = robotChainProblem(*robot_); !chain.isEmpty()) parts << chain;
    }
    if (!failure.isEmpty()) parts << tr("the last robot file could not be loaded");

    const QString name = robot_ ? toQString(robot_->name) : tr("none");
    const QString head =
        bundled && robot_ ? tr("Robot: %1 (bundled)").arg(name) : tr("Robot: %1").arg(name);
    text_->setText(
        parts.isEmpty() ? head : head + QStringLiteral(" — ") + parts.join(QStringLiteral(" · ")));
    text_->setToolTip(robot_ ? text_->text() + QLatin1Char('\n') + toQString(robot_->source)
                             : text_->text());
    const bool trouble = linksWithErrors_ > 0 || !failure.isEmpty();
    const QStyle::StandardPixmap icon =
        trouble ? QStyle::SP_MessageBoxWarning : QStyle::SP_MessageBoxInformation;
    icon_->setPixmap(style()->standardIcon(icon).pixmap(16, 16));
    // The warning tint of the stand-in boxes, faint, so a broken robot is noticed at a glance.
    QPalette tinted = parentWidget() ? parentWidget()->palette() : QPalette();
    if (trouble) tinted.setColor(QPalette::Window, QColor(255, 236, 214));
    setPalette(tinted);
    detailsButton_->setEnabled(true);
    fillDetails(failure);
    setVisible(robot_ || !failure.isEmpty());
}

QString RobotStatusStrip::text() const { return text_->text(); }

void RobotStatusStrip::fillDetails(const QString& failure) {
    tree_->clear();
    QStringList header;
    if (robot_) {
        header << tr("<b>%1</b> from %2")
                      .arg(toQString(robot_->name).toHtmlEscaped(),
                           toQString(robot_->source).toHtmlEscaped());
        if (const QString chain = robotChainProblem(*robot_); !chain.isEmpty())
            header << chain.toHtmlEscaped();
    }
    if (!failure.isEmpty()) {
        header << tr("Not loaded: %1").arg(failure.toHtmlEscaped());
    }
    detailsHeader_->setText(header.join(QStringLiteral("<br>")));
    if (!robot_) return;
    QStyle* s = style();
    for (const Link& link : robot_->links) {
        auto* item = new QTreeWidgetItem(tree_, {toQString(link.name)});
        item->setData(0, Qt::UserRole, toQString(link.name));
        if (link.errors.empty() && link.warnings.empty()) {
            item->setText(1, tr("OK"));
            item->setIcon(0, s->standardIcon(QStyle::SP_DialogApplyButton));
            continue;
        }
        item->setText(1, link.errors.empty()
                             ? tr("%n warning(s)", nullptr, static_cast<int>(link.warnings.size()))
                             : tr("%n error(s)", nullptr, static_cast<int>(link.errors.size())));
        item->setIcon(0, s->standardIcon(link.errors.empty() ? QStyle::SP_MessageBoxWarning
                                                             : QStyle::SP_MessageBoxCritical));
        for (const std::string& e : link.errors)
            addMessage(item, tr("Error: %1").arg(toQString(e)), QStyle::SP_MessageBoxCritical, s);
        for (const std::string& w : link.warnings)
            addMessage(item, tr("Warning: %1").arg(toQString(w)), QStyle::SP_MessageBoxWarning, s);
        item->setExpanded(true);
        if (!tree_->currentItem()) tree_->setCurrentItem(item->child(0));
    }
}

}  // namespace sb
