// Wheel loader (machines.md §2, preset wheel_loader_19t): the spec's checks (a)–(c), the
// example V-cycle's expected figures, penetration, breakout and dump payload, the plan checks,
// scaling (S7), the drawing and the type descriptor.
//
// Expected values come from machines.md; where a test needs more it re-derives them from the
// spec's equations (written here from the spec's text):
//   E = L·u(θ1), T = E + L_k·u(ψ), L 3.10 m, L_k 1.30 m, m_arm 1900 kg, m_k 1500 kg
//   τ_A = g·[m_arm·(L/2)·cos θ1 + (m_k + m_p)·(L·cos θ1 + (L_k/2)·cos ψ)] − M_A
//   τ_E = g·(m_k + m_p)·(L_k/2)·cos ψ − M_E,  P_lift = τ_A·θ̇1, P_tilt = τ_E·(ψ̇ − θ̇1)
//   penetration F = K_p·b·(x − x_pile) for x > x_pile, ẋ > 0; m_p = f_pen·m_max·(x − x_pile)/s_p
//   breakout F_t = k_c·b·h_bo = 50 kPa·3.0 m·0.30 m = 45 kN; m_max = 3.1 m³·1800 kg/m³ = 5580 kg
// (That the example file is canonical is tested with every bundled example in test_listing.)

#include "machinetest.h"

#include "machines/machine.h"

#include <QtTest>

#include <map>
#include <set>

using namespace lpg;
using namespace lpgtest;

namespace {

constexpr double kL = 3.10, kLk = 1.30, kMarm = 1900, kMk = 1500, kMmax = 5580;

const std::string kPreset = R"({"preset": "wheel_loader_19t"})";

//! The example plan with every velocity_max replaced by the exact |S|/(D·(1 − r)) of its
//! table row (the table prints them rounded to three digits).
Run runExactExample() {
    io::LoadedPlan l = io::loadPlanFile(examplePath("wheel_loader_v_cycle"), presets());
    for (Task& t : l.plan.tasks)
        if (t.value_ini && t.value_fin && t.ramp && t.duration_s)
            t.velocity_max =
                std::fabs(*t.value_fin - *t.value_ini) / (*t.duration_s * (1 - *t.ramp));
    return runLoaded(std::move(l));
}

} // namespace

class TestWheelLoader : public QObject {
    Q_OBJECT

private slots:
    void typeAndTasks();
    void columns();
    void poseCheck();
    void powerIdentity();
    void penetrationWork_data();
    void penetrationWork();
    void exampleCycle_data();
    void exampleCycle();
    void payload();
    void planChecks_data();
    void planChecks();
    void scaling();
    void drawing();
    void sequentialBlocks();
};

void TestWheelLoader::typeAndTasks() {
    checkMachineType("wheel_loader", "Wheel loader", Category::Construction, {},
                     "wheel_loader_19t");
    const auto m = presets().find("wheel_loader_19t");
    QVERIFY(m);
    QCOMPARE(dofIds(*m), (QStringList{"travel", "lift", "bucket"}));
    QCOMPARE(taskKindNames(*m), (QStringList{"drive", "dig", "lift_raise", "lift_lower",
                                             "bucket_curl", "bucket_dump", "wait"}));
    QCOMPARE(m->findTaskKind("dig")->dof, 0);
}

void TestWheelLoader::columns() {
    const Run r = runExample("wheel_loader_v_cycle");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const QStringList names = channelNames(r);
    for (const char* n :
         {"travel_position_m", "lift_angle_deg", "lift_rate_deg_s", "bucket_angle_deg",
          "payload_kg", "lift_torque_kNm", "lift_cyl_length_m", "lift_cyl_pressure_bar",
          "lift_recoverable_kW", "tilt_torque_kNm", "tilt_cyl_length_m", "tilt_cyl_force_kN",
          "tilt_demand_kW", "drive_force_kN", "drive_power_kW", "drive_demand_kW",
          "drive_recoverable_kW", "penetration_force_kN", "total_demand_kW"})
        QVERIFY2(names.contains(QLatin1String(n)), n);
    for (const QString& n : names)
        QVERIFY2(!n.startsWith(QLatin1String("swing_")) && !n.startsWith(QLatin1String("boom_")),
                 qPrintable(n));
}

// Check (c): θ1 0°, ψ 0°, full bucket.
void TestWheelLoader::poseCheck() {
    const Run r = runText(planText(kPreset, R"({"travel": 0, "lift": 0, "bucket": 0})",
                                   task("wait", R"("duration": 0.1, "load": 5580)")));
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    QNEAR_ABS(r.at("lift_torque_kNm", 0) * 1e-3, 289.35, 0.005);
    QNEAR_ABS(r.at("lift_cyl_length_m", 0), 1.7287, 5e-5);
    QNEAR_ABS(r.at("lift_torque_kNm", 0) / r.at("lift_cyl_force_kN", 0), 0.8644, 5e-5);
    QNEAR_ABS(r.at("lift_cyl_force_kN", 0) * 1e-3, 334.7, 0.05);
    QNEAR_ABS(r.at("lift_cyl_pressure_bar", 0) * 1e-5, 108.7, 0.05);
    QNEAR_ABS(r.at("tilt_torque_kNm", 0) * 1e-3, 45.15, 0.005);
    QNEAR_ABS(r.at("tilt_cyl_force_kN", 0) * 1e-3, 150.5, 0.05);
    QCOMPARE(r.at("payload_kg", 0), 5580.0);
    QCOMPARE(r.at("drive_force_kN", 0), 0.0);
}

// Check (a): P_lift + P_tilt = g·Σ mᵢ·ẏᵢ + F_t·|v_T| at every sample of the example cycle;
// F_t = 45 kN while the in-pile curl (task 2) governs the bucket and the tip moves.
void TestWheelLoader::powerIdentity() {
    const Run r = runExample("wheel_loader_v_cycle");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const auto& th = r.col("lift_angle_deg");
    const auto& w1 = r.col("lift_rate_deg_s");
    const auto& psi = r.col("bucket_angle_deg");
    const auto& wp = r.col("bucket_rate_deg_s");
    const auto& mp = r.col("payload_kg");
    const auto& Pl = r.col("lift_power_kW");
    const auto& Pt = r.col("tilt_power_kW");
    const TaskInstance& curl = r.c.schedule.instances.at(1);
    QCOMPARE(curl.task, 1);
    std::size_t breakout = 0;
    for (Eigen::Index k = 0; k < th.size(); ++k) {
        const double t = static_cast<double>(k) * r.c.profile.dt;
        const double mkt = kMk + mp[k];
        const double ya = kL / 2 * std::cos(th[k]) * w1[k];
        const double yk = kL * std::cos(th[k]) * w1[k] + kLk / 2 * std::cos(psi[k]) * wp[k];
        const double vx = -kL * std::sin(th[k]) * w1[k] - kLk * std::sin(psi[k]) * wp[k];
        const double vy = kL * std::cos(th[k]) * w1[k] + kLk * std::cos(psi[k]) * wp[k];
        const double speed = std::hypot(vx, vy);
        const bool inPile = t >= curl.start_s - 1e-9 && t <= curl.end_s && speed > 0;
        const double Ft = inPile ? 50e3 * 3.0 * 0.30 : 0.0;
        breakout += inPile;
        const double rhs = kG * (kMarm * ya + mkt * yk) + Ft * speed;
        const double lhs = Pl[k] + Pt[k];
        const QString d = powerBalanceDifference(t, "P_lift + P_tilt", lhs, rhs);
        if (!d.isEmpty())
            QFAIL(qPrintable(d));
    }
    QVERIFY(breakout > 200);
}

void TestWheelLoader::penetrationWork_data() {
    QTest::addColumn<QString>("params");
    QTest::addColumn<double>("expected"); // ½·K_p·b·s_p² [J]
    // ½·28 kN/m²·3.0 m·(1.2 m)² = 60.48 kJ.
    QTest::newRow("example profile (2.49 m/s, r 0.4)")
        << R"("duration": 5.5, "value_ini": 0, "value_fin": 8.2, "velocity_max": 2.49, "ramp %": 0.4, "s_p": 1.2)"
        << 60480.0;
    QTest::newRow("triangle")
        << R"("duration": 6, "value_ini": 0, "value_fin": 8.2, "velocity_max": 5, "ramp %": 0.5, "s_p": 1.2)"
        << 60480.0;
    QTest::newRow("slow, short ramps")
        << R"("duration": 9, "value_ini": 0, "value_fin": 8.2, "velocity_max": 1, "ramp %": 0.05, "s_p": 1.2, "material": "gravel")"
        << 60480.0;
    QTest::newRow("K_p given")
        << R"("duration": 5.5, "value_ini": 0, "value_fin": 8.2, "velocity_max": 2.49, "ramp %": 0.4, "s_p": 1.2, "K_p": 28)"
        << 60480.0;
    // ½·60 kN/m²·3.0 m·(0.8 m)² = 57.6 kJ.
    QTest::newRow("blasted rock, s_p 0.8")
        << R"("duration": 5.5, "value_ini": 0, "value_fin": 8.2, "velocity_max": 2.49, "ramp %": 0.4, "s_p": 0.8, "material": "blasted_rock")"
        << 57600.0;
}

// Check (b): the penetration work ∫F_pen·ẋ dt = ½·K_p·b·s_p² whatever the speed profile.
void TestWheelLoader::penetrationWork() {
    QFETCH(QString, params);
    QFETCH(double, expected);
    const Run r = runText(planText(kPreset, R"({"travel": 0, "lift": -32, "bucket": 0})",
                                   task("dig", params.toStdString())));
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const Eigen::ArrayXd P = r.col("penetration_force_kN") * r.col("travel_speed_m_s");
    QNEAR_REL(r.integral(P), expected, 0.002);
}

void TestWheelLoader::exampleCycle_data() {
    QTest::addColumn<bool>("exact");
    QTest::addColumn<QString>("quantity");
    QTest::addColumn<double>("expected");
    // machines.md §2 "Expected (29 s, payload 5.58 t): …". Every row runs on the example as
    // written and on the same plan with the exact velocities |S|/(D·(1 − r)) of which the
    // table's v_max are the rounded values.
    const std::pair<const char*, double> rows[] = {
        {"cycle", 29.0},
        {"payload", 5.58},
        {"peak traction", 93.0},
        {"peak lift", 44.0},
        {"peak tilt", 32.0},
        {"peak total", 136.0},
        {"engine share", 0.76},
        {"energy", 932.0},
        {"mean", 32.0},
        // 346 kJ = lift 104 + tilt 76 + braking 167 counted at the wheels (−P_w).
        {"recoverable, braking at the wheels", 346.0},
        {"braking at the wheels", 167.0},
        // model.md §4.5 counts braking after the driveline: −P_w·η_d, so the recoverable
        // total is 346 − 167 + 0.9·167 = 329.3 kJ and braking 0.9·167 = 150.3 kJ.
        {"recoverable", 329.3},
        {"recoverable braking", 150.3},
        {"recoverable lift", 104.0},
        {"recoverable tilt", 76.0},
        {"peak penetration force", 101.0},
        {"tilt pressure", 119.0},
    };
    for (bool exact : {false, true})
        for (const auto& [q, v] : rows)
            QTest::newRow(qPrintable(QString::fromLatin1(q) +
                                     (exact ? QStringLiteral(", exact v") : QString())))
                << exact << QString::fromLatin1(q) << v;
    // The peak lift pressure, 137 bar, falls at the end of the breakout, where the 45 kN force
    // opposes the tip velocity. With the rounded table velocities the curl (2.5014 s) ends
    // 5 ms before the lift (2.5063 s): in that last sample the edge only rises and the force
    // points down (143.4 bar). With the exact velocities both end together, as in the spec.
    QTest::newRow("lift pressure, exact v") << true << QStringLiteral("lift pressure") << 137.0;
}

// The example cycle reproduces the expected figures of machines.md §2 within 3 %.
void TestWheelLoader::exampleCycle() {
    QFETCH(bool, exact);
    QFETCH(QString, quantity);
    QFETCH(double, expected);
    static const Run asWritten = runExample("wheel_loader_v_cycle");
    static const Run exactRun = runExactExample();
    const Run& r = exact ? exactRun : asWritten;
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const Summary& s = r.c.summary;
    const double wheelBraking = r.integral((-r.col("drive_power_kW")).max(0.0));
    const std::map<QString, double> computed = {
        {"cycle", s.cycle_time_s},
        {"payload", r.col("payload_kg").maxCoeff() * 1e-3},
        {"peak traction", r.actuator("drive").peak_demand.value * 1e-3},
        {"peak lift", r.actuator("lift").peak_demand.value * 1e-3},
        {"peak tilt", r.actuator("tilt").peak_demand.value * 1e-3},
        {"peak total", s.peak_total_demand.value * 1e-3},
        {"engine share", s.peak_total_demand.value * 1e-3 / 180.0},
        {"energy", s.energy_demand_J * 1e-3},
        {"mean", s.mean_power_W * 1e-3},
        {"recoverable, braking at the wheels",
         (r.actuator("lift").energy_recoverable_J + r.actuator("tilt").energy_recoverable_J +
          wheelBraking) *
             1e-3},
        {"braking at the wheels", wheelBraking * 1e-3},
        {"recoverable", s.energy_recoverable_J * 1e-3},
        {"recoverable braking", r.actuator("drive").energy_recoverable_J * 1e-3},
        {"recoverable lift", r.actuator("lift").energy_recoverable_J * 1e-3},
        {"recoverable tilt", r.actuator("tilt").energy_recoverable_J * 1e-3},
        {"peak penetration force", r.col("penetration_force_kN").maxCoeff() * 1e-3},
        {"lift pressure", r.actuator("lift").peak_pressure->value * 1e-5},
        {"tilt pressure", r.actuator("tilt").peak_pressure->value * 1e-5},
    };
    QNEAR_REL(computed.at(quantity), expected, 0.03);
    QCOMPARE(r.messages.count(Severity::Warning), std::size_t(0));
}

// The payload through the cycle: penetration 0.6·5580·(x − 7)/1.2 beyond the pile face, the
// breakout 3348 + 2232·ψ/45°, the dump 5580·(1 − (45° − ψ)/90°), then empty.
void TestWheelLoader::payload() {
    const Run r = runExample("wheel_loader_v_cycle");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const auto& mp = r.col("payload_kg");
    const auto& x = r.col("travel_position_m");
    const auto& psi = r.col("bucket_angle_deg");
    const auto& in = r.c.schedule.instances;
    const double dt = r.c.profile.dt;
    std::size_t dig = 0, curl = 0, dump = 0;
    for (Eigen::Index k = 0; k < mp.size(); ++k) {
        const double t = static_cast<double>(k) * dt;
        if (t <= in[0].end_s) {
            QNEAR_ABS(mp[k], x[k] > 7.0 ? 0.6 * kMmax * (x[k] - 7.0) / 1.2 : 0.0, 1e-6);
            ++dig;
        } else if (t <= in[1].end_s) {
            QNEAR_ABS(mp[k], 0.6 * kMmax + 0.4 * kMmax * psi[k] / (45 * kDeg), 1e-6);
            ++curl;
        } else if (t < in[7].start_s) {
            QNEAR_ABS(mp[k], kMmax, 1e-6);
        } else if (t <= in[7].end_s) {
            QNEAR_ABS(mp[k], kMmax * (1 - (45 * kDeg - psi[k]) / (90 * kDeg)), 1e-6);
            ++dump;
        } else {
            QCOMPARE(mp[k], 0.0);
        }
    }
    QVERIFY(dig > 500 && curl > 200 && dump > 150);
    // The penetration force K_p·b·(x − x_pile) rises to 28 kN/m²·3 m·1.2 m = 100.8 kN (it acts
    // while ẋ > 0, so the last sample before the stop carries the peak).
    QVERIFY(r.col("penetration_force_kN").maxCoeff() <= 100800);
    QNEAR_REL(r.col("penetration_force_kN").maxCoeff(), 100800, 1e-3);
}

void TestWheelLoader::planChecks_data() {
    addPlanCheckColumns();
    const QString preset = QString::fromStdString(kPreset);
    const QString pose = QStringLiteral(R"({"travel": 0, "lift": 0, "bucket": 0})");
    const QString full =
        QStringLiteral(R"({"task": "wait", "params": {"duration": 1, "load": 5580}})");
    // θ1 = 50°: γ = 135°, l = √(3.25 + 3·0.7071) = 2.318 m > 2.27 m.
    QTest::newRow("lift cylinder beyond its stroke")
        << preset << pose
        << R"({"task": "lift_raise", "params": {"duration": 4, "value_ini": 0, "value_fin": 50, "velocity_max": 20, "ramp %": 0.375}})"
        << "check.limit"
        << "machine.lift_cylinder.l_max" << int(Severity::Warning);
    // ψ = −100° at θ1 = 0: θ_rel = −100° < −95°, the tilt cylinder below l_min.
    QTest::newRow("tilt cylinder below its stroke")
        << preset << pose
        << R"({"task": "bucket_dump", "params": {"duration": 4, "value_ini": 0, "value_fin": -100, "velocity_max": 50, "ramp %": 0.5}})"
        << "check.limit"
        << "machine.tilt_cylinder.l_max" << int(Severity::Warning);
    // Pose (c): 108.7 bar in the lift cylinders.
    QTest::newRow("p_max") << R"({"preset": "wheel_loader_19t", "overrides": {"p_max_bar": 100}})"
                           << pose << full << "check.limit"
                           << "machine.p_max_bar" << int(Severity::Warning);
    // Blasted rock: F_pen up to 60 kN/m²·3 m·1.2 m = 216 kN > 0.6·(19 070 + 3348)·9.81 = 132 kN.
    QTest::newRow("traction above adhesion")
        << preset << QStringLiteral(R"({"travel": 0, "lift": -32, "bucket": 0})")
        << R"({"task": "dig", "params": {"duration": 5.5, "value_ini": 0, "value_fin": 8.2, "velocity_max": 2.49, "ramp %": 0.4, "s_p": 1.2, "material": "blasted_rock"}})"
        << "check.adhesion"
        << "drive" << int(Severity::Warning);
    QTest::newRow("dig without s_p")
        << preset << pose
        << R"({"task": "dig", "params": {"duration": 5, "value_ini": 0, "value_fin": 5, "velocity_max": 2}})"
        << "task.missing"
        << "s_p" << int(Severity::Error);
    QTest::newRow("dig with K_p and material")
        << preset << pose
        << R"({"task": "dig", "params": {"duration": 5, "value_ini": 0, "value_fin": 5, "velocity_max": 2, "s_p": 1, "K_p": 40, "material": "gravel"}})"
        << "task.combination"
        << "K_p" << int(Severity::Warning);
    QTest::newRow("dig starting in the pile")
        << preset << pose
        << R"({"task": "dig", "params": {"duration": 5, "value_ini": 0, "value_fin": 1, "velocity_max": 2, "s_p": 1.5}})"
        << "task.combination"
        << "s_p" << int(Severity::Warning);
    QTest::newRow("k_c without in_pile")
        << preset << pose
        << R"({"task": "bucket_curl", "params": {"duration": 2, "value_ini": 0, "value_fin": 40, "velocity_max": 30, "k_c": 60}})"
        << "task.combination"
        << "k_c" << int(Severity::Warning);
    QTest::newRow("in_pile not a bool")
        << preset << pose
        << R"({"task": "bucket_curl", "params": {"duration": 2, "value_ini": 0, "value_fin": 40, "velocity_max": 30, "in_pile": 1}})"
        << "task.type"
        << "in_pile" << int(Severity::Error);
    QTest::newRow("rod not smaller than bore")
        << R"({"preset": "wheel_loader_19t", "overrides": {"tilt_cylinder": {"rod_mm": 200}}})"
        << pose << full << "machine.range"
        << "machine.tilt_cylinder.rod_mm" << int(Severity::Error);
    QTest::newRow("tilt moment arm 0")
        << R"({"preset": "wheel_loader_19t", "overrides": {"tilt_cylinder": {"rho": 0}}})" << pose
        << full << "machine.range"
        << "machine.tilt_cylinder.rho" << int(Severity::Error);
}

// The plan checks of machines.md §2 and the parameter and task validation.
void TestWheelLoader::planChecks() {
    std::vector<Message> found;
    checkPlanMessage(&found);
    if (QTest::currentTestFailed())
        return;
    QFETCH(QString, code);
    if (code == QLatin1String("check.adhesion")) {
        // Reported with its time, inside the dig.
        QVERIFY(found.front().time_s && *found.front().time_s > 3 && *found.front().time_s < 5.5);
    }
}

// S7: scaled to twice the mass with twice the payload the cylinder pressures are unchanged.
void TestWheelLoader::scaling() {
    const auto ref = presets().find("wheel_loader_19t");
    const auto scaled = scaleMachine(*ref, 2 * 19070);
    const double l = std::cbrt(2.0);
    QNEAR_REL(parameter(*scaled, "bucket.volume"), 3.1 * 2, 1e-12);
    QNEAR_REL(parameter(*scaled, "bucket.width"), 3.0 * l, 1e-12);
    QNEAR_REL(parameter(*scaled, "L_arm"), 3.1 * l, 1e-12);
    QNEAR_REL(parameter(*scaled, "tilt_cylinder.rho"), 0.3 * l, 1e-12);
    QNEAR_REL(parameter(*scaled, "lift_cylinder.bore_mm"), 140 * std::sqrt(2.0), 1e-12);
    QCOMPARE(parameter(*scaled, "K_p_gravel_kN_m2"), 28.0);
    QCOMPARE(parameter(*scaled, "k_c_pile_kPa"), 50.0);
    QCOMPARE(parameter(*scaled, "f_pen"), 0.6);
    QCOMPARE(parameter(*scaled, "eta_drive"), 0.9);

    const std::string pose = R"({"travel": 0, "lift": -32, "bucket": 0})";
    auto tasks = [](double load) {
        return task("lift_raise",
                    R"("duration": 5, "value_ini": -32, "value_fin": 40, )"
                    R"("velocity_max": 20.5714285714285714, "ramp %": 0.3, "load": )" +
                        std::to_string(load)) +
               ", " +
               task("bucket_curl", R"("time_ini": "simultan", "duration": 2, "value_ini": 0, )"
                                   R"("value_fin": 40, "velocity_max": 28.5714285714285714, )"
                                   R"("ramp %": 0.3)") +
               ", " +
               task("bucket_dump", R"("duration": 2, "value_ini": 40, "value_fin": -40, )"
                                   R"("velocity_max": 57.142857142857143, "ramp %": 0.3)");
    };
    const Run a = runText(planText(kPreset, pose, tasks(5000)));
    const Run b = runText(
        planText(R"({"preset": "wheel_loader_19t", "scale_to_mass": 38140})", pose, tasks(10000)));
    checkSameColumns(a, b, {"lift_cyl_pressure_bar", "tilt_cyl_pressure_bar"}, 1e-9, true);
}

// The drawing uses the mechanics' geometry: tip = T, the lift cylinder between its pins at the
// modelled length, colour keys = actuator ids.
void TestWheelLoader::drawing() {
    const auto m = presets().find("wheel_loader_19t");
    const std::set<std::string> actuators = actuatorKeys(*m);
    for (const auto& [th, psi] :
         {std::pair{-32.0, 0.0}, std::pair{44.0, -45.0}, std::pair{0.0, 45.0}}) {
        const std::vector<double> q{3.0, th * kDeg, psi * kDeg};
        const PoseDrawing d = m->poseDrawing(q, 3000);
        QNEAR_ABS(d.tip.x, kL * std::cos(q[1]) + kLk * std::cos(q[2]), 1e-12);
        QNEAR_ABS(d.tip.y, kL * std::sin(q[1]) + kLk * std::sin(q[2]), 1e-12);
        QVERIFY(!d.has_top);
        QVERIFY2(unknownColourKey(d, actuators).isEmpty(),
                 qPrintable(unknownColourKey(d, actuators)));
        bool lift = false, tilt = false, wheel = false;
        for (const PoseShape& sh : d.side) {
            wheel = wheel || sh.kind == ShapeKind::Wheel;
            if (sh.kind != ShapeKind::Cylinder)
                continue;
            if (sh.actuator == "lift") {
                lift = true;
                const double g = 85 * kDeg + q[1];
                const double l = std::sqrt(1.5 * 1.5 + 1 - 3 * std::cos(g));
                QNEAR_ABS(
                    std::hypot(sh.points[1].x - sh.points[0].x, sh.points[1].y - sh.points[0].y), l,
                    1e-9);
            }
            tilt = tilt || sh.actuator == "tilt";
        }
        QVERIFY(lift && tilt && wheel);
    }
}

// The payload state does not depend on the block size; repeated cycles dig and dump alike.
void TestWheelLoader::sequentialBlocks() {
    const Run a = runExample("wheel_loader_v_cycle");
    checkBlocksAgree(a, "wheel_loader_v_cycle");
    if (QTest::currentTestFailed())
        return;
    ComputeOptions two;
    two.schedule.cycle_repeats = 2;
    const Run c = runExample("wheel_loader_v_cycle", two);
    QVERIFY2(c.ok(), qPrintable(allTexts(c.messages)));
    // The cycle boundary (29.0346 s) falls between samples: equal within the trapezoid error.
    QNEAR_REL(c.c.summary.energy_demand_J, 2 * a.c.summary.energy_demand_J, 0.005);
    QNEAR_REL(c.col("payload_kg").maxCoeff(), kMmax, 1e-12);
}

QTEST_APPLESS_MAIN(TestWheelLoader)
#include "test_wheelloader.moc"
