// lpg — LPG's desktop application. Everything but the command line lives in lpg::ui.

#include "coretranslation.h"
#include "mainwindow.h"

#include "core/messages.h"
#include "io/library.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QMessageBox>
#include <QTranslator>

#include <memory>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("LPG"));
    QApplication::setApplicationName(QStringLiteral("LPG"));
    QApplication::setApplicationDisplayName(QStringLiteral("LPG"));
    QApplication::setApplicationVersion(QStringLiteral(LPG_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("org.lpgnrmm.lpg"));

    // Qt's own texts, then LPG's (embedded at :/i18n/ once translations exist); the core's
    // messages go through the same translators.
    QTranslator qtTranslator;
    if (qtTranslator.load(QLocale(), QStringLiteral("qtbase"), QStringLiteral("_"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QApplication::installTranslator(&qtTranslator);
    QTranslator lpgTranslator;
    if (lpgTranslator.load(QLocale(), QStringLiteral("lpg"), QStringLiteral("_"),
                           QStringLiteral(":/i18n")))
        QApplication::installTranslator(&lpgTranslator);
    lpg::ui::installCoreTranslation();

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate(
        "main", "LPG — Load Profile Generator for non-road mobile machinery."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("PLAN"),
        QApplication::translate("main", "Plan to open: a *.lpg.json file or the id of a bundled "
                                        "example (default: material_handler_cycle)."),
        QStringLiteral("[PLAN]"));
    parser.process(app);

    lpg::Messages presetMessages;
    auto presets = std::make_shared<const lpg::PresetCatalog>(lpg::io::loadPresets(presetMessages));
    lpg::ui::MainWindow window(presets);
    window.show();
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
