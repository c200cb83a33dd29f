// Excavator (machines.md §1, preset excavator_20t): the spec's checks (a)–(d), the example
// cycle's expected figures, the plan checks, payload growth and dump, scaling (S7), the drive,
// the drawing and the type descriptor.
//
// Expected values come from machines.md; where a test needs more than the quoted figures it
// re-derives them here from the spec's equations (SpecExcavator below, written from the
// spec's text, not from the implementation):
//   D = L_b·u(θ1), φ = θ1 + θ2 − 180°, E = D + L_a·u(φ), ψ = φ + θ3 − 180°, T = E + L_k·u(ψ)
//   τ_A = g·[(m_b·L_b/2 + (m_a + m_kt)·L_b)·cos θ1 + (m_a·L_a/2 + m_kt·L_a)·cos φ
//            + m_kt·(L_k/2)·cos ψ] − M_A,  τ_D, τ_E likewise, M_J = (T − J) × F
//   boom cylinder (S3): l = √(a² + b² − 2ab·cos γ), γ = γ₀ + s·θ1, ρ = s·a·b·sin γ / l
//   swing inertia: I_up + Σ m·(r² + (L·cos α)²/12) + m_kt·r_k², r from the slew axis (+0.15 m)
// (That the example file is canonical is tested with every bundled example in test_listing.)

#include "machinetest.h"

#include "machines/machine.h"

#include <QtTest>

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

using namespace lpg;
using namespace lpgtest;

namespace {

//! The preset's numbers (machines.md §1 table) and the spec's equations.
struct SpecExcavator {
    double Lb = 5.70, La = 2.90, Lk = 1.47;
    double mb = 1800, ma = 950, mk = 970;
    double rA = 0.15;
    double Iup = 41200, mup = 10700, xup = -1.25;

    struct Pose {
        double phi, psi;
        double Dx, Dy, Ex, Ey, Tx, Ty;
    };
    Pose pose(double th1, double th2, double th3) const {
        Pose p;
        p.phi = th1 + th2 - std::numbers::pi;
        p.psi = p.phi + th3 - std::numbers::pi;
        p.Dx = Lb * std::cos(th1);
        p.Dy = Lb * std::sin(th1);
        p.Ex = p.Dx + La * std::cos(p.phi);
        p.Ey = p.Dy + La * std::sin(p.phi);
        p.Tx = p.Ex + Lk * std::cos(p.psi);
        p.Ty = p.Ey + Lk * std::sin(p.psi);
        return p;
    }
    //! Gravity torques (no process force).
    void torques(double th1, double th2, double th3, double payload, double& tA, double& tD,
                 double& tE) const {
        const Pose p = pose(th1, th2, th3);
        const double mkt = mk + payload;
        tE = kG * mkt * (Lk / 2) * std::cos(p.psi);
        tD = kG * (ma * La / 2 + mkt * La) * std::cos(p.phi) + tE;
        tA = kG * (mb * Lb / 2 + (ma + mkt) * Lb) * std::cos(th1) + tD;
    }
    double inertia(double th1, double th2, double th3, double payload) const {
        const Pose p = pose(th1, th2, th3);
        const double xb = rA + Lb / 2 * std::cos(th1);
        const double xa = rA + p.Dx + La / 2 * std::cos(p.phi);
        const double xk = rA + (p.Ex + p.Tx) / 2;
        const double cb = Lb * std::cos(th1), ca = La * std::cos(p.phi);
        return Iup + mb * (xb * xb + cb * cb / 12) + ma * (xa * xa + ca * ca / 12) +
               (mk + payload) * xk * xk;
    }
    static void pinCylinder(double a, double b, double gamma0, double s, double q, double& l,
                            double& rho) {
        const double g = gamma0 + s * q;
        l = std::sqrt(a * a + b * b - 2 * a * b * std::cos(g));
        rho = s * a * b * std::sin(g) / l;
    }
};

const std::string kPreset = R"({"preset": "excavator_20t"})";

} // namespace

class TestExcavator : public QObject {
    Q_OBJECT

private slots:
    void typeAndTasks();
    void columns();
    void poseCheck();
    void poseTorques_data();
    void poseTorques();
    void powerIdentity();
    void materialHandlerLimit();
    void swingEnergy();
    void exampleCycle_data();
    void exampleCycle();
    void payloadGrowthAndDump();
    void planChecks_data();
    void planChecks();
    void drive_data();
    void drive();
    void scaling();
    void drawing();
    void sequentialBlocks();
    void rigidBodyNotAvailable();
};

void TestExcavator::typeAndTasks() {
    checkMachineType("excavator", "Excavator", Category::Construction, {"crawler", "wheeled"},
                     "excavator_20t");
    const MachineType* t = findMachineType("excavator");
    QCOMPARE(std::string(t->variants[1].param), std::string("undercarriage"));
    QCOMPARE(std::string(t->variants[1].value), std::string("wheeled"));
    const auto m = presets().find("excavator_20t");
    QVERIFY(m);
    // DOFs and tasks as machines.md §1 lists them; arm_lower/arm_lift are aliases.
    QCOMPARE(dofIds(*m), (QStringList{"boom", "arm", "bucket", "swing", "travel"}));
    QCOMPARE(taskKindNames(*m),
             (QStringList{"boom_lift", "boom_lower", "arm_in", "arm_out", "bucket_curl",
                          "bucket_dump", "dig", "rotate", "drive", "wait"}));
    QCOMPARE(std::string(m->findTaskKind("arm_lower")->name), std::string("arm_in"));
    QCOMPARE(std::string(m->findTaskKind("arm_lift")->name), std::string("arm_out"));
    QCOMPARE(m->findTaskKind("dig")->dof, 1);
    QCOMPARE(m->findTaskKind("bucket_curl")->direction, -1);
    // m_max = V_b·f_fill·ρ_bank/s_w = 1.19·1.0·1800/1.25 = 1713.6 kg.
    QCOMPARE(m->number(static_cast<std::size_t>(m->findParameter("bucket.volume"))), 1.19);
}

void TestExcavator::columns() {
    const Run r = runExample("excavator_truck_loading");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const QStringList names = channelNames(r);
    for (const char* n : {"boom_angle_deg",       "arm_angle_deg",
                          "bucket_angle_deg",     "bucket_rate_deg_s",
                          "swing_angle_deg",      "travel_position_m",
                          "payload_kg",           "boom_torque_kNm",
                          "boom_cyl_length_m",    "boom_cyl_pressure_bar",
                          "arm_cyl_force_kN",     "bucket_torque_kNm",
                          "bucket_cyl_length_m",  "bucket_cyl_speed_m_s",
                          "bucket_demand_kW",     "swing_inertia_kgm2",
                          "swing_torque_kNm",     "swing_friction_kNm",
                          "swing_recoverable_kW", "drive_force_kN",
                          "drive_demand_kW",      "total_demand_kW",
                          "energy_demand_kWh"})
        QVERIFY2(names.contains(QLatin1String(n)), n);
    for (const QString& n : names)
        QVERIFY2(!n.startsWith(QLatin1String("lift_")) && !n.startsWith(QLatin1String("tilt_")),
                 qPrintable(n));
}

// Check (b): θ1 0°, θ2 90°, θ3 180°, empty.
void TestExcavator::poseCheck() {
    const Run r = runText(planText(kPreset, R"({"boom": 0, "arm": 90, "bucket": 180, "swing": 0})",
                                   task("wait", R"("duration": 0.1)")));
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    QNEAR_ABS(r.at("boom_torque_kNm", 0) * 1e-3, 157.69, 0.005);
    QNEAR_ABS(r.at("arm_torque_kNm", 0), 0.0, 1e-6);
    QNEAR_ABS(r.at("bucket_torque_kNm", 0), 0.0, 1e-6);
    QNEAR_ABS(r.at("boom_cyl_length_m", 0), 2.4432, 5e-5);
    QNEAR_ABS(r.at("boom_torque_kNm", 0) / r.at("boom_cyl_force_kN", 0), 0.9000, 5e-5);
    QNEAR_ABS(r.at("boom_cyl_force_kN", 0) * 1e-3, 175.2, 0.05);
    QNEAR_ABS(r.at("boom_cyl_pressure_bar", 0) * 1e-5, 77.5, 0.05);
    QNEAR_ABS(r.at("payload_kg", 0), 0.0, 0.0);
    // A held joint carries its load at zero power (S1).
    QCOMPARE(r.at("boom_power_kW", 0), 0.0);
}

void TestExcavator::poseTorques_data() {
    QTest::addColumn<double>("th1");
    QTest::addColumn<double>("th2");
    QTest::addColumn<double>("th3");
    QTest::addColumn<double>("load");
    QTest::newRow("check (b)") << 0.0 << 90.0 << 180.0 << 0.0;
    QTest::newRow("dig start") << -10.0 << 150.0 << 150.0 << 0.0;
    QTest::newRow("raised, full") << 38.0 << 110.0 << 70.0 << 1713.6;
    QTest::newRow("reach out, part full") << 10.0 << 160.0 << 120.0 << 800.0;
}

// Gravity torques, boom-cylinder geometry and swing inertia at static poses against the spec's
// equations (SpecExcavator).
void TestExcavator::poseTorques() {
    QFETCH(double, th1);
    QFETCH(double, th2);
    QFETCH(double, th3);
    QFETCH(double, load);
    const std::string pose = "{\"boom\": " + std::to_string(th1) +
                             ", \"arm\": " + std::to_string(th2) +
                             ", \"bucket\": " + std::to_string(th3) + "}";
    const Run r = runText(planText(
        kPreset, pose, task("wait", R"("duration": 0.1, "load": )" + std::to_string(load))));
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const SpecExcavator s;
    double tA = 0, tD = 0, tE = 0;
    s.torques(th1 * kDeg, th2 * kDeg, th3 * kDeg, load, tA, tD, tE);
    QNEAR_ABS(r.at("boom_torque_kNm", 0), tA, 1e-6 * std::max(1.0, std::fabs(tA)));
    QNEAR_ABS(r.at("arm_torque_kNm", 0), tD, 1e-6 * std::max(1.0, std::fabs(tD)));
    QNEAR_ABS(r.at("bucket_torque_kNm", 0), tE, 1e-6 * std::max(1.0, std::fabs(tE)));
    double l = 0, rho = 0;
    SpecExcavator::pinCylinder(0.90, 2.60, 70 * kDeg, +1, th1 * kDeg, l, rho);
    QNEAR_ABS(r.at("boom_cyl_length_m", 0), l, 1e-12);
    QNEAR_ABS(r.at("boom_cyl_force_kN", 0), tA / rho, 1e-6 * std::fabs(tA / rho));
    SpecExcavator::pinCylinder(2.90, 0.75, 195 * kDeg, -1, th2 * kDeg, l, rho);
    QNEAR_ABS(r.at("arm_cyl_length_m", 0), l, 1e-12);
    QNEAR_ABS(r.at("arm_cyl_force_kN", 0), tD / rho, 1e-6 * std::max(1.0, std::fabs(tD / rho)));
    // Bucket cylinder: constant arm ρ_k = −0.36 m.
    QNEAR_ABS(r.at("bucket_cyl_force_kN", 0), tE / -0.36,
              1e-6 * std::max(1.0, std::fabs(tE / 0.36)));
    const double I = s.inertia(th1 * kDeg, th2 * kDeg, th3 * kDeg, load);
    QNEAR_ABS(r.at("swing_inertia_kgm2", 0), I, 1e-9 * I);
}

// Check (a): P_boom + P_arm + P_bucket = g·Σ mᵢ·ẏᵢ + F_t·|v_T| at every sample of the example
// cycle. F_t = k_c·b·h = 100 kPa·1.2 m·0.17 m = 20.4 kN while the dig task (task 1) governs
// and the cutting edge is below the surface y = −2.0 m; the velocities come from the sampled
// joint rates.
void TestExcavator::powerIdentity() {
    const Run r = runExample("excavator_truck_loading");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const SpecExcavator s;
    const auto& th1 = r.col("boom_angle_deg");
    const auto& th2 = r.col("arm_angle_deg");
    const auto& th3 = r.col("bucket_angle_deg");
    const auto& w1 = r.col("boom_rate_deg_s");
    const auto& w2 = r.col("arm_rate_deg_s");
    const auto& w3 = r.col("bucket_rate_deg_s");
    const auto& mp = r.col("payload_kg");
    const auto& Pb = r.col("boom_power_kW");
    const auto& Pa = r.col("arm_power_kW");
    const auto& Pk = r.col("bucket_power_kW");
    const TaskInstance& dig = r.c.schedule.instances.at(0);
    QCOMPARE(dig.task, 0);
    std::size_t cuttingSamples = 0;
    for (Eigen::Index k = 0; k < th1.size(); ++k) {
        const double t = static_cast<double>(k) * r.c.profile.dt;
        const SpecExcavator::Pose p = s.pose(th1[k], th2[k], th3[k]);
        const double phid = w1[k] + w2[k];
        const double psid = phid + w3[k];
        // Vertical velocities of the centres of mass; the tip velocity.
        const double yb = s.Lb / 2 * std::cos(th1[k]) * w1[k];
        const double yD = s.Lb * std::cos(th1[k]) * w1[k];
        const double ya = yD + s.La / 2 * std::cos(p.phi) * phid;
        const double yE = yD + s.La * std::cos(p.phi) * phid;
        const double yk = yE + s.Lk / 2 * std::cos(p.psi) * psid;
        const double vx = -s.Lb * std::sin(th1[k]) * w1[k] - s.La * std::sin(p.phi) * phid -
                          s.Lk * std::sin(p.psi) * psid;
        const double vy = yE + s.Lk * std::cos(p.psi) * psid;
        const double speed = std::hypot(vx, vy);
        const bool digging = t >= dig.start_s - 1e-9 && t < dig.end_s && p.Ty < -2.0;
        const double Ft = digging && speed > 0 ? 100e3 * 1.2 * 0.17 : 0.0;
        cuttingSamples += Ft > 0;
        const double rhs = kG * (s.mb * yb + s.ma * ya + (s.mk + mp[k]) * yk) + Ft * speed;
        const double lhs = Pb[k] + Pa[k] + Pk[k];
        const QString d = powerBalanceDifference(t, "P_boom + P_arm + P_bucket", lhs, rhs);
        if (!d.isEmpty())
            QFAIL(qPrintable(d));
    }
    QVERIFY(cuttingSamples > 500); // the whole dig runs below the surface
}

// Check (c): with L_k → 0 and no process force the torques are the material handler's
// (model.md §4.2) with m_tip = m_k + payload: the same plan on the material-handler preset
// given the excavator's lengths and masses (grapple = bucket) gives the same boom and arm
// torques and powers at every sample.
void TestExcavator::materialHandlerLimit() {
    const std::string tasks =
        task("boom_lift", R"("time_ini": 0, "duration": 4, "value_ini": -10, "value_fin": 40, )"
                          R"("velocity_max": 16.6667, "ramp %": 0.25, "load": 1200)") +
        ", " +
        task("arm_lift", R"("time_ini": "simultan", "duration": 4, "value_ini": 150, )"
                         R"("value_fin": 80, "velocity_max": 23.3333, "ramp %": 0.25)") +
        ", " + task("wait", R"("duration": 0.5, "load": 300)");
    const std::string pose = R"("boom": -10, "arm": 150, "swing": 0)";
    const Run e =
        runText(planText(R"({"preset": "excavator_20t", "overrides": {"L_bucket": 1e-9}})",
                         "{" + pose + R"(, "bucket": 150})", tasks));
    QVERIFY2(e.ok(), qPrintable(allTexts(e.messages)));
    const Run h = runText(
        planText(R"({"preset": "material_handler_35t", "overrides": {"L_boom": 5.7, "L_arm": 2.9, )"
                 R"("m_boom": 1800, "m_arm": 950, "m_grapple": 970, )"
                 R"("a_max": {"boom": 0, "arm": 0, "swing": 0, "travel": 0}}})",
                 "{" + pose + "}", tasks));
    QVERIFY2(h.ok(), qPrintable(allTexts(h.messages)));
    QCOMPARE(e.col("boom_torque_kNm").size(), h.col("boom_torque_kNm").size());
    for (const char* c : {"boom_torque_kNm", "arm_torque_kNm", "boom_power_kW", "arm_power_kW"}) {
        const Eigen::ArrayXd d = (e.col(c) - h.col(c)).abs();
        const double scale = std::max(1.0, h.col(c).abs().maxCoeff());
        QVERIFY2(
            d.maxCoeff() <= 1e-6 * scale,
            qPrintable(QStringLiteral("%1 differs by %2").arg(QLatin1String(c)).arg(d.maxCoeff())));
    }
    QCOMPARE(e.at("payload_kg", 0), 1200.0);
    // The bucket torque vanishes with L_k.
    QVERIFY(e.col("bucket_torque_kNm").abs().maxCoeff() < 1e-3);
}

// Check (d): swing with the front frozen and μ = 0: ∫max(P, 0) dt = ½·I·ω_max², net energy 0.
// Pose θ1 0°, θ2 90°, θ3 180°: x_b = 0.15 + 2.85 = 3.00 m, x_a = x_k = 0.15 + 5.70 = 5.85 m,
// cos φ = cos ψ = 0, so I = 41 200 + 1800·(3.00² + 5.70²/12) + (950 + 970)·5.85²
// = 41 200 + 21 073.5 + 65 707.2 = 127 980.7 kg m². rotate 0→90° in 4 s at 30°/s, r 0.25 (as
// set: 30·4·0.75 = 90), Δt = 1 ms; the trapezoid error at the two power jumps is about
// I·a·ω·Δt/2 = 18 J each.
void TestExcavator::swingEnergy() {
    const Run r =
        runText(planText(R"({"preset": "excavator_20t", "overrides": {"mu": 0}})",
                         R"({"boom": 0, "arm": 90, "bucket": 180, "swing": 0})",
                         task("rotate", R"("duration": 4, "value_ini": 0, "value_fin": 90, )"
                                        R"("velocity_max": 30, "ramp %": 0.25)"),
                         0.001));
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const double I = 127980.7;
    QNEAR_ABS(r.at("swing_inertia_kgm2", 0), I, 0.05);
    const double w = 30 * kDeg;
    const double E = 0.5 * I * w * w; // 17 543.4 J
    const Eigen::ArrayXd P = r.col("swing_power_kW");
    QNEAR_REL(r.integral(P.max(0.0)), E, 0.005);
    QNEAR_ABS(r.integral(P), 0.0, 0.005 * E);
    QNEAR_REL(r.integral("swing_recoverable_kW"), E, 0.005);
    QCOMPARE(r.col("swing_friction_kNm").abs().maxCoeff(), 0.0);
    // ω_max is reached: the rate column peaks at 30°/s.
    QNEAR_ABS(r.col("swing_rate_deg_s").maxCoeff(), w, 1e-12);
}

void TestExcavator::exampleCycle_data() {
    QTest::addColumn<QString>("quantity");
    QTest::addColumn<double>("expected");
    // machines.md §1 "Expected (18 s, payload 1.71 t): …".
    QTest::newRow("cycle time [s]") << "cycle" << 18.0;
    QTest::newRow("payload [t]") << "payload" << 1.71;
    QTest::newRow("peak demand boom [kW]") << "peak boom" << 61.0;
    QTest::newRow("peak demand arm [kW]") << "peak arm" << 26.0;
    QTest::newRow("peak demand bucket [kW]") << "peak bucket" << 13.0;
    QTest::newRow("peak demand swing [kW]") << "peak swing" << 39.0;
    QTest::newRow("peak simultaneous [kW]") << "peak total" << 98.0;
    QTest::newRow("peak / engine 121 kW") << "engine share" << 0.81;
    QTest::newRow("energy per cycle [kJ]") << "energy" << 462.0;
    QTest::newRow("mean demand [kW]") << "mean" << 25.6;
    QTest::newRow("dig work [kJ]") << "dig work" << 121.0;
    QTest::newRow("recoverable [kJ]") << "recoverable" << 232.0;
    QTest::newRow("recoverable, boom lowering [kJ]") << "recoverable boom" << 156.0;
    QTest::newRow("recoverable, swing braking [kJ]") << "recoverable swing" << 61.0;
    QTest::newRow("boom pressure max [bar]") << "boom pressure" << 156.0;
    QTest::newRow("swing torque max [kNm]") << "swing torque" << 68.5;
}

// The example cycle reproduces every expected figure of machines.md §1 within 3 %.
void TestExcavator::exampleCycle() {
    QFETCH(QString, quantity);
    QFETCH(double, expected);
    static const Run r = runExample("excavator_truck_loading");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const Summary& s = r.c.summary;
    const std::map<QString, double> computed = {
        {"cycle", s.cycle_time_s},
        {"payload", r.col("payload_kg").maxCoeff() * 1e-3},
        {"peak boom", r.actuator("boom").peak_demand.value * 1e-3},
        {"peak arm", r.actuator("arm").peak_demand.value * 1e-3},
        {"peak bucket", r.actuator("bucket").peak_demand.value * 1e-3},
        {"peak swing", r.actuator("swing").peak_demand.value * 1e-3},
        {"peak total", s.peak_total_demand.value * 1e-3},
        {"engine share", s.peak_total_demand.value * 1e-3 / 121.0},
        {"energy", s.energy_demand_J * 1e-3},
        {"mean", s.mean_power_W * 1e-3},
        {"dig work", r.integral("cutting_power_kW") * 1e-3},
        {"recoverable", s.energy_recoverable_J * 1e-3},
        {"recoverable boom", r.actuator("boom").energy_recoverable_J * 1e-3},
        {"recoverable swing", r.actuator("swing").energy_recoverable_J * 1e-3},
        {"boom pressure", r.actuator("boom").peak_pressure->value * 1e-5},
        {"swing torque", r.actuator("swing").peak_torque->value * 1e-3},
    };
    QNEAR_REL(computed.at(quantity), expected, 0.03);
    // The cycle passes the plan checks: no warnings, no errors.
    QCOMPARE(r.messages.count(Severity::Warning), std::size_t(0));
}

// S6: while cutting the payload grows at ρ_bank·b·h·|v_T| (trapezoid in time) up to
// m_max = 1713.6 kg; the dump (task 6, θ3 70°→175°) ramps it linearly to 0 with its progress.
void TestExcavator::payloadGrowthAndDump() {
    const Run r = runExample("excavator_truck_loading");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const auto& mp = r.col("payload_kg");
    const auto& speedFrom = r.col("cutting_force_kN");
    const auto& power = r.col("cutting_power_kW");
    const double mmax = 1.19 * 1.0 * 1800 / 1.25;
    QNEAR_ABS(mp.maxCoeff(), mmax, 1e-9);
    // Growth: Δm = Δt/2·(ṁ_{k−1} + ṁ_k), ṁ = ρ·b·h·|v_T| = 1800·1.2·0.17·(P_cut / F_t).
    double m = 0, lastRate = 0;
    const double dt = r.c.profile.dt;
    Eigen::Index capped = -1;
    for (Eigen::Index k = 0; k < mp.size() && capped < 0; ++k) {
        const double rate = speedFrom[k] > 0 ? 1800 * 1.2 * 0.17 * power[k] / speedFrom[k] : 0.0;
        if (k > 0)
            m = std::min(mmax, m + 0.5 * dt * (rate + lastRate));
        lastRate = rate;
        QNEAR_ABS(mp[k], m, 1e-9 * mmax);
        if (m >= mmax)
            capped = k;
    }
    QVERIFY(capped > 0);
    QVERIFY(static_cast<double>(capped) * dt < 5.5); // full before the dig ends
    // Dump.
    const TaskInstance& dump = r.c.schedule.instances.at(5);
    QCOMPARE(dump.task, 5);
    const auto& th3 = r.col("bucket_angle_deg");
    std::size_t n = 0;
    for (Eigen::Index k = 0; k < mp.size(); ++k) {
        const double t = static_cast<double>(k) * dt;
        if (t < dump.start_s + 1e-9 || t > dump.end_s)
            continue;
        const double progress = (th3[k] - 70 * kDeg) / (105 * kDeg);
        QNEAR_ABS(mp[k], mmax * (1 - progress), 1e-6);
        ++n;
    }
    QVERIFY(n > 150);
    QCOMPARE(mp[mp.size() - 1], 0.0);
}

void TestExcavator::planChecks_data() {
    addPlanCheckColumns();
    const QString preset = QString::fromStdString(kPreset);
    const QString pose = QStringLiteral(R"({"boom": 0, "arm": 90, "bucket": 180, "swing": 0})");
    const QString wait = QStringLiteral(R"({"task": "wait", "params": {"duration": 1}})");
    // Boom cylinder at θ1 = 60°: γ = 130°, l = √(0.81 + 6.76 + 4.68·0.6428) = 3.252 m > 3.17 m.
    QTest::newRow("boom cylinder beyond its stroke")
        << preset << pose
        << R"({"task": "boom_lift", "params": {"duration": 4, "value_ini": 0, "value_fin": 60, "velocity_max": 20, "ramp %": 0.25}})"
        << "check.limit"
        << "machine.boom_cylinder.l_max" << int(Severity::Warning);
    // Arm cylinder at θ2 = 30°: γ = 165°, l = √(8.9725 + 4.35·0.9659) = 3.60 m > 3.59 m.
    QTest::newRow("arm cylinder beyond its stroke")
        << preset << pose
        << R"({"task": "arm_in", "params": {"duration": 4, "value_ini": 90, "value_fin": 30, "velocity_max": 20, "ramp %": 0.25}})"
        << "check.limit"
        << "machine.arm_cylinder.l_max" << int(Severity::Warning);
    // Pose (b): 77.5 bar in the boom cylinders, above a 50 bar relief setting.
    QTest::newRow("p_max") << R"({"preset": "excavator_20t", "overrides": {"p_max_bar": 50}})"
                           << pose << wait << "check.limit"
                           << "machine.p_max_bar" << int(Severity::Warning);
    // I·ψ̈ = 127 981 kg m²·(90°/s² in rad) = 201 kNm > 74 kNm.
    QTest::newRow("swing torque limit")
        << preset << pose
        << R"({"task": "rotate", "params": {"duration": 2, "value_ini": 0, "value_fin": 90, "velocity_max": 90, "ramp %": 0.5}})"
        << "check.limit"
        << "machine.swing_motor.torque_max_kNm" << int(Severity::Warning);
    // θ1 = −70°: γ = 0, the boom cylinder line passes through A.
    QTest::newRow("boom moment arm vanishes")
        << preset << QStringLiteral(R"({"boom": -70, "arm": 90, "bucket": 180})") << wait
        << "mechanics.moment_arm"
        << "boom" << int(Severity::Error);
    const QString dig = QStringLiteral(
        R"({"task": "dig", "params": {"duration": 4, "value_ini": 150, "value_fin": 90, "velocity_max": 20, "ramp %": 0.25%1}})");
    const QString digPose = QStringLiteral(R"({"boom": -10, "arm": 150, "bucket": 150})");
    QTest::newRow("dig without soil") << preset << digPose << dig.arg(QString()) << "task.missing"
                                      << "soil_class" << int(Severity::Error);
    QTest::newRow("dig soil class 3.5")
        << preset << digPose << dig.arg(QStringLiteral(R"(, "soil_class": 3.5)")) << "task.range"
        << "soil_class" << int(Severity::Error);
    QTest::newRow("dig soil class 6")
        << preset << digPose << dig.arg(QStringLiteral(R"(, "soil_class": 6)")) << "task.range"
        << "soil_class" << int(Severity::Error);
    QTest::newRow("dig with soil_class and k_c")
        << preset << digPose << dig.arg(QStringLiteral(R"(, "soil_class": 4, "k_c": 80)"))
        << "task.combination"
        << "k_c" << int(Severity::Warning);
    QTest::newRow("dig deeper than the bucket")
        << preset << digPose << dig.arg(QStringLiteral(R"(, "k_c": 80, "cut_depth": 2)"))
        << "task.combination"
        << "cut_depth" << int(Severity::Warning);
    QTest::newRow("rod not smaller than bore")
        << R"({"preset": "excavator_20t", "overrides": {"arm_cylinder": {"rod_mm": 140}}})" << pose
        << wait << "machine.range"
        << "machine.arm_cylinder.rod_mm" << int(Severity::Error);
    QTest::newRow("stroke l_min ≥ l_max")
        << R"({"preset": "excavator_20t", "overrides": {"bucket_cylinder": {"l_max": 1.5}}})"
        << pose << wait << "machine.range"
        << "machine.bucket_cylinder.l_max" << int(Severity::Error);
    QTest::newRow("cylinder sense 0")
        << R"({"preset": "excavator_20t", "overrides": {"boom_cylinder": {"s": 0}}})" << pose
        << wait << "machine.range"
        << "machine.boom_cylinder.s" << int(Severity::Error);
}

// The plan checks of machines.md §1 and the parameter and task validation.
void TestExcavator::planChecks() {
    checkPlanMessage();
}

void TestExcavator::drive_data() {
    QTest::addColumn<QString>("params");
    QTest::addColumn<double>("f");
    QTest::newRow("machine default: crawler") << QString() << 0.06;
    QTest::newRow("undercarriage wheeled")
        << QStringLiteral(R"(, "undercarriage": "wheeled")") << 0.02;
    QTest::newRow("rolling_resistance") << QStringLiteral(R"(, "rolling_resistance": 0.1)") << 0.1;
}

// S5 at constant speed: F = f·m·g + ½·ρ·c_dA·v², m = 22 500 kg, c_dA 7 m², v = 1 m/s; demand
// P/η_d with η_d = 0.90.
void TestExcavator::drive() {
    QFETCH(QString, params);
    QFETCH(double, f);
    const Run r = runText(planText(
        kPreset, R"({"travel": 0})",
        task("drive", R"("duration": 12, "value_ini": 0, "value_fin": 10, "velocity_max": 1, )"
                      R"("ramp %": 0.1666666666666667)" +
                          params.toStdString())));
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const std::size_t k = 600; // t = 6 s, constant speed
    QNEAR_ABS(r.at("travel_speed_m_s", k), 1.0, 1e-9);
    const double F = f * 22500 * kG + 0.5 * 1.2 * 7 * 1.0;
    QNEAR_ABS(r.at("drive_force_kN", k), F, 1e-6 * F);
    QNEAR_ABS(r.at("drive_demand_kW", k), F / 0.9, 1e-6 * F);
}

// S7: scaled to twice the mass (masses × 2, lengths × 2^(1/3), bores × √2, bucket volume × 2,
// bucket width × 2^(1/3)) with twice the payload, the cylinder pressures are unchanged at every
// sample of a motion; k_c and the efficiencies do not scale.
void TestExcavator::scaling() {
    const auto ref = presets().find("excavator_20t");
    const auto scaled = scaleMachine(*ref, 45000);
    const double k = 2, l = std::cbrt(2.0);
    QNEAR_REL(parameter(*scaled, "bucket.volume"), 1.19 * k, 1e-12);
    QNEAR_REL(parameter(*scaled, "bucket.width"), 1.2 * l, 1e-12);
    QNEAR_REL(parameter(*scaled, "L_boom"), 5.7 * l, 1e-12);
    QNEAR_REL(parameter(*scaled, "boom_cylinder.bore_mm"), 120 * std::sqrt(k), 1e-12);
    QNEAR_REL(parameter(*scaled, "upper_structure.I"), 41200 * std::pow(k, 5.0 / 3.0), 1e-12);
    QCOMPARE(parameter(*scaled, "soil.k_c_class4_kPa"), 100.0);
    QCOMPARE(parameter(*scaled, "eta_drive"), 0.9);
    QCOMPARE(parameter(*scaled, "boom_cylinder.gamma0_deg"), 70.0);

    const std::string pose = R"({"boom": -10, "arm": 150, "bucket": 150, "swing": 0})";
    auto tasks = [](double load) {
        return task("boom_lift",
                    R"("duration": 4, "value_ini": -10, "value_fin": 30, )"
                    R"("velocity_max": 13.3333333333333333, "ramp %": 0.25, "load": )" +
                        std::to_string(load)) +
               ", " +
               task("arm_out", R"("time_ini": "simultan", "duration": 4, "value_ini": 150, )"
                               R"("value_fin": 100, "velocity_max": 16.66666666666667, )"
                               R"("ramp %": 0.25)") +
               ", " +
               task("bucket_curl", R"("time_ini": "simultan", "duration": 4, "value_ini": 150, )"
                                   R"("value_fin": 90, "velocity_max": 20, "ramp %": 0.25)");
    };
    const Run a = runText(planText(kPreset, pose, tasks(1000)));
    const Run b = runText(
        planText(R"({"preset": "excavator_20t", "scale_to_mass": 45000})", pose, tasks(2000)));
    checkSameColumns(a, b,
                     {"boom_cyl_pressure_bar", "arm_cyl_pressure_bar", "bucket_cyl_pressure_bar"},
                     1e-9, true);
    if (QTest::currentTestFailed())
        return;
    // Forces and powers grow with the mass.
    QNEAR_REL(b.col("boom_cyl_force_kN").abs().maxCoeff(),
              k * a.col("boom_cyl_force_kN").abs().maxCoeff(), 1e-9);
}

// The drawing uses the mechanics' geometry: tip = the cutting edge T, cylinders between their
// pins at the modelled length, colour keys = actuator ids of the channels.
void TestExcavator::drawing() {
    const auto m = presets().find("excavator_20t");
    const std::set<std::string> actuators = actuatorKeys(*m);
    const SpecExcavator s;
    for (const auto& [t1, t2, t3] : {std::tuple{-10.0, 150.0, 150.0}, std::tuple{38.0, 110.0, 70.0},
                                     std::tuple{0.0, 90.0, 180.0}}) {
        const std::vector<double> q{t1 * kDeg, t2 * kDeg, t3 * kDeg, 30 * kDeg, 0.0};
        const PoseDrawing d = m->poseDrawing(q, 900);
        const SpecExcavator::Pose p = s.pose(q[0], q[1], q[2]);
        QNEAR_ABS(d.tip.x, p.Tx, 1e-12);
        QNEAR_ABS(d.tip.y, p.Ty, 1e-12);
        QVERIFY(d.has_top);
        QVERIFY(!d.top.empty());
        QVERIFY2(unknownColourKey(d, actuators).isEmpty(),
                 qPrintable(unknownColourKey(d, actuators)));
        int cylinders = 0;
        bool payload = false;
        for (const PoseShape& sh : d.side) {
            payload = payload || sh.kind == ShapeKind::Payload;
            if (sh.kind != ShapeKind::Cylinder)
                continue;
            ++cylinders;
            QCOMPARE(sh.points.size(), std::size_t(2));
            const double len =
                std::hypot(sh.points[1].x - sh.points[0].x, sh.points[1].y - sh.points[0].y);
            double l = 0, rho = 0;
            if (sh.actuator == "boom") {
                SpecExcavator::pinCylinder(0.90, 2.60, 70 * kDeg, +1, q[0], l, rho);
                QNEAR_ABS(len, l, 1e-9);
            } else if (sh.actuator == "arm") {
                SpecExcavator::pinCylinder(2.90, 0.75, 195 * kDeg, -1, q[1], l, rho);
                QNEAR_ABS(len, l, 1e-9);
            }
        }
        QCOMPARE(cylinders, 3);
        QVERIFY(payload);
    }
}

// The payload is a state carried from sample to sample: the result must not depend on the
// block size or the thread count, and every cycle of a repeated plan digs and dumps alike.
void TestExcavator::sequentialBlocks() {
    const Run a = runExample("excavator_truck_loading");
    checkBlocksAgree(a, "excavator_truck_loading");
    if (QTest::currentTestFailed())
        return;
    ComputeOptions three;
    three.schedule.cycle_repeats = 3;
    three.block_size = 100;
    const Run c = runExample("excavator_truck_loading", three);
    QVERIFY2(c.ok(), qPrintable(allTexts(c.messages)));
    // The cycle boundary (18.0042 s) falls between grid samples, so the cycles are sampled at
    // shifted phases: equal within the trapezoid error.
    QNEAR_REL(c.c.summary.energy_demand_J, 3 * a.c.summary.energy_demand_J, 0.005);
    const auto& m3 = c.col("payload_kg");
    const double T = c.c.schedule.cycle_time_s;
    const double dt = c.c.profile.dt;
    for (int cycle = 0; cycle < 3; ++cycle) {
        double lo = 1e9, hi = 0;
        for (Eigen::Index k = 0; k < m3.size(); ++k) {
            const double t = static_cast<double>(k) * dt;
            if (t >= cycle * T && t < (cycle + 1) * T) {
                lo = std::min(lo, m3[k]);
                hi = std::max(hi, m3[k]);
            }
        }
        QCOMPARE(lo, 0.0);
        QNEAR_ABS(hi, 1713.6, 1e-9);
    }
}

void TestExcavator::rigidBodyNotAvailable() {
    const std::string text = planText(kPreset, R"({"boom": 0, "arm": 90, "bucket": 180})",
                                      task("wait", R"("duration": 0.1)"));
    std::string rigid = text;
    rigid.insert(rigid.find(R"("initial_pose")"), R"("dynamics": "rigid_body", )");
    const Run r = runText(rigid);
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    const auto w = withCode(r.messages, "mechanics.dynamics");
    QCOMPARE(w.size(), std::size_t(1));
    QVERIFY(w.front().severity == Severity::Warning);
    QCOMPARE(withCode(runText(text).messages, "mechanics.dynamics").size(), std::size_t(0));
}

QTEST_APPLESS_MAIN(TestExcavator)
#include "test_excavator.moc"
