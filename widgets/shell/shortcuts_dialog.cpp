// The keyboard shortcuts, read from the menus themselves so the list cannot go stale.
#include "widgets/shell/shortcuts_dialog.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>

namespace sb {
namespace {

QString plain(QString text) { return text.remove(QLatin1Char('&')).remove(QStringLiteral("…")); }

QString row(const QString& what, const QString& keys) {
    return QStringLiteral("<tr><td>%1</td><td>&nbsp;&nbsp;<b>%2</b></td></tr>")
        .arg(what.toHtmlEscaped(), keys.toHtmlEscaped());
}

void addMenu(const QMenu& menu, const QString& path, QString& rows) {
    for (const QAction* action : menu.actions()) {
        if (action->menu()) {
            addMenu(*action->menu(), path + QStringLiteral(" › ") + plain(action->text()), rows);
        } else if (!action->shortcut().isEmpty()) {
            rows += row(path + QStringLiteral(" › ") + plain(action->text()),
                        action->shortcut().toString(QKeySequence::NativeText));
        }
    }
}

}  // namespace

QString shortcutTable(const QMenuBar& menus) {
    QString rows;
    for (const QAction* action : menus.actions()) {
        if (action->menu()) addMenu(*action->menu(), plain(action->text()), rows);
    }
    rows += row(QObject::tr("3D view › play or pause the replay"), QStringLiteral("Space"));
    rows += row(QObject::tr("Skills › label the selected skill with entry 1–9, 10"),
                QStringLiteral("1–9, 0"));
    rows += row(QObject::tr("Skills › next unlabeled skill"), QStringLiteral("Enter"));
    rows += row(QObject::tr("Skills › clear the label"), QStringLiteral("Delete"));
    return QStringLiteral("<table>") + rows + QStringLiteral("</table>");
}

void showShortcuts(QWidget* parent, const QMenuBar& menus) {
    QMessageBox box(QMessageBox::NoIcon, QObject::tr("Keyboard shortcuts"), shortcutTable(menus),
                    QMessageBox::Close, parent);
    box.setTextFormat(Qt::RichText);
    box.exec();
}

}  // namespace sb
