// Most-recently-used lists (projects, data) kept in QSettings.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;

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

// File > Recent: the recent projects and data; an entry that no longer exists is removed.
class RecentMenu : public QObject {
    Q_OBJECT

public:
    // Fills `menu` (and refills it whenever a list changes).
    explicit RecentMenu(QMenu* menu);

    void add(const QString& path, bool project);
    void remove(const QString& path, bool project);

signals:
    void openRequested(const QString& path, bool project);

private:
    void rebuild();
    RecentFiles& list(bool project) { return project ? projects_ : data_; }

    QMenu* menu_;
    RecentFiles projects_{QStringLiteral("recent/projects")};
    RecentFiles data_{QStringLiteral("recent/data")};
};

}  // namespace sb
