// The chart layout (ui/charts/chartlayout.h, seriesvisibility.h, chartdata.h), without a chart on
// screen: which series go in which chart for a hand-made channel layout (split by unit, the second
// unit on the right axis, the power chart's totals and dashed recoverables), the legend choices,
// the axis ranges and 1-2-5 ticks, the pens, the decimated points and the chart geometry. Every
// expected value is worked out by hand from the rules in the headers.

#include "actuatorcolours.h"
#include "charts/chartdata.h"
#include "charts/chartlayout.h"
#include "charts/seriesvisibility.h"

#include "profile/profile.h"
#include "profile/summary.h"

#include <QFontMetrics>
#include <QGuiApplication>
#include <QtTest>

#include <cmath>
#include <numbers>

using namespace lpg;
using namespace lpg::ui;

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

ChannelSpec spec(const char* name, const char* label, const char* unit, double scale,
                 ChannelRole role, const char* actuator = "", const char* dof = "") {
    return {name, label, unit, scale, role, actuator, dof, {}};
}

//! Four DOFs in three units (two angles, a travel in metres, a PTO speed in rpm), the boom's
//! rate and acceleration, a cylinder force, two demands, a recoverable power and the totals.
ChannelLayout handLayout() {
    ChannelLayout l;
    l.specs = {
        spec("time_s", "Time", "s", 1, ChannelRole::Time),                                // 0
        spec("boom_angle_deg", "Boom", "deg", kDeg, ChannelRole::Position, "", "boom"),   // 1
        spec("arm_angle_deg", "Arm", "deg", kDeg, ChannelRole::Position, "", "arm"),      // 2
        spec("travel_position_m", "Travel", "m", 1, ChannelRole::Position, "", "travel"), // 3
        spec("pto_speed_rpm", "PTO", "rpm", 1, ChannelRole::Position, "", "pto"),         // 4
        spec("boom_rate_deg_s", "Boom rate", "deg/s", kDeg, ChannelRole::Velocity, "",
             "boom"), // 5
        spec("boom_accel_deg_s2", "Boom acceleration", "deg/s²", kDeg, ChannelRole::Acceleration,
             "", "boom"),                                             // 6
        spec("payload_kg", "Payload", "kg", 1, ChannelRole::Payload), // 7
        spec("boom_cyl_force_kN", "Boom cylinder force", "kN", 1e-3, ChannelRole::Force,
             "boom"),                                                                   // 8
        spec("boom_demand_kW", "Boom demand", "kW", 1e-3, ChannelRole::Demand, "boom"), // 9
        spec("arm_demand_kW", "Arm demand", "kW", 1e-3, ChannelRole::Demand, "arm"),    // 10
        spec("boom_recoverable_kW", "Boom recoverable", "kW", 1e-3, ChannelRole::Recoverable,
             "boom"),                                                                  // 11
        spec("total_demand_kW", "Total demand", "kW", 1e-3, ChannelRole::TotalDemand), // 12
        spec("total_recoverable_kW", "Total recoverable", "kW", 1e-3,
             ChannelRole::TotalRecoverable), // 13
    };
    l.payload = 7;
    l.first_machine = 8;
    l.machine_count = 4;
    l.demands = {9, 10};
    l.recoverables = {11};
    l.total_demand = 12;
    l.total_recoverable = 13;
    return l;
}

std::vector<ChartDef> handCharts(bool accelerations = false,
                                 LoadQuantity load = LoadQuantity::Force) {
    const ChannelLayout l = handLayout();
    return ChartLayout::charts(l, Summary(), nullptr, ActuatorColours(l), load, accelerations);
}

QStringList names(const ChartDef& c) {
    QStringList out;
    for (const SeriesDef& s : c.series)
        out << s.name;
    return out;
}

std::vector<std::size_t> channels(const ChartDef& c) {
    std::vector<std::size_t> out;
    for (const SeriesDef& s : c.series)
        out.push_back(s.channel);
    return out;
}

//! Five samples 0.25 s apart with the boom angle 0, 30, 45, 60, 90° (in rad).
Profile handProfile() {
    Profile p;
    p.dt = 0.25;
    p.size = 5;
    p.layout.specs = {spec("time_s", "Time", "s", 1, ChannelRole::Time),
                      spec("boom_angle_deg", "Boom", "deg", kDeg, ChannelRole::Position)};
    Eigen::ArrayXd time(5), boom(5);
    time << 0, 0.25, 0.5, 0.75, 1;
    boom << 0, 30 / kDeg, 45 / kDeg, 60 / kDeg, 90 / kDeg;
    p.columns = {time, boom};
    return p;
}

} // namespace

class TestChartLayout : public QObject {
    Q_OBJECT

private slots:
    void chartsSplitByUnit();
    void powerChart();
    void accelerationsAndLoad();
    void signature();
    void powertrainCharts();
    void powertrainChartsPerDrive();
    void constantSeries();
    void visibility();
    void niceStep_data();
    void niceStep();
    void tickFormat_data();
    void tickFormat();
    void fitValues_data();
    void fitValues();
    void bandValues();
    void ranges();
    void dense();
    void pens();
    void decimatedPoints();
    void geometry();
};

void TestChartLayout::chartsSplitByUnit() {
    const auto charts = handCharts();
    // Positions (° left, m right), positions in rpm, velocities, forces, power.
    QCOMPARE(charts.size(), std::size_t(5));
    const ChartDef& pos = charts[0];
    QCOMPARE(pos.kind, ChartKind::Position);
    QCOMPARE(names(pos), (QStringList{QStringLiteral("Boom"), QStringLiteral("Arm"),
                                      QStringLiteral("Travel (right axis, m)")}));
    QCOMPARE(channels(pos), (std::vector<std::size_t>{1, 2, 3}));
    QCOMPARE(pos.series[0].axis, 0);
    QCOMPARE(pos.series[2].axis, 1);
    QCOMPARE(pos.units[0], QStringLiteral("°"));
    QCOMPARE(pos.units[1], QStringLiteral("m"));
    QCOMPARE(pos.titles[0], QStringLiteral("Joint angle [°]"));
    QCOMPARE(pos.titles[1], QStringLiteral("Position [m]"));
    QCOMPARE(pos.series[0].key, std::string("0/boom_angle_deg"));
    QCOMPARE(pos.series[0].scale, kDeg);
    QCOMPARE(pos.series[0].colourKey, std::string("boom"));
    // A third unit: a chart of its own.
    const ChartDef& rpm = charts[1];
    QCOMPARE(rpm.kind, ChartKind::Position);
    QCOMPARE(names(rpm), QStringList{QStringLiteral("PTO")});
    QCOMPARE(rpm.titles[0], QStringLiteral("Speed [rpm]"));
    QVERIFY(rpm.units[1].isEmpty());
    QVERIFY(rpm.titles[1].isEmpty());
    // The velocity is named after its DOF's position channel.
    QCOMPARE(charts[2].kind, ChartKind::Velocity);
    QCOMPARE(names(charts[2]), QStringList{QStringLiteral("Boom")});
    QCOMPARE(charts[2].titles[0], QStringLiteral("Joint velocity [°/s]"));
    QCOMPARE(charts[2].series[0].key, std::string("1/boom_rate_deg_s"));
    QCOMPARE(charts[3].kind, ChartKind::Load);
    QCOMPARE(names(charts[3]), QStringList{QStringLiteral("Boom cylinder force")});
    QCOMPARE(charts[3].titles[0], QStringLiteral("Force [kN]"));
    QCOMPARE(charts[3].series[0].colourKey, std::string("boom"));
}

void TestChartLayout::powerChart() {
    const ChartDef power = handCharts().back();
    QCOMPARE(power.kind, ChartKind::Power);
    QCOMPARE(power.titles[0], QStringLiteral("Power [kW]"));
    // Without a summary the actuators go by their ids.
    QCOMPARE(names(power),
             (QStringList{QStringLiteral("boom"), QStringLiteral("arm"), QStringLiteral("Total"),
                          QStringLiteral("Recoverable"), QStringLiteral("boom recoverable"),
                          QStringLiteral("Total recoverable")}));
    QCOMPARE(channels(power), (std::vector<std::size_t>{9, 10, 12, kNoChannel, 11, 13}));
    for (const SeriesDef& s : power.series)
        QCOMPARE(s.axis, 0);
    // The totals neutral; the recoverables dashed, without legend entries of their own,
    // following their demand and the "Recoverable" entry.
    QVERIFY(!power.series[0].total);
    QVERIFY(power.series[2].total);
    const SeriesDef& toggle = power.series[3];
    QVERIFY(toggle.total && toggle.dashed && toggle.legend);
    QCOMPARE(toggle.key, std::string("4/recoverable"));
    QCOMPARE(toggle.unit, QStringLiteral("kW"));
    const SeriesDef& boomRec = power.series[4];
    QVERIFY(boomRec.dashed && !boomRec.legend && !boomRec.total);
    QCOMPARE(boomRec.follows, 0);
    QCOMPARE(boomRec.group, 3);
    QCOMPARE(boomRec.colourKey, std::string("boom"));
    const SeriesDef& totalRec = power.series[5];
    QVERIFY(totalRec.dashed && !totalRec.legend && totalRec.total);
    QCOMPARE(totalRec.follows, 2);
    QCOMPARE(totalRec.group, 3);
    // With an actuator summary the demands carry the actuators' labels.
    Summary summary;
    summary.actuators.push_back({});
    summary.actuators.back().id = "boom";
    summary.actuators.back().label = "Boom";
    const ChannelLayout l = handLayout();
    const ChartDef labelled =
        ChartLayout::charts(l, summary, nullptr, ActuatorColours(l), LoadQuantity::Force, false)
            .back();
    QCOMPARE(labelled.series[0].name, QStringLiteral("Boom"));
    QCOMPARE(labelled.series[1].name, QStringLiteral("arm"));
    QCOMPARE(labelled.series[4].name, QStringLiteral("Boom recoverable"));
}

void TestChartLayout::accelerationsAndLoad() {
    const auto charts = handCharts(true);
    QCOMPARE(charts.size(), std::size_t(6));
    QCOMPARE(charts[3].kind, ChartKind::Acceleration);
    QCOMPARE(charts[3].titles[0], QStringLiteral("Acceleration [°/s²]"));
    // The layout has forces only: no pressure chart; the panel falls back to forces.
    const auto pressure = handCharts(false, LoadQuantity::Pressure);
    QCOMPARE(pressure.size(), std::size_t(4));
    for (const ChartDef& c : pressure)
        QVERIFY(c.kind != ChartKind::Load);
    const ChannelLayout l = handLayout();
    QVERIFY(ChartLayout::hasLoad(l, LoadQuantity::Force));
    QVERIFY(!ChartLayout::hasLoad(l, LoadQuantity::Torque));
    QCOMPARE(ChartLayout::availableLoad(l, LoadQuantity::Pressure), LoadQuantity::Force);
    QCOMPARE(ChartLayout::availableLoad(l, LoadQuantity::Force), LoadQuantity::Force);
    QCOMPARE(ChartLayout::loadRole(LoadQuantity::Torque), ChannelRole::Torque);
    QCOMPARE(ChartLayout::availableLoad(ChannelLayout(), LoadQuantity::Torque),
             LoadQuantity::Torque);
}

void TestChartLayout::signature() {
    ChannelLayout l;
    l.specs = {spec("time_s", "Time", "s", 1, ChannelRole::Time),
               spec("x_m", "X", "m", 1, ChannelRole::Position)};
    Summary s;
    s.actuators.push_back({});
    s.actuators.back().label = "Drive";
    QCOMPARE(ChartLayout::signature(&l, &s, LoadQuantity::Pressure, true),
             std::string("1a|time_s|x_m|Drive"));
    QCOMPARE(ChartLayout::signature(nullptr, nullptr, LoadQuantity::Torque, false),
             std::string("2-"));
    // The powertrain charts name the first variant: another one means new charts.
    QCOMPARE(ChartLayout::signature(&l, &s, LoadQuantity::Pressure, true, "eh"),
             std::string("1a|time_s|x_m|Drive|variant eh"));
}

void TestChartLayout::powertrainCharts() {
    // The hand layout and the §3.1 channels of a fuel-cell EH variant (no pump of its own;
    // the pump channels here stand for a valve supply's), in their SI scales.
    ChannelLayout l = handLayout();
    auto other = [](const char* name, const char* unit, double scale) {
        return spec(name, name, unit, scale, ChannelRole::Other);
    };
    l.specs.push_back(other("pump_pressure_bar", "bar", 1e-5));  // 14
    l.specs.push_back(other("pump_flow_l_min", "l/min", 60000)); // 15
    l.specs.push_back(other("pump_shaft_kW", "kW", 1e-3));       // 16, not charted
    l.specs.push_back(other("aux_kW", "kW", 1e-3));              // 17, not charted
    l.specs.push_back(other("prime_mover_kW", "kW", 1e-3));      // 18
    l.specs.push_back(other("battery_kW", "kW", 1e-3));          // 19
    l.specs.push_back(other("battery_soc_pct", "%", 100));       // 20
    l.specs.push_back(other("fc_kW", "kW", 1e-3));               // 21
    l.specs.push_back(other("h2_g_s", "g/s", 1e3));              // 22
    const auto charts = ChartLayout::charts(l, Summary(), nullptr, ActuatorColours(l),
                                            LoadQuantity::Force, false, "fc");
    // The five charts of the hand layout, then pump, prime mover and carrier.
    QCOMPARE(charts.size(), std::size_t(8));
    for (std::size_t i = 0; i < 5; ++i)
        QVERIFY(charts[i].kind != ChartKind::Powertrain);
    for (std::size_t i = 5; i < 8; ++i)
        QCOMPARE(charts[i].kind, ChartKind::Powertrain);

    const ChartDef& pump = charts[5];
    QCOMPARE(names(pump), (QStringList{QStringLiteral("Pump pressure"),
                                       QStringLiteral("Pump flow (right axis, l/min)")}));
    QCOMPARE(channels(pump), (std::vector<std::size_t>{14, 15}));
    QCOMPARE(pump.series[0].axis, 0);
    QCOMPARE(pump.series[1].axis, 1);
    QCOMPARE(pump.units[0], QStringLiteral("bar"));
    QCOMPARE(pump.units[1], QStringLiteral("l/min"));
    QCOMPARE(pump.titles[0], QStringLiteral("Pump pressure [bar] · variant fc"));
    QCOMPARE(pump.titles[1], QStringLiteral("Pump flow [l/min]"));
    QCOMPARE(pump.series[0].scale, 1e-5);    // Pa → bar
    QCOMPARE(pump.series[1].scale, 60000.0); // m³/s → l/min
    QCOMPARE(pump.series[0].key, std::string("5/pump_pressure_bar"));
    // Fixed colours of their own, distinct in a chart.
    QCOMPARE(pump.series[0].colour, 0);
    QCOMPARE(pump.series[1].colour, 1);

    // The prime mover (the neutral total), the fuel cell and the battery, all in kW.
    const ChartDef& power = charts[6];
    QCOMPARE(names(power), (QStringList{QStringLiteral("Prime mover"), QStringLiteral("Fuel cell"),
                                        QStringLiteral("Battery")}));
    QCOMPARE(channels(power), (std::vector<std::size_t>{18, 21, 19}));
    for (const SeriesDef& s : power.series) {
        QCOMPARE(s.axis, 0);
        QCOMPARE(s.unit, QStringLiteral("kW"));
    }
    QVERIFY(power.series[0].total);
    QVERIFY(!power.series[1].total && !power.series[2].total);
    QVERIFY(power.series[1].colour != power.series[2].colour);
    QCOMPARE(power.titles[0], QStringLiteral("Power [kW] · variant fc"));
    QVERIFY(power.titles[1].isEmpty());

    // Hydrogen [g/s] left, state of charge [%] right.
    const ChartDef& carrier = charts[7];
    QCOMPARE(names(carrier), (QStringList{QStringLiteral("Hydrogen"),
                                          QStringLiteral("State of charge (right axis, %)")}));
    QCOMPARE(channels(carrier), (std::vector<std::size_t>{22, 20}));
    QCOMPARE(carrier.titles[0], QStringLiteral("Hydrogen [g/s] · variant fc"));
    QCOMPARE(carrier.titles[1], QStringLiteral("State of charge [%]"));
    QCOMPARE(carrier.series[1].scale, 100.0);

    // The same charts alone; a plan of one variant ("default") names none.
    const auto alone = ChartLayout::powertrainCharts(l, "default");
    QCOMPARE(alone.size(), std::size_t(3));
    QCOMPARE(alone[0].titles[0], QStringLiteral("Pump pressure [bar]"));
    QCOMPARE(alone[2].titles[0], QStringLiteral("Hydrogen [g/s]"));
    // Without those channels, no powertrain charts.
    QVERIFY(ChartLayout::powertrainCharts(handLayout(), "fc").empty());
}

void TestChartLayout::powertrainChartsPerDrive() {
    auto other = [](const char* name, const char* unit, double scale) {
        return spec(name, name, unit, scale, ChannelRole::Other);
    };
    // Load sensing with a diesel engine: pump, prime mover, fuel [l/h].
    ChannelLayout diesel;
    diesel.specs = {spec("time_s", "Time", "s", 1, ChannelRole::Time),
                    other("pump_pressure_bar", "bar", 1e-5),
                    other("pump_flow_l_min", "l/min", 60000),
                    other("prime_mover_kW", "kW", 1e-3),
                    other("engine_speed_rpm", "rpm", 1),
                    other("fuel_g_s", "g/s", 1e3),
                    other("fuel_l_h", "l/h", 1),
                    other("co2_g_s", "g/s", 1e3)};
    const auto ls = ChartLayout::powertrainCharts(diesel, "ls");
    QCOMPARE(ls.size(), std::size_t(3));
    QCOMPARE(names(ls[1]), QStringList{QStringLiteral("Prime mover")});
    QCOMPARE(names(ls[2]), QStringList{QStringLiteral("Fuel rate")});
    QCOMPARE(channels(ls[2]), std::vector<std::size_t>{6});
    QCOMPARE(ls[2].titles[0], QStringLiteral("Fuel [l/h] · variant ls"));
    // Electro-hydraulic on a battery: no pump chart; the battery with the prime mover, the
    // state of charge alone.
    ChannelLayout battery;
    battery.specs = {spec("time_s", "Time", "s", 1, ChannelRole::Time),
                     other("eh_boom_shaft_kW", "kW", 1e-3),
                     other("prime_mover_kW", "kW", 1e-3),
                     other("bus_kW", "kW", 1e-3),
                     other("battery_kW", "kW", 1e-3),
                     other("battery_soc_pct", "%", 100),
                     other("battery_c_rate", "1/h", 1)};
    const auto eh = ChartLayout::powertrainCharts(battery, "eh");
    QCOMPARE(eh.size(), std::size_t(2));
    QCOMPARE(names(eh[0]), (QStringList{QStringLiteral("Prime mover"), QStringLiteral("Battery")}));
    QCOMPARE(channels(eh[0]), (std::vector<std::size_t>{2, 4}));
    QCOMPARE(names(eh[1]), QStringList{QStringLiteral("State of charge")});
    QCOMPARE(eh[1].titles[0], QStringLiteral("State of charge [%] · variant eh"));
}

void TestChartLayout::constantSeries() {
    Profile p;
    p.size = 3;
    Eigen::ArrayXd flat(3), moving(3);
    flat << 2, 2, 2;
    moving << 0, 1, 0;
    p.columns = {flat, moving, Eigen::ArrayXd()};
    QVERIFY(ChartLayout::isConstant(p, 0));
    QVERIFY(!ChartLayout::isConstant(p, 1));
    QVERIFY(ChartLayout::isConstant(p, 2)); // no samples
    ChartDef c;
    c.series.resize(3);
    c.series[0].channel = 0;
    c.series[1].channel = 1;
    c.series[2].channel = kNoChannel;
    QCOMPARE(ChartLayout::constantSeries(c, p), (std::vector<bool>{true, false, false}));
}

void TestChartLayout::visibility() {
    // A demand, a constant series, the "Recoverable" entry and a recoverable following both.
    ChartDef c;
    c.series.resize(4);
    c.series[0].key = "4/a";
    c.series[0].channel = 1;
    c.series[1].key = "4/b";
    c.series[1].channel = 2;
    c.series[2].key = "4/recoverable";
    c.series[3].key = "4/r";
    c.series[3].channel = 3;
    c.series[3].legend = false;
    c.series[3].follows = 0;
    c.series[3].group = 2;
    const std::vector<bool> constant = {false, true, false, false};
    SeriesVisibility v;
    QVERIFY(v.userVisible(c, constant, 0));
    QVERIFY(!v.userVisible(c, constant, 1)); // never changes: hidden by default
    QVERIFY(v.userVisible(c, constant, 2));
    QVERIFY(v.visible(c, constant, 3));
    v.toggle(c, constant, 0); // the demand off: its recoverable too
    QVERIFY(!v.visible(c, constant, 0));
    QVERIFY(!v.visible(c, constant, 3));
    QVERIFY(v.userVisible(c, constant, 3));
    v.toggle(c, constant, 0);
    QVERIFY(v.visible(c, constant, 3));
    v.toggle(c, constant, 2); // the dashed group off
    QVERIFY(!v.visible(c, constant, 2));
    QVERIFY(!v.visible(c, constant, 3));
    QVERIFY(v.visible(c, constant, 0));
    v.toggle(c, constant, 1); // the constant series on
    QVERIFY(v.visible(c, constant, 1));
    // The choices go by key: a chart rebuilt with the same series keeps them.
    const ChartDef rebuilt = c;
    QVERIFY(v.visible(rebuilt, constant, 1));
    QVERIFY(!v.visible(rebuilt, constant, 2));
    // The series that follows has no entry of its own: its choice stays the default.
    QVERIFY(!v.userVisible(c, {false, true, false, true}, 3));
}

void TestChartLayout::niceStep_data() {
    QTest::addColumn<double>("span");
    QTest::addColumn<double>("ticks");
    QTest::addColumn<double>("step");
    QTest::newRow("10 in 5") << 10.0 << 5.0 << 2.0;       // raw 2
    QTest::newRow("7 in 5") << 7.0 << 5.0 << 2.0;         // raw 1.4 → 2
    QTest::newRow("45 in 10") << 45.0 << 10.0 << 5.0;     // raw 4.5 → 5
    QTest::newRow("1000 in 4") << 1000.0 << 4.0 << 500.0; // raw 250 → 500
    QTest::newRow("0.3 in 4") << 0.3 << 4.0 << 0.1;       // raw 0.075 → 0.1
    QTest::newRow("under one tick") << 100.0 << 0.5 << 100.0;
    QTest::newRow("empty span") << 0.0 << 5.0 << 1.0;
    QTest::newRow("infinite span") << qInf() << 5.0 << 1.0;
}

void TestChartLayout::niceStep() {
    QFETCH(double, span);
    QFETCH(double, ticks);
    QFETCH(double, step);
    QCOMPARE(ChartLayout::niceStep(span, ticks), step);
}

void TestChartLayout::tickFormat_data() {
    QTest::addColumn<double>("step");
    QTest::addColumn<QString>("format");
    QTest::newRow("5") << 5.0 << QStringLiteral("%.0f");
    QTest::newRow("100") << 100.0 << QStringLiteral("%.0f");
    QTest::newRow("1") << 1.0 << QStringLiteral("%.0f");
    QTest::newRow("0.5") << 0.5 << QStringLiteral("%.1f");
    QTest::newRow("0.1") << 0.1 << QStringLiteral("%.1f");
    QTest::newRow("0.02") << 0.02 << QStringLiteral("%.2f");
    QTest::newRow("1e-8: at most 6 decimals") << 1e-8 << QStringLiteral("%.6f");
}

void TestChartLayout::tickFormat() {
    QFETCH(double, step);
    QFETCH(QString, format);
    QCOMPARE(ChartLayout::tickFormat(step), format);
}

void TestChartLayout::fitValues_data() {
    QTest::addColumn<double>("lo");
    QTest::addColumn<double>("hi");
    QTest::addColumn<double>("y0");
    QTest::addColumn<double>("y1");
    QTest::newRow("4 % room") << 0.0 << 10.0 << -0.4 << 10.4;
    QTest::newRow("negative") << -20.0 << -10.0 << -20.4 << -9.6;
    QTest::newRow("flat at 5: ±1") << 5.0 << 5.0 << 4.0 << 6.0;
    QTest::newRow("flat at 100: ±10 %") << 100.0 << 100.0 << 90.0 << 110.0;
    QTest::newRow("flat at −50") << -50.0 << -50.0 << -55.0 << -45.0;
    QTest::newRow("no data") << qInf() << -qInf() << 0.0 << 1.0;
}

void TestChartLayout::fitValues() {
    QFETCH(double, lo);
    QFETCH(double, hi);
    QFETCH(double, y0);
    QFETCH(double, y1);
    const auto [a, b] = ChartLayout::fitValues(lo, hi);
    QCOMPARE(a, y0);
    QCOMPARE(b, y1);
}

void TestChartLayout::bandValues() {
    // An axis of 0 … 100 on a plot from y = 10 to 210; a band from y = 60 to 160.
    const auto [lo, hi] = ChartLayout::bandValues(0, 100, QRectF(40, 10, 500, 200), 60, 160);
    QCOMPARE(lo, 25.0);
    QCOMPARE(hi, 75.0);
}

void TestChartLayout::ranges() {
    // 30 s on a 900 × 180 px plot, labels 10 px high (ticks ≥ 17 px apart: 10.6 of them).
    ChartLayout::DataRange data;
    data.lo[0] = 0;
    data.hi[0] = 10;
    const std::optional<std::pair<double, double>> none[2] = {};
    const ChartLayout::Ranges r =
        ChartLayout::ranges(0, 30, QSizeF(900, 180), 10, data, none, 3001);
    QCOMPARE(r.x, std::make_pair(0.0, 30.0));
    QCOMPARE(r.xStep, 5.0); // 10 ticks of 90 px: raw 3 s → 5 s
    QCOMPARE(r.y[0].first, -0.4);
    QCOMPARE(r.y[0].second, 10.4);
    QCOMPARE(r.yStep[0], 2.0);                  // 10.8 / 10.6 = 1.02 → 2
    QCOMPARE(r.y[1], std::make_pair(0.0, 1.0)); // no data on the right axis
    QCOMPARE(r.yStep[1], 0.1);                  // 1 / 10.6 = 0.094 → 0.1
    QVERIFY(!r.dense);                          // 3001 samples on 900 px
    // Set by a rubber band: kept.
    const std::optional<std::pair<double, double>> manual[2] = {std::make_pair(2.0, 4.0),
                                                                std::nullopt};
    const ChartLayout::Ranges m =
        ChartLayout::ranges(0, 30, QSizeF(900, 180), 10, data, manual, 3001);
    QCOMPARE(m.y[0], std::make_pair(2.0, 4.0));
    QCOMPARE(m.yStep[0], 0.2); // 2 / 10.6 = 0.19 → 0.2
}

void TestChartLayout::dense() {
    const ChartLayout::DataRange data;
    const std::optional<std::pair<double, double>> none[2] = {};
    // Dense above 16 samples per pixel column; a plot counts at least 50 columns.
    QVERIFY(ChartLayout::ranges(0, 1, QSizeF(900, 100), 10, data, none, 14401).dense);
    QVERIFY(!ChartLayout::ranges(0, 1, QSizeF(900, 100), 10, data, none, 14400).dense);
    QVERIFY(ChartLayout::ranges(0, 1, QSizeF(30, 100), 10, data, none, 801).dense);
    QVERIFY(!ChartLayout::ranges(0, 1, QSizeF(30, 100), 10, data, none, 800).dense);
}

void TestChartLayout::pens() {
    const QColor red(200, 30, 30);
    SeriesDef s;
    QPen p = ChartLayout::pen(s, false, red);
    QCOMPARE(p.widthF(), 1.6);
    QCOMPARE(p.style(), Qt::SolidLine);
    QCOMPARE(p.capStyle(), Qt::FlatCap);
    QCOMPARE(p.color(), red);
    QCOMPARE(ChartLayout::pen(s, true, red).widthF(), 1.0);
    s.total = true;
    QCOMPARE(ChartLayout::pen(s, false, red).widthF(), 2.4);
    QCOMPARE(ChartLayout::pen(s, true, red).widthF(), 2.0);
    s.total = false;
    s.dashed = true;
    p = ChartLayout::pen(s, false, red);
    QCOMPARE(p.style(), Qt::CustomDashLine);
    QCOMPARE(p.dashPattern(), (QList<qreal>{4, 3}));
    // Dense: a light solid band.
    p = ChartLayout::pen(s, true, red);
    QCOMPARE(p.style(), Qt::SolidLine);
    QVERIFY(std::abs(p.color().alphaF() - 0.45) < 1e-3);
    QCOMPARE(p.color().rgb(), red.rgb());
}

void TestChartLayout::decimatedPoints() {
    const Profile p = handProfile();
    QCOMPARE(ChartData::columnsFor(30), std::size_t(50));
    QCOMPARE(ChartData::columnsFor(850), std::size_t(850));
    // Five samples in 50 columns: all of them, in degrees.
    const auto all = ChartData::decimate(p, SampleRange{0, 5}, {{1, kDeg, 50}});
    QCOMPARE(all.size(), std::size_t(1));
    const QList<QPointF> expected = {{0, 0}, {0.25, 30}, {0.5, 45}, {0.75, 60}, {1, 90}};
    QCOMPARE(all[0].points.size(), expected.size());
    for (qsizetype i = 0; i < expected.size(); ++i) {
        QCOMPARE(all[0].points[i].x(), expected[i].x());
        QCOMPARE(all[0].points[i].y(), expected[i].y());
    }
    QCOMPARE(all[0].lo, 0.0);
    QCOMPARE(all[0].hi, 90.0);
    // 0.3 … 0.6 s holds sample 2; one more on each side: samples 1 … 3.
    const auto window =
        ChartData::decimate(p, sampleRange(0.3, 0.6, 0.25, 5), {{1, kDeg, 50}, {0, 1, 50}});
    QCOMPARE(window.size(), std::size_t(2));
    QCOMPARE(window[0].points.size(), qsizetype(3));
    QCOMPARE(window[0].points.front().x(), 0.25);
    QCOMPARE(window[0].points.back().x(), 0.75);
    QCOMPARE(window[0].lo, 30.0);
    QCOMPARE(window[0].hi, 60.0);
    QCOMPARE(window[1].lo, 0.25); // the time channel itself
    QCOMPARE(window[1].hi, 0.75);
    QVERIFY(ChartData::decimate(p, SampleRange{0, 5}, {}).empty());
}

void TestChartLayout::geometry() {
    QFont label = QGuiApplication::font();
    QFont title = label;
    title.setBold(true);
    const QFontMetrics fm(label);
    ChartDef a;
    a.titles[0] = QStringLiteral("Joint angle [°]");
    a.series.resize(1);
    a.series[0].name = QStringLiteral("Boom");
    ChartDef b = a;
    b.titles[0] = QStringLiteral("Power [kW]");
    b.titles[1] = QStringLiteral("Flow [l/min]");
    const QSizeF size(1000, 200);
    const auto ga = ChartLayout::geometry(a, size, false, false, label, title);
    const auto gb = ChartLayout::geometry(b, size, false, false, label, title);
    // The plots line up on the shared time axis whatever the titles.
    QCOMPARE(ga.plot.left(), gb.plot.left());
    QCOMPARE(ga.plot.right(), gb.plot.right());
    // A right axis anywhere: the same room on both sides.
    const auto right = ChartLayout::geometry(a, size, true, false, label, title);
    QCOMPARE(right.plot.left(), ga.plot.left());
    QCOMPARE(size.width() - right.plot.right(), right.plot.left());
    QVERIFY(right.plot.width() < ga.plot.width());
    // One row of legend: the plot starts 3 px below it.
    QCOMPARE(ga.legend.top(), 0.0);
    QCOMPARE(ga.legend.height(), double(fm.height() + 4 + 2));
    QCOMPARE(ga.plot.top(), ga.legend.bottom() + 3);
    QCOMPARE(ga.titleHeight, double(fm.height() + 4));
    QCOMPARE(ga.plot.bottom(), size.height() - 6);
    // The bottom chart also holds the time axis labels and title.
    const auto last = ChartLayout::geometry(a, size, false, true, label, title);
    QCOMPARE(ga.plot.height() - last.plot.height(), double(ChartLayout::timeAxisHeight(label)));
    QCOMPARE(ChartLayout::timeAxisHeight(label), 2 * fm.height() + 6);
    // Many long entries wrap the legend into more rows on a narrow chart.
    ChartDef many = a;
    many.series.assign(12, SeriesDef());
    for (SeriesDef& s : many.series)
        s.name = QStringLiteral("Boom cylinder force");
    const auto wrapped = ChartLayout::geometry(many, QSizeF(500, 300), false, false, label, title);
    QVERIFY(wrapped.legend.height() >= 3 * (fm.height() + 4) + 2);
    QCOMPARE(wrapped.plot.top(), wrapped.legend.bottom() + 3);
}

QTEST_MAIN(TestChartLayout)
#include "test_chartlayout.moc"
