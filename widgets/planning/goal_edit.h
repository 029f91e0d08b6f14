// The Plan dock's goal editor: a few lines of goal language that wrap, with the QLineEdit-like
// calls the panel needs. Enter asks for a plan (returnPressed), Shift+Enter starts a new line.
#pragma once

#include <QPlainTextEdit>

class QCompleter;

namespace sb {

class GoalEdit : public QPlainTextEdit {
    Q_OBJECT

public:
    explicit GoalEdit(QWidget* parent = nullptr);

    QString text() const { return toPlainText(); }
    void setText(const QString& text);
    int cursorPosition() const { return textCursor().position(); }
    void setCursorPosition(int position);
    QSize sizeHint() const override;
    // Completes words into this box; while its popup is open, Enter, Tab and Escape are its.
    void setCompleter(QCompleter* completer);

signals:
    // Typed by the user (not by setText), as QLineEdit::textEdited.
    void textEdited(const QString& text);
    void returnPressed();

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    QCompleter* completer_ = nullptr;
};

}  // namespace sb
