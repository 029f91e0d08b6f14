// The central area until data is loaded.
#include "widgets/shell/start_view.h"

#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QPalette>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/shell/recent_files.h"

namespace sb {
namespace {
constexpr int kShownRecent = 5;
}

StartView::StartView(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel(this)),
      body_(new QLabel(this)),
      openFolder_(new QPushButton(tr("Open data folder…"), this)),
      openProject_(new QPushButton(tr("Open project…"), this)),
      kitchen_(new QPushButton(tr("New from built-in kitchen"), this)),
      recent_(new QWidget(this)),
      recentList_(new QVBoxLayout(recent_)) {
    setObjectName(QStringLiteral("startView"));
    setAutoFillBackground(true);
    QPalette pal = palette();
    pal.setColor(QPalette::Window, pal.color(QPalette::Base));
    setPalette(pal);

    auto* icon = new QLabel(this);
    icon->setPixmap(QIcon(QStringLiteral(":/icons/skillbench.svg")).pixmap(96, 96));
    icon->setAlignment(Qt::AlignCenter);

    title_->setObjectName(QStringLiteral("startTitle"));
    title_->setText(QStringLiteral("skillbench"));
    title_->setAlignment(Qt::AlignCenter);
    QFont titleFont = title_->font();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.6);
    titleFont.setBold(true);
    title_->setFont(titleFont);

    body_->setObjectName(QStringLiteral("startBody"));
    body_->setAlignment(Qt::AlignCenter);
    body_->setWordWrap(true);
    // A fixed width inside a row with stretches keeps height-for-width working (an aligned
    // widget in a box layout gets no height for its wrapped lines and is cut off).
    body_->setFixedWidth(560);
    body_->setTextFormat(Qt::RichText);

    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);
    layout->addWidget(icon);
    layout->addSpacing(8);
    layout->addWidget(title_);
    layout->addSpacing(8);
    auto* bodyRow = new QHBoxLayout;
    bodyRow->addStretch(1);
    bodyRow->addWidget(body_);
    bodyRow->addStretch(1);
    layout->addLayout(bodyRow);
    layout->addSpacing(16);
    layout->addLayout(createButtons());
    layout->addStretch(2);
    body_->setText(
        tr("<p>Load demonstrations to see the kitchen, the robot and the demonstrations' paths "
           "in 3D, with a timeline to play them back.</p><p>Open a folder of demonstrations "
           "(<b>File › Open data folder…</b>), a single data file or a saved project, or make "
           "demonstrations with <b>New from built-in kitchen</b>. You can also drop a "
           "folder or a file onto this window.</p><p style=\"color:gray\">Supported: CSV/TSV "
           "(one demo per file, or a demo-id column), JSON and NumPy .npy.</p>"));
}

// The three ways in, and under them the recent projects.
QLayout* StartView::createButtons() {
    openFolder_->setObjectName(QStringLiteral("startOpenFolder"));
    openProject_->setObjectName(QStringLiteral("startOpenProject"));
    connect(openFolder_, &QPushButton::clicked, this, &StartView::openFolderRequested);
    connect(openProject_, &QPushButton::clicked, this, &StartView::openProjectRequested);
    kitchen_->setObjectName(QStringLiteral("startKitchen"));
    kitchen_->setToolTip(
        tr("40 scripted demonstrations of the ten kitchen skills, in a new "
           "project"));
    connect(kitchen_, &QPushButton::clicked, this, &StartView::kitchenRequested);
    recent_->setObjectName(QStringLiteral("startRecent"));
    recentList_->setContentsMargins(0, 0, 0, 0);
    recentList_->setSpacing(2);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(kitchen_);
    buttons->addWidget(openFolder_);
    buttons->addWidget(openProject_);
    buttons->addStretch(1);
    auto* recentRow = new QHBoxLayout;
    recentRow->addStretch(1);
    recentRow->addWidget(recent_);
    recentRow->addStretch(1);

    auto* column = new QVBoxLayout;
    column->addLayout(buttons);
    column->addSpacing(16);
    column->addLayout(recentRow);
    return column;
}

void StartView::showEvent(QShowEvent* event) {
    fillRecent();
    QWidget::showEvent(event);
}

void StartView::fillRecent() {
    while (QLayoutItem* item = recentList_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    QStringList files;
    for (const QString& file : RecentFiles(QStringLiteral("recent/projects")).entries())
        if (QFileInfo::exists(file) && files.size() < kShownRecent) files << file;
    recent_->setVisible(!files.isEmpty());
    if (files.isEmpty()) return;
    recentList_->addWidget(new QLabel(tr("<b>Recent projects</b>"), recent_));
    // Added to a page on screen: shown now, not at the next turn of the event loop.
    for (const QString& file : files) {
        const QFileInfo info(file);
        auto* button = new QPushButton(
            tr("%1  —  %2").arg(info.completeBaseName(), QDir::toNativeSeparators(info.path())),
            recent_);
        button->setFlat(true);
        button->setStyleSheet(QStringLiteral("text-align: left;"));
        button->setMinimumHeight(button->sizeHint().height());
        button->setToolTip(QDir::toNativeSeparators(file));
        connect(button, &QPushButton::clicked, this,
                [this, file] { emit openRecentRequested(file); });
        recentList_->addWidget(button);
    }
    for (QWidget* w : recent_->findChildren<QWidget*>()) w->show();
}

QList<QPushButton*> StartView::recentButtons() const {
    return recent_->findChildren<QPushButton*>();
}

}  // namespace sb
