// The chart panel: the series follow every edit (x extent), legend entries toggle series, a
// zoom on one chart moves every chart's time axis, cursors and the energy between them, task
// windows and clicks, the PNG/SVG export and the CSV of the visible range; and the
// edit-to-redraw time for one cycle and for a 1-hour plan (printed).

#include "charts/chartpanel.h"
#include "plandocument.h"
#include "settaskcommand.h"
#include "uitestsupport.h"
#include "units.h"

#include "io/csvwriter.h"
#include "io/library.h"
#include "profile/decimate.h"

#include <QApplication>
#include <QChartView>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QPainter>
#include <QSet>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTimer>
#include <QXmlStreamReader>
#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace lpg;
using namespace lpg::ui;

namespace {

using test::loadWithPowertrain;

double planEnd(const PlanDocument& doc) {
    const Profile& p = doc.computation()->profile;
    return static_cast<double>(p.size - 1) * p.dt;
}

//! Index of the first chart of a kind, −1 if none.
int chartOf(const ChartPanel& panel, ChartPanel::ChartKind kind) {
    for (int i = 0; i < panel.chartCount(); ++i)
        if (panel.chartKind(i) == kind)
            return i;
    return -1;
}

//! Index of the series behind a CSV channel in a chart, −1 if none.
int seriesOf(const ChartPanel& panel, int chart, const QString& channel) {
    for (int i = 0; i < panel.seriesCount(chart); ++i)
        if (panel.seriesChannel(chart, i) == channel)
            return i;
    return -1;
}

struct Window {
    PlanDocument doc{test::presets()};
    ChartPanel panel{&doc};
    explicit Window(const char* example, QSize size = {1000, 800}) {
        if (!test::loadExample(doc, example))
            qFatal("cannot load %s", example);
        panel.resize(size);
        panel.show();
        if (!QTest::qWaitForWindowExposed(&panel))
            qFatal("not exposed");
        QCoreApplication::processEvents();
    }
};

const QString kLsThenEh = QStringLiteral(
    R"("compare": [{"id": "ls", "supply": "load_sensing", "drive": "diesel"},
                   {"id": "eh", "supply": "electro_hydraulic", "drive": "battery"}])");
const QString kEhThenLs = QStringLiteral(
    R"("compare": [{"id": "eh", "supply": "electro_hydraulic", "drive": "battery"},
                   {"id": "ls", "supply": "load_sensing", "drive": "diesel"}])");

QStringList csvLines(const QString& text) {
    QStringList lines = text.split(QStringLiteral("\r\n"));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.removeLast();
    return lines;
}

} // namespace

class TestChartPanel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void chartsFromTheLayout();
    void durationChangesTheExtent();
    void legendTogglesSeries();
    void zoomIsLinked();
    void decimatedForThePlotWidth();
    void cursorsAndEnergy();
    void taskWindowsAndClicks();
    void exportImages();
    void powertrainCharts();
    void visibleRangeCsv();
    void everyExample_data();
    void everyExample();
    void followsThePalette();
    void editToRedraw_data();
    void editToRedraw();
};

void TestChartPanel::initTestCase() {
    test::isolateSettings();
}

void TestChartPanel::chartsFromTheLayout() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    // Angles (with travel on the right axis), velocities, forces, power.
    QCOMPARE(p.chartCount(), 4);
    QCOMPARE(p.chartKind(0), ChartPanel::ChartKind::Position);
    QCOMPARE(p.chartTitle(0), QStringLiteral("Joint angle [°]"));
    QCOMPARE(p.chartKind(1), ChartPanel::ChartKind::Velocity);
    QCOMPARE(p.chartTitle(1), QStringLiteral("Joint velocity [°/s]"));
    QCOMPARE(p.chartKind(2), ChartPanel::ChartKind::Load);
    QCOMPARE(p.chartTitle(2), QStringLiteral("Force [kN]"));
    QCOMPARE(p.chartKind(3), ChartPanel::ChartKind::Power);
    QCOMPARE(p.chartTitle(3), QStringLiteral("Power [kW]"));
    // The travel DOF (metres) is on the right axis and says so; it does not move, so it
    // starts hidden.
    const int travel = seriesOf(p, 0, QStringLiteral("travel_position_m"));
    QVERIFY(travel >= 0);
    QVERIFY(p.seriesName(0, travel).contains(QStringLiteral("right axis")));
    QVERIFY(!p.isSeriesVisible(0, travel));
    QVERIFY(p.isSeriesVisible(0, seriesOf(p, 0, QStringLiteral("boom_angle_deg"))));
    // Power: a series per actuator demand, the total, the dashed recoverables.
    QVERIFY(seriesOf(p, 3, QStringLiteral("total_demand_kW")) >= 0);
    QVERIFY(seriesOf(p, 3, QStringLiteral("boom_recoverable_kW")) >= 0);
    QVERIFY(p.isSeriesVisible(3, seriesOf(p, 3, QStringLiteral("boom_recoverable_kW"))));
    // Accelerations on demand; pressure instead of force.
    p.setAccelerationsVisible(true);
    QCOMPARE(p.chartCount(), 5);
    QVERIFY(chartOf(p, ChartPanel::ChartKind::Acceleration) >= 0);
    p.setLoadQuantity(ChartPanel::LoadQuantity::Pressure);
    const int load = chartOf(p, ChartPanel::ChartKind::Load);
    QCOMPARE(p.chartTitle(load), QStringLiteral("Pressure [bar]"));
    QVERIFY(seriesOf(p, load, QStringLiteral("boom_cyl_pressure_bar")) >= 0);
    // Same actuator, same colour in every chart (boom angle, boom force, boom demand).
    const ActuatorColours& c = p.colours();
    QCOMPARE(c.actuatorOfDof("boom"), std::string("boom"));
    QCOMPARE(c.actuatorOfDof("travel"), std::string("drive")); // the unmatched pair
    QVERIFY(c.colour("boom", p.palette()) != c.colour("arm", p.palette()));
}

void TestChartPanel::durationChangesTheExtent() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    const double end = planEnd(w.doc);
    for (int c = 0; c < p.chartCount(); ++c) {
        QCOMPARE(p.axisTimeRange(c).first, 0.0);
        QCOMPARE(p.axisTimeRange(c).second, end);
    }
    const int boom = seriesOf(p, 0, QStringLiteral("boom_angle_deg"));
    QCOMPARE(p.seriesTimeExtent(0, boom).second, end);
    // Two seconds more for the first task: every later task is appended, the plan grows.
    Task t = w.doc.task(0);
    t.duration_s = *t.duration_s + 2;
    QSignalSpy updated(&p, &ChartPanel::updated);
    w.doc.undoStack()->push(new SetTaskCommand(&w.doc, 0, t, TaskField::Duration));
    QVERIFY(w.doc.waitForComputation());
    QVERIFY(updated.count() >= 1);
    const double longer = planEnd(w.doc);
    QVERIFY(std::abs(longer - end - 2) < 0.02);
    QCOMPARE(p.seriesTimeExtent(0, boom).first, 0.0);
    QCOMPARE(p.seriesTimeExtent(0, boom).second, longer);
    for (int c = 0; c < p.chartCount(); ++c)
        QCOMPARE(p.axisTimeRange(c).second, longer);
    // Undo brings the old extent back.
    w.doc.undoStack()->undo();
    QVERIFY(w.doc.waitForComputation());
    QCOMPARE(p.seriesTimeExtent(0, boom).second, end);
    // A plan with errors has no profile: the charts stay, empty, with the zoom kept.
    p.setTimeRange(5, 10);
    t = w.doc.task(0);
    t.ramp = 0.9;
    w.doc.undoStack()->push(new SetTaskCommand(&w.doc, 0, t, TaskField::Ramp));
    QVERIFY(w.doc.waitForComputation());
    QCOMPARE(p.chartCount(), 4);
    QCOMPARE(p.seriesPointCount(0, boom), 0);
    QVERIFY(p.cursorText().contains(QStringLiteral("errors")));
    w.doc.undoStack()->undo();
    QVERIFY(w.doc.waitForComputation());
    QVERIFY(p.seriesPointCount(0, boom) > 0);
    QCOMPARE(p.axisTimeRange(0), std::make_pair(5.0, 10.0));
}

void TestChartPanel::legendTogglesSeries() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    const int arm = seriesOf(p, 0, QStringLiteral("arm_angle_deg"));
    QVERIFY(p.isSeriesVisible(0, arm));
    QVERIFY(p.seriesPointCount(0, arm) > 2);
    // A click on the legend marker (what a mouse click on it emits).
    auto* view = qobject_cast<QChartView*>(p.chartWidget(0));
    QVERIFY(view);
    QLegendMarker* marker = nullptr;
    for (QLegendMarker* m : view->chart()->legend()->markers())
        if (m->label() == p.seriesName(0, arm))
            marker = m;
    QVERIFY(marker);
    emit marker->clicked();
    QVERIFY(!p.isSeriesVisible(0, arm));
    QCOMPARE(p.seriesPointCount(0, arm), 0);
    QVERIFY(marker->isVisible()); // the entry stays, dimmed, to turn it back on
    // The other series are untouched.
    QVERIFY(p.isSeriesVisible(0, seriesOf(p, 0, QStringLiteral("boom_angle_deg"))));
    emit marker->clicked();
    QVERIFY(p.isSeriesVisible(0, arm));
    QVERIFY(p.seriesPointCount(0, arm) > 2);

    // The "Recoverable (dashed)" entry hides every dashed series of the power chart; a
    // demand entry hides that actuator's demand and its recoverable power.
    const int power = chartOf(p, ChartPanel::ChartKind::Power);
    const int boomRec = seriesOf(p, power, QStringLiteral("boom_recoverable_kW"));
    const int totalRec = seriesOf(p, power, QStringLiteral("total_recoverable_kW"));
    int toggle = -1;
    for (int i = 0; i < p.seriesCount(power); ++i)
        if (p.seriesChannel(power, i).isEmpty())
            toggle = i;
    QVERIFY(toggle >= 0);
    p.toggleSeries(power, toggle);
    QVERIFY(!p.isSeriesVisible(power, boomRec));
    QVERIFY(!p.isSeriesVisible(power, totalRec));
    p.toggleSeries(power, toggle);
    QVERIFY(p.isSeriesVisible(power, boomRec));
    p.toggleSeries(power, seriesOf(p, power, QStringLiteral("boom_demand_kW")));
    QVERIFY(!p.isSeriesVisible(power, boomRec));
    QVERIFY(p.isSeriesVisible(power, totalRec));
    // The choice survives a recomputation.
    Task t = w.doc.task(1);
    t.duration_s = *t.duration_s + 1;
    w.doc.setTask(1, t);
    QVERIFY(w.doc.waitForComputation());
    QVERIFY(!p.isSeriesVisible(power, seriesOf(p, power, QStringLiteral("boom_demand_kW"))));
}

void TestChartPanel::zoomIsLinked() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    const double end = planEnd(w.doc);
    const auto fullRange = p.axisValueRange(1);
    QSignalSpy ranges(&p, &ChartPanel::timeRangeChanged);
    // Rubber band on the velocity chart from 25 % to 50 % of its plot width.
    QWidget* view = p.chartWidget(1);
    auto* viewport = qobject_cast<QChartView*>(view)->viewport();
    const QRectF plot = p.plotArea(1);
    const QPoint a(static_cast<int>(plot.left() + 0.25 * plot.width()),
                   static_cast<int>(plot.top() + 0.3 * plot.height()));
    const QPoint b(static_cast<int>(plot.left() + 0.5 * plot.width()),
                   static_cast<int>(plot.top() + 0.7 * plot.height()));
    QTest::mousePress(viewport, Qt::LeftButton, {}, a);
    QTest::mouseMove(viewport, a + QPoint(10, 5));
    QTest::mouseMove(viewport, b);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, b);
    QCOMPARE(ranges.count(), 1);
    QVERIFY(p.isZoomed());
    const auto [t0, t1] = p.axisTimeRange(1);
    const double px = end / plot.width(); // one pixel in seconds
    QVERIFY2(std::abs(t0 - 0.25 * end) < 2 * px, qPrintable(QString::number(t0)));
    QVERIFY2(std::abs(t1 - 0.5 * end) < 2 * px, qPrintable(QString::number(t1)));
    for (int c = 0; c < p.chartCount(); ++c) {
        QCOMPARE(p.axisTimeRange(c).first, t0);
        QCOMPARE(p.axisTimeRange(c).second, t1);
    }
    // The series are cut to the window (plus one sample each side).
    const int boom = seriesOf(p, 0, QStringLiteral("boom_angle_deg"));
    QVERIFY(p.seriesTimeExtent(0, boom).first >= t0 - 0.011);
    QVERIFY(p.seriesTimeExtent(0, boom).second <= t1 + 0.011);

    // Wheel on the power chart: zooms in about the mouse, again in every chart.
    QWidget* powerView = qobject_cast<QChartView*>(p.chartWidget(3))->viewport();
    const QRectF pp = p.plotArea(3);
    const QPointF at(pp.center());
    QWheelEvent wheel(at, powerView->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(powerView, &wheel);
    const auto [w0, w1] = p.axisTimeRange(3);
    QVERIFY(w1 - w0 < 0.7 * (t1 - t0));
    for (int c = 0; c < p.chartCount(); ++c)
        QCOMPARE(p.axisTimeRange(c), std::make_pair(w0, w1));

    // Pan with the middle button: the window moves, its length stays.
    QTest::mousePress(viewport, Qt::MiddleButton, {}, a);
    QTest::mouseMove(viewport, a + QPoint(40, 0));
    QTest::mouseRelease(viewport, Qt::MiddleButton, {}, a + QPoint(40, 0));
    const auto [m0, m1] = p.axisTimeRange(0);
    QVERIFY(m0 < w0);
    QVERIFY(std::abs((m1 - m0) - (w1 - w0)) < 1e-9);

    // Without horizontal-only zoom the band also sets the value axis of its chart.
    p.setHorizontalZoomOnly(false);
    const auto before = p.axisValueRange(1);
    QTest::mousePress(viewport, Qt::LeftButton, {}, a);
    QTest::mouseMove(viewport, a + QPoint(10, 5));
    QTest::mouseMove(viewport, b);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, b);
    const auto after = p.axisValueRange(1);
    QVERIFY(after.second - after.first < 0.6 * (before.second - before.first));

    // Reset (the action, Ctrl+0): the whole plan everywhere, value axes fitted again.
    p.resetZoomAction()->trigger();
    QVERIFY(!p.isZoomed());
    for (int c = 0; c < p.chartCount(); ++c)
        QCOMPARE(p.axisTimeRange(c), std::make_pair(0.0, end));
    QCOMPARE(p.axisValueRange(1), fullRange);
}

void TestChartPanel::decimatedForThePlotWidth() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    const int boom = seriesOf(p, 0, QStringLiteral("boom_angle_deg"));
    const Profile& prof = w.doc.computation()->profile;
    // 3 111 samples on ~850 pixels: min/max per column, at most 2 per pixel (+ the ends).
    const int width = static_cast<int>(p.plotArea(0).width());
    QVERIFY(static_cast<std::size_t>(width) * 2 < prof.size);
    QVERIFY(p.seriesPointCount(0, boom) <= 2 * width + 2);
    QVERIFY(p.seriesPointCount(0, boom) > width / 2);
    // Zoomed to two seconds the chart shows every sample of the window; between samples,
    // one more on each side so the line reaches the edges.
    p.setTimeRange(10, 12);
    QCOMPARE(p.seriesPointCount(0, boom), 201);
    p.setTimeRange(10.005, 11.995);
    QCOMPARE(p.seriesPointCount(0, boom), 201);
    QCOMPARE(p.seriesTimeExtent(0, boom), std::make_pair(10.0, 12.0));
    // The peak of the total demand is drawn at full height at any zoom.
    p.resetZoom();
    const int power = chartOf(p, ChartPanel::ChartKind::Power);
    const auto range = p.axisValueRange(power);
    QVERIFY(range.second >= w.doc.computation()->summary.peak_total_demand.value / 1e3);
}

void TestChartPanel::cursorsAndEnergy() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    QSignalSpy moved(&p, &ChartPanel::cursorTimeChanged);
    p.setCursorTime(5);
    QCOMPARE(moved.count(), 1);
    QCOMPARE(p.cursorTime(), 5.0);
    QVERIFY(p.intervalEnergies().empty());
    // From 0 to the end: the energy of the whole plan, per actuator and in total.
    p.setCursorTime(0);
    p.setSecondCursorTime(planEnd(w.doc));
    const auto e = p.intervalEnergies();
    const Summary& s = w.doc.computation()->summary;
    QCOMPARE(e.size(), s.actuators.size() + 1);
    QCOMPARE(e.back().first, QStringLiteral("Total"));
    QVERIFY(std::abs(e.back().second - s.energy_demand_J) < 1e-6 * s.energy_demand_J);
    for (std::size_t a = 0; a < s.actuators.size(); ++a)
        QVERIFY(std::abs(e[a].second - s.actuators[a].energy_demand_J) <=
                1e-6 * std::abs(s.actuators[a].energy_demand_J) + 1e-6);
    const QString text = p.cursorText();
    QVERIFY2(text.contains(QStringLiteral("Δt")) && text.contains(QStringLiteral("kJ")),
             qPrintable(text));
    // Shift+click sets the second cursor; a click moves the first.
    QWidget* viewport = qobject_cast<QChartView*>(p.chartWidget(2))->viewport();
    const QRectF plot = p.plotArea(2);
    const QPoint mid(static_cast<int>(plot.center().x()), static_cast<int>(plot.center().y()));
    QTest::mouseClick(viewport, Qt::LeftButton, Qt::ShiftModifier, mid);
    QVERIFY(std::abs(*p.secondCursorTime() - planEnd(w.doc) / 2) < planEnd(w.doc) / plot.width());
    QTest::mouseClick(viewport, Qt::LeftButton, {}, mid - QPoint(100, 0));
    QVERIFY(p.cursorTime() < *p.secondCursorTime());
    // Readout of every visible series with its unit.
    const QStringList r = p.readout(0, 5);
    QVERIFY(!r.isEmpty());
    for (const QString& line : r)
        QVERIFY2(line.contains(QStringLiteral("°")), qPrintable(line));
    p.clearSecondCursorAction()->trigger();
    QVERIFY(!p.secondCursorTime());
    // The hover cursor follows the mouse.
    QSignalSpy hover(&p, &ChartPanel::hoverTimeChanged);
    QTest::mouseMove(viewport, mid);
    QVERIFY(hover.count() >= 1);
    QVERIFY(p.hoverTime().has_value());
}

void TestChartPanel::taskWindowsAndClicks() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    const Schedule& s = w.doc.computation()->schedule;
    const TaskInstance* rotate = nullptr;
    for (const TaskInstance& i : s.instances)
        if (i.task == 3)
            rotate = &i;
    QVERIFY(rotate);
    const double mid = 0.5 * (rotate->start_s + rotate->end_s);
    QCOMPARE(p.tasksAt(mid), QList<int>{3});
    p.setHighlightedTasks({3});
    QCOMPARE(p.highlightedTasks(), QList<int>{3});
    // The shaded window is drawn: pixels inside it differ from the same chart unshaded.
    QWidget* viewport = qobject_cast<QChartView*>(p.chartWidget(0))->viewport();
    const QRectF plot = p.plotArea(0);
    const int x = static_cast<int>(plot.left() + mid / planEnd(w.doc) * plot.width());
    const QImage shaded = viewport->grab().toImage();
    p.setHighlightedTasks({});
    const QImage plain = viewport->grab().toImage();
    const int y = static_cast<int>(plot.top() + 4);
    QVERIFY(shaded.pixel(x * shaded.width() / viewport->width(), y) !=
            plain.pixel(x * plain.width() / viewport->width(), y));
    // A click at that time selects the task.
    QSignalSpy clicked(&p, &ChartPanel::tasksClicked);
    QTest::mouseClick(viewport, Qt::LeftButton, {}, QPoint(x, static_cast<int>(plot.center().y())));
    QCOMPARE(clicked.count(), 1);
    QCOMPARE(clicked.front().front().value<QList<int>>(), QList<int>{3});
    // A repeated plan: every cycle's copy is a window of its own.
    Plan plan = w.doc.plan();
    plan.cycle_repeats = 3;
    w.doc.reset(plan, {});
    QVERIFY(w.doc.waitForComputation());
    const double cycle = w.doc.computation()->schedule.cycle_time_s;
    QCOMPARE(p.tasksAt(mid + cycle), QList<int>{3});
    QCOMPARE(p.tasksAt(mid + 2 * cycle), QList<int>{3});
}

void TestChartPanel::exportImages() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    QTemporaryDir dir;
    QString error;
    const QString png = dir.filePath(QStringLiteral("charts.png"));
    QVERIFY2(p.exportImage(png, QSize(1400, 1100), error), qPrintable(error));
    QImage image(png);
    QCOMPARE(image.size(), QSize(1400, 1100));
    QVERIFY(QFileInfo(png).size() > 10000);
    // The export lays the charts out for the image and puts them back afterwards.
    QCOMPARE(p.axisTimeRange(0).second, planEnd(w.doc));
    QVERIFY(p.plotArea(0).width() < 1000);
    const QString svg = dir.filePath(QStringLiteral("charts.svg"));
    QVERIFY2(p.exportImage(svg, QSize(1200, 900), error), qPrintable(error));
    QVERIFY(QFileInfo(svg).size() > 10000);
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&f);
    int elements = 0;
    bool root = false;
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement) {
            root = root || xml.name() == QStringLiteral("svg");
            ++elements;
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(root);
    QVERIFY(elements > 50);
    QSvgRenderer renderer(svg);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.viewBox(), QRect(0, 0, 1200, 900));
    QVERIFY(
        !p.exportImage(dir.filePath(QStringLiteral("no/such/dir/x.png")), QSize(800, 600), error));
}

void TestChartPanel::powertrainCharts() {
    // Without a powertrain: no powertrain charts.
    {
        Window w("material_handler_cycle");
        QCOMPARE(chartOf(w.panel, ChartPanel::ChartKind::Powertrain), -1);
    }
    PlanDocument doc(test::presets());
    QVERIFY(loadWithPowertrain(doc, kLsThenEh));
    ChartPanel p(&doc);
    p.resize(1000, 1100);
    p.show();
    QVERIFY(QTest::qWaitForWindowExposed(&p));
    // After the four actuator-level charts: the first variant's pump, prime mover and fuel.
    QCOMPARE(p.chartCount(), 7);
    QCOMPARE(chartOf(p, ChartPanel::ChartKind::Powertrain), 4);
    QCOMPARE(p.chartTitle(4), QStringLiteral("Pump pressure [bar] · variant ls"));
    QCOMPARE(p.chartTitle(5), QStringLiteral("Power [kW] · variant ls"));
    QCOMPARE(p.chartTitle(6), QStringLiteral("Fuel [l/h] · variant ls"));
    const int pressure = seriesOf(p, 4, QStringLiteral("pump_pressure_bar"));
    const int flow = seriesOf(p, 4, QStringLiteral("pump_flow_l_min"));
    QVERIFY(pressure >= 0 && flow >= 0);
    QVERIFY(p.isSeriesVisible(4, pressure));
    QVERIFY(p.seriesPointCount(4, pressure) > 2);
    QVERIFY(seriesOf(p, 5, QStringLiteral("prime_mover_kW")) >= 0);
    QVERIFY(seriesOf(p, 6, QStringLiteral("fuel_l_h")) >= 0);
    // The readout in display units: the pump pressure at 10 s, from the profile in Pa.
    const Profile& prof = doc.computation()->profile;
    const int column = prof.find("pump_pressure_bar");
    QVERIFY(column >= 0);
    const auto k = static_cast<Eigen::Index>(std::lround(10.0 / prof.dt));
    const double bar = prof.columns[static_cast<std::size_t>(column)][k] / 1e5;
    QVERIFY(bar > 25); // the boom is lifting: above the standby pressure
    QVERIFY(p.readout(4, 10.0).contains(
        QStringLiteral("Pump pressure: %1").arg(formatQuantity(bar, QStringLiteral("bar"), 4))));
    // The same time axis as the others; legend entries toggle.
    p.setTimeRange(5, 10);
    QCOMPARE(p.axisTimeRange(4), std::make_pair(5.0, 10.0));
    QCOMPARE(p.axisTimeRange(6), p.axisTimeRange(0));
    p.toggleSeries(4, flow);
    QVERIFY(!p.isSeriesVisible(4, flow));
    p.toggleSeries(4, flow);
    p.resetZoom();

    // docs/screenshots/powertrain-charts.png: the charts with the LS-diesel variant first
    // (left) and with the battery-EH one first (right).
    QString error;
    QTemporaryDir dir;
    const QString left = dir.filePath(QStringLiteral("ls.png"));
    QVERIFY2(p.exportImage(left, QSize(820, 1180), error), qPrintable(error));
    PlanDocument other(test::presets());
    QVERIFY(loadWithPowertrain(other, kEhThenLs));
    ChartPanel q(&other);
    q.resize(820, 1180);
    q.show();
    QVERIFY(QTest::qWaitForWindowExposed(&q));
    // The battery machine has no pump: prime mover with the battery, then the state of charge.
    QCOMPARE(q.chartCount(), 6);
    QCOMPARE(q.chartTitle(4), QStringLiteral("Power [kW] · variant eh"));
    QVERIFY(seriesOf(q, 4, QStringLiteral("battery_kW")) >= 0);
    QCOMPARE(q.chartTitle(5), QStringLiteral("State of charge [%] · variant eh"));
    const QString right = dir.filePath(QStringLiteral("eh.png"));
    QVERIFY2(q.exportImage(right, QSize(820, 1180), error), qPrintable(error));
    QImage both(QSize(1640, 1180), QImage::Format_ARGB32);
    both.fill(Qt::white);
    QPainter painter(&both);
    painter.drawImage(0, 0, QImage(left));
    painter.drawImage(820, 0, QImage(right));
    painter.end();
    const QString shots = QStringLiteral(LPG_BINARY_DIR "/screenshots");
    QDir().mkpath(shots);
    QVERIFY(both.save(shots + QStringLiteral("/powertrain-charts.png")));
}

void TestChartPanel::visibleRangeCsv() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    p.setTimeRange(5, 6);
    const QStringList lines = csvLines(p.visibleRangeCsv(false));
    QCOMPARE(lines.size(), 1 + 101); // header + 5.00 … 6.00 s
    const QStringList header = lines[0].split(QLatin1Char(','));
    QCOMPARE(header[0], QStringLiteral("time_s"));
    QCOMPARE(header[1], QStringLiteral("active_tasks"));
    QVERIFY(header.contains(QStringLiteral("boom_angle_deg")));
    QVERIFY(header.contains(QStringLiteral("total_demand_kW")));
    QVERIFY(!header.contains(QStringLiteral("travel_position_m"))); // hidden: not visible
    QVERIFY(lines[1].startsWith(QStringLiteral("5,")));
    QVERIFY(lines.back().startsWith(QStringLiteral("6,")));
    // Every field equals the full CSV export of the same sample and column.
    QTemporaryDir dir;
    std::string error;
    const std::string path = dir.filePath(QStringLiteral("full.csv")).toStdString();
    QVERIFY(io::writeProfileCsv(w.doc.computation()->profile, path, {}, error));
    QFile f(QString::fromStdString(path));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList full = csvLines(QString::fromUtf8(f.readAll()));
    const QStringList fullHeader = full[0].split(QLatin1Char(','));
    for (int row = 1; row < lines.size(); ++row) {
        const QStringList fields = lines[row].split(QLatin1Char(','));
        const QStringList ref = full[500 + row].split(QLatin1Char(','));
        QCOMPARE(fields.size(), header.size());
        for (int c = 0; c < header.size(); ++c)
            QCOMPARE(fields[c], ref[fullHeader.indexOf(header[c])]);
    }
    // German format: semicolons and decimal commas.
    const QStringList de = csvLines(p.visibleRangeCsv(true));
    QVERIFY(de[0].startsWith(QStringLiteral("time_s;active_tasks;")));
    QVERIFY(de[2].startsWith(QStringLiteral("5,01;")));
}

void TestChartPanel::everyExample_data() {
    QTest::addColumn<QString>("example");
    for (const std::string& path : io::examplePlanPaths())
        QTest::newRow(QFileInfo(QString::fromStdString(path)).fileName().toLatin1().constData())
            << QFileInfo(QString::fromStdString(path)).fileName().section(QLatin1Char('.'), 0, 0);
}

// Whatever machine the plan runs on (none is named here), the charts come from its channel
// layout: at most two units per chart (the second on the right axis, saying so), a colour per
// actuator shared by its series, and every chart exports.
void TestChartPanel::everyExample() {
    QFETCH(QString, example);
    Window w(example.toLatin1().constData());
    ChartPanel& p = w.panel;
    QVERIFY(p.chartCount() >= 3);
    QVERIFY(chartOf(p, ChartPanel::ChartKind::Position) >= 0);
    QVERIFY(chartOf(p, ChartPanel::ChartKind::Power) >= 0);
    const Profile& prof = w.doc.computation()->profile;
    for (int c = 0; c < p.chartCount(); ++c) {
        QVERIFY(p.seriesCount(c) > 0);
        QVERIFY(!p.chartTitle(c).isEmpty());
        QSet<QString> units;
        bool anyVisible = false;
        for (int i = 0; i < p.seriesCount(c); ++i) {
            const QString channel = p.seriesChannel(c, i);
            if (channel.isEmpty())
                continue;
            const ChannelSpec& spec =
                prof.layout.specs[static_cast<std::size_t>(prof.find(channel.toStdString()))];
            units.insert(QString::fromStdString(spec.unit));
            anyVisible = anyVisible || p.isSeriesVisible(c, i);
        }
        QVERIFY2(units.size() <= 2, qPrintable(p.chartTitle(c)));
        if (units.size() == 2) {
            int right = 0;
            for (int i = 0; i < p.seriesCount(c); ++i)
                right += p.seriesName(c, i).contains(QStringLiteral("right axis"));
            QVERIFY(right > 0);
        }
        // A chart of a plan that moves something shows something.
        if (p.chartKind(c) != ChartPanel::ChartKind::Load)
            QVERIFY2(anyVisible, qPrintable(p.chartTitle(c)));
    }
    // Distinct colours for the machine's actuators (up to the palette's size).
    const ActuatorColours& colours = p.colours();
    QSet<QRgb> seen;
    for (const std::string& key : colours.keys())
        seen.insert(colours.colour(key, p.palette()).rgb());
    QCOMPARE(static_cast<std::size_t>(seen.size()),
             std::min(colours.keys().size(), ActuatorColours::seriesColours().size()));
    QTemporaryDir dir;
    QString error;
    QVERIFY2(p.exportImage(dir.filePath(QStringLiteral("x.png")), QSize(900, 700), error),
             qPrintable(error));
}

// A palette change (the desktop switching to dark) recolours the charts at once.
void TestChartPanel::followsThePalette() {
    Window w("material_handler_cycle");
    ChartPanel& p = w.panel;
    auto background = [&] {
        QWidget* viewport = qobject_cast<QChartView*>(p.chartWidget(0))->viewport();
        const QImage image = viewport->grab().toImage();
        const QPointF at = p.plotArea(0).topLeft() + QPointF(2, 2);
        return QColor(image.pixel((at * image.devicePixelRatio()).toPoint()));
    };
    QVERIFY(background().lightness() > 200);
    const QPalette light = QApplication::palette();
    QPalette dark = light;
    dark.setColor(QPalette::Window, QColor(0x2b, 0x2d, 0x30));
    dark.setColor(QPalette::Base, QColor(0x1f, 0x20, 0x22));
    dark.setColor(QPalette::WindowText, QColor(0xe8, 0xe8, 0xe8));
    dark.setColor(QPalette::Text, QColor(0xe8, 0xe8, 0xe8));
    QApplication::setPalette(dark);
    QCoreApplication::processEvents();
    QVERIFY(background().lightness() < 60);
    QApplication::setPalette(light);
    QCoreApplication::processEvents();
    QVERIFY(background().lightness() > 200);
}

void TestChartPanel::editToRedraw_data() {
    QTest::addColumn<int>("cycles");
    QTest::addColumn<bool>("duration"); // edit a duration (the plan length changes) or a speed
    QTest::newRow("one cycle (31 s), speed") << 1 << false;
    QTest::newRow("one cycle (31 s), duration") << 1 << true;
    QTest::newRow("1-hour plan (116 cycles), speed") << 116 << false;
    QTest::newRow("1-hour plan (116 cycles), duration") << 116 << true;
}

// Edit → recomputation on the worker → chart update → painted, timed with QElapsedTimer from
// the edit (the setTask of an undo command) to the end of the event loop's paint of every chart.
void TestChartPanel::editToRedraw() {
    QFETCH(int, cycles);
    QFETCH(bool, duration);
    Window w("material_handler_cycle", QSize(1100, 800));
    Plan plan = w.doc.plan();
    plan.cycle_repeats = cycles;
    w.doc.reset(plan, {});
    QVERIFY(w.doc.waitForComputation());
    ChartPanel& p = w.panel;
    const std::size_t samples = w.doc.computation()->profile.size;
    std::vector<double> total, compute, charts, paint;
    for (int i = 0; i < 21; ++i) {
        Task t = w.doc.task(2);
        if (duration)
            t.duration_s = *t.duration_s + (i % 2 ? -0.1 : 0.1);
        else
            t.velocity_max = *t.velocity_max + (i % 2 ? -0.5 : 0.5);
        QElapsedTimer clock;
        double arrivedMs = -1, updatedMs = -1, paintedMs = -1;
        int paintedCharts = 0;
        // Connected after the panel: runs once the charts have their data.
        auto c1 = connect(&w.doc, &PlanDocument::computationChanged, &p, [&] {
            updatedMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
            arrivedMs = updatedMs - p.lastUpdateMs();
            paintedCharts = 0;
        });
        // The event loop paints every chart once after the update.
        QEventLoop loop; // a real event loop: it wakes at once (QTest::qWait polls every 10 ms)
        auto c2 = connect(&p, &ChartPanel::painted, &p, [&] {
            if (updatedMs >= 0 && ++paintedCharts == p.chartCount()) {
                paintedMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
                loop.quit();
            }
        });
        QTimer::singleShot(20000, &loop, &QEventLoop::quit);
        clock.start();
        w.doc.undoStack()->push(new SetTaskCommand(
            &w.doc, 2, t, duration ? TaskField::Duration : TaskField::VelocityMax));
        loop.exec();
        QVERIFY(paintedMs >= 0);
        disconnect(c1);
        disconnect(c2);
        if (i > 0) { // the first edit warms the caches
            total.push_back(paintedMs);
            compute.push_back(arrivedMs);
            charts.push_back(updatedMs - arrivedMs);
            paint.push_back(paintedMs - updatedMs);
        }
    }
    for (auto* v : {&total, &compute, &charts, &paint})
        std::sort(v->begin(), v->end());
    const auto median = [](const std::vector<double>& v) { return v[v.size() / 2]; };
    qInfo("edit-to-redraw (%s edits), %d cycle(s), %zu samples: median %.1f ms (min %.1f, max "
          "%.1f) = "
          "edit to result on the GUI thread %.1f + chart update %.1f + repaint %.1f (medians)",
          duration ? "duration" : "speed", cycles, samples, median(total), total.front(),
          total.back(), median(compute), median(charts), median(paint));

    // The target is 50 ms; the bound here only catches gross regressions on a busy machine.
    QVERIFY(median(total) < 1000);
}

QTEST_MAIN(TestChartPanel)
#include "test_chartpanel.moc"
