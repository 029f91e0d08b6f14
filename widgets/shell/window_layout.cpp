// The main window's saved layout.
#include "widgets/shell/window_layout.h"

#include <QDockWidget>
#include <QEvent>
#include <QMainWindow>
#include <QResizeEvent>
#include <QSettings>

namespace sb {
namespace {

constexpr char kGeometryKey[] = "window/geometry";
constexpr char kStateKey[] = "window/state";
// Bump when docks are added or renamed, so an old saved layout does not hide new docks.
constexpr int kStateVersion = 3;

}  // namespace

WindowLayout::WindowLayout(QMainWindow& window)
    : QObject(&window), window_(window), default_(window.saveState(kStateVersion)) {}

void WindowLayout::restore() {
    const QSettings settings;
    if (!window_.restoreGeometry(settings.value(kGeometryKey).toByteArray()))
        window_.resize(1400, 900);
    pending_ = settings.value(kStateKey).toByteArray();
    window_.installEventFilter(this);
}

bool WindowLayout::eventFilter(QObject* watched, QEvent* event) {
    if (watched != &window_) return QObject::eventFilter(watched, event);
    if (event->type() == QEvent::Show && !shown_) {
        shown_ = true;
        if (!window_.restoreState(pending_, kStateVersion)) applyDefaultSizes();
        pending_.clear();
    } else if (event->type() == QEvent::Resize && shown_) {
        shareResize(*static_cast<QResizeEvent*>(event));
    }
    return QObject::eventFilter(watched, event);
}

// QMainWindow gives all new room to the central view and takes all lost room from the docks
// once it is at its minimum; docks keep their share of the window instead.
void WindowLayout::shareResize(const QResizeEvent& event) {
    const QSize before = event.oldSize(), after = event.size();
    if (!before.isValid() || before.isEmpty()) return;
    QList<QDockWidget*> columns, rows;
    QList<int> widths, heights;
    for (QDockWidget* dock : window_.findChildren<QDockWidget*>()) {
        if (!dock->isVisible() || dock->isFloating()) continue;
        const Qt::DockWidgetArea area = window_.dockWidgetArea(dock);
        if (area == Qt::LeftDockWidgetArea || area == Qt::RightDockWidgetArea) {
            columns << dock;
            widths << dock->width() * after.width() / before.width();
        } else {
            rows << dock;
            heights << dock->height() * after.height() / before.height();
        }
    }
    if (after.width() != before.width() && !columns.isEmpty())
        window_.resizeDocks(columns, widths, Qt::Horizontal);
    if (after.height() != before.height() && !rows.isEmpty())
        window_.resizeDocks(rows, heights, Qt::Vertical);
}

void WindowLayout::save() const {
    QSettings settings;
    settings.setValue(kGeometryKey, window_.saveGeometry());
    // Not shown yet: what was saved stays.
    settings.setValue(kStateKey, pending_.isEmpty() ? window_.saveState(kStateVersion) : pending_);
}

void WindowLayout::reset() {
    window_.restoreState(default_, kStateVersion);
    for (QDockWidget* dock : window_.findChildren<QDockWidget*>()) {
        dock->setFloating(false);
        dock->show();
    }
    applyDefaultSizes();
}

void WindowLayout::applyDefaultSizes() {
    for (QDockWidget* dock : window_.findChildren<QDockWidget*>()) {
        if (dock->objectName() == QLatin1String("demonstrationsDock")) {
            window_.resizeDocks({dock}, {460}, Qt::Horizontal);
        } else if (dock->objectName() == QLatin1String("trainingDock")) {
            window_.resizeDocks({dock}, {300}, Qt::Vertical);  // tabbed with the Log
        } else if (dock->objectName() == QLatin1String("skillsDock")) {
            window_.resizeDocks({dock}, {420}, Qt::Horizontal);  // room for a label column
        }
    }
}

}  // namespace sb
