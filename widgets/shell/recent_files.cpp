// Most-recently-used lists kept in QSettings.
#include "widgets/shell/recent_files.h"

#include <QFileInfo>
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

}  // namespace sb
