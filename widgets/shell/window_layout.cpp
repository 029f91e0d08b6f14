// The main window's saved layout.
#include "widgets/shell/window_layout.h"

#include <QDockWidget>
#include <QMainWindow>
#include <QSettings>

namespace sb {
namespace {

constexpr char kGeometryKey[] = "window/geometry";
constexpr char kStateKey[] = "window/state";
// Bump when docks are added or renamed, so an old saved layout does not hide new docks.
constexpr int kStateVersion = 3;

}  // namespace

void restoreWindowLayout(QMainWindow& window) {
    const QSettings settings;
    if (!window.restoreGeometry(settings.value(kGeometryKey).toByteArray()))
        window.resize(1400, 900);
    if (window.restoreState(settings.value(kStateKey).toByteArray(), kStateVersion)) return;
    for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
        if (dock->objectName() == QLatin1String("demonstrationsDock")) {
            window.resizeDocks({dock}, {460}, Qt::Horizontal);
        } else if (dock->objectName() == QLatin1String("trainingDock")) {
            window.resizeDocks({dock}, {300}, Qt::Vertical);  // tabbed with the Log
        } else if (dock->objectName() == QLatin1String("skillsDock")) {
            window.resizeDocks({dock}, {420}, Qt::Horizontal);  // room for a label column
        }
    }
}

void saveWindowLayout(const QMainWindow& window) {
    QSettings settings;
    settings.setValue(kGeometryKey, window.saveGeometry());
    settings.setValue(kStateKey, window.saveState(kStateVersion));
}

}  // namespace sb
