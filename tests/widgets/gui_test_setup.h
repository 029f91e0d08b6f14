// What the GUI test programs share: the application set up with its settings and test paths
// inside a test's temp folder, in English; and screenshots of a window.
#pragma once

#include <QCoreApplication>
#include <QDir>
#include <QSettings>
#include <QStandardPaths>
#include <QString>
#include <QWidget>

#include "widgets/shell/app_settings.h"

namespace sb::test {

inline void setUpTestApplication(const QString& settingsDir) {
    QStandardPaths::setTestModeEnabled(true);  // e.g. unsaved projects discover into a test folder
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir);
    sb::configureApplication();
    sb::setLanguageSetting("en");
    sb::installTranslations(*QCoreApplication::instance());
}

// `widget` as NAME in $SKILLBENCH_SCREENSHOT_DIR (else `fallbackDir`); the file, or empty.
inline QString saveShot(QWidget& widget, const QString& name, const QString& fallbackDir) {
    QString dir = qEnvironmentVariable("SKILLBENCH_SCREENSHOT_DIR");
    if (dir.isEmpty()) dir = fallbackDir;
    const QString file = QDir(dir).filePath(name);
    return widget.grab().save(file) ? file : QString();
}

}  // namespace sb::test
