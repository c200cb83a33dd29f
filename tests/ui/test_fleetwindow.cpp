// File → Fleet Scenario… (fleet issue): the window computes the bundled example off the GUI
// thread and shows the same annual figures as the core; an edit of a count, of the hours or of
// a share is one undoable command that recomputes the total (and the others of a share list are
// scaled to 100 %); an impossible edit is refused without a change; the load chart zooms, pans
// and reads out the hour under the cursor; saving writes the edited numbers; both exports are
// the core's CSV. Screenshots of the window and of a zoomed week.

#include "fleet/fleetdocument.h"
#include "fleet/fleetloadchart.h"
#include "fleet/fleetmixmodel.h"
#include "fleet/fleettablemodel.h"
#include "fleet/fleetwindow.h"
#include "uitestsupport.h"

#include "io/fleetio.h"
#include "io/library.h"

#include <QAbstractItemModelTester>
#include <QDir>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace lpg;
using namespace lpg::ui;

namespace {

using lpg::ui::test::screenshotDir;

std::string examplePath() {
    return io::dataDirectory() + "/fleets/example_region.lpg-fleet.json";
}

bool openAndWait(FleetWindow& w, const QString& path) {
    QSignalSpy loaded(w.document(), &FleetDocument::loaded);
    w.openScenario(path);
    return loaded.wait(60000);
}

int row(const FleetTableModel& m, const QString& name) {
    for (int r = 0; r < m.rowCount(); ++r)
        if (m.data(m.index(r, FleetTableModel::Name)).toString() == name)
            return r;
    return -1;
}

double cell(const FleetTableModel& m, int r, int c) {
    return m.data(m.index(r, c), Qt::UserRole).toDouble();
}

} // namespace

class TestFleetWindow : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }
    void showsTheCoreFigures();
    void editsAreUndoable();
    void shareEditsKeepTheSum();
    void impossibleEditIsRefused();
    void chartZoomsAndReadsOut();
    void saveAndExport();
    void screenshots();
};

void TestFleetWindow::showsTheCoreFigures() {
    FleetWindow w;
    QAbstractItemModelTester tester(w.tableModel());
    QAbstractItemModelTester mixTester(w.mixModel());
    QVERIFY(openAndWait(w, QString::fromStdString(examplePath())));
    const io::FleetRun core = io::runFleetFile(examplePath());
    QVERIFY(core.ok());
    const FleetTableModel& m = *w.tableModel();
    const std::size_t classes = core.scenario.classes.size();
    QCOMPARE(m.rowCount(), static_cast<int>(classes + core.result.categories.size() + 1));
    const int total = m.rowCount() - 1;
    QCOMPARE(m.data(m.index(total, FleetTableModel::Name)).toString(), tr("Total"));
    QCOMPARE(cell(m, total, FleetTableModel::DieselTWh), core.result.total.use.diesel_kWh * 1e-9);
    QCOMPARE(cell(m, total, FleetTableModel::GridTWh), core.result.total.use.grid_kWh * 1e-9);
    QCOMPARE(cell(m, total, FleetTableModel::H2Tonnes), core.result.total.use.h2_kg * 1e-3);
    // A class row: litres = count · hours · per-hour litres.
    const int ex = row(m, QStringLiteral("excavator_20t"));
    QVERIFY(ex >= 0);
    const fleet::ClassResult& cr = core.result.classes[static_cast<std::size_t>(ex)];
    QCOMPARE(cell(m, ex, FleetTableModel::DieselLitres), 12000.0 * 1000.0 * cr.per_hour.diesel_l);
    // Every header carries its unit (or is a name).
    for (int c = FleetTableModel::HoursPerYear; c < FleetTableModel::ColumnCount; ++c)
        QVERIFY2(m.headerData(c, Qt::Horizontal).toString().contains(QLatin1Char('[')),
                 qPrintable(m.headerData(c, Qt::Horizontal).toString()));
    // The mix of the first class: its plans, then its powertrains, in %.
    w.mixModel()->setClassIndex(ex);
    QCOMPARE(w.mixModel()->rowCount(), 4);
    QCOMPARE(
        w.mixModel()->data(w.mixModel()->index(1, FleetMixModel::Share), Qt::EditRole).toDouble(),
        85.0);
    QVERIFY(w.windowTitle().contains(QStringLiteral("Example region")));
}

void TestFleetWindow::editsAreUndoable() {
    FleetWindow w;
    QVERIFY(openAndWait(w, QString::fromStdString(examplePath())));
    FleetTableModel& m = *w.tableModel();
    const int ex = row(m, QStringLiteral("excavator_20t"));
    const int total = m.rowCount() - 1;
    const double before = cell(m, total, FleetTableModel::DieselLitres);
    const double exBefore = cell(m, ex, FleetTableModel::DieselLitres);
    // Doubling the excavators adds their litres once more.
    QVERIFY(m.setData(m.index(ex, FleetTableModel::Machines), 24000.0));
    QCOMPARE(w.document()->undoStack()->count(), 1);
    QVERIFY(std::fabs(cell(m, total, FleetTableModel::DieselLitres) - (before + exBefore)) <
            1e-6 * before);
    QVERIFY(w.isWindowModified());
    // Halving the hours halves the class again.
    QVERIFY(m.setData(m.index(ex, FleetTableModel::HoursPerYear), 500.0));
    QVERIFY(std::fabs(cell(m, ex, FleetTableModel::DieselLitres) - exBefore) < 1e-6 * exBefore);
    w.document()->undoStack()->undo();
    w.document()->undoStack()->undo();
    QCOMPARE(cell(m, total, FleetTableModel::DieselLitres), before);
    QVERIFY(!w.isWindowModified());
    // Category rows are not editable.
    QVERIFY(!(m.flags(m.index(total, FleetTableModel::Machines)) & Qt::ItemIsEditable));
}

void TestFleetWindow::shareEditsKeepTheSum() {
    QCOMPARE(rescaledShares({0.85, 0.12, 0.03}, 1, 0.30),
             (std::vector<double>{0.85 / 0.88 * 0.7, 0.30, 0.03 / 0.88 * 0.7}));
    QCOMPARE(rescaledShares({1.0, 0.0}, 0, 0.5), (std::vector<double>{0.5, 0.5}));
    QCOMPARE(rescaledShares({1.0}, 0, 0.5), (std::vector<double>{1.0}));
    FleetWindow w;
    QVERIFY(openAndWait(w, QString::fromStdString(examplePath())));
    const int ex = row(*w.tableModel(), QStringLiteral("excavator_20t"));
    FleetMixModel& mix = *w.mixModel();
    mix.setClassIndex(ex);
    const double gridBefore =
        w.document()->result().classes[static_cast<std::size_t>(ex)].annual.use.grid_kWh;
    // Battery share 12 % → 24 %: the class's grid energy doubles (only battery draws grid).
    QVERIFY(mix.setData(mix.index(2, FleetMixModel::Share), 24.0));
    const fleet::FleetClass& c = w.document()->scenario().classes[static_cast<std::size_t>(ex)];
    double sum = 0;
    for (const auto& p : c.powertrains)
        sum += p.share;
    QVERIFY(std::fabs(sum - 1) < 1e-12);
    QVERIFY(std::fabs(c.powertrains[1].share - 0.24) < 1e-15);
    const double gridAfter =
        w.document()->result().classes[static_cast<std::size_t>(ex)].annual.use.grid_kWh;
    QVERIFY(std::fabs(gridAfter - 2 * gridBefore) < 1e-9 * gridAfter);
    // The single plan's share is not editable.
    QVERIFY(!(mix.flags(mix.index(0, FleetMixModel::Share)) & Qt::ItemIsEditable));
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->scenario().classes[static_cast<std::size_t>(ex)].powertrains[1].share,
             0.12);
}

void TestFleetWindow::impossibleEditIsRefused() {
    FleetWindow w;
    QVERIFY(openAndWait(w, QString::fromStdString(examplePath())));
    FleetTableModel& m = *w.tableModel();
    const int ex = row(m, QStringLiteral("excavator_20t"));
    QSignalSpy refused(&m, &FleetTableModel::editRefused);
    // Weekdays 7–17 h leave about 2300 weighted hours: 8000 h a year cannot be worked.
    QTimer::singleShot(0, [] {
        if (QWidget* box = QApplication::activeModalWidget())
            box->close();
    });
    QVERIFY(!m.setData(m.index(ex, FleetTableModel::HoursPerYear), 8000.0));
    QCOMPARE(refused.count(), 1);
    QVERIFY(refused.at(0).at(0).toString().contains(QStringLiteral("hours_per_year")));
    QCOMPARE(w.document()->undoStack()->count(), 0);
    QCOMPARE(w.document()->scenario().classes[static_cast<std::size_t>(ex)].hours_per_year, 1000.0);
    QTimer::singleShot(0, [] {
        if (QWidget* box = QApplication::activeModalWidget())
            box->close();
    });
    QVERIFY(!m.setData(m.index(ex, FleetTableModel::Machines), QStringLiteral("many")));
    QCOMPARE(refused.count(), 2);
}

void TestFleetWindow::chartZoomsAndReadsOut() {
    FleetWindow w;
    QVERIFY(openAndWait(w, QString::fromStdString(examplePath())));
    w.resize(1100, 800);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    FleetLoadChart* chart = w.chart();
    QCOMPARE(chart->windowEnd() - chart->windowStart(), 8760.0);
    // The peak hour of the grid (fleet.md: the first hour of the maximum) reads out its total.
    const fleet::FleetResult& r = w.document()->result();
    const fleet::Peak& peak = r.peaks[static_cast<std::size_t>(fleet::Carrier::Grid)];
    chart->setCursorHour(static_cast<int>(peak.hour));
    const QString text = chart->readout(fleet::Carrier::Grid);
    QVERIFY2(text.startsWith(
                 QString::fromStdString(fleet::isoTime(w.document()->calendar().hours[peak.hour]))),
             qPrintable(text));
    QVERIFY2(text.contains(QLocale().toString(peak.MW, 'g', 5) + QStringLiteral(" MW")),
             qPrintable(text));
    // Keyboard zoom around the cursor, pan, and Home for the whole year.
    chart->setFocus();
    QTest::keyClick(chart, Qt::Key_Plus);
    QCOMPARE(chart->windowEnd() - chart->windowStart(), 4380.0);
    const double start = chart->windowStart();
    QTest::keyClick(chart, Qt::Key_Right);
    QCOMPARE(chart->windowStart(), std::min(start + 4380.0 / 4, 8760.0 - 4380.0));
    QTest::keyClick(chart, Qt::Key_Home);
    QCOMPARE(chart->windowStart(), 0.0);
    QCOMPARE(chart->windowEnd(), 8760.0);
}

void TestFleetWindow::saveAndExport() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    FleetWindow w;
    QVERIFY(openAndWait(w, QString::fromStdString(examplePath())));
    FleetTableModel& m = *w.tableModel();
    const int wl = row(m, QStringLiteral("wheel_loader_19t"));
    QVERIFY(m.setData(m.index(wl, FleetTableModel::Machines), 6000.0));
    QString error;
    const QString saved = dir.filePath(QStringLiteral("edited.lpg-fleet.json"));
    QVERIFY2(w.document()->save(saved, error), qPrintable(error));
    // The saved scenario reads back with the edit and its notes; relative plan ids still work.
    Messages msgs;
    const fleet::Scenario back = io::loadScenarioFile(saved.toStdString(), msgs);
    QVERIFY(!msgs.hasErrors());
    QCOMPARE(back.classes[static_cast<std::size_t>(wl)].count, 6000.0);
    QCOMPARE(back.classes[static_cast<std::size_t>(wl)].note,
             w.document()->scenario().classes[static_cast<std::size_t>(wl)].note);
    const io::FleetRun run = io::runFleetFile(saved.toStdString());
    QVERIFY(run.ok());
    QVERIFY(w.document()->exportAnnual(dir.filePath(QStringLiteral("annual.csv")), error));
    QVERIFY(w.document()->exportHourly(dir.filePath(QStringLiteral("hourly.csv")), error));
    QFile annual(dir.filePath(QStringLiteral("annual.csv")));
    QVERIFY(annual.open(QIODevice::ReadOnly));
    QCOMPARE(annual.readAll().toStdString(),
             fleet::annualCsv(run.scenario, run.result, run.calendar));
    QFile hourly(dir.filePath(QStringLiteral("hourly.csv")));
    QVERIFY(hourly.open(QIODevice::ReadOnly));
    QCOMPARE(hourly.readAll().toStdString(),
             fleet::hourlyCsv(run.scenario, run.result, run.calendar, fleet::GroupBy::Category));
}

// docs/screenshots/fleet.png and fleet-week.png: the example region.
void TestFleetWindow::screenshots() {
    FleetWindow w;
    QVERIFY(openAndWait(w, QString::fromStdString(examplePath())));
    w.resize(1280, 860);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const fleet::FleetResult& r = w.document()->result();
    const std::size_t peak = r.peaks[static_cast<std::size_t>(fleet::Carrier::Diesel)].hour;
    w.chart()->setCursorHour(static_cast<int>(peak));
    QCoreApplication::processEvents();
    QVERIFY(w.grab().save(screenshotDir() + QStringLiteral("/fleet.png")));
    // A week in April around the diesel peak, hour by hour.
    w.chart()->setWindow(static_cast<double>(peak) - 24 * 3, static_cast<double>(peak) + 24 * 4);
    QCoreApplication::processEvents();
    QVERIFY(w.chart()->grab().save(screenshotDir() + QStringLiteral("/fleet-week.png")));
    // A small window still shows the table, the mix and the four panels (checked by eye).
    w.chart()->resetZoom();
    w.resize(760, 540);
    QCoreApplication::processEvents();
    QVERIFY(w.grab().save(screenshotDir() + QStringLiteral("/fleet-small.png")));
    // The empty state, before a scenario is open.
    FleetWindow empty;
    empty.resize(900, 600);
    empty.show();
    QVERIFY(QTest::qWaitForWindowExposed(&empty));
    QVERIFY(empty.grab().save(screenshotDir() + QStringLiteral("/fleet-empty.png")));
}

QTEST_MAIN(TestFleetWindow)
#include "test_fleetwindow.moc"
