#include "language.h"

#include "coretranslation.h"
#include "preferences.h"

#include "core/numberformat.h"

#include "io/library.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

#include <memory>

namespace lpg::ui {

namespace {
std::unique_ptr<QTranslator>& qtTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}
std::unique_ptr<QTranslator>& lpgTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}
void remove(std::unique_ptr<QTranslator>& t) {
    if (t)
        QCoreApplication::removeTranslator(t.get());
    t.reset();
}
//! Numbers as the user writes them: the system's locale if it speaks `language` (de_AT, en_GB),
//! else the language's main country.
void setLocaleFor(QLocale::Language language) {
    const QLocale system = QLocale::system();
    if (system.language() == language)
        QLocale::setDefault(system);
    else
        QLocale::setDefault(QLocale(language, language == QLocale::English
                                                  ? QLocale::UnitedStates
                                                  : QLocale::AnyTerritory));
    // The core's messages write their numbers with the same decimal mark.
    const QString point = QLocale().decimalPoint();
    setMessageDecimalMark(point == QLatin1String(",") ? ',' : '.');
}
} // namespace

QStringList availableLanguages() {
    return {QStringLiteral("de")};
}

QString translationsDirectory() {
    return QDir(QString::fromStdString(io::dataDirectory()))
        .filePath(QStringLiteral("translations"));
}

QString chooseLanguage(const QString& requested) {
    QString lang = requested;
    if (lang.isEmpty())
        lang = preferences::language.get();
    if (lang.isEmpty())
        lang = QLocale::system().name();
    lang = lang.section(QLatin1Char('_'), 0, 0).section(QLatin1Char('-'), 0, 0).toLower();
    return availableLanguages().contains(lang) ? lang : QStringLiteral("en");
}

bool installTranslations(const QString& language) {
    remove(qtTranslator());
    remove(lpgTranslator());
    installCoreTranslation();
    if (language == QLatin1String("en") || language.isEmpty()) {
        setLocaleFor(QLocale::English);
        return true;
    }
    auto lpg = std::make_unique<QTranslator>();
    if (!lpg->load(QStringLiteral("lpg_") + language, translationsDirectory())) {
        setLocaleFor(QLocale::English);
        return false;
    }
    QCoreApplication::installTranslator(lpg.get());
    lpgTranslator() = std::move(lpg);
    // Qt's own texts: the copy installed with LPG, else Qt's translations directory.
    auto qt = std::make_unique<QTranslator>();
    const QString qtFile = QStringLiteral("qtbase_") + language;
    if (qt->load(qtFile, translationsDirectory()) ||
        qt->load(qtFile, QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        qtTranslator() = std::move(qt);
    }
    setLocaleFor(QLocale(language).language());
    return true;
}

} // namespace lpg::ui
