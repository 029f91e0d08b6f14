// Help > Keyboard shortcuts: every menu entry with a shortcut, and the keys the panels take.
#pragma once

#include <QString>

class QMenuBar;
class QWidget;

namespace sb {

// An HTML table: the menu shortcuts (menu › entry, keys) found in `menus`, then the panels' keys.
QString shortcutTable(const QMenuBar& menus);
void showShortcuts(QWidget* parent, const QMenuBar& menus);

}  // namespace sb
