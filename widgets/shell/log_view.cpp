// The Log dock's contents.
#include "widgets/shell/log_view.h"

#include <QFontDatabase>
#include <QTime>

namespace sb {

LogView::LogView(QWidget* parent) : QPlainTextEdit(parent) {
    setObjectName(QStringLiteral("logView"));
    setReadOnly(true);
    setMaximumBlockCount(5000);  // a long session must not grow memory without bound
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    setPlaceholderText(tr("Messages from imports and project operations appear here."));
}

void LogView::addMessage(Level level, const QString& text) {
    QString prefix;
    QString color;
    switch (level) {
        case Level::Info:
            break;
        case Level::Warning:
            prefix = tr("warning: ");
            color = QStringLiteral("#9a6700");
            break;
        case Level::Error:
            prefix = tr("error: ");
            color = QStringLiteral("#c62828");
            break;
    }
    const QString stamp = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
    QString body = (prefix + text).toHtmlEscaped();
    if (!color.isEmpty())
        body = QStringLiteral("<span style=\"color:%1\">%2</span>").arg(color, body);
    appendHtml(
        QStringLiteral("<span style=\"color:#777\">%1</span>&nbsp;&nbsp;%2").arg(stamp, body));
    ++count_;
}

}  // namespace sb
