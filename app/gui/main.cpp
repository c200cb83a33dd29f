// lpg — LPG's desktop application. Everything but the command line lives in lpg::ui.

#include "language.h"
#include "mainwindow.h"

#include "core/messages.h"
#include "io/library.h"

#include <QApplication>
#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QMessageBox>

#include <memory>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("LPG"));
    QApplication::setApplicationName(QStringLiteral("LPG"));
    QApplication::setApplicationDisplayName(QStringLiteral("LPG"));
    QApplication::setApplicationVersion(QStringLiteral(LPG_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.lpgnrmm.lpg"));

    // The language: --lang, else the setting (Help → Language), else the system's. It is read
    // before the parser so that --help is translated too.
    QString requestedLanguage;
    const QStringList arguments = QApplication::arguments();
    for (qsizetype i = 1; i < arguments.size(); ++i) {
        if (arguments[i] == QLatin1String("--lang") && i + 1 < arguments.size())
            requestedLanguage = arguments[i + 1];
        else if (arguments[i].startsWith(QLatin1String("--lang=")))
            requestedLanguage = arguments[i].mid(7);
    }
    const QString language = lpg::ui::chooseLanguage(requestedLanguage);
    const bool translated = lpg::ui::installTranslations(language);

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate(
        "main", "LPG — Load Profile Generator for non-road mobile machinery."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption(QCommandLineOption(
        QStringLiteral("lang"),
        QApplication::translate("main", "User-interface language: en or de (default: the "
                                        "setting in Help → Language, else the system's)."),
        QStringLiteral("LANG")));
    parser.addPositionalArgument(
        QStringLiteral("PLAN"),
        QApplication::translate("main", "Plan to open: a *.lpg.json file or the id of a bundled "
                                        "example (default: %1).")
            .arg(QString::fromStdString(lpg::io::defaultExampleId())),
        QStringLiteral("[PLAN]"));
    parser.process(app);

    lpg::Messages presetMessages;
    auto presets = std::make_shared<const lpg::PresetCatalog>(lpg::io::loadPresets(presetMessages));
    lpg::ui::MainWindow window(presets);
    window.show();
    if (!translated)
        QMessageBox::warning(&window, QStringLiteral("LPG"),
                             QApplication::translate("main", "The %1 translation was not found "
                                                             "in %2; LPG runs in English.")
                                 .arg(language, lpg::ui::translationsDirectory()));
    if (presetMessages.hasErrors()) {
        QStringList lines;
        for (const lpg::Message& m : presetMessages.items())
            lines << QString::fromStdString(m.text);
        QMessageBox::critical(&window, QApplication::translate("main", "Machine Presets"),
                              QApplication::translate("main", "Some machine presets could not be "
                                                              "read:\n\n%1")
                                  .arg(lines.join(QLatin1Char('\n'))));
    }

    QString error;
    const QStringList args = parser.positionalArguments();
    bool loaded = false;
    if (!args.isEmpty()) {
        QString path = args.front();
        if (!QFileInfo::exists(path) && !lpg::ui::MainWindow::examplePath(path).isEmpty())
            path = lpg::ui::MainWindow::examplePath(path);
        loaded = window.loadFile(path, error);
    } else {
        loaded = window.loadDefaultPlan(error);
    }
    if (!loaded)
        QMessageBox::warning(&window, QApplication::translate("main", "Open Plan"), error);
    // Unsaved changes are autosaved every 30 s; after a crash the next start offers them.
    window.startAutosave();
    return app.exec();
}
