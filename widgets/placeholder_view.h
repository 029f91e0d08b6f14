// The central area until the 3D view exists: says what will be shown and how to load data.
#pragma once

#include <QWidget>

class QLabel;
class QPushButton;

namespace sb {

class PlaceholderView : public QWidget {
    Q_OBJECT

public:
    explicit PlaceholderView(QWidget* parent = nullptr);

    // Describes the loaded data; an empty text returns to the "how to start" hint.
    void setDatasetInfo(const QString& info);

signals:
    void openFolderRequested();
    void openProjectRequested();

private:
    QLabel* title_;
    QLabel* body_;
    QPushButton* openFolder_;
    QPushButton* openProject_;
};

}  // namespace sb
