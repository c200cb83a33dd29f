#pragma once

// The application's language: LPG's translations (share/lpg/translations/lpg_<lang>.qm), Qt's
// own (qtbase_<lang>.qm, installed next to them, else from Qt's directory) and the number
// format of the UI (QLocale::setDefault: "0,45" in German). Plan files and the default CSV
// do not depend on it.

#include <QString>
#include <QStringList>

namespace lpg::ui {

//! Languages LPG has a translation for, besides English ("de").
QStringList availableLanguages();

//! The language to use: `requested` ("de", "en", "de_DE"), else the setting, else the system
//! locale's language; "en" when LPG has no translation for it.
QString chooseLanguage(const QString& requested = {});

//! Installs the translators of `language` and makes its locale the default, replacing any
//! installed before. Returns false (and stays English) if LPG's translation is missing.
bool installTranslations(const QString& language);

//! Where the .qm files are: <data directory>/translations.
QString translationsDirectory();

} // namespace lpg::ui
