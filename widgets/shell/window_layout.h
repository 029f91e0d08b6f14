// The main window's geometry and dock layout: kept in QSettings between sessions, and View >
// Reset layout.
#pragma once

#include <QByteArray>
#include <QObject>

class QMainWindow;
class QResizeEvent;

namespace sb {

class WindowLayout : public QObject {
    Q_OBJECT

public:
    // Remembers the docks as the window has placed them now: the default layout.
    explicit WindowLayout(QMainWindow& window);

    // The saved geometry at once; the saved docks when the window is first shown (restored
    // earlier, Qt squeezes them into a window not laid out yet). Without a saved layout (or
    // after kStateVersion changed), a default size and dock widths that leave room for ids,
    // plots and labels.
    void restore();
    void save() const;
    // Every dock back where the window first put it, shown, at the default sizes.
    void reset();
    // Resizing the window resizes the docks in proportion (see shareResize).

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void applyDefaultSizes();
    void shareResize(const QResizeEvent& event);

    QMainWindow& window_;
    QByteArray default_;
    QByteArray pending_;  // the saved docks, until the window is shown
    bool shown_ = false;
};

}  // namespace sb
