// Application-wide settings and translations.
#include "widgets/shell/app_settings.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

namespace sb {
namespace {
constexpr char kLanguageKey[] = "ui/language";
constexpr char kMoveOnKey[] = "labeling/moveOnAfterLabel";
constexpr char kPackagePathsKey[] = "robot/packagePaths";
constexpr char kRobotFileKey[] = "robot/urdf";
constexpr char kVlmProviderKey[] = "vlm/provider";
constexpr char kVlmBaseUrlKey[] = "vlm/baseUrl";
constexpr char kVlmModelKey[] = "vlm/model";
constexpr char kVlmTimeoutKey[] = "vlm/timeoutSeconds";
constexpr char kVlmRowsKey[] = "vlm/gridRows";
constexpr char kVlmColsKey[] = "vlm/gridCols";
constexpr char kVlmViewKey[] = "vlm/view";
constexpr char kVlmApiKeyKey[] = "vlm/apiKey";

// The key of this session; seeded from QSettings on first use when one was remembered.
QString& sessionApiKey() {
    static QString key = QSettings().value(kVlmApiKeyKey).toString();
    return key;
}
}  // namespace

QString languageSetting() { return QSettings().value(kLanguageKey).toString(); }

void setLanguageSetting(const QString& code) { QSettings().setValue(kLanguageKey, code); }

bool moveOnAfterLabelSetting() { return QSettings().value(kMoveOnKey, true).toBool(); }

void setMoveOnAfterLabelSetting(bool on) { QSettings().setValue(kMoveOnKey, on); }

QStringList packagePathsSetting() { return QSettings().value(kPackagePathsKey).toStringList(); }

void setPackagePathsSetting(const QStringList& entries) {
    QSettings().setValue(kPackagePathsKey, entries);
}

QString robotFileSetting() { return QSettings().value(kRobotFileKey).toString(); }

void setRobotFileSetting(const QString& file) { QSettings().setValue(kRobotFileKey, file); }

VlmSettings vlmSettings() {
    const QSettings settings;
    const VlmSettings defaults;
    VlmSettings s;
    s.provider = settings.value(kVlmProviderKey, defaults.provider).toString();
    s.baseUrl = settings.value(kVlmBaseUrlKey).toString();
    s.model = settings.value(kVlmModelKey).toString();
    s.timeoutSeconds = settings.value(kVlmTimeoutKey, defaults.timeoutSeconds).toDouble();
    s.gridRows = settings.value(kVlmRowsKey, defaults.gridRows).toInt();
    s.gridCols = settings.value(kVlmColsKey, defaults.gridCols).toInt();
    s.view = settings.value(kVlmViewKey, defaults.view).toString();
    return s;
}

void setVlmSettings(const VlmSettings& s) {
    QSettings settings;
    settings.setValue(kVlmProviderKey, s.provider);
    settings.setValue(kVlmBaseUrlKey, s.baseUrl);
    settings.setValue(kVlmModelKey, s.model);
    settings.setValue(kVlmTimeoutKey, s.timeoutSeconds);
    settings.setValue(kVlmRowsKey, s.gridRows);
    settings.setValue(kVlmColsKey, s.gridCols);
    settings.setValue(kVlmViewKey, s.view);
}

QString vlmApiKey() { return sessionApiKey(); }

bool vlmApiKeyRemembered() { return QSettings().contains(kVlmApiKeyKey); }

void setVlmApiKey(const QString& key, bool remember) {
    sessionApiKey() = key;
    QSettings settings;
    if (remember && !key.isEmpty()) {
        settings.setValue(kVlmApiKeyKey, key);
    } else {
        settings.remove(kVlmApiKeyKey);
    }
}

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
