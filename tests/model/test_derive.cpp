// Deriving a plan from a log (measurements.md §3): the trapezoid by hand; the least-squares fit
// recovers a known trapezoid from its samples; a clean log of a plan gives its tasks back (per
// joint the same number of motions, end values within 0.5°, durations within 3 %, the loads
// from the payload channel, the first pose), with noise too; --relative writes "append" where
// the plan appends and "wait" tasks for pauses; the derived plan passes the plan check.

#include "modeltest.h"

#include "io/library.h"
#include "machines/machine.h"
#include "measure/derive.h"
#include "plan/planvalidator.h"
#include "profile/compute.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace lpg;
using namespace lpg::meas;

namespace {

Computation computeExample(const char* id, Plan* planOut = nullptr) {
    io::LoadedPlan l = io::loadPlanFile(io::examplePlanPath(id), lpgtest::presets());
    if (!l.ok())
        qFatal("example does not load");
    ComputeOptions opt;
    opt.keep_profile = true;
    Computation c = compute(l.plan, opt);
    if (planOut)
        *planOut = l.plan;
    return c;
}

//! A log of the plan's joint angles and payload at the plan's own samples (+ noise σ).
Log logOf(const Computation& c, double sigma, LogMap& map) {
    map = {};
    Log log;
    log.path = "clean_log.csv";
    const char* names[] = {"boom_angle_deg", "arm_angle_deg", "swing_angle_deg", "payload_kg"};
    std::mt19937_64 rng(7);
    std::normal_distribution<double> noise(0, sigma > 0 ? sigma : 1);
    const Eigen::ArrayXd time = c.profile.display("time_s");
    log.time.assign(time.data(), time.data() + time.size());
    for (const char* n : names) {
        map.channels.push_back({n, n, "", 1, 0});
        const Eigen::ArrayXd v = c.profile.display(n);
        std::vector<double> x(v.data(), v.data() + v.size());
        if (sigma > 0 && std::string(n) != "payload_kg")
            for (double& e : x)
                e += noise(rng);
        log.values.push_back(std::move(x));
    }
    return log;
}

MachineRef machineOf(const Plan& plan) {
    return plan.machine;
}

} // namespace

class TestDerive : public QObject {
    Q_OBJECT

private slots:
    void trapezoidByHand();
    void fitRecoversAKnownTrapezoid();
    void cleanLogGivesThePlanBack();
    void noisyLogGivesTheSameMotions();
    void relativeStartsAndWaits();
};

void TestDerive::trapezoidByHand() {
    // S = 30 over D = 3 s with r = 0.25: v = 30/(3·0.75) = 13.333, Ta = 0.75 s, a = 17.778.
    const Trapezoid m{1.0, 3.0, 0.25, 10.0, 40.0};
    const double v = 30.0 / (3.0 * 0.75), a = v / 0.75;
    QCOMPARE(m.at(0.5), 10.0);
    QCOMPARE(m.at(4.5), 40.0);
    QVERIFY(std::fabs(m.at(1.0 + 0.75) - (10 + 0.5 * a * 0.75 * 0.75)) < 1e-12);
    QVERIFY(std::fabs(m.at(2.5) - 25.0) < 1e-12); // the middle, by symmetry
    QVERIFY(std::fabs(m.at(1.0 + 2.0) - (10 + 0.5 * a * 0.5625 + v * 1.25)) < 1e-12);
    QVERIFY(std::fabs(m.at(3.9) - (40 - 0.5 * a * 0.1 * 0.1)) < 1e-12);
}

void TestDerive::fitRecoversAKnownTrapezoid() {
    const Trapezoid truth{1.3, 2.7, 0.3, 10.0, -35.0};
    const double dt = 0.01;
    std::vector<double> y;
    for (int k = 0; k < 600; ++k)
        y.push_back(truth.at(k * dt));
    const Trapezoid m = fitTrapezoid(y, 0, dt, {1.0, 3.2, 0.25, 10.0, -35.0});
    QVERIFY2(std::fabs(m.start - 1.3) < 2e-3, qPrintable(QString::number(m.start, 'g', 10)));
    QVERIFY2(std::fabs(m.duration - 2.7) < 2e-3, qPrintable(QString::number(m.duration, 'g', 10)));
    QVERIFY2(std::fabs(m.ramp - 0.3) < 2e-3, qPrintable(QString::number(m.ramp, 'g', 10)));
}

void TestDerive::cleanLogGivesThePlanBack() {
    Plan original;
    const Computation c = computeExample("material_handler_cycle", &original);
    QVERIFY(c.ok());
    LogMap map;
    const Log log = logOf(c, 0, map);
    Messages m;
    const Derivation d = derivePlan(log, map, machineOf(original), {}, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(d.plan.tasks.size(), original.tasks.size());
    const Machine& machine = *original.machine.machine;
    // In start order the derived tasks are the plan's (the plan's appends follow each other).
    for (std::size_t i = 0; i < original.tasks.size(); ++i) {
        const Task& o = original.tasks[i];
        const Task& t = d.plan.tasks[i];
        QCOMPARE(machine.findTaskKind(t.name)->name, machine.findTaskKind(o.name)->name);
        QVERIFY2(std::fabs(*t.value_fin - *o.value_fin) < 0.5,
                 qPrintable(QStringLiteral("task %1: value_fin %2, plan %3")
                                .arg(i + 1)
                                .arg(*t.value_fin)
                                .arg(*o.value_fin)));
        const double D = c.schedule.tasks[i].duration_s;
        QVERIFY2(std::fabs(*t.duration_s - D) < 0.03 * D,
                 qPrintable(QStringLiteral("task %1: duration %2 s, plan %3 s")
                                .arg(i + 1)
                                .arg(*t.duration_s)
                                .arg(D)));
        QVERIFY(std::fabs(t.time_ini_s - c.schedule.tasks[i].first_start_s) < 0.1);
        // The load is the payload's median over the task (the plan's own load).
        QCOMPARE(*t.load_kg, o.load_kg.value_or(0.0));
    }
    // The first pose; the per-joint motions and a small RMSE against the log.
    QCOMPARE(d.plan.initial_pose.size(), std::size_t{3});
    QVERIFY(std::fabs(d.plan.initial_pose[0].value - 70) < 0.05);
    QCOMPARE(d.joints.size(), std::size_t{3});
    const std::size_t motions[] = {4, 3, 2}; // boom, arm, swing in the plan
    for (std::size_t j = 0; j < 3; ++j) {
        QCOMPARE(d.joints[j].motions, motions[j]);
        QVERIFY2(d.joints[j].rmse < 0.1, qPrintable(QString::number(d.joints[j].rmse)));
    }
    // The derived plan is an ordinary plan: no errors, no adjustments.
    const Messages check = validatePlan(d.plan);
    QVERIFY2(!check.hasErrors(), qPrintable(lpgtest::allTexts(check)));
    QCOMPARE(check.count(Severity::Adjustment), std::size_t{0});
}

void TestDerive::noisyLogGivesTheSameMotions() {
    Plan original;
    const Computation c = computeExample("material_handler_cycle", &original);
    LogMap map;
    const Log log = logOf(c, 0.02, map); // 0.02° of noise on every angle (an encoder's)
    Messages m;
    const Derivation d = derivePlan(log, map, machineOf(original), {}, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(d.plan.tasks.size(), original.tasks.size());
    for (std::size_t i = 0; i < original.tasks.size(); ++i) {
        QVERIFY(std::fabs(*d.plan.tasks[i].value_fin - *original.tasks[i].value_fin) < 0.5);
        const double D = c.schedule.tasks[i].duration_s;
        QVERIFY(std::fabs(*d.plan.tasks[i].duration_s - D) < 0.03 * D);
    }
}

void TestDerive::relativeStartsAndWaits() {
    Plan original;
    const Computation c = computeExample("material_handler_cycle", &original);
    LogMap map;
    Log log = logOf(c, 0, map);
    // Two seconds of stillness inserted at 15.0 s: every channel holds its value there.
    const double dt = c.profile.dt;
    const std::size_t at = static_cast<std::size_t>(std::lround(14.0 / dt)); // between motions
    const std::size_t n = static_cast<std::size_t>(std::lround(2.0 / dt));
    for (auto& v : log.values)
        v.insert(v.begin() + static_cast<long>(at), n, v[at]);
    log.time.resize(log.time.size() + n);
    for (std::size_t k = 0; k < log.time.size(); ++k)
        log.time[k] = static_cast<double>(k) * dt;
    DeriveOptions opt;
    opt.relative = true;
    Messages m;
    const Derivation d = derivePlan(log, map, machineOf(original), opt, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    // The plan's nine appended tasks and one wait of about 2 s.
    QCOMPARE(d.plan.tasks.size(), original.tasks.size() + 1);
    int waits = 0;
    for (const Task& t : d.plan.tasks) {
        if (t.name == "wait") {
            ++waits;
            QVERIFY2(std::fabs(*t.duration_s - 2.0) < 0.15,
                     qPrintable(QString::number(*t.duration_s)));
        }
        QVERIFY2(t.start == StartMode::Append,
                 qPrintable(QString::fromStdString(t.name) + QStringLiteral(" not appended")));
    }
    QCOMPARE(waits, 1);
    QVERIFY(!validatePlan(d.plan).hasErrors());
}

QTEST_MAIN(TestDerive)
#include "test_derive.moc"
