// The status bar's import indicator.
#include "widgets/shell/busy_indicator.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace sb {

BusyIndicator::BusyIndicator(QWidget* parent)
    : QWidget(parent),
      label_(new QLabel(this)),
      bar_(new QProgressBar(this)),
      cancel_(new QToolButton(this)) {
    label_->setObjectName(QStringLiteral("busyLabel"));
    bar_->setObjectName(QStringLiteral("busyIndicator"));
    bar_->setMaximumWidth(140);
    bar_->setMaximumHeight(fontMetrics().height() + 4);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(label_);
    layout->addWidget(bar_);
    cancel_->setObjectName(QStringLiteral("cancelImportButton"));
    cancel_->setMaximumHeight(bar_->maximumHeight());  // the status bar keeps its height
    cancel_->setText(tr("Cancel"));
    cancel_->setToolTip(tr("Stop after the file being read; the data shown stays"));
    connect(cancel_, &QToolButton::clicked, this, &BusyIndicator::cancelRequested);
    layout->addWidget(cancel_);
    setBusy(false);
}

void BusyIndicator::setBusy(bool busy, const QString& text) {
    label_->setText(text);
    bar_->setRange(0, 0);  // no total is known yet: an indeterminate "working" bar
    bar_->setFormat(tr("%v of %m files"));
    setVisible(busy);
}

void BusyIndicator::setProgress(int done, int total) {
    bar_->setRange(0, total);
    bar_->setValue(done);
}

}  // namespace sb
