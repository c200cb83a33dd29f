// The counterbalance forklift (machines.md §4): the spec's checks (a)–(c), the example
// `forklift_vdi60_cycle` against the spec's expected figures (within 3 %), the plan checks
// (capacity, rated speeds, adhesion), sign conventions, S7 scaling and the pose drawing.
//
// Every expected number comes from machines.md §4 or is derived by hand from its equations:
//   Q_h = (m_L + m_c)·g + m_im·g/2; F_lift = 2·Q_h/η_m (raise), 2·Q_h·η_m (lower); v = ḣ/2;
//   τ_β = g·Σ mᵢ·(uᵢ·cos β − wᵢ·sin β); F_tilt = τ_β/ρ; drive S5 with m = m_truck + m_L.
// Preset: m_truck 4300, m_L 2500 (rated), m_c 250, m_im 300, m_om 350 kg, η_m 0.85, u_f 0.45,
// z_p 0.35, h_L 1.0, c 0.5 m, ρ −0.55 m, δ 1.08, f 0.015, η_d 0.90; lift 2 × Ø50 mm plungers,
// tilt 2 × Ø63/35 mm.
// (That the example file is canonical and passes the plan checks is tested with every bundled
// example in test_listing.)

#include "machinetest.h"

#include "machines/forklift.h"
#include "machines/machinejson.h"
#include "plan/planvalidator.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <set>

using namespace lpg;
using namespace lpgtest;

namespace {

//! A plan on the preset: `tasks`, `pose` the initial_pose object ("" for none).
std::string plan(const std::string& tasks, const std::string& pose = {}) {
    return planText(preset("forklift_2_5t"), pose, tasks);
}

const double kLiftArea = 2 * std::numbers::pi * 0.05 * 0.05 / 4;
const double kTiltPiston = 2 * std::numbers::pi * 0.063 * 0.063 / 4;
const double kTiltAnnulus = 2 * std::numbers::pi * (0.063 * 0.063 - 0.035 * 0.035) / 4;

//! τ_β by hand (machines.md §4) for the preset.
double tiltTorqueByHand(double h, double beta, double mL) {
    const double c = std::cos(beta), s = std::sin(beta);
    auto m = [&](double mass, double u, double w) { return mass * (u * c - w * s); };
    return kG * (m(mL, 0.45 + 0.5, h + 0.5 - 0.35) + m(250, 0.45 - 0.1, h + 0.3 - 0.35) +
                 m(300, 0.1, h / 2 + 1.0) + m(350, 0.1, 1.1));
}

} // namespace

class TestForklift : public QObject {
    Q_OBJECT

private slots:
    void raiseAndLowerEnergy();
    void outAndBackDrive();
    void tiltPose();
    void exampleCycle();
    void powerIdentities();
    void capacityWarning();
    void speedWarnings_data();
    void speedWarnings();
    void adhesionWarning();
    void scalingKeepsPressures();
    void poseDrawing();
    void columns();
};

// Check (a): per raise [(m_L + m_c)·g·Δh + m_im·g·Δh/2]/η_m = 56.90 kJ demand; per lowering
// the same work × η_m = 41.11 kJ recoverable.
void TestForklift::raiseAndLowerEnergy() {
    const double work = (2500 + 250) * kG * 1.7 + 300 * kG * 1.7 / 2;
    QNEAR_REL(work / 0.85, 56.90e3, 0.0005);
    QNEAR_REL(work * 0.85, 41.11e3, 0.0005);
    const Run r = runExample("forklift_vdi60_cycle");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    for (int raise : {0, 7}) {
        QNEAR_REL(r.taskEnergy(raise, "lift"), 56.90e3, 0.001);
        QNEAR_REL(r.integral("lift_demand_kW", r.taskStart(raise), r.taskEnd(raise)), work / 0.85,
                  0.001);
    }
    for (int lower : {2, 9})
        QNEAR_REL(r.integral("lift_recoverable_kW", r.taskStart(lower), r.taskEnd(lower)), 41.11e3,
                  0.001);
}

// Check (b): level out-and-back drive, signed wheel work 2·f·m·g·L = 2·0.015·6800·9.81·30 =
// 60.04 kJ (the inertia terms cancel). The power jumps at the ends of the ramps by δ·m·a·v
// ≈ 22 kW; each jump carries a trapezoid error up to 22 kW·Δt/2 = 0.11 kJ (model.md §3).
void TestForklift::outAndBackDrive() {
    QNEAR_REL(2 * 0.015 * 6800 * kG * 30, 60.04e3, 0.0005);
    const Run r = runExample("forklift_vdi60_cycle");
    QVERIFY(r.ok());
    QNEAR_REL(r.integral("drive_power_kW", 0, r.c.summary.duration_s), 60.04e3, 0.008);
    QNEAR_REL(r.c.summary.findActuator("drive")->energy_power_J, 60.04e3, 0.008);
    // Cruise: F = f·m·g; reversing (ẋ < 0) flips the rolling resistance, not the power's sign.
    const Eigen::Index out = r.sampleAt(23);
    const Eigen::Index back = r.sampleAt(53);
    QNEAR_REL(r.col("drive_force_kN")[out], 0.015 * 6800 * kG, 1e-12);
    QNEAR_REL(r.col("drive_force_kN")[back], -0.015 * 6800 * kG, 1e-12);
    QVERIFY(r.col("drive_power_kW")[back] > 0);
}

// Check (c): pose β 0, h 0.3 m, rated load: τ_β = 24.79 kNm → F_tilt = τ/ρ = −45.1 kN (pull).
void TestForklift::tiltPose() {
    const auto machine = presets().find("forklift_2_5t");
    QVERIFY(machine);
    const auto& fl = dynamic_cast<const Forklift&>(*machine);
    QNEAR_REL(tiltTorqueByHand(0.3, 0, 2500), 24.79e3, 0.0005);
    QNEAR_REL(Forklift::tiltTorque(fl.params, 0.3, 0, 2500), 24.79e3, 0.0005);
    QNEAR_REL(Forklift::tiltTorque(fl.params, 1.7, 0.1, 1200), tiltTorqueByHand(1.7, 0.1, 1200),
              1e-12);
    // Through the evaluator: a wait at that pose with the rated load.
    LPG_RUN(r, plan(R"({"task": "wait", "params": {"time_ini": 0, "duration": 1, "load": 2500}})",
                    R"({"travel": 0, "lift": 0.3, "tilt": 0})"));
    QNEAR_REL(r.col("tilt_torque_kNm")[50], 24.79e3, 0.0005);
    QNEAR_REL(r.col("tilt_cyl_force_kN")[50], -45.1e3, 0.001);
    QNEAR_REL(r.col("tilt_cyl_pressure_bar")[50], 24795.0 / 0.55 / kTiltAnnulus, 0.0005);
    QCOMPARE(r.col("tilt_power_kW")[50], 0.0);
    // Lift held with the load: 2·Q_h at rest, p = F/A.
    const double Q = (2500 + 250) * kG + 300 * kG / 2;
    QNEAR_REL(r.col("lift_cyl_force_kN")[50], 2 * Q, 1e-12);
    QNEAR_REL(r.col("lift_cyl_pressure_bar")[50], 2 * Q / kLiftArea, 1e-12);
}

// The example cycle against machines.md §4's expected figures (within 3 %; "tilt 4 kJ" is
// quoted to a whole kJ and compared at that precision).
void TestForklift::exampleCycle() {
    const Run r = runExample("forklift_vdi60_cycle");
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    for (const Message& m : r.messages.items())
        QVERIFY2(m.severity != Severity::Warning, m.text.c_str());
    const Summary& s = r.c.summary;
    const ActuatorSummary* lift = s.findActuator("lift");
    const ActuatorSummary* tilt = s.findActuator("tilt");
    const ActuatorSummary* drive = s.findActuator("drive");
    QVERIFY(lift && tilt && drive);
    QNEAR_REL(s.cycle_time_s, 60.0, 0.03);
    // Peaks: drive 27.8, lift 14.9 kW (F 66.9 kN, 170 bar), tilt 2.0 kW.
    QNEAR_REL(drive->peak_demand.value, 27.8e3, 0.03);
    QNEAR_REL(lift->peak_demand.value, 14.9e3, 0.03);
    QNEAR_REL(lift->peak_force->value, 66.9e3, 0.03);
    QNEAR_REL(lift->peak_pressure->value, 170e5, 0.03);
    QNEAR_REL(tilt->peak_demand.value, 2.0e3, 0.03);
    // 250 kJ per cycle (lift 116, drive 130, tilt 4) = 4.2 kWh/h at the actuators.
    QNEAR_REL(s.energy_demand_J, 250e3, 0.03);
    QNEAR_REL(lift->energy_demand_J, 116e3, 0.03);
    QNEAR_REL(drive->energy_demand_J, 130e3, 0.03);
    QVERIFY2(std::fabs(tilt->energy_demand_J - 4e3) <= 0.5e3,
             qPrintable(QString::number(tilt->energy_demand_J)));
    QNEAR_REL(s.energy_per_hour_J / 3.6e6, 4.2, 0.03);
    // Recoverable: lowering 82 kJ; braking 57 kJ at the wheels (∫max(0, −P_w) dt). The drive's
    // recoverable channel is −P_w·η_d (model.md §4.5, which S4 names for traction), so it holds
    // 57·0.90; the spec's total 143 = 82 + 57 + 4 counts braking at the wheels (see
    // docs/machines-agri-industry.md): with η_d it is 143 − 57·0.10 = 137.3 kJ.
    QNEAR_REL(lift->energy_recoverable_J, 82e3, 0.03);
    const Eigen::ArrayXd& P = r.col("drive_power_kW");
    double braking = 0;
    for (Eigen::Index k = 0; k + 1 < P.size(); ++k)
        braking += 0.5 * r.c.profile.dt * (std::max(0.0, -P[k]) + std::max(0.0, -P[k + 1]));
    QNEAR_REL(braking, 57e3, 0.03);
    QNEAR_REL(drive->energy_recoverable_J, 0.90 * braking, 1e-9);
    QNEAR_REL(s.energy_recoverable_J, 143e3 - 0.10 * 57e3, 0.03);
    QNEAR_REL(s.energy_recoverable_J + (braking - drive->energy_recoverable_J), 143e3, 0.03);
}

// P = F·v for both cylinders at every sample; P_lift = Q_h·ḣ/η_m raising, Q_h·η_m·ḣ lowering;
// P_tilt = τ·β̇; the sign conventions of the tilt cylinder (ρ < 0: tilting back pulls).
void TestForklift::powerIdentities() {
    const Run r = runExample("forklift_vdi60_cycle");
    QVERIFY(r.ok());
    const Eigen::ArrayXd& hd = r.col("lift_speed_m_s");
    const Eigen::ArrayXd& bd = r.col("tilt_rate_deg_s");
    const Eigen::ArrayXd& b = r.col("tilt_angle_deg");
    const Eigen::ArrayXd& h = r.col("lift_position_m");
    const Eigen::ArrayXd& mL = r.col("payload_kg");
    const double Q = (2500 + 250) * kG + 300 * kG / 2;
    for (Eigen::Index k = 0; k < hd.size(); ++k) {
        const double Pl = r.col("lift_power_kW")[k];
        QNEAR_REL(Pl, r.col("lift_cyl_force_kN")[k] * r.col("lift_cyl_speed_m_s")[k], 1e-12);
        QCOMPARE(mL[k], 2500.0);
        if (hd[k] > 0)
            QNEAR_REL(Pl, Q * hd[k] / 0.85, 1e-12);
        if (hd[k] < 0) {
            QNEAR_REL(Pl, Q * 0.85 * hd[k], 1e-12);
            // Lowering: demand p_back·A·|v| of the plunger (model.md §4.3 with rod 0).
            QNEAR_REL(r.col("lift_demand_kW")[k], 2.5e5 * kLiftArea * std::fabs(hd[k] / 2), 1e-12);
        }
        const double tau = tiltTorqueByHand(h[k], b[k], mL[k]);
        QNEAR_REL(r.col("tilt_torque_kNm")[k], tau, 1e-12);
        QNEAR_REL(r.col("tilt_power_kW")[k], tau * bd[k], 1e-9);
        QNEAR_REL(r.col("tilt_cyl_speed_m_s")[k], -0.55 * bd[k], 1e-12);
        if (bd[k] > 0) { // tilting back: the cylinders retract and pull, annulus side
            QVERIFY(r.col("tilt_cyl_force_kN")[k] < 0);
            QVERIFY(r.col("tilt_cyl_speed_m_s")[k] < 0);
            QNEAR_REL(r.col("tilt_cyl_pressure_bar")[k],
                      -r.col("tilt_cyl_force_kN")[k] / kTiltAnnulus, 1e-12);
            QVERIFY(r.col("tilt_demand_kW")[k] > 0);
        }
        if (bd[k] < 0) // tilting forward: the load lowers the mast, the rod extends
            QNEAR_REL(r.col("tilt_demand_kW")[k],
                      2.5e5 * kTiltPiston * std::fabs(r.col("tilt_cyl_speed_m_s")[k]), 1e-12);
    }
}

// A load above the rated capacity warns, naming the task and the field.
void TestForklift::capacityWarning() {
    io::LoadedPlan l = io::parsePlanText(
        plan(
            R"({"task": "lift_raise", "params": {"time_ini": 0, "duration": 4.5, "value_ini": 0.3, "value_fin": 2.0, "velocity_max": 0.444, "ramp %": 0.15, "load": 3000}})"),
        "test", presets());
    QVERIFY(l.ok());
    const Messages m = validatePlan(l.plan);
    QVERIFY(!m.hasErrors());
    const Message* w = findCode(m, "check.capacity");
    QVERIFY2(w, qPrintable(allTexts(m)));
    QCOMPARE(w->severity, Severity::Warning);
    QCOMPARE(w->task, 0);
    QCOMPARE(QString::fromStdString(w->field), QStringLiteral("load"));
    QVERIFY2(w->text.starts_with("task 1 (lift_raise): load 3000 kg"), w->text.c_str());
    // It still computes: 3000 kg lift at 3250·g·… → pressure above the rated-load 170 bar.
    const Computation c = compute(l.plan);
    QVERIFY(c.ok());
    QVERIFY(findCode(c.messages, "check.capacity"));
}

void TestForklift::speedWarnings_data() {
    QTest::addColumn<QString>("task");
    QTest::addColumn<bool>("warns");
    QTest::newRow("raise laden too fast")
        << R"({"task": "lift_raise", "params": {"time_ini": 0, "duration": 4, "value_ini": 0.3, "value_fin": 2.0, "velocity_max": 0.6, "load": 2500}})"
        << true;
    QTest::newRow("raise empty fast")
        << R"({"task": "lift_raise", "params": {"time_ini": 0, "duration": 4, "value_ini": 0.3, "value_fin": 2.0, "velocity_max": 0.6, "load": 0}})"
        << false;
    QTest::newRow("raise at the rated speed")
        << R"({"task": "lift_raise", "params": {"time_ini": 0, "duration": 4.5, "value_ini": 0.3, "value_fin": 2.0, "velocity_max": 0.45}})"
        << false;
    QTest::newRow("lower too fast")
        << R"({"task": "lift_lower", "params": {"time_ini": 0, "duration": 4, "value_ini": 2.0, "value_fin": 0.3, "velocity_max": 0.55}})"
        << true;
    QTest::newRow("drive too fast")
        << R"({"task": "drive", "params": {"time_ini": 0, "duration": 10, "value_ini": 0, "value_fin": 30, "velocity_max": 4}})"
        << true;
    QTest::newRow("drive at 3 m/s")
        << R"({"task": "drive", "params": {"time_ini": 0, "duration": 13, "value_ini": 0, "value_fin": 30, "velocity_max": 3}})"
        << false;
}

void TestForklift::speedWarnings() {
    QFETCH(QString, task);
    QFETCH(bool, warns);
    io::LoadedPlan l = io::parsePlanText(plan(task.toStdString()), "test", presets());
    QVERIFY(l.ok());
    const Messages m = validatePlan(l.plan);
    const Message* w = findCode(m, "check.speed");
    QCOMPARE(w != nullptr, warns);
    if (w) {
        QCOMPARE(w->task, 0);
        QCOMPARE(QString::fromStdString(w->field), QStringLiteral("velocity_max"));
    }
}

// A drive up an 80 % ramp needs m·g·sin 38.7° = 0.62·m·g > 0.6·m·g: warning with its time.
void TestForklift::adhesionWarning() {
    LPG_RUN(
        r,
        plan(
            R"({"task": "drive", "params": {"time_ini": 0, "duration": 10, "value_ini": 0, "value_fin": 5, "velocity_max": 1, "ramp %": 0.5, "grade_percent": 80, "load": 2500}})"));
    const Message* m = findCode(r.messages, "check.adhesion");
    QVERIFY2(m, qPrintable(allTexts(r.messages)));
    QCOMPARE(m->severity, Severity::Warning);
    QVERIFY(m->time_s);
    const Eigen::ArrayXd& F = r.col("drive_force_kN");
    const double limit = 0.6 * 6800 * kG;
    Eigen::Index first = -1;
    for (Eigen::Index k = 0; k < F.size() && first < 0; ++k)
        if (std::fabs(F[k]) > limit)
            first = k;
    QVERIFY(first >= 0);
    QCOMPARE(r.sampleAt(*m->time_s), first);
}

// S7: masses and the capacity ∝ m, lengths ∝ m^(1/3), bores ∝ m^(1/2). The VDI cycle of a
// geometrically similar truck (load × k, heights × k^(1/3)) has the same pressures at every
// sample.
void TestForklift::scalingKeepsPressures() {
    const double k = 2.0;
    const double l = std::cbrt(k);
    io::LoadedPlan ex = io::loadPlanFile(examplePath("forklift_vdi60_cycle"), presets());
    QVERIFY(ex.ok());
    Plan big = ex.plan;
    const std::shared_ptr<const Machine> scaled = scaleMachine(*ex.plan.machine.machine, 4300 * k);
    const auto& fl = dynamic_cast<const Forklift&>(*scaled);
    QNEAR_REL(fl.params.capacity, 2500 * k, 1e-12);
    QNEAR_REL(fl.params.load_centre, 0.5 * l, 1e-12);
    QNEAR_REL(fl.params.tilt_cylinder.rho, -0.55 * l, 1e-12);
    QNEAR_REL(fl.params.lift_cylinder.bore_mm, 50 * std::sqrt(k), 1e-12);
    QCOMPARE(fl.params.eta_mast, 0.85);
    big.machine.machine = scaled;
    big.machine.base = scaled;
    for (PoseValue& p : big.initial_pose)
        if (p.dof == "lift")
            p.value *= l;
    for (Task& t : big.tasks) {
        if (t.load_kg)
            *t.load_kg *= k;
        if (t.name == "lift_raise" || t.name == "lift_lower") {
            *t.value_ini *= l;
            *t.value_fin *= l;
            *t.velocity_max *= l;
        }
    }
    const Run small = runPlan(ex.plan);
    const Run large = runPlan(big);
    checkSameColumns(small, large, {"lift_cyl_pressure_bar", "tilt_cyl_pressure_bar"}, 1e-9);
    if (QTest::currentTestFailed())
        return;
    for (const char* c : {"lift_cyl_pressure_bar", "tilt_cyl_pressure_bar"})
        QVERIFY(small.col(c).maxCoeff() > 50e5);
    QNEAR_REL(large.col("lift_cyl_force_kN").maxCoeff(),
              k * small.col("lift_cyl_force_kN").maxCoeff(), 1e-9);
}

// Side view only: mast tilted by β, forks at h, load box when loaded; tip = the fork heel.
void TestForklift::poseDrawing() {
    const auto machine = presets().find("forklift_2_5t");
    QVERIFY(machine);
    const std::set<std::string> actuators = actuatorKeys(*machine);
    for (double beta : {0.0, 5 * kDeg})
        for (double h : {0.3, 2.0})
            for (double load : {0.0, 2500.0}) {
                const std::vector<double> q{0, h, beta};
                const PoseDrawing d = machine->poseDrawing(q, load);
                QVERIFY(!d.has_top);
                QVERIFY(d.top.empty());
                // Fork heel (u_f, h − z_p) in mast coordinates, turned by β about the pivot.
                const double u = 0.45, w = h - 0.35;
                QNEAR_REL(d.tip.x + 10, u * std::cos(beta) - w * std::sin(beta) + 10, 1e-12);
                QNEAR_REL(d.tip.y + 10, u * std::sin(beta) + w * std::cos(beta) + 10, 1e-12);
                QVERIFY2(unknownColourKey(d, actuators).isEmpty(),
                         qPrintable(unknownColourKey(d, actuators)));
                bool payload = false, wheel = false, mast = false;
                for (const PoseShape& s : d.side) {
                    payload = payload || s.kind == ShapeKind::Payload;
                    wheel = wheel || s.kind == ShapeKind::Wheel;
                    mast = mast || (s.actuator == "tilt" && s.kind == ShapeKind::Link);
                }
                QCOMPARE(payload, load > 0);
                QVERIFY(wheel && mast);
            }
}

// The columns the machine writes (model.md §8 naming: <dof>_position_m / _angle_deg …,
// <actuator>_cyl_force_kN …); a machine writes only the columns it has.
void TestForklift::columns() {
    checkColumns("forklift_vdi60_cycle", {"time_s",
                                          "active_tasks",
                                          "travel_position_m",
                                          "travel_speed_m_s",
                                          "travel_accel_m_s2",
                                          "lift_position_m",
                                          "lift_speed_m_s",
                                          "lift_accel_m_s2",
                                          "tilt_angle_deg",
                                          "tilt_rate_deg_s",
                                          "tilt_accel_deg_s2",
                                          "payload_kg",
                                          "lift_cyl_speed_m_s",
                                          "lift_cyl_force_kN",
                                          "lift_cyl_pressure_bar",
                                          "lift_power_kW",
                                          "lift_demand_kW",
                                          "lift_recoverable_kW",
                                          "tilt_torque_kNm",
                                          "tilt_cyl_speed_m_s",
                                          "tilt_cyl_force_kN",
                                          "tilt_cyl_pressure_bar",
                                          "tilt_power_kW",
                                          "tilt_demand_kW",
                                          "tilt_recoverable_kW",
                                          "drive_force_kN",
                                          "drive_power_kW",
                                          "drive_demand_kW",
                                          "drive_recoverable_kW",
                                          "total_demand_kW",
                                          "total_recoverable_kW",
                                          "energy_demand_kWh"});
}

QTEST_APPLESS_MAIN(TestForklift)
#include "test_forklift.moc"
