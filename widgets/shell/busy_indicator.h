// The status bar's "working" sign while data is imported: what is being done, and a bar that
// moves while no total is known.
#pragma once

#include <QWidget>

class QLabel;
class QProgressBar;

namespace sb {

class BusyIndicator : public QWidget {
    Q_OBJECT

public:
    explicit BusyIndicator(QWidget* parent = nullptr);
    // Shown with `text` while busy, hidden otherwise.
    void setBusy(bool busy, const QString& text = {});

private:
    QLabel* label_;
    QProgressBar* bar_;
};

}  // namespace sb
