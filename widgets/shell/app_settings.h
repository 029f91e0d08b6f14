// Application-wide settings (names, language, the robot, the vision-language model) and loading
// the translations at start-up.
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

// Whether a number key in the Skills list, after labeling, moves on to the next unlabeled skill
// (on by default, as Label Studio does).
bool moveOnAfterLabelSetting();
void setMoveOnAfterLabelSetting(bool on);
// The locale the interface uses for a language code ("" = the system's).
QLocale localeForLanguage(const QString& code);

// Package search paths for package:// mesh URIs, in the order the user gave them. Each entry is a
// folder whose subfolders are packages (as in ROS_PACKAGE_PATH) or NAME=DIR for one package.
QStringList packagePathsSetting();
void setPackagePathsSetting(const QStringList& entries);
// The URDF the 3D view uses, reloaded at start; "" is the bundled UR10.
QString robotFileSetting();
void setRobotFileSetting(const QString& file);

// Tools > Settings > Vision-language model. The API key is not part of it: see vlmApiKey.
struct VlmSettings {
    QString provider = QStringLiteral("offline");  // "offline", "openai" or "gemini"
    QString baseUrl;                               // empty: the provider's public endpoint
    QString model;
    double timeoutSeconds = 120.0;
    int gridRows = 4;
    int gridCols = 4;
    QString view = QStringLiteral("reset");  // front, top, left, right or reset

    bool operator==(const VlmSettings&) const = default;
};
VlmSettings vlmSettings();
void setVlmSettings(const VlmSettings& settings);

// The key typed in the settings: kept in memory for the session, and written to QSettings only
// when `remember` is set (otherwise any stored key is erased). Empty: core's resolveApiKey falls
// back to OPENAI_API_KEY / GEMINI_API_KEY.
QString vlmApiKey();
bool vlmApiKeyRemembered();
void setVlmApiKey(const QString& key, bool remember);

// Sets organization/application names (so QSettings finds "skillbench/skillbench").
void configureApplication();
// Installs skillbench's and Qt's own translations for the chosen language. Returns the locale
// used. Must run before any window is created: switching takes effect on restart.
QLocale installTranslations(QCoreApplication& app);

}  // namespace sb
