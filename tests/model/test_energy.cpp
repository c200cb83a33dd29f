// Energy balances as independent checks of the mechanics (STYLE.md): the work the cylinders do
// equals the change of potential (and, for rigid_body, kinetic) energy of boom, arm and tip,
// computed here from the positions and velocities of the masses alone; the swing obeys the
// angular-momentum balance ∫M dt = Δ(I·ψ̇).

#include "machinetest.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace lpgtest;

namespace {

//! Masses and lengths of a preset's crane (model.md §6), for the energies below.
struct Crane {
    double Lb, La, mb, ma, mg;
};
constexpr Crane kMHCrane{8.0, 6.5, 3200, 1600, 1500};
constexpr Crane kFFCrane{3.5, 3.5, 500, 300, 260};

//! Potential energy of boom, arm and tip relative to the height of A [J] (model.md §4.1: boom
//! and arm uniform bars, grapple + payload a point at E).
double potentialEnergy(const Crane& c, double th1, double th2, double payload) {
    const double phi = th1 + th2 - std::numbers::pi;
    const double yb = c.Lb / 2 * std::sin(th1);
    const double ya = c.Lb * std::sin(th1) + c.La / 2 * std::sin(phi);
    const double yE = c.Lb * std::sin(th1) + c.La * std::sin(phi);
    return kG * (c.mb * yb + c.ma * ya + (c.mg + payload) * yE);
}

//! Kinetic energy of boom, arm and tip in the vertical plane [J]: ½·m·|v_c|² + ½·I_c·ω² per
//! bar (I_c = m·L²/12), ½·m·|v|² for the tip. The boom turns at ω1 about A, the arm at
//! φ̇ = ω1 + ω2.
double kineticEnergy(const Crane& c, double th1, double th2, double w1, double w2, double payload) {
    const double phi = th1 + th2 - std::numbers::pi;
    const double wp = w1 + w2;
    // Velocity of a point at distance s along the arm: Lb·ω1·u⊥(θ1) + s·φ̇·u⊥(φ).
    auto speed2 = [&](double s) {
        const double vx = -c.Lb * w1 * std::sin(th1) - s * wp * std::sin(phi);
        const double vy = c.Lb * w1 * std::cos(th1) + s * wp * std::cos(phi);
        return vx * vx + vy * vy;
    };
    const double boom = 0.5 * c.mb * c.Lb * c.Lb / 3 * w1 * w1; // about the fixed pin A
    const double arm = 0.5 * c.ma * speed2(c.La / 2) + 0.5 * c.ma * c.La * c.La / 12 * wp * wp;
    const double tip = 0.5 * (c.mg + payload) * speed2(c.La);
    return boom + arm + tip;
}

//! Bound of the trapezoid rule's error on the grid, accumulated up to each sample: where a
//! joint acceleration changes between two samples (and on the first interval) the power may
//! jump, costing up to |ΔP|·h/2; elsewhere the error is h³/12·|P''| ≈ h/12·|second difference|
//! (the larger of the two second differences around the interval). Factor 2 margin.
std::vector<double> trapezoidErrorBound(const lpgtest::Run& r, const Eigen::ArrayXd& P) {
    const double h = r.c.profile.dt;
    const Eigen::ArrayXd& a1 = r.col("boom_accel_deg_s2");
    const Eigen::ArrayXd& a2 = r.col("arm_accel_deg_s2");
    const Eigen::ArrayXd& a3 = r.col("swing_accel_deg_s2");
    const Eigen::Index n = P.size();
    auto second = [&](Eigen::Index k) { // at sample k, 1 ≤ k ≤ n − 2
        return k >= 1 && k + 1 < n ? std::fabs(P[k + 1] - 2 * P[k] + P[k - 1]) : 0.0;
    };
    std::vector<double> bound(static_cast<std::size_t>(n), 0.0);
    double acc = 0;
    for (Eigen::Index k = 1; k < n; ++k) {
        const bool jump = k == 1 || a1[k] != a1[k - 1] || a2[k] != a2[k - 1] || a3[k] != a3[k - 1];
        if (jump)
            acc += 0.5 * h * std::fabs(P[k] - P[k - 1]);
        else
            acc += h / 12 * std::max(second(k - 1), second(k));
        bound[static_cast<std::size_t>(k)] = 2 * acc;
    }
    return bound;
}

//! A cycle that starts and ends at rest in the same pose, with boom and arm moving at the same
//! time and the payload constant (1000 kg from t = 0).
std::string closedCycle() {
    return "{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
           "\"value_ini\": "
           "70, \"value_fin\": 45, \"velocity_max\": 15, \"load\": 1000}},"
           "{\"task\": \"arm_lift\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 3, "
           "\"value_ini\": 60, \"value_fin\": 90, \"velocity_max\": 20}},"
           "{\"task\": \"boom_lift\", \"params\": {\"duration\": 4, \"value_ini\": 45, "
           "\"value_fin\": 75, \"velocity_max\": 10}},"
           "{\"task\": \"arm_lift\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 3, "
           "\"value_ini\": 90, \"value_fin\": 105, \"velocity_max\": 10}},"
           "{\"task\": \"rotate\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 5, "
           "\"value_ini\": 0, \"value_fin\": 50, \"velocity_max\": 18, \"ramp %\": 0.45}},"
           "{\"task\": \"arm_lower\", \"params\": {\"duration\": 4, \"value_ini\": 105, "
           "\"value_fin\": 60, \"velocity_max\": 15}},"
           "{\"task\": \"boom_lower\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 3, "
           "\"value_ini\": 75, \"value_fin\": 70, \"velocity_max\": 3}},"
           "{\"task\": \"rotate\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 5, "
           "\"value_ini\": 50, \"value_fin\": 0, \"velocity_max\": 18, \"ramp %\": 0.45}}";
}

} // namespace

class TestEnergy : public QObject {
    Q_OBJECT

private slots:
    void singleJoint_data();
    void singleJoint();
    void closedCycleQuasiStatic();
    void workEnergyAtEverySample_data();
    void workEnergyAtEverySample();
    void swingFixedPose();
    void swingAngularMomentum();
};

// One joint moves, the other holds: ∫P dt (trapezoid) = ΔPE, by hand:
// PE = g·(k1·sin θ1 + k2·sin φ), k1 = m_b·L_b/2 + (m_a + m_tip)·L_b, k2 = m_a·L_a/2 + m_tip·L_a.
// P is continuous (quasi-static τ, continuous θ̇) and piecewise smooth, so the trapezoid error
// is O(h²): ~h²/12·Σ|ΔP'| ≈ 1e-5 relative here, well inside the required 0.1 %.
void TestEnergy::singleJoint_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<QString>("pose");
    QTest::addColumn<QString>("task");
    QTest::addColumn<QString>("actuator");
    QTest::addColumn<double>("dPE");         // [J]
    QTest::addColumn<double>("lowerDemand"); // demand energy of a lowering, < 0: lift [J]
    // MH boom lift 45→60, arm 90, payload 2000: k1 = 3200·4 + 5100·8 = 53600, k2 = 1600·3.25 +
    // 3500·6.5 = 27950; φ −45° → −30°:
    // ΔPE = 9.81·(53600·(sin 60° − sin 45°) + 27950·(sin(−30°) − sin(−45°)))
    //     = 9.81·(53600·0.1589186 + 27950·0.2071068) = 9.81·(8518.038 + 5788.634) = 140348.46 J.
    QTest::newRow("MH boom lift")
        << QString(kMH) << QString("{\"boom\": 45, \"arm\": 90}")
        << QString("{\"task\": \"boom_lift\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
                   "\"value_ini\": 45, \"value_fin\": 60, \"velocity_max\": 7.5, \"load\": 2000}}")
        << QString("boom") << 140348.4592400816 << -1.0;
    // MH arm lift 60→90, boom 45, empty: k2 = 14950; φ −75° → −45°:
    // ΔPE = 9.81·14950·(sin(−45°) − sin(−75°)) = 146659.5·0.2588190 = 37958.27 J.
    QTest::newRow("MH arm lift")
        << QString(kMH) << QString("{\"boom\": 45, \"arm\": 60}")
        << QString("{\"task\": \"arm_lift\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
                   "\"value_ini\": 60, \"value_fin\": 90, \"velocity_max\": 20}}")
        << QString("arm") << 37958.27174521316 << -1.0;
    // FF boom lower 65→30 (unreachable at v 8: D' = 5.8333 s, ramps not on the grid), arm 90,
    // empty: k1 = 500·1.75 + 560·3.5 = 2835, k2 = 300·1.75 + 260·3.5 = 1435; φ −25° → −60°:
    // ΔPE = 9.81·(2835·(0.5 − 0.9063078) + 1435·(−0.8660254 + 0.4226183))
    //     = 9.81·(−1151.883 − 636.289) = −17541.97 J.
    // The whole motion lowers (P < 0): demand = p_back·A_annulus·|v|, so its energy is
    // p_back·A_annulus·|Δl| with l(65°) = 1.9535371, l(30°) = 1.7595436 (see test_mechanics):
    // 2.5e5·0.01036726·0.1939935 = 502.795 J; the recoverable energy is −ΔPE.
    QTest::newRow("FF boom lower")
        << QString(kFF) << QString("{\"boom\": 65, \"arm\": 90}")
        << QString("{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
                   "\"value_ini\": 65, \"value_fin\": 30, \"velocity_max\": 8}}")
        << QString("boom") << -17541.96560405117 << 502.79502340940826;
    // FF arm lift 90→120, boom 30, payload 400 (m_tip 660): k2 = 525 + 2310 = 2835;
    // φ −60° → −30°: ΔPE = 9.81·2835·(−0.5 + 0.8660254) = 27811.35·0.3660254 = 10179.66 J.
    QTest::newRow("FF arm lift")
        << QString(kFF) << QString("{\"boom\": 30, \"arm\": 90}")
        << QString("{\"task\": \"arm_lift\", \"params\": {\"time_ini\": 0, \"duration\": 8, "
                   "\"value_ini\": 90, \"value_fin\": 120, \"velocity_max\": 16, \"load\": 400}}")
        << QString("arm") << 10179.660613540349 << -1.0;
}

void TestEnergy::singleJoint() {
    QFETCH(QString, machine);
    QFETCH(QString, pose);
    QFETCH(QString, task);
    QFETCH(QString, actuator);
    QFETCH(double, dPE);
    QFETCH(double, lowerDemand);
    LPG_RUN(r, planText(preset(machine.toStdString()), pose.toStdString(), task.toStdString()));
    const double h = r.c.profile.dt;
    const auto n = static_cast<Eigen::Index>(r.c.profile.size);
    const double W = trapezoid(r.col("boom_power_kW"), h, 0, n - 1) +
                     trapezoid(r.col("arm_power_kW"), h, 0, n - 1);
    LPG_NEAR("∫(P_boom + P_arm) dt = ΔPE", W, dPE, 1e-3, 0);
    qInfo("relative error of the trapezoid work: %.2g", (W - dPE) / dPE);
    // The joint that holds does no work.
    const std::string other = actuator == QLatin1String("boom") ? "arm" : "boom";
    LPG_NEAR("holding joint's power", maxAbs(r.col(other + "_power_kW")), 0.0, 0, 0);
    // The summary integrates the same channels.
    const lpg::ActuatorSummary* a = r.c.summary.findActuator(actuator.toStdString());
    QVERIFY(a);
    LPG_NEAR("summary net work", a->energy_power_J, dPE, 1e-3, 0);
    if (lowerDemand < 0) {
        LPG_NEAR("lift: demand energy = ΔPE", a->energy_demand_J, dPE, 1e-3, 0);
        LPG_NEAR("lift: nothing recoverable", a->energy_recoverable_J, 0.0, 0, 0);
    } else {
        LPG_NEAR("lowering: recoverable = −ΔPE", a->energy_recoverable_J, -dPE, 1e-3, 0);
        LPG_NEAR("lowering: demand = p_back·A_annulus·|Δl|", a->energy_demand_J, lowerDemand, 1e-3,
                 0);
    }
}

// A closed cycle with constant payload: the quasi-static torques are the gradient of PE, so the
// net work of boom and arm over the cycle is 0. Compared with the gross work ∫|P| dt; P is
// continuous (no payload steps), so the trapezoid leaves only O(h²) ≈ 1e-5 relative.
void TestEnergy::closedCycleQuasiStatic() {
    LPG_RUN(r, planText(preset(kMH), "{\"boom\": 70, \"arm\": 60, \"swing\": 0}", closedCycle()));
    const auto n = static_cast<Eigen::Index>(r.c.profile.size);
    const double h = r.c.profile.dt;
    // The cycle returns to its start pose.
    LPG_NEAR("boom back", r.col("boom_angle_deg")[n - 1], 70 * kDeg, 1e-12, 0);
    LPG_NEAR("arm back", r.col("arm_angle_deg")[n - 1], 60 * kDeg, 1e-12, 0);
    const Eigen::ArrayXd P = r.col("boom_power_kW") + r.col("arm_power_kW");
    const double net = trapezoid(P, h, 0, n - 1);
    const double gross = trapezoid(P.abs(), h, 0, n - 1);
    QVERIFY(gross > 1e5); // [J]
    LPG_NEAR("net work over a closed cycle", net, 0.0, 0, 1e-4 * gross);
    LPG_NEAR("summary: boom + arm net work",
             r.c.summary.findActuator("boom")->energy_power_J +
                 r.c.summary.findActuator("arm")->energy_power_J,
             0.0, 0, 1e-4 * gross);
}

// At every sample of the closed cycle: ∫_0^t (P_boom + P_arm) dt = ΔPE(t) (quasi_static) or
// ΔPE(t) + ΔKE(t) (rigid_body), with PE and KE from the masses' positions and velocities
// (independent of the code's mass matrix and Coriolis terms). The trapezoid error is bounded
// sample by sample (trapezoidErrorBound); in rigid_body the power jumps where an acceleration
// does, hence the fine grid.
void TestEnergy::workEnergyAtEverySample_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<QString>("dynamics");
    QTest::addColumn<double>("dt");
    QTest::newRow("MH quasi_static") << QString(kMH) << QString("quasi_static") << 0.01;
    QTest::newRow("MH rigid_body") << QString(kMH) << QString("rigid_body") << 2e-4;
    QTest::newRow("FF rigid_body") << QString(kFF) << QString("rigid_body") << 2e-4;
}

void TestEnergy::workEnergyAtEverySample() {
    QFETCH(QString, machine);
    QFETCH(QString, dynamics);
    QFETCH(double, dt);
    const bool rigid = dynamics == QLatin1String("rigid_body");
    const Crane& crane = machine == QLatin1String(kMH) ? kMHCrane : kFFCrane;
    const std::string tasks = closedCycle(); // the forwarder's crane takes the same angles
    LPG_RUN(r, planText(preset(machine.toStdString()), "{\"boom\": 70, \"arm\": 60, \"swing\": 0}",
                        tasks, dt, "\"dynamics\": \"" + dynamics.toStdString() + "\""));
    const Eigen::ArrayXd& th1 = r.col("boom_angle_deg");
    const Eigen::ArrayXd& th2 = r.col("arm_angle_deg");
    const Eigen::ArrayXd& w1 = r.col("boom_rate_deg_s");
    const Eigen::ArrayXd& w2 = r.col("arm_rate_deg_s");
    const Eigen::ArrayXd& m = r.col("payload_kg");
    const Eigen::ArrayXd P = r.col("boom_power_kW") + r.col("arm_power_kW");
    const std::vector<double> bound = trapezoidErrorBound(r, P);
    auto energy = [&](Eigen::Index k) {
        const double pe = potentialEnergy(crane, th1[k], th2[k], m[k]);
        return rigid ? pe + kineticEnergy(crane, th1[k], th2[k], w1[k], w2[k], m[k]) : pe;
    };
    const double E0 = energy(0);
    double W = 0;
    double worst = 0;
    double kineticMax = 0;
    for (Eigen::Index k = 1; k < P.size(); ++k) {
        W += 0.5 * dt * (P[k - 1] + P[k]);
        const double dE = energy(k) - E0;
        kineticMax = std::max(kineticMax, kineticEnergy(crane, th1[k], th2[k], w1[k], w2[k], m[k]));
        worst = std::max(worst, std::fabs(W - dE));
        QVERIFY2(std::fabs(W - dE) <=
                     bound[static_cast<std::size_t>(k)] + 1e-9 * std::fabs(dE) + 1e-6,
                 qPrintable(QString("t = %1 s: work %2 J, ΔE %3 J, bound %4 J")
                                .arg(static_cast<double>(k) * dt)
                                .arg(W, 0, 'g', 10)
                                .arg(dE, 0, 'g', 10)
                                .arg(bound[static_cast<std::size_t>(k)])));
    }
    qInfo("largest |work − ΔE| = %.3g J, final bound %.3g J, largest KE %.3g J", worst,
          bound.back(), kineticMax);
}

// Rotate 0→40° (D 5, v 10°/s, ramp 0.2: Ta = 1 s, ψ̈ = ±0.1745329 rad/s²) at a fixed pose with
// μ = 0: İ = 0 and M = I·ψ̈, so P = I·ψ̈·ψ̇ and ∫P dt = ½·I·ψ̇² |start→end = 0. P jumps twice
// (from ±I·ψ̈·ψ̇_max to 0 at t = Ta and back at D − Ta), each costing up to I·ψ̈·ψ̇_max·h/2:
// I = 445200.95 kg m² (45°/90°, empty; see test_mechanics) → I·ψ̈·ψ̇ = 445200.95·0.1745329²
// = 13561.6 W, so |∫P dt| ≤ 13561.6·h = 13.56 J at h = 1 ms, against ½·I·ψ̇² = 6780.8 J.
void TestEnergy::swingFixedPose() {
    const double h = 1e-3;
    LPG_RUN(r, planText(preset(kMH, "{\"mu\": 0}"), "{\"boom\": 45, \"arm\": 90, \"swing\": 0}",
                        "{\"task\": \"rotate\", \"params\": {\"time_ini\": 0, \"duration\": 5, "
                        "\"value_ini\": 0, \"value_fin\": 40, \"velocity_max\": 10, \"ramp %\": "
                        "0.2}}",
                        h));
    const auto n = static_cast<Eigen::Index>(r.c.profile.size);
    const Eigen::ArrayXd& P = r.col("swing_power_kW");
    const double I = 445200.95482883166;
    const double a = 10 * kDeg;
    const double peakKE = 0.5 * I * a * a; // ψ̇_max = 10°/s = a·1 s
    LPG_NEAR("peak kinetic energy", 0.5 * I * std::pow(maxAbs(r.col("swing_rate_deg_s")), 2),
             peakKE, 1e-12, 0);
    const double net = trapezoid(P, h, 0, n - 1);
    LPG_NEAR("∫P dt over a rest-to-rest rotate", net, 0.0, 0, I * a * a * h * 1.01);
    // Up to the end of the acceleration the swing takes up ½·I·ψ̇². The sample at Ta already
    // belongs to the cruise (P = 0), so the trapezoid there loses exactly I·ψ̈·ψ̇_max·h/2; the
    // demand energy carries the same deficit, the recoverable energy the same excess (the
    // sample at D − Ta belongs to the braking, P = −I·ψ̈·ψ̇_max). Tolerance: that term + 1 %.
    const double jump = I * a * a * h / 2;
    const auto kTa = static_cast<Eigen::Index>(std::llround(1.0 / h));
    LPG_NEAR("∫P dt up to Ta = ½·I·ψ̇²", trapezoid(P, h, 0, kTa), peakKE, 0, 1.01 * jump);
    LPG_NEAR("demand energy = ½·I·ψ̇²", r.c.summary.findActuator("swing")->energy_demand_J, peakKE,
             0, 1.01 * jump);
    LPG_NEAR("recoverable energy = ½·I·ψ̇²", r.c.summary.findActuator("swing")->energy_recoverable_J,
             peakKE, 0, 1.01 * jump);
}

// Angular momentum about the slew axis with μ = 0: M = d(I·ψ̇)/dt, so at every sample
// ∫_0^t M dt = I(t)·ψ̇(t) while boom and arm move during the rotate and I changes. This holds
// only if the İ·ψ̇ term is right; without it the balance misses ∫İ·ψ̇ dt. M jumps where ψ̈ or
// a boom/arm acceleration jumps (İ depends on the rates, not the accelerations, so only ψ̈
// jumps make M jump): the trapezoid bound of the energy test applies to M as well.
void TestEnergy::swingAngularMomentum() {
    const double h = 1e-3;
    const std::string tasks =
        "{\"task\": \"boom_lift\", \"params\": {\"time_ini\": 0, \"duration\": 3, \"value_ini\": "
        "45, \"value_fin\": 60, \"velocity_max\": 7.5}},"
        "{\"task\": \"arm_lower\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 4, "
        "\"value_ini\": 90, \"value_fin\": 70, \"velocity_max\": 7}},"
        "{\"task\": \"rotate\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 5, "
        "\"value_ini\": 0, \"value_fin\": 40, \"velocity_max\": 10, \"ramp %\": 0.2, \"load\": "
        "1500}}";
    LPG_RUN(r, planText(preset(kMH, "{\"mu\": 0}"), "{\"boom\": 45, \"arm\": 90, \"swing\": 0}",
                        tasks, h));
    const Eigen::ArrayXd& M = r.col("swing_torque_kNm");
    const Eigen::ArrayXd& I = r.col("swing_inertia_kgm2");
    const Eigen::ArrayXd& w = r.col("swing_rate_deg_s");
    const std::vector<double> bound = trapezoidErrorBound(r, M);
    double L = 0;
    double missing = 0; // ∫İ·ψ̇ dt: what a model without İ would get wrong
    for (Eigen::Index k = 1; k < M.size(); ++k) {
        L += 0.5 * h * (M[k - 1] + M[k]);
        missing += (I[k] - I[k - 1]) * 0.5 * (w[k] + w[k - 1]);
        QVERIFY2(std::fabs(L - I[k] * w[k]) <= bound[static_cast<std::size_t>(k)] + 1e-9,
                 qPrintable(QString("t = %1 s: ∫M dt = %2, I·ψ̇ = %3, bound %4")
                                .arg(static_cast<double>(k) * h)
                                .arg(L, 0, 'g', 10)
                                .arg(I[k] * w[k], 0, 'g', 10)
                                .arg(bound[static_cast<std::size_t>(k)])));
    }
    // The test is sensitive: the İ term's share is far above the bound.
    QVERIFY2(std::fabs(missing) > 20 * bound.back(),
             qPrintable(QString("∫İψ̇ dt = %1, bound %2").arg(missing).arg(bound.back())));
    LPG_NEAR("ends at rest", L, 0.0, 0, bound.back() + 1e-9);
}

QTEST_GUILESS_MAIN(TestEnergy)
#include "test_energy.moc"
