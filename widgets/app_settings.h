// Application-wide settings (names, language, the robot) and loading the translations at
// start-up.
#pragma once

#include <QLocale>
#include <QString>
#include <QStringList>

class QCoreApplication;

namespace sb {

inline constexpr char kOrganizationName[] = "skillbench";
inline constexpr char kApplicationName[] = "skillbench";

// Language codes stored in the settings: "" follows the system, else "en" or "tr".
QString languageSetting();
void setLanguageSetting(const QString& code);
// The locale the interface uses for a language code ("" = the system's).
QLocale localeForLanguage(const QString& code);

// Package search paths for package:// mesh URIs, in the order the user gave them. Each entry is a
// folder whose subfolders are packages (as in ROS_PACKAGE_PATH) or NAME=DIR for one package.
QStringList packagePathsSetting();
void setPackagePathsSetting(const QStringList& entries);
// The URDF the 3D view uses, reloaded at start; "" is the bundled UR10.
QString robotFileSetting();
void setRobotFileSetting(const QString& file);

// Sets organization/application names (so QSettings finds "skillbench/skillbench").
void configureApplication();
// Installs skillbench's and Qt's own translations for the chosen language. Returns the locale
// used. Must run before any window is created: switching takes effect on restart.
QLocale installTranslations(QCoreApplication& app);

}  // namespace sb
