// Most-recently-used lists (projects, data) kept in QSettings.
#pragma once

#include <QString>
#include <QStringList>

namespace sb {

class RecentFiles {
public:
    static constexpr int kMaxEntries = 8;

    // key is the QSettings key, e.g. "recent/projects".
    explicit RecentFiles(QString key) : key_(std::move(key)) {}

    QStringList entries() const;
    void add(const QString& path);  // moves it to the front
    void remove(const QString& path);
    void clear();

private:
    void store(const QStringList& entries) const;

    QString key_;
};

}  // namespace sb
