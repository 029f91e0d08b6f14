// The central area until data is loaded: what skillbench will show and how to load data.
#pragma once

#include <QWidget>

class QLabel;
class QPushButton;

namespace sb {

class StartView : public QWidget {
    Q_OBJECT

public:
    explicit StartView(QWidget* parent = nullptr);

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
