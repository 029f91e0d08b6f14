// Application-wide settings and translations.
#include "widgets/app_settings.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

namespace sb {
namespace {
constexpr char kLanguageKey[] = "ui/language";
constexpr char kPackagePathsKey[] = "robot/packagePaths";
constexpr char kRobotFileKey[] = "robot/urdf";
}  // namespace

QString languageSetting() { return QSettings().value(kLanguageKey).toString(); }

void setLanguageSetting(const QString& code) { QSettings().setValue(kLanguageKey, code); }

QStringList packagePathsSetting() { return QSettings().value(kPackagePathsKey).toStringList(); }

void setPackagePathsSetting(const QStringList& entries) {
    QSettings().setValue(kPackagePathsKey, entries);
}

QString robotFileSetting() { return QSettings().value(kRobotFileKey).toString(); }

void setRobotFileSetting(const QString& file) { QSettings().setValue(kRobotFileKey, file); }

QLocale localeForLanguage(const QString& code) {
    if (code == QLatin1String("tr")) return QLocale(QLocale::Turkish, QLocale::Turkey);
    if (code == QLatin1String("en")) return QLocale(QLocale::English, QLocale::UnitedStates);
    return QLocale::system();
}

void configureApplication() {
    QCoreApplication::setOrganizationName(QString::fromLatin1(kOrganizationName));
    QCoreApplication::setApplicationName(QString::fromLatin1(kApplicationName));
    QCoreApplication::setApplicationVersion(QStringLiteral(SKILLBENCH_VERSION));
}

QLocale installTranslations(QCoreApplication& app) {
    const QLocale locale = localeForLanguage(languageSetting());
    QLocale::setDefault(locale);
    // The English file holds only plural forms ("1 demonstration", "2 demonstrations"); it is
    // installed first so that any other language, installed after it, is searched before it.
    const QString ours = QStringLiteral(":/i18n");
    auto* english = new QTranslator(&app);
    if (english->load(QStringLiteral("skillbench_en"), ours)) {
        QCoreApplication::installTranslator(english);
    }
    if (locale.language() == QLocale::English || locale.language() == QLocale::C) return locale;

    auto* translation = new QTranslator(&app);
    if (translation->load(locale, QStringLiteral("skillbench"), QStringLiteral("_"), ours)) {
        QCoreApplication::installTranslator(translation);
    }
    // Qt's own strings (Save / Discard / Cancel, file dialogs) in the same language.
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt);
    }
    return locale;
}

}  // namespace sb
