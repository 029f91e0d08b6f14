// GoalEdit: a short wrapping text box for goals.
#include "widgets/planning/goal_edit.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QKeyEvent>
#include <QTextBlock>
#include <algorithm>

namespace sb {
namespace {
constexpr int kShownLines = 3;
}

GoalEdit::GoalEdit(QWidget* parent) : QPlainTextEdit(parent) {
    setTabChangesFocus(true);
    setLineWrapMode(QPlainTextEdit::WidgetWidth);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setFixedHeight(sizeHint().height());
}

void GoalEdit::setText(const QString& text) {
    if (text == toPlainText()) return;
    setPlainText(text);
    moveCursor(QTextCursor::End);
}

void GoalEdit::setCursorPosition(int position) {
    QTextCursor cursor = textCursor();
    cursor.setPosition(std::clamp(position, 0, static_cast<int>(toPlainText().size())));
    setTextCursor(cursor);
}

QSize GoalEdit::sizeHint() const {
    const int margins = static_cast<int>(2 * document()->documentMargin()) + 2 * frameWidth();
    return {QPlainTextEdit::sizeHint().width(),
            kShownLines * fontMetrics().lineSpacing() + margins};
}

void GoalEdit::setCompleter(QCompleter* completer) {
    completer_ = completer;
    completer_->setWidget(this);
}

void GoalEdit::keyPressEvent(QKeyEvent* event) {
    const bool enter = event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter;
    if (completer_ && completer_->popup()->isVisible() &&
        (enter || event->key() == Qt::Key_Tab || event->key() == Qt::Key_Escape)) {
        event->ignore();  // the popup takes it
        return;
    }
    if (enter && !(event->modifiers() & Qt::ShiftModifier)) {
        emit returnPressed();
        event->accept();
        return;
    }
    const QString before = toPlainText();
    QPlainTextEdit::keyPressEvent(event);
    if (toPlainText() != before) emit textEdited(toPlainText());
}

}  // namespace sb
