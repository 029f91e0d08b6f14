// The central area until data is loaded: what skillbench will show and how to load data.
#pragma once

#include <QWidget>

class QLabel;
class QLayout;
class QPushButton;
class QVBoxLayout;

namespace sb {

class StartView : public QWidget {
    Q_OBJECT

public:
    explicit StartView(QWidget* parent = nullptr);

    // The recent projects offered (read again each time the page is shown).
    QList<QPushButton*> recentButtons() const;

signals:
    void openFolderRequested();
    void openProjectRequested();
    void kitchenRequested();
    void openRecentRequested(const QString& projectFile);

protected:
    void showEvent(QShowEvent* event) override;

private:
    QLayout* createButtons();
    void fillRecent();

    QLabel* title_;
    QLabel* body_;
    QPushButton* openFolder_;
    QPushButton* openProject_;
    QPushButton* kitchen_;
    QWidget* recent_;  // a heading and one button per recent project that still exists
    QVBoxLayout* recentList_;
};

}  // namespace sb
