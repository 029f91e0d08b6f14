// The central area until data is loaded.
#include "widgets/shell/start_view.h"

#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QPalette>
#include <QPushButton>
#include <QVBoxLayout>

namespace sb {

StartView::StartView(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel(this)),
      body_(new QLabel(this)),
      openFolder_(new QPushButton(tr("Open data folder…"), this)),
      openProject_(new QPushButton(tr("Open project…"), this)) {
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

    openFolder_->setObjectName(QStringLiteral("startOpenFolder"));
    openProject_->setObjectName(QStringLiteral("startOpenProject"));
    connect(openFolder_, &QPushButton::clicked, this, &StartView::openFolderRequested);
    connect(openProject_, &QPushButton::clicked, this, &StartView::openProjectRequested);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    buttons->addWidget(openFolder_);
    buttons->addWidget(openProject_);
    buttons->addStretch(1);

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
    layout->addLayout(buttons);
    layout->addStretch(2);
    body_->setText(
        tr("<p>Load demonstrations to see the kitchen, the robot and the demonstrations' paths "
           "in 3D, with a timeline to play them back.</p><p>Open a folder of demonstrations "
           "(<b>File › Open data folder…</b>), a single data file or a saved project, or make "
           "demonstrations with <b>File › New from built-in kitchen</b>. You can also drop a "
           "folder or a file onto this window.</p><p style=\"color:gray\">Supported: CSV/TSV "
           "(one demo per file, or a demo-id column), JSON and NumPy .npy.</p>"));
}

}  // namespace sb
