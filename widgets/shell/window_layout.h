// The main window's geometry and dock layout, kept in QSettings between sessions.
#pragma once

class QMainWindow;

namespace sb {

// The saved geometry and docks; the first time (or after kStateVersion changed), a default
// size and dock widths that leave room for ids, plots and labels.
void restoreWindowLayout(QMainWindow& window);
void saveWindowLayout(const QMainWindow& window);

}  // namespace sb
