// The status bar's "working" sign while data is imported: what is being done, a bar (moving
// until the number of files is known, then files read of all) and Cancel.
#pragma once

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace sb {

class BusyIndicator : public QWidget {
    Q_OBJECT

public:
    explicit BusyIndicator(QWidget* parent = nullptr);
    // Shown with `text` while busy, hidden otherwise.
    void setBusy(bool busy, const QString& text = {});
    void setProgress(int done, int total);

signals:
    void cancelRequested();

private:
    QLabel* label_;
    QProgressBar* bar_;
    QToolButton* cancel_;
};

}  // namespace sb
