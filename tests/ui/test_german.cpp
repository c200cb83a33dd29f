// The UI in German (issue: translations): menus, column headers, docks, the machine editor,
// the core's plan-check messages and Qt's own buttons come from lpg_de.qm / qtbase_de.qm, and
// numbers in the UI use the decimal comma — while the plan file and the default CSV stay
// locale-independent.

#include "charts/chartpanel.h"
#include "checkmessagemodel.h"
#include "language.h"
#include "machineeditor.h"
#include "mainwindow.h"
#include "plandocument.h"
#include "planeditor.h"
#include "plantablemodel.h"
#include "taskparameterspanel.h"
#include "uitestsupport.h"
#include "units.h"

#include "io/csvwriter.h"
#include "io/files.h"
#include "machineparametermodel.h"
#include "machines/machinejson.h"
#include "plan/planjson.h"
#include "preferences.h"
#include "profile/compute.h"
#include "json/jsonwriter.h"

#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QTableView>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include <cstring>

using namespace lpg;
using namespace lpg::ui;

class TestGerman : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanupTestCase();
    void chooseLanguage();
    void menusHeadersDocks();
    void numbersUseTheDecimalComma();
    void coreMessagesAndParameters();
    void qtsOwnTexts();
    void screenshot();
};

void TestGerman::initTestCase() {
    test::isolateSettings();
    QSettings().clear();
    QVERIFY2(installTranslations(QStringLiteral("de")),
             qPrintable(QStringLiteral("lpg_de.qm not found in ") + translationsDirectory()));
}

void TestGerman::cleanupTestCase() {
    QVERIFY(installTranslations(QStringLiteral("en")));
    QCOMPARE(QLocale().decimalPoint(), QStringLiteral("."));
}

void TestGerman::chooseLanguage() {
    QCOMPARE(ui::chooseLanguage(QStringLiteral("de_AT")), QStringLiteral("de"));
    QCOMPARE(ui::chooseLanguage(QStringLiteral("en")), QStringLiteral("en"));
    QCOMPARE(ui::chooseLanguage(QStringLiteral("fr")), QStringLiteral("en")); // no translation
    preferences::language.set(QStringLiteral("de"));
    QCOMPARE(ui::chooseLanguage(), QStringLiteral("de"));
    preferences::language.clear();
}

namespace {
QStringList menuTitles(const QMenuBar* bar) {
    QStringList titles;
    for (const QAction* a : bar->actions())
        titles << a->text();
    return titles;
}
} // namespace

void TestGerman::menusHeadersDocks() {
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadDefaultPlan(error), qPrintable(error));
    QCOMPARE(menuTitles(w.menuBar()),
             (QStringList{QStringLiteral("&Datei"), QStringLiteral("&Bearbeiten"),
                          QStringLiteral("&Ansicht"), QStringLiteral("Dia&gramme"),
                          QStringLiteral("&Hilfe")}));
    const PlanTableModel* model = w.planEditor()->model();
    auto header = [&](PlanTableModel::Column c) {
        return model->headerData(PlanTableModel::column(c), Qt::Horizontal).toString();
    };
    QCOMPARE(header(PlanTableModel::Column::Task), QStringLiteral("Aufgabe"));
    QCOMPARE(header(PlanTableModel::Column::Duration), QStringLiteral("Dauer\n[s]"));
    QCOMPARE(header(PlanTableModel::Column::Repeats), QStringLiteral("Wdh."));
    QCOMPARE(w.machineDock()->windowTitle(), QStringLiteral("Maschine"));
    QCOMPARE(w.taskSelectorDock()->windowTitle(), QStringLiteral("Arbeitsaufgaben"));
    QCOMPARE(w.checkDock()->windowTitle(), QStringLiteral("Planprüfung"));
    QCOMPARE(w.taskParametersDock()->windowTitle(), QStringLiteral("Aufgabenparameter"));
    // The task kinds (data of the core) are translated in the table.
    QCOMPARE(model->data(model->index(0, PlanTableModel::column(PlanTableModel::Column::Task)))
                 .toString(),
             QStringLiteral("Ausleger senken"));
}

void TestGerman::numbersUseTheDecimalComma() {
    QCOMPARE(formatNumber(0.45), QStringLiteral("0,45"));
    QCOMPARE(formatQuantity(2.5, QStringLiteral("m")), QStringLiteral("2,5 m"));
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadDefaultPlan(error), qPrintable(error));
    QVERIFY(w.document()->waitForComputation());
    const PlanTableModel* model = w.planEditor()->model();
    // Task 4 of the example: ramp 0.45, shown "0,45"; its end 14.0505 s, shown "14,0505".
    QCOMPARE(model->data(model->index(3, PlanTableModel::column(PlanTableModel::Column::Ramp)))
                 .toString(),
             QStringLiteral("0,45"));
    QVERIFY(
        model->data(model->index(3, PlanTableModel::column(PlanTableModel::Column::EffectiveEnd)))
            .toString()
            .startsWith(QStringLiteral("14,05")));
    // The plan file and the default CSV do not follow the UI's locale.
    const std::string json = json::write(planToJson(w.document()->plan()));
    QVERIFY(json.find("0.45") != std::string::npos);
    QVERIFY(json.find("0,45") == std::string::npos);
    // A machine scaled in the German UI keeps '.' in its id (data), its name is German text.
    const auto scaled = scaleMachine(*w.document()->machine(), 35000.5);
    QCOMPARE(scaled->id, std::string("material_handler_35t_scaled_35000.5kg"));
    char buffer[64];
    char* end = io::formatCsvNumber(buffer, 0.45, io::CsvFormat().decimal);
    QCOMPARE(QString::fromLatin1(buffer, static_cast<qsizetype>(end - buffer)),
             QStringLiteral("0.45"));
}

void TestGerman::coreMessagesAndParameters() {
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadDefaultPlan(error), qPrintable(error));
    QVERIFY(w.document()->waitForComputation());
    // The adjustment of task 4 (duration extended), from the core, in German.
    const Computation& c = *w.document()->computation();
    bool found = false;
    for (const Message& m : c.messages.items())
        if (m.task == 3)
            found = found || QString::fromStdString(m.text).contains(QStringLiteral("Aufgabe 4"));
    QVERIFY(found);
    // Its numbers have the decimal comma too ("von 5 s auf 5,05051 s").
    bool comma = false;
    for (const Message& m : c.messages.items())
        if (m.task == 3)
            comma = comma || QString::fromStdString(m.text).contains(QStringLiteral("5,05051 s"));
    QVERIFY(comma);
    // One word per severity: the core's (the CLI and the summary files) is the check panel's
    // and the plan table's.
    QCOMPARE(QString::fromStdString(severityName(Severity::Info)), QStringLiteral("Info"));
    QCOMPARE(severityDisplayName(Severity::Info), QStringLiteral("Info"));
    QCOMPARE(severityDisplayName(Severity::Adjustment), QStringLiteral("angepasst"));
    QCOMPARE(severityDisplayName(Severity::Warning), QStringLiteral("Warnung"));
    QCOMPARE(severityDisplayName(Severity::Error), QStringLiteral("Fehler"));
    // The machine editor's groups and parameter labels.
    const QAbstractItemModel* params = w.machineEditor()->model();
    QStringList labels;
    for (int g = 0; g < params->rowCount(); ++g) {
        const QModelIndex group = params->index(g, 0);
        labels << group.data().toString();
        for (int r = 0; r < params->rowCount(group); ++r)
            labels << params->index(r, 0, group).data().toString();
    }
    const QString text = labels.join(QLatin1Char('|'));
    QVERIFY2(text.contains(QStringLiteral("Geometrie")), qPrintable(text.left(300)));
    QVERIFY2(text.contains(QStringLiteral("Auslegerlänge")), qPrintable(text.left(300)));
    // The JSON reader's messages are German too, with line and column.
    const io::LoadedPlan bad = io::parsePlanText("{\"format\": \"lpg-plan\",\n  \"version\": 1,,}",
                                                 "bad.lpg.json", *test::presets());
    QVERIFY(!bad.ok());
    const QString badText = QString::fromStdString(bad.messages.items().front().text);
    QVERIFY2(badText.contains(QStringLiteral("Zeile 2, Spalte")), qPrintable(badText));
    QVERIFY2(badText.contains(QStringLiteral("Schlüssel")), qPrintable(badText));
    // An implement named in a plan-check message: a subsoiler without its number of tools.
    std::string why;
    const auto tractorText =
        io::readFile(io::examplePlanPath("tractor_ploughing_pass"), why).value_or(std::string());
    std::string subsoiler = tractorText;
    const std::size_t at = subsoiler.find("moldboard_plough");
    QVERIFY(at != std::string::npos);
    subsoiler.replace(at, std::strlen("moldboard_plough"), "subsoiler");
    const io::LoadedPlan sub = io::parsePlanText(subsoiler, "sub.lpg.json", *test::presets());
    QVERIFY(sub.ok());
    const Computation sc = compute(sub.plan);
    bool implementNamed = false;
    for (const Message& m : sc.messages.items())
        implementNamed = implementNamed ||
                         QString::fromStdString(m.text).contains(QStringLiteral("Tieflockerer"));
    QVERIFY2(implementNamed, sc.messages.items().empty()
                                 ? "no messages"
                                 : sc.messages.items().front().text.c_str());
    // Machines that name a part differently get their own word: the bucket of an excavator is
    // a Löffel, of a wheel loader a Schaufel; the loader's bucket tips (Kippzylinder), the
    // forklift's mast tilts (Neigezylinder).
    auto machineOf = [](const char* example) {
        io::LoadedPlan l = io::loadPlanFile(io::examplePlanPath(example), *test::presets());
        return l.plan.machine.machine;
    };
    const auto excavator = machineOf("excavator_truck_loading");
    const auto loader = machineOf("wheel_loader_v_cycle");
    const auto forklift = machineOf("forklift_vdi60_cycle");
    QVERIFY(excavator && loader && forklift);
    QCOMPARE(machineText("Channel", "Bucket", excavator.get()), QStringLiteral("Löffel"));
    QCOMPARE(machineText("Channel", "Bucket", loader.get()), QStringLiteral("Schaufel"));
    QCOMPARE(machineText("MachineParameter", "Bucket mass", excavator.get()),
             QStringLiteral("Löffelmasse"));
    QCOMPARE(machineText("MachineParameter", "Bucket mass", loader.get()),
             QStringLiteral("Schaufelmasse"));
    QCOMPARE(machineText("Channel", "Tilt cylinder force", loader.get()),
             QStringLiteral("Kraft Kippzylinder"));
    QCOMPARE(machineText("Channel", "Tilt cylinder force", forklift.get()),
             QStringLiteral("Kraft Neigezylinder"));
    // Words every machine shares use the common entry.
    QCOMPARE(machineText("Channel", "Boom", excavator.get()), QStringLiteral("Ausleger"));
    QCOMPARE(machineText("Channel", "Boom", nullptr), QStringLiteral("Ausleger"));
    // A task parameter's help (data of the core) and the panel's own texts.
    PlanDocument tractor(test::presets());
    QVERIFY(test::loadExample(tractor, "tractor_ploughing_pass"));
    TaskParametersPanel panel(&tractor);
    panel.setTask(0);
    QWidget* depth = panel.editor(QStringLiteral("depth_cm"));
    QVERIFY(depth);
    QCOMPARE(depth->toolTip(), QStringLiteral("Arbeitstiefe T."));
    QCOMPARE(static_cast<QLineEdit*>(panel.editor(QStringLiteral("tools")))->placeholderText(),
             QStringLiteral("Standard"));
}

void TestGerman::qtsOwnTexts() {
    QDialogButtonBox box(QDialogButtonBox::Cancel | QDialogButtonBox::Save);
    QCOMPARE(box.button(QDialogButtonBox::Cancel)->text().remove(QLatin1Char('&')),
             QStringLiteral("Abbrechen"));
}

void TestGerman::screenshot() {
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadDefaultPlan(error), qPrintable(error));
    w.resize(1400, 850);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.document()->waitForComputation());
    w.planEditor()->selectRows({3});
    w.chartPanel()->setCursorTime(17.2);
    QTest::qWait(50);
    const QString dir = QStringLiteral(LPG_BINARY_DIR "/screenshots");
    QDir().mkpath(dir);
    QVERIFY(w.grab().toImage().save(dir + QStringLiteral("/german.png")));
    // The chart toolbar's short German labels fit: no overflow chevron at 1400 px.
    QVERIFY(!test::toolBarOverflows(w.chartPanel()));
    QCOMPARE(w.chartPanel()->resetZoomAction()->iconText(), QStringLiteral("Gesamtansicht"));
    QVERIFY(w.chartPanel()->resetZoomAction()->text().contains(QStringLiteral("zurücksetzen")));
}

QTEST_MAIN(TestGerman)
#include "test_german.moc"
