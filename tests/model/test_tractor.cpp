// The agricultural tractor (machines.md §3): the spec's checks (a)–(c), the example pass
// `tractor_ploughing_pass` against the spec's expected figures (within 3 %), the plan checks
// (adhesion, rated power, task parameters), the PTO, S7 scaling and the pose drawing.
//
// Every expected number comes from machines.md §3 or is derived by hand from its equations:
//   D = F_i·(A + B·S + C·S²)·W·T, S = 3.6·|ẋ|;  F_db = D + δ·m·ẍ + m·g·sin α;  P_db = F_db·ẋ;
//   demand = P_db/(TE·η_d);  hitch P = m_impl·g·ż, F = m_impl·g·i_h;  PTO T = P_ss/ω_n·(ω/ω_n)²
//   + J·ω̇. Preset: m 8500 kg, implement 1900 kg, δ 1.10, η_d 0.96, TE(MFWD, firm) 0.77.
// (That the example file is canonical and passes the plan checks is tested with every bundled
// example in test_listing.)

#include "machinetest.h"

#include "machines/machinejson.h"
#include "machines/tractor.h"
#include "plan/planvalidator.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <numbers>
#include <set>

using namespace lpg;
using namespace lpgtest;

namespace {

//! A plan of `tasks` on `machine` (a "machine" value; the preset by default).
std::string plan(const std::string& tasks, const std::string& machine = preset("tractor_120kw")) {
    return planText(machine, {}, tasks);
}

// Field work with the preset's plough: medium texture, firm stubble (TE 0.77 with MFWD).
const char* kPloughParams =
    R"("implement": "moldboard_plough", "width": 2, "depth_cm": 25, "texture": "medium", "surface": "firm")";

std::string ploughTask(const std::string& motion, const std::string& extra = {}) {
    std::string s = R"({"task": "plough", "params": {)" + motion + ", " + kPloughParams;
    if (!extra.empty())
        s += ", " + extra;
    s += "}}";
    return s;
}

} // namespace

class TestTractor : public QObject {
    Q_OBJECT

private slots:
    void draftOfTheSpec();
    void draftTable_data();
    void draftTable();
    void constantSpeedDrawbarPower();
    void hitchRaiseEnergy();
    void exampleCycle();
    void roadDrive();
    void ptoBaler();
    void lastTaskWhileHolding();
    void adhesionWarning();
    void ratedPowerWarning();
    void taskChecks_data();
    void taskChecks();
    void implementMassWithoutLoad();
    void scalingKeepsPressures();
    void poseDrawing();
    void columns();
};

// Check (c): D = 0.70·(652 + 5.1·7.0²)·2.0·25 = 31 566.5 N.
void TestTractor::draftOfTheSpec() {
    const auto machine = presets().find("tractor_120kw");
    QVERIFY(machine);
    const auto& t = dynamic_cast<const Tractor&>(*machine);
    Task task;
    task.name = "plough";
    task.extra = {{"texture", std::string("medium")}, {"surface", std::string("firm")}};
    Messages m;
    const Tractor::TaskSetting s = t.resolveTask(task, 0, &m);
    QVERIFY2(m.empty(), qPrintable(allTexts(m)));
    QCOMPARE(int(s.kind), int(Tractor::TaskSetting::Draft));
    QNEAR_REL(s.draft(7.0), 0.70 * (652 + 5.1 * 49) * 2.0 * 25, 1e-12);
    QNEAR_REL(s.draft(7.0), 31570.0, 0.001);
    QNEAR_REL(s.TE, 0.77, 1e-12);
}

// Table 3.1 by hand: D at S = 8 km/h for each implement, texture and width/count.
void TestTractor::draftTable_data() {
    QTest::addColumn<QString>("params");
    QTest::addColumn<double>("expected"); // [N]
    QTest::addColumn<double>("TE");
    const double S = 8;
    QTest::newRow("subsoiler coarse 5 tools 35 cm")
        << R"("implement": "subsoiler", "tools": 5, "depth_cm": 35, "texture": "coarse", "surface": "tilled")"
        << 0.45 * (226 + 1.8 * S * S) * 5 * 35 << 0.73;
    QTest::newRow("tandem disk primary fine 4 m")
        << R"("implement": "tandem_disk_primary", "width": 4, "texture": "fine", "surface": "soft", "drive_type": "4WD")"
        << 1.0 * (309 + 16 * S) * 4 << 0.70;
    QTest::newRow("tandem disk secondary coarse 3 m")
        << R"("implement": "tandem_disk_secondary", "width": 3, "texture": "coarse", "surface": "firm", "drive_type": "2WD")"
        << 0.78 * (216 + 11.2 * S) * 3 << 0.72;
    QTest::newRow("field cultivator primary medium 20 tools 10 cm")
        << R"("implement": "field_cultivator_primary", "tools": 20, "depth_cm": 10, "texture": "medium", "surface": "tilled")"
        << 0.85 * (46 + 2.8 * S) * 20 * 10 << 0.73;
    QTest::newRow("field cultivator secondary coarse 24 tools 8 cm")
        << R"("implement": "field_cultivator_secondary", "tools": 24, "depth_cm": 8, "texture": "coarse", "surface": "soft", "drive_type": "2WD")"
        << 0.65 * (32 + 1.9 * S) * 24 * 8 << 0.55;
    QTest::newRow("grain drill 1.5 m 12 rows")
        << R"("implement": "grain_drill", "width": 1.5, "rows": 12, "texture": "fine", "surface": "tilled")"
        << 400.0 * 12 << 0.73;
    QTest::newRow("grain drill 3 m 24 rows")
        << R"("implement": "grain_drill", "width": 3, "rows": 24, "texture": "coarse", "surface": "tilled")"
        << 300.0 * 24 << 0.73;
    QTest::newRow("grain drill 6 m 48 rows")
        << R"("implement": "grain_drill", "width": 6, "rows": 48, "texture": "medium", "surface": "tilled")"
        << 200.0 * 48 << 0.73;
    QTest::newRow("row planter mounted 8 rows")
        << R"("implement": "row_planter_mounted", "rows": 8, "texture": "medium", "surface": "firm", "drive_type": "4WD")"
        << 500.0 * 8 << 0.78;
    QTest::newRow("row planter drawn 12 rows")
        << R"("implement": "row_planter_drawn", "rows": 12, "texture": "medium", "surface": "tilled", "drive_type": "4WD")"
        << 900.0 * 12 << 0.75;
    QTest::newRow("plough fine 1.6 m 30 cm")
        << R"("implement": "moldboard_plough", "width": 1.6, "depth_cm": 30, "texture": "fine", "surface": "soft")"
        << 1.0 * (652 + 5.1 * S * S) * 1.6 * 30 << 0.65;
}

void TestTractor::draftTable() {
    QFETCH(QString, params);
    QFETCH(double, expected);
    QFETCH(double, TE);
    // 100 m at S = 8 km/h (v = 2.2222 m/s), ramps 0.05 of D: cruise from 2.5 s on.
    const double v = 8 / 3.6;
    const double D = 100 / (v * 0.95);
    const std::string motion =
        R"("time_ini": 0, "duration": )" + QString::number(D, 'g', 17).toStdString() +
        R"(, "value_ini": 0, "value_fin": 100, "velocity_max": )" +
        QString::number(v, 'g', 17).toStdString() + R"(, "ramp %": 0.05, )" + params.toStdString();
    LPG_RUN(r, plan(R"({"task": "till", "params": {)" + motion + "}}"));
    const Eigen::Index k = r.sampleAt(D / 2);
    QNEAR_REL(r.col("draft_force_kN")[k], expected, 1e-6);
    QNEAR_REL(r.col("drive_demand_kW")[k], expected * v / TE / 0.96, 1e-6);
}

// Check (a): at constant speed P_db = D·v exactly; the pass's drawbar work ≈ D·200 m = 6.31 MJ.
void TestTractor::constantSpeedDrawbarPower() {
    const Run r = runExample("tractor_ploughing_pass");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const Eigen::ArrayXd& v = r.col("travel_speed_m_s");
    const Eigen::ArrayXd& a = r.col("travel_accel_m_s2");
    const Eigen::ArrayXd& draft = r.col("draft_force_kN");
    const Eigen::ArrayXd& pdb = r.col("drawbar_power_kW");
    const double end = r.taskEnd(0);
    int cruise = 0;
    for (Eigen::Index k = 0; k < r.sampleAt(end); ++k) {
        if (a[k] != 0 || v[k] == 0)
            continue;
        ++cruise;
        // D from Table 3.1 at S = 3.6·v, independently of the program.
        const double S = 3.6 * v[k];
        const double D = 0.70 * (652 + 5.1 * S * S) * 2.0 * 25;
        QNEAR_REL(draft[k], D, 1e-12);
        QNEAR_REL(pdb[k], D * v[k], 1e-12);
    }
    QVERIFY(cruise > 9000);
    const double D7 = 0.70 * (652 + 5.1 * 7.0 * 7.0) * 2.0 * 25;
    QNEAR_REL(r.integral("drawbar_power_kW", 0, end), D7 * 200, 0.03);
    QNEAR_REL(r.integral("drawbar_power_kW", 0, end), 6.31e6, 0.03);
}

// Check (b): hitch raise energy m_impl·g·Δz = 1900·9.81·0.45 = 8.39 kJ; the lowering gives it
// back as recoverable energy.
void TestTractor::hitchRaiseEnergy() {
    const Run r = runExample("tractor_ploughing_pass");
    QVERIFY(r.ok());
    const double work = 1900 * kG * 0.45;
    QNEAR_REL(work, 8390.0, 0.001);
    QNEAR_REL(r.taskEnergy(1, "hitch"), work, 0.002);
    QNEAR_REL(r.integral("hitch_recoverable_kW", r.taskStart(3), r.taskEnd(3)), work, 0.002);
    // Force, speed and power of the cylinders: F = m·g·i_h, v = ż/i_h, P = F·v.
    const Eigen::Index k = r.sampleAt(r.taskStart(1) + 1.25);
    QNEAR_REL(r.col("hitch_cyl_force_kN")[k], 1900 * kG * 4, 1e-12);
    QNEAR_REL(r.col("hitch_cyl_speed_m_s")[k], r.col("hitch_speed_m_s")[k] / 4, 1e-12);
    QNEAR_REL(r.col("hitch_power_kW")[k], 1900 * kG * r.col("hitch_speed_m_s")[k], 1e-12);
    // 2 × Ø90 mm plungers: p = F/A.
    const double A = 2 * std::numbers::pi * 0.09 * 0.09 / 4;
    QNEAR_REL(r.col("hitch_cyl_pressure_bar")[k], 1900 * kG * 4 / A, 1e-12);
    // A held hitch carries the implement at zero power (S1).
    const Eigen::Index hold = r.sampleAt(50);
    QNEAR_REL(r.col("hitch_cyl_force_kN")[hold], 1900 * kG * 4, 1e-12);
    QCOMPARE(r.col("hitch_power_kW")[hold], 0.0);
}

// The example pass against machines.md §3's expected figures (within 3 %).
void TestTractor::exampleCycle() {
    const Run r = runExample("tractor_ploughing_pass");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    QVERIFY2(!findCode(r.messages, "check.adhesion"), qPrintable(allTexts(r.messages)));
    QVERIFY2(!findCode(r.messages, "check.rated_power"), qPrintable(allTexts(r.messages)));
    const Summary& s = r.c.summary;
    QNEAR_REL(s.cycle_time_s, 130.5, 0.03);
    // Draft at cruise (S = 7.0 km/h): 31.57 kN.
    const Eigen::Index mid = r.sampleAt(54);
    QNEAR_REL(r.col("draft_force_kN")[mid], 31570.0, 0.03);
    // Steady demand 83 kW, peak 94 kW.
    QNEAR_REL(r.col("drive_demand_kW")[mid], 83e3, 0.03);
    QNEAR_REL(s.peak_total_demand.value, 94e3, 0.03);
    QNEAR_REL(s.findActuator("drive")->peak_demand.value, 94e3, 0.03);
    // 8.74 MJ (2.43 kWh) per pass, mean 67 kW.
    QNEAR_REL(s.energy_demand_J, 8.74e6, 0.03);
    QNEAR_REL(s.energy_demand_J / 3.6e6, 2.43, 0.03);
    QNEAR_REL(s.mean_power_W, 67e3, 0.03);
    // Hitch 4.8 kW peak, 8.4 kJ recoverable.
    QNEAR_REL(s.findActuator("hitch")->peak_demand.value, 4.8e3, 0.03);
    QNEAR_REL(s.findActuator("hitch")->energy_recoverable_J, 8.4e3, 0.03);
    QNEAR_REL(s.energy_recoverable_J, 8.4e3, 0.03);
    // About 59 kWh/ha at the transmission input: the plough task's drive demand over the
    // ploughed area 2.0 m × 200 m = 0.04 ha; ≈ 17–18 l/ha at 0.3 l/kWh.
    const double kWhPerHa = r.taskEnergy(0, "drive") / 3.6e6 / 0.04;
    QNEAR_REL(kWhPerHa, 59.0, 0.03);
    QVERIFY(kWhPerHa * 0.3 >= 17 && kWhPerHa * 0.3 <= 18);
}

// Road drive (S5): F = δ·m·ẍ + sgn(ẋ)·f·m·g, demand = F·ẋ/η_d; braking gives −P·η_d back.
void TestTractor::roadDrive() {
    // 0 → 80 m: D 10, v 10 m/s, r 0.2 → 10·10·0.8 = 80 = |S|; Ta = 2 s, a = 5 m/s².
    LPG_RUN(
        r,
        plan(
            R"({"task": "drive", "params": {"time_ini": 0, "duration": 10, "value_ini": 0, "value_fin": 80, "velocity_max": 10, "ramp %": 0.2, "surface": "road"}})"));
    const double m = 8500 + 1900; // tractor + the preset's implement (the plan sets no load)
    const Eigen::Index cruise = r.sampleAt(5);
    QNEAR_REL(r.col("drive_force_kN")[cruise], 0.02 * m * kG, 1e-12);
    QNEAR_REL(r.col("drive_demand_kW")[cruise], 0.02 * m * kG * 10 / 0.96, 1e-12);
    const Eigen::Index accel = r.sampleAt(1);
    QNEAR_REL(r.col("drive_force_kN")[accel], 1.10 * m * 5 + 0.02 * m * kG, 1e-12);
    const Eigen::Index brake = r.sampleAt(9);
    const double F = -1.10 * m * 5 + 0.02 * m * kG;
    QNEAR_REL(r.col("drive_recoverable_kW")[brake], -F * r.col("travel_speed_m_s")[brake] * 0.96,
              1e-12);
    // No draft on the road.
    QCOMPARE(r.col("draft_force_kN").abs().maxCoeff(), 0.0);
}

// PTO: a large round baler at Q = 20 t/h: P_ss = 4 + 1.1·20 = 26 kW at 1000 rpm. Spin-up
// 0 → 1000 rpm in 10 s (r 0.1 → Ta 1 s), then the implement stays coupled while the shaft
// holds, then a spin-down task with P_set 0 (only the inertia).
void TestTractor::ptoBaler() {
    const std::string tasks =
        R"({"task": "pto", "params": {"time_ini": 0, "duration": 10, "value_ini": 0, "value_fin": 1000, "velocity_max": 111.11111111111111, "ramp %": 0.1, "implement": "large_round_baler", "throughput_t_h": 20}},)"
        R"({"task": "wait", "params": {"duration": 5}},)"
        R"({"task": "pto", "params": {"duration": 4, "value_ini": 1000, "value_fin": 0, "velocity_max": 500, "ramp %": 0.5, "P_set_kW": 0}})";
    LPG_RUN(r, plan(tasks));
    const double wn = 1000 * std::numbers::pi / 30;
    const Eigen::ArrayXd& T = r.col("pto_torque_kNm");
    const Eigen::ArrayXd& P = r.col("pto_power_kW");
    // The DOF is the speed n: its §2 profile ramps ṅ up over Ta = 1 s to 111.1 rpm/s
    // (a = 111.1 rpm/s²), so at t = 0.5 s n = a·τ²/2 = 13.89 rpm and ṅ = a·τ = 55.56 rpm/s.
    const double a = 1000.0 / 9; // [rpm/s²]
    const Eigen::Index k1 = r.sampleAt(0.5);
    const double w1 = a * 0.25 / 2 * std::numbers::pi / 30;
    const double w1d = a * 0.5 * std::numbers::pi / 30;
    QNEAR_REL(T[k1], 26e3 / wn * (w1 / wn) * (w1 / wn) + 3 * w1d, 1e-9);
    QNEAR_REL(P[k1], T[k1] * w1, 1e-12);
    // Halfway (cruise of ṅ): n = 500 rpm, ṅ = 111.1 rpm/s: P = (P_ss/8 + J·ω̇·ω_n/2)…
    const double w5 = wn / 2, w5d = a * std::numbers::pi / 30;
    QNEAR_REL(P[r.sampleAt(5)], (26e3 / wn * 0.25 + 3 * w5d) * w5, 1e-9);
    // At the rated speed at the task's end and after it (the wait: outside any pto task).
    QNEAR_REL(P[r.sampleAt(10)], 26e3, 1e-9);
    QNEAR_REL(P[r.sampleAt(12)], 26e3, 1e-9);
    QNEAR_REL(r.col("pto_demand_kW")[r.sampleAt(12)], 26e3, 1e-9);
    // Spin-down with P_set 0: only J·ω̇ → recoverable ½·J·ω_n² over the task.
    QNEAR_REL(r.integral("pto_recoverable_kW", 15, 19), 0.5 * 3 * wn * wn, 0.005);
    QCOMPARE(r.integral("pto_demand_kW", 15, 19), 0.0);
}

// SampleBlock::dof_last_task: while a DOF holds, the task that moved it last (-1 before any),
// also for a block that starts inside the hold.
void TestTractor::lastTaskWhileHolding() {
    const std::string tasks =
        R"({"task": "wait", "params": {"time_ini": 0, "duration": 1}},)"
        R"({"task": "pto", "params": {"duration": 2, "value_ini": 0, "value_fin": 540, "velocity_max": 540, "ramp %": 0.5, "P_set_kW": 10}},)"
        R"({"task": "wait", "params": {"duration": 3}},)"
        R"({"task": "pto", "params": {"duration": 2, "value_ini": 540, "value_fin": 0, "velocity_max": 540, "ramp %": 0.5, "P_set_kW": 10}})";
    LPG_RUN(r, plan(tasks));
    const DofTimeline& tl = r.c.schedule.timelines[Tractor::Pto];
    const std::size_t n = 50;
    std::vector<double> q(n), qd(n), qdd(n);
    std::vector<std::int32_t> task(n), last(n);
    // t = 0 … 0.49: before any pto task; t = 4.0 … 4.49: holding after task 2 (index 1);
    // t = 6.5 …: inside task 4 (index 3).
    const std::pair<std::size_t, std::array<std::int32_t, 2>> cases[] = {
        {0, {-1, -1}}, {400, {-1, 1}}, {650, {3, 3}}};
    for (const auto& [k0, expected] : cases) {
        tl.sample(k0, n, r.c.profile.dt, q.data(), qd.data(), qdd.data(), task.data(), last.data());
        for (std::size_t i = 0; i < n; ++i) {
            QCOMPARE(task[i], expected[0]);
            QCOMPARE(last[i], expected[1]);
        }
    }
    // The PTO load of the first pto task persists through the wait: P = 10 kW at 540 rpm…
    // with n_n = 1000 rpm: P = P_ss·(540/1000)³.
    QNEAR_REL(r.col("pto_power_kW")[r.sampleAt(4.5)], 10e3 * std::pow(0.54, 3), 1e-9);
}

// A draft beyond the adhesion limit 0.6·m·g warns, with the time of the first sample.
// Fine texture, 40 cm, 2.5 m/s: D = (652 + 5.1·9²)·2.0·40 = 85.2 kN > 0.6·10 400·9.81 = 61.2 kN.
void TestTractor::adhesionWarning() {
    LPG_RUN(
        r,
        plan(
            R"({"task": "plough", "params": {"time_ini": 0, "duration": 41, "value_ini": 0, "value_fin": 100, "velocity_max": 2.5, "ramp %": 0.024390243902439025, "load": 1900, "depth_cm": 40, "texture": "fine", "surface": "firm"}})"));
    const Message* m = findCode(r.messages, "check.adhesion");
    QVERIFY2(m, qPrintable(allTexts(r.messages)));
    QCOMPARE(m->severity, Severity::Warning);
    QVERIFY(m->time_s);
    QCOMPARE(m->task, 0);
    const double limit = 0.6 * 10400 * kG;
    const Eigen::ArrayXd& F = r.col("drive_force_kN");
    const Eigen::Index k = r.sampleAt(*m->time_s);
    QVERIFY(std::fabs(F[k]) > limit);
    QVERIFY(k == 0 || std::fabs(F[k - 1]) <= limit);
    QVERIFY2(m->text.find("adhesion") != std::string::npos, m->text.c_str());
}

// A draft the engine cannot pull at that speed: fine texture, 25 cm, 9 km/h: D = (652 +
// 5.1·81)·50 = 53.3 kN, plus δ·m·ẍ = 1.1·10 400·0.5 = 5.7 kN while accelerating (Ta = 5 s):
// below 61.2 kN, but 53.3 kN·2.5 m/s/(0.77·0.96) = 180 kW > 120 kW.
void TestTractor::ratedPowerWarning() {
    LPG_RUN(
        r,
        plan(
            R"({"task": "plough", "params": {"time_ini": 0, "duration": 45, "value_ini": 0, "value_fin": 100, "velocity_max": 2.5, "ramp %": 0.1111111111111111, "load": 1900, "texture": "fine", "surface": "firm"}})"));
    QVERIFY2(!findCode(r.messages, "check.adhesion"), qPrintable(allTexts(r.messages)));
    const Message* m = findCode(r.messages, "check.rated_power");
    QVERIFY2(m, qPrintable(allTexts(r.messages)));
    QCOMPARE(m->severity, Severity::Warning);
    QVERIFY(m->time_s);
    const Eigen::ArrayXd& dem = r.col("total_demand_kW");
    const Eigen::Index k = r.sampleAt(*m->time_s);
    QVERIFY(dem[k] > 120e3);
    QVERIFY(dem[k - 1] <= 120e3);
    QNEAR_REL(r.col("drive_demand_kW")[r.sampleAt(20)], (652 + 5.1 * 81) * 50 * 2.5 / (0.77 * 0.96),
              1e-9);
}

void TestTractor::taskChecks_data() {
    QTest::addColumn<QString>("task");
    QTest::addColumn<QString>("field");
    const QString motion = QStringLiteral(
        R"("time_ini": 0, "duration": 10, "value_ini": 0, "value_fin": 10, "velocity_max": 2)");
    auto plough = [&](const char* name, const char* extra) {
        return QStringLiteral(R"({"task": "%1", "params": {%2, %3}})")
            .arg(QLatin1String(name), motion, QString::fromUtf8(extra));
    };
    QTest::newRow("no texture") << plough("plough", R"("surface": "firm")") << "texture";
    QTest::newRow("no surface") << plough("plough", R"("texture": "fine")") << "surface";
    QTest::newRow("subsoiler without tools")
        << plough(
               "till",
               R"("implement": "subsoiler", "depth_cm": 30, "texture": "fine", "surface": "firm")")
        << "tools";
    QTest::newRow("subsoiler without depth")
        << plough("till",
                  R"("implement": "subsoiler", "tools": 5, "texture": "fine", "surface": "firm")")
        << "depth_cm";
    QTest::newRow("disk without width")
        << plough("till",
                  R"("implement": "tandem_disk_primary", "texture": "fine", "surface": "firm")")
        << "width";
    QTest::newRow("drill without width")
        << plough("till",
                  R"("implement": "grain_drill", "rows": 20, "texture": "fine", "surface": "firm")")
        << "width";
    QTest::newRow("tools and rows")
        << plough(
               "till",
               R"("implement": "row_planter_drawn", "tools": 6, "rows": 6, "texture": "fine", "surface": "firm")")
        << "rows";
    QTest::newRow("unknown implement")
        << plough("plough", R"("implement": "chisel", "texture": "fine", "surface": "firm")")
        << "implement";
    const QString pto = QStringLiteral(
        R"("time_ini": 0, "duration": 10, "value_ini": 0, "value_fin": 1000, "velocity_max": 200)");
    QTest::newRow("pto without implement")
        << QStringLiteral(R"({"task": "pto", "params": {%1}})").arg(pto) << "implement";
    QTest::newRow("mower without width")
        << QStringLiteral(R"({"task": "pto", "params": {%1, "implement": "disk_mower"}})").arg(pto)
        << "width";
    QTest::newRow("baler without throughput")
        << QStringLiteral(R"({"task": "pto", "params": {%1, "implement": "large_square_baler"}})")
               .arg(pto)
        << "throughput_t_h";
}

// Missing or contradictory task parameters are errors naming the task and the field.
void TestTractor::taskChecks() {
    QFETCH(QString, task);
    QFETCH(QString, field);
    io::LoadedPlan l = io::parsePlanText(plan(task.toStdString()), "test", presets());
    QVERIFY2(l.ok(), qPrintable(allTexts(l.messages)));
    const Messages m = validatePlan(l.plan);
    bool found = false;
    for (const Message& msg : m.items())
        if (msg.severity == Severity::Error && msg.field == field.toStdString() && msg.task == 0) {
            found = true;
            QVERIFY2(msg.text.starts_with("task 1 ("), msg.text.c_str());
        }
    QVERIFY2(found, qPrintable(allTexts(m)));
}

// A plan that sets no load carries the preset's implement (1900 kg) on the hitch.
void TestTractor::implementMassWithoutLoad() {
    LPG_RUN(
        r,
        plan(
            R"({"task": "hitch_raise", "params": {"time_ini": 0, "duration": 2.5, "value_ini": 0.2, "value_fin": 0.65, "velocity_max": 0.25714285714285714, "ramp %": 0.3}})"));
    QCOMPARE(r.col("payload_kg")[5], 1900.0);
    QNEAR_REL(r.taskEnergy(0, "hitch"), 1900 * kG * 0.45, 0.002);
}

// S7: implement width ∝ m (and masses ∝ m, bores ∝ √k): the draft per tonne, and the hitch
// pressure, do not change with size.
void TestTractor::scalingKeepsPressures() {
    const auto ref = presets().find("tractor_120kw");
    QVERIFY(ref);
    const double k = 2.0;
    const std::unique_ptr<Machine> big = scaleMachine(*ref, 8500 * k);
    const auto& t = dynamic_cast<const Tractor&>(*big);
    QNEAR_REL(t.params.implement.width, 2.0 * k, 1e-12);
    QNEAR_REL(t.params.implement.mass, 1900 * k, 1e-12);
    QNEAR_REL(t.params.hitch.bore_mm, 90 * std::sqrt(k), 1e-12);
    QNEAR_REL(t.params.P_rated_kW, 120 * k, 1e-12);
    QCOMPARE(t.params.hitch.i_h, 4.0);
    QCOMPARE(t.params.implement.depth_cm, 25.0);
    const std::string tasks =
        ploughTask(
            R"("time_ini": 0, "duration": 20, "value_ini": 0, "value_fin": 38.025, "velocity_max": 1.95, "ramp %": 0.025)") +
        R"(, {"task": "hitch_raise", "params": {"duration": 2.5, "value_ini": 0.2, "value_fin": 0.65, "velocity_max": 0.25714285714285714, "ramp %": 0.3}})";
    // Plough with the machine's own implement: no width given.
    std::string own = tasks;
    own.replace(own.find(R"("width": 2, )"), 12, "");
    LPG_RUN(small, plan(own));
    LPG_RUN(large, plan(own, R"({"preset": "tractor_120kw", "scale_to_mass": 17000})"));
    checkSameColumns(small, large, {"hitch_cyl_pressure_bar"}, 1e-9);
    QVERIFY(small.col("hitch_cyl_pressure_bar").maxCoeff() > 50e5);
    const Eigen::Index mid = small.sampleAt(10);
    QNEAR_REL(large.col("draft_force_kN")[mid], k * small.col("draft_force_kN")[mid], 1e-9);
    QNEAR_REL(large.col("drive_demand_kW")[mid], k * small.col("drive_demand_kW")[mid], 1e-9);
}

// Side view only; the tip is the lower-link ends at height z; colour keys are actuator ids.
void TestTractor::poseDrawing() {
    const auto machine = presets().find("tractor_120kw");
    QVERIFY(machine);
    const std::set<std::string> actuators = actuatorKeys(*machine);
    for (double z : {0.2, 0.65}) {
        const std::vector<double> q{0, z, 0};
        const PoseDrawing d = machine->poseDrawing(q, 1900);
        QVERIFY(!d.has_top);
        QVERIFY(d.top.empty());
        QCOMPARE(d.tip.y, z);
        QVERIFY(d.tip.x < 0); // behind the rear axle
        QVERIFY2(unknownColourKey(d, actuators).isEmpty(),
                 qPrintable(unknownColourKey(d, actuators)));
        bool wheel = false, implement = false, pto = false;
        for (const PoseShape& s : d.side) {
            wheel = wheel || s.kind == ShapeKind::Wheel;
            implement = implement || (s.actuator == "hitch" && s.kind == ShapeKind::Body);
            pto = pto || s.actuator == "pto";
            for (const Point2& p : s.points)
                QVERIFY(std::isfinite(p.x) && std::isfinite(p.y));
        }
        QVERIFY(wheel && implement && pto);
    }
}

// The columns the machine writes (model.md §8 naming: <dof>_position_m / _angle_deg …,
// <actuator>_cyl_force_kN …); a machine writes only the columns it has.
void TestTractor::columns() {
    checkColumns("tractor_ploughing_pass", {"time_s",
                                            "active_tasks",
                                            "travel_position_m",
                                            "travel_speed_m_s",
                                            "travel_accel_m_s2",
                                            "hitch_position_m",
                                            "hitch_speed_m_s",
                                            "hitch_accel_m_s2",
                                            "pto_speed_rpm",
                                            "pto_accel_rpm_s",
                                            "pto_jerk_rpm_s2",
                                            "payload_kg",
                                            "hitch_cyl_speed_m_s",
                                            "hitch_cyl_force_kN",
                                            "hitch_cyl_pressure_bar",
                                            "hitch_power_kW",
                                            "hitch_demand_kW",
                                            "hitch_recoverable_kW",
                                            "pto_torque_kNm",
                                            "pto_power_kW",
                                            "pto_demand_kW",
                                            "pto_recoverable_kW",
                                            "draft_force_kN",
                                            "drive_force_kN",
                                            "drawbar_power_kW",
                                            "drive_axle_power_kW",
                                            "drive_demand_kW",
                                            "drive_recoverable_kW",
                                            "total_demand_kW",
                                            "total_recoverable_kW",
                                            "energy_demand_kWh"});
}

QTEST_APPLESS_MAIN(TestTractor)
#include "test_tractor.moc"
