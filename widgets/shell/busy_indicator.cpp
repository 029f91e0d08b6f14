// The status bar's import indicator.
#include "widgets/shell/busy_indicator.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>

namespace sb {

BusyIndicator::BusyIndicator(QWidget* parent)
    : QWidget(parent), label_(new QLabel(this)), bar_(new QProgressBar(this)) {
    label_->setObjectName(QStringLiteral("busyLabel"));
    bar_->setObjectName(QStringLiteral("busyIndicator"));
    bar_->setRange(0, 0);  // no total is known: an indeterminate "working" bar
    bar_->setMaximumWidth(140);
    bar_->setMaximumHeight(fontMetrics().height() + 4);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(label_);
    layout->addWidget(bar_);
    setBusy(false);
}

void BusyIndicator::setBusy(bool busy, const QString& text) {
    label_->setText(text);
    setVisible(busy);
}

}  // namespace sb
