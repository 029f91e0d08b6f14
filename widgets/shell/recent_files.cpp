// Most-recently-used lists kept in QSettings.
#include "widgets/shell/recent_files.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace sb {

QStringList RecentFiles::entries() const { return QSettings().value(key_).toStringList(); }

void RecentFiles::add(const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList list = entries();
    list.removeAll(absolute);
    list.prepend(absolute);
    while (list.size() > kMaxEntries) list.removeLast();
    store(list);
}

void RecentFiles::remove(const QString& path) {
    QStringList list = entries();
    list.removeAll(path);
    store(list);
}

void RecentFiles::clear() { store({}); }

void RecentFiles::store(const QStringList& entries) const { QSettings().setValue(key_, entries); }

RecentMenu::RecentMenu(QMenu* menu) : QObject(menu), menu_(menu) { rebuild(); }

void RecentMenu::add(const QString& path, bool project) {
    list(project).add(path);
    rebuild();
}

void RecentMenu::remove(const QString& path, bool project) {
    list(project).remove(path);
    rebuild();
}

void RecentMenu::rebuild() {
    menu_->clear();
    const auto addSection = [this](const QString& title, bool project) {
        menu_->addSection(title);
        const QStringList paths = list(project).entries();
        if (paths.isEmpty()) menu_->addAction(tr("(none)"))->setEnabled(false);
        for (const QString& path : paths) {
            QAction* action = menu_->addAction(QFileInfo(path).fileName());
            action->setToolTip(path);
            action->setStatusTip(path);
            connect(action, &QAction::triggered, this,
                    [this, path, project] { emit openRequested(path, project); });
        }
    };
    addSection(tr("Projects"), true);
    addSection(tr("Data"), false);
    menu_->addSeparator();
    menu_->addAction(tr("Clear recent"), this, [this] {
        projects_.clear();
        data_.clear();
        rebuild();
    });
}

}  // namespace sb
