// The central area until the 3D view exists.
#include "widgets/placeholder_view.h"

#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QPalette>
#include <QPushButton>
#include <QVBoxLayout>

namespace sb {

PlaceholderView::PlaceholderView(QWidget* parent)
    : QWidget(parent),
      title_(new QLabel(this)),
      body_(new QLabel(this)),
      openFolder_(new QPushButton(tr("Open data folder…"), this)),
      openProject_(new QPushButton(tr("Open project…"), this)) {
    setObjectName(QStringLiteral("placeholderView"));
    setAutoFillBackground(true);
    QPalette pal = palette();
    pal.setColor(QPalette::Window, pal.color(QPalette::Base));
    setPalette(pal);

    auto* icon = new QLabel(this);
    icon->setPixmap(QIcon(QStringLiteral(":/icons/skillbench.svg")).pixmap(96, 96));
    icon->setAlignment(Qt::AlignCenter);

    title_->setObjectName(QStringLiteral("placeholderTitle"));
    title_->setText(tr("3D view"));
    title_->setAlignment(Qt::AlignCenter);
    QFont titleFont = title_->font();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.6);
    titleFont.setBold(true);
    title_->setFont(titleFont);

    body_->setObjectName(QStringLiteral("placeholderBody"));
    body_->setAlignment(Qt::AlignCenter);
    body_->setWordWrap(true);
    // A fixed width inside a row with stretches keeps height-for-width working (an aligned
    // widget in a box layout gets no height for its wrapped lines and is cut off).
    body_->setFixedWidth(560);
    body_->setTextFormat(Qt::RichText);

    openFolder_->setObjectName(QStringLiteral("placeholderOpenFolder"));
    openProject_->setObjectName(QStringLiteral("placeholderOpenProject"));
    connect(openFolder_, &QPushButton::clicked, this, &PlaceholderView::openFolderRequested);
    connect(openProject_, &QPushButton::clicked, this, &PlaceholderView::openProjectRequested);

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
    setDatasetInfo({});
}

void PlaceholderView::setDatasetInfo(const QString& info) {
    const QString future =
        tr("The kitchen, the robot and the paths of the demonstrations will be "
           "shown here in 3D, with a timeline to play them back.");
    if (info.isEmpty()) {
        body_->setText(tr("<p>%1</p><p>To start, open a folder of demonstrations "
                          "(<b>File › Open data folder…</b>), a single data file, or a saved "
                          "project. You can also drop a folder or a file onto this window.</p>"
                          "<p style=\"color:gray\">Supported: CSV/TSV (one demo per file, or a "
                          "demo-id column), JSON and NumPy .npy.</p>")
                           .arg(future));
    } else {
        body_->setText(tr("<p>%1</p><p>%2</p><p>Select demonstrations in the list on the left "
                          "to plot their channels.</p>")
                           .arg(future, info.toHtmlEscaped()));
    }
    openFolder_->setVisible(info.isEmpty());
    openProject_->setVisible(info.isEmpty());
}

}  // namespace sb
