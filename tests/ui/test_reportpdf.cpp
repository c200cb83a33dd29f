// File → Export Report…: the PDF of the material handler with an LS-diesel and a battery-EH
// variant, read back with poppler-utils (pdfinfo, pdftotext; scripts/deps.sh installs them):
// its page count, and that its text holds the plan name, task names, units, the variant ids, an
// energy-flow label and the page numbers. The variant table's figures are the model's; a
// failed export leaves the previous file.

#include "plandocument.h"
#include "reportpdf.h"
#include "settaskcommand.h"
#include "uitestsupport.h"
#include "units.h"

#include "io/library.h"
#include "profile/compute.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

namespace {

using test::loadWithPowertrain;

const QString kTwoVariants = QStringLiteral(
    R"("compare": [{"id": "ls_diesel", "supply": "load_sensing", "drive": "diesel"},
                   {"id": "eh_battery", "supply": "electro_hydraulic", "drive": "battery"}])");

//! Runs a poppler tool; fails the test with a clear message when it is missing.
QString popplerTool(const char* tool) {
    return QStandardPaths::findExecutable(QString::fromLatin1(tool));
}

QString run(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

const ReportPdf::Table::Row* rowOf(const ReportPdf::Table& t, const QString& name,
                                   const QString& unit) {
    for (const auto& r : t.rows)
        if (!r.section && r.cells.value(0) == name && r.cells.value(1) == unit)
            return &r;
    return nullptr;
}

} // namespace

class TestReportPdf : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void variantTable();
    void pdfPagesAndText();
    void failedExportKeepsTheFile();
};

void TestReportPdf::initTestCase() {
    test::isolateSettings();
}

void TestReportPdf::variantTable() {
    PlanDocument doc(test::presets());
    QVERIFY(loadWithPowertrain(doc, kTwoVariants));
    const auto& variants = doc.computation()->powertrain;
    QCOMPARE(variants.size(), std::size_t(2));
    const ReportPdf::Table t = ReportPdf::variantTable(variants);
    QCOMPARE(t.header, (QStringList{QStringLiteral("Figure"), QStringLiteral("Unit"),
                                    QStringLiteral("ls_diesel"), QStringLiteral("eh_battery")}));
    // Fuel per hour: the diesel's figure, none for the battery machine.
    const auto* fuel = rowOf(t, QStringLiteral("Fuel"), QStringLiteral("l/h"));
    QVERIFY(fuel);
    QCOMPARE(fuel->cells[2], formatNumber(variants[0].figures.fuel_l, 4));
    QCOMPARE(fuel->cells[3], QStringLiteral("–"));
    // Battery energy per hour: the other way round.
    const auto* battery = rowOf(t, QStringLiteral("Battery, chemical"), QStringLiteral("kWh/h"));
    QVERIFY(battery);
    QCOMPARE(battery->cells[2], QStringLiteral("–"));
    QCOMPARE(battery->cells[3], formatNumber(variants[1].figures.battery_chemical_kWh, 4));
    // Per cycle in kJ; the savings against the first in %.
    const auto* carrier = rowOf(t, QStringLiteral("Energy carrier"), QStringLiteral("kJ"));
    QVERIFY(carrier);
    QCOMPARE(carrier->cells[2],
             formatNumber(variants[0].ledger.carrier / variants[0].cycles / 1e3, 4));
    const auto* saving = rowOf(t, QStringLiteral("Energy carrier"), QStringLiteral("%"));
    QVERIFY(saving);
    QVERIFY(variants[1].saving_carrier.has_value());
    QCOMPARE(saving->cells[3], formatNumber(*variants[1].saving_carrier * 100, 4));
    // The supply and drive rows.
    QCOMPARE(t.rows[0].cells[2], QStringLiteral("load sensing"));
    QCOMPARE(t.rows[1].cells[3], QStringLiteral("battery"));
    // No row for what applies to neither variant (hydrogen).
    QVERIFY(!rowOf(t, QStringLiteral("Hydrogen"), QStringLiteral("kg/h")));
}

void TestReportPdf::pdfPagesAndText() {
    const QString pdftotext = popplerTool("pdftotext");
    const QString pdfinfo = popplerTool("pdfinfo");
    if (pdftotext.isEmpty() || pdfinfo.isEmpty())
        QFAIL("pdftotext/pdfinfo not found: install poppler-utils (scripts/deps.sh does)");

    PlanDocument doc(test::presets());
    QVERIFY(loadWithPowertrain(doc, kTwoVariants));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("study.pdf"));
    QString error;
    int pages = 0;
    QVERIFY2(ReportPdf::write(doc, nullptr, path, error, &pages), qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.read(5) == "%PDF-");
    f.close();
    // A copy to look at, beside the screenshots.
    const QString copy = QStringLiteral(LPG_BINARY_DIR "/screenshots/report.pdf");
    QDir().mkpath(QFileInfo(copy).absolutePath());
    QFile::remove(copy);
    QVERIFY(QFile::copy(path, copy));

    // Title, plan, machine, charts, summary, variants, energy flows: at least seven pages.
    const QString info = run(pdfinfo, {path});
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    QVERIFY2(m.hasMatch(), qPrintable(info));
    QCOMPARE(m.captured(1).toInt(), pages);
    QVERIFY2(pages >= 7, qPrintable(QString::number(pages)));

    const QString text = run(pdftotext, {path, QStringLiteral("-")});
    QVERIFY(!text.isEmpty());
    auto has = [&](const QString& s) {
        if (!text.contains(s))
            qWarning("missing: %s", qPrintable(s));
        return text.contains(s);
    };
    QVERIFY(has(QStringLiteral("Material handler loading cycle (paper Table 1)")));
    for (const char* task : {"Boom lift", "Boom lower", "Rotate"})
        QVERIFY(has(QString::fromLatin1(task)));
    QVERIFY(has(QStringLiteral("Kapustyan")));
    QVERIFY(has(QStringLiteral("boom_cylinder.bore_mm"))); // a machine parameter's key
    QVERIFY(has(QStringLiteral("kW")));
    QVERIFY(has(QStringLiteral("l/h")));
    QVERIFY(has(QStringLiteral("kWh/h")));
    QVERIFY(has(QStringLiteral("ls_diesel")));
    QVERIFY(has(QStringLiteral("eh_battery")));
    QVERIFY(has(QStringLiteral("Throttling loss"))); // the LS diagram
    QVERIFY(has(QStringLiteral("EH units")));        // the EH diagram
    QVERIFY(has(QStringLiteral("Energy flows per cycle")));
    QVERIFY(has(QStringLiteral("3. Charts"))); // (the charts' text is drawn as outlines)
    QVERIFY(has(QStringLiteral("Page 1 of %1").arg(pages)));
    QVERIFY(has(QStringLiteral("Page %1 of %1").arg(pages)));
    // One page per form feed.
    QCOMPARE(static_cast<int>(text.count(QLatin1Char('\f'))), pages);
}

void TestReportPdf::failedExportKeepsTheFile() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("study.pdf"));
    {
        QFile old(path);
        QVERIFY(old.open(QIODevice::WriteOnly));
        old.write("previous");
    }
    // A plan with errors (a ramp that cannot be reached): nothing written, the file stays.
    Task t = doc.task(0);
    t.ramp = 0.9;
    doc.undoStack()->push(new SetTaskCommand(&doc, 0, t, TaskField::Ramp));
    QVERIFY(doc.waitForComputation());
    QString error;
    QVERIFY(!ReportPdf::write(doc, nullptr, path, error));
    QVERIFY(error.contains(QStringLiteral("errors")));
    QFile kept(path);
    QVERIFY(kept.open(QIODevice::ReadOnly));
    QCOMPARE(kept.readAll(), QByteArray("previous"));
    // A directory that does not exist: a clear message.
    doc.undoStack()->undo();
    QVERIFY(doc.waitForComputation());
    QVERIFY(
        !ReportPdf::write(doc, nullptr, dir.filePath(QStringLiteral("missing/study.pdf")), error));
    QVERIFY(error.contains(QStringLiteral("missing")));
    // Without a powertrain the report has no variant pages, and still writes.
    QVERIFY2(ReportPdf::write(doc, nullptr, path, error), qPrintable(error));
    QFile fresh(path);
    QVERIFY(fresh.open(QIODevice::ReadOnly));
    QVERIFY(fresh.read(5) == "%PDF-");
}

QTEST_MAIN(TestReportPdf)
#include "test_reportpdf.moc"
