// Motion profile of one task (model.md §2): the worked-example table and a seeded sweep.

#include "motion/motionprofile.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace lpg;

class TestMotionProfile : public QObject {
    Q_OBJECT

private slots:
    void workedExamples_data();
    void workedExamples();
    void derivedRampCases();
    void holdAndDistanceFromSpeed();
    void durationForADistance();
    void accelLimit();
    void accelLimitTriangle();
    void randomSweep();
};

// The table of model.md §2, row by row. The expected numbers are the spec's.
void TestMotionProfile::workedExamples_data() {
    QTest::addColumn<double>("D");
    QTest::addColumn<double>("S");
    QTest::addColumn<double>("v");
    QTest::addColumn<double>("ramp"); // < 0: not given
    QTest::addColumn<int>("rule");
    QTest::addColumn<double>("effD");
    QTest::addColumn<double>("effV");
    QTest::addColumn<double>("effR");

    QTest::newRow("boom lower 70→45, r derived")
        << 3.0 << -25.0 << 15.0 << -1.0 << int(MotionRule::DerivedRamp) << 3.0 << 15.0 << 0.4444;
    QTest::newRow("arm lift 60→90, triangle by derivation")
        << 3.0 << 30.0 << 20.0 << -1.0 << int(MotionRule::DerivedRamp) << 3.0 << 20.0 << 0.5;
    QTest::newRow("rotate 0→50, Eq. 2")
        << 5.0 << 50.0 << 18.0 << 0.45 << int(MotionRule::Extended) << 5.0505 << 18.0 << 0.45;
    QTest::newRow("boom lower 70→45 at 8, unreachable")
        << 3.0 << -25.0 << 8.0 << -1.0 << int(MotionRule::Unreachable) << 4.1667 << 8.0 << 0.25;
    QTest::newRow("rotate 0→50 at 6, Eq. 2")
        << 5.0 << 50.0 << 6.0 << 0.45 << int(MotionRule::Extended) << 15.1515 << 6.0 << 0.45;
    QTest::newRow("arm lift 90→120 (Table 2), triangle")
        << 8.0 << 30.0 << 16.0 << -1.0 << int(MotionRule::Triangle) << 8.0 << 7.5 << 0.5;
}

void TestMotionProfile::workedExamples() {
    QFETCH(double, D);
    QFETCH(double, S);
    QFETCH(double, v);
    QFETCH(double, ramp);
    QFETCH(int, rule);
    QFETCH(double, effD);
    QFETCH(double, effV);
    QFETCH(double, effR);

    MotionRequest req;
    req.duration_s = D;
    req.distance = S;
    req.velocity_max = v;
    if (ramp > 0)
        req.ramp = ramp;
    const MotionResult r = planMotion(req);
    QCOMPARE(int(r.rule), rule);
    // The spec prints 4 decimals.
    QVERIFY2(std::fabs(r.profile.duration_s - effD) < 5e-5,
             qPrintable(QString::number(r.profile.duration_s, 'g', 10)));
    QVERIFY2(std::fabs(r.profile.velocity - effV) < 1e-9,
             qPrintable(QString::number(r.profile.velocity, 'g', 10)));
    QVERIFY2(std::fabs(r.profile.rampFraction() - effR) < 5e-5,
             qPrintable(QString::number(r.profile.rampFraction(), 'g', 10)));
    // The end value is reached exactly, at rest.
    double p = 0, vel = 0, acc = 0;
    r.profile.evaluate(r.profile.duration_s, p, vel, acc);
    QCOMPARE(p, S);
    QCOMPARE(vel, 0.0);
}

void TestMotionProfile::derivedRampCases() {
    // Eq. 3: r given, set speed too high → v' = |S| / (D (1 − r)).
    MotionRequest req{4.0, 20.0, 20.0, 0.25, 0.25, 0.0};
    MotionResult r = planMotion(req);
    QCOMPARE(int(r.rule), int(MotionRule::SlowedDown));
    QCOMPARE(r.profile.velocity, 20.0 / (4.0 * 0.75));
    QCOMPARE(r.profile.duration_s, 4.0);
    QCOMPARE(r.adjustments.size(), std::size_t(1));
    QCOMPARE(r.adjustments[0].set, 20.0);
    // Exactly as set: no adjustment.
    req = MotionRequest{4.0, 30.0, 10.0, 0.25, 0.25, 0.0};
    r = planMotion(req);
    QCOMPARE(int(r.rule), int(MotionRule::AsSet));
    QVERIFY(r.adjustments.empty());
    // The unreachable case uses the plan's default_ramp.
    req = MotionRequest{2.0, 30.0, 10.0, std::nullopt, 0.4, 0.0};
    r = planMotion(req);
    QCOMPARE(int(r.rule), int(MotionRule::Unreachable));
    QCOMPARE(r.profile.rampFraction(), 0.4);
    QVERIFY(std::fabs(r.profile.duration_s - 30.0 / (10.0 * 0.6)) < 1e-12);
}

void TestMotionProfile::holdAndDistanceFromSpeed() {
    MotionRequest req{3.0, 0.0, 5.0, std::nullopt, 0.25, 0.0};
    MotionResult r = planMotion(req);
    QCOMPARE(int(r.rule), int(MotionRule::Hold));
    QCOMPARE(r.profile.duration_s, 3.0);
    QCOMPARE(r.profile.position(1.5), 0.0);
    // Drive without end values: distance v·D·(1 − r).
    r = planDistanceFromSpeed(10.0, 2.0, 0.2);
    QCOMPARE(r.profile.distance, 2.0 * 10.0 * 0.8);
    QVERIFY(r.adjustments.empty());
    QCOMPARE(r.profile.velocity, 2.0);
}

// D = |S|/(v·(1 − r)) (paper Eq. 2): the duration a move needs with a given ramp.
void TestMotionProfile::durationForADistance() {
    QCOMPARE(motionDuration(50.0, 18.0, 0.45), 50.0 / 9.9); // the rotate of Eq. 2: 5.0505 s
    QCOMPARE(motionDuration(-25.0, 8.0, 0.25), 25.0 / 6.0); // direction does not matter
    QCOMPARE(motionDuration(30.0, 20.0, 0.5), 3.0);
    QCOMPARE(motionDuration(0.0, 5.0, 0.25), 0.0);
    // A profile of that duration covers the distance with exactly that ramp.
    MotionRequest req{motionDuration(20.0, 10.0, 0.1), 20.0, 10.0, 0.1, 0.25, 0.0};
    const MotionResult r = planMotion(req);
    QCOMPARE(int(r.rule), int(MotionRule::AsSet));
    QCOMPARE(r.profile.duration_s, 20.0 / 9.0);
}

void TestMotionProfile::accelLimit() {
    // r derived 0.0625 → a = 8 / (0.0625·2) = 64 > 25: Ta = v/a_max, D' = |S|/v + v/a_max.
    MotionRequest req{2.0, 15.0, 8.0, std::nullopt, 0.25, 25.0};
    const MotionResult r = planMotion(req);
    QVERIFY(r.accel_limited);
    QCOMPARE(r.profile.velocity, 8.0);
    QVERIFY(std::fabs(r.profile.ramp_s - 8.0 / 25.0) < 1e-12);
    QVERIFY(std::fabs(r.profile.duration_s - (15.0 / 8.0 + 8.0 / 25.0)) < 1e-12);
    QVERIFY(std::fabs(r.profile.accel - 25.0) < 1e-9);
    bool reported = false;
    for (const auto& a : r.adjustments)
        reported = reported || (a.field == MotionAdjustment::Field::Duration && a.set == 2.0);
    QVERIFY(reported);
}

void TestMotionProfile::accelLimitTriangle() {
    // |S| < v²/a_max: v' = √(|S|·a_max), D' = 2·√(|S|/a_max).
    MotionRequest req{0.5, 1.0, 10.0, 0.5, 0.25, 4.0};
    const MotionResult r = planMotion(req);
    QVERIFY(r.accel_limited);
    QVERIFY(std::fabs(r.profile.velocity - 2.0) < 1e-12);
    QVERIFY(std::fabs(r.profile.duration_s - 1.0) < 1e-12);
    QVERIFY(std::fabs(r.profile.ramp_s - 0.5) < 1e-12);
}

// ≥ 10 000 random tasks: end value reached exactly, |v| ≤ v', |a| ≤ a_max, continuity.
void TestMotionProfile::randomSweep() {
    std::mt19937_64 rng(20261213);
    std::uniform_real_distribution<double> dur(0.05, 60.0), dist(-180.0, 180.0), vel(0.1, 60.0),
        ramp(0.01, 0.5), amax(0.5, 100.0), coin(0.0, 1.0);
    int accelChecks = 0;
    for (int n = 0; n < 12000; ++n) {
        MotionRequest req;
        req.duration_s = dur(rng);
        req.distance = coin(rng) < 0.02 ? 0.0 : dist(rng);
        req.velocity_max = vel(rng);
        if (coin(rng) < 0.5)
            req.ramp = ramp(rng);
        req.default_ramp = ramp(rng);
        req.a_max = coin(rng) < 0.4 ? amax(rng) : 0.0;
        const MotionResult r = planMotion(req);
        const MotionProfile& p = r.profile;
        const QString ctx = QStringLiteral("task %1: D %2 S %3 v %4 r %5 a_max %6")
                                .arg(n)
                                .arg(req.duration_s, 0, 'g', 17)
                                .arg(req.distance, 0, 'g', 17)
                                .arg(req.velocity_max, 0, 'g', 17)
                                .arg(req.ramp ? *req.ramp : -1.0, 0, 'g', 17)
                                .arg(req.a_max, 0, 'g', 17);
        double q = 0, v = 0, a = 0;
        p.evaluate(p.duration_s, q, v, a);
        QVERIFY2(q == req.distance, qPrintable(ctx)); // reached exactly
        QVERIFY2(v == 0.0, qPrintable(ctx));
        QVERIFY2(p.velocity <= req.velocity_max * (1 + 1e-12), qPrintable(ctx));
        QVERIFY2(p.ramp_s <= p.duration_s / 2 * (1 + 1e-12), qPrintable(ctx));
        // Sample densely, and on both sides of every phase boundary.
        const double tol = 1e-9 * std::max(1.0, std::fabs(req.distance));
        const double bounds[] = {0.0, p.ramp_s, p.duration_s - p.ramp_s, p.duration_s};
        for (double b : bounds) {
            const double h = 1e-9 * std::max(1.0, p.duration_s);
            double q1 = 0, v1 = 0, a1 = 0, q2 = 0, v2 = 0, a2 = 0;
            p.evaluate(b - h, q1, v1, a1);
            p.evaluate(b + h, q2, v2, a2);
            QVERIFY2(std::fabs(q1 - q2) <= tol + 2 * h * p.velocity,
                     qPrintable(ctx + QStringLiteral(" pos at %1").arg(b)));
            QVERIFY2(std::fabs(v1 - v2) <= 1e-9 * std::max(1.0, p.velocity) + 2 * h * p.accel,
                     qPrintable(ctx + QStringLiteral(" vel at %1").arg(b)));
        }
        for (int k = 0; k <= 50; ++k) {
            p.evaluate(p.duration_s * k / 50.0, q, v, a);
            QVERIFY2(std::fabs(v) <= p.velocity * (1 + 1e-12) + 1e-15, qPrintable(ctx));
            QVERIFY2(std::fabs(q) <= std::fabs(req.distance) * (1 + 1e-12) + 1e-12,
                     qPrintable(ctx));
            if (req.a_max > 0) {
                QVERIFY2(std::fabs(a) <= req.a_max * (1 + 1e-9), qPrintable(ctx));
                ++accelChecks;
            }
        }
        // Position is the integral of velocity (midpoint rule on a fine grid).
        if (n % 50 == 0 && p.velocity > 0) {
            const int steps = 4000;
            const double h = p.duration_s / steps;
            double integral = 0;
            for (int k = 0; k < steps; ++k) {
                p.evaluate((k + 0.5) * h, q, v, a);
                integral += v * h;
            }
            QVERIFY2(std::fabs(integral - req.distance) <
                         1e-4 * std::max(1.0, std::fabs(req.distance)),
                     qPrintable(ctx));
        }
    }
    QVERIFY(accelChecks > 100000);
}

QTEST_APPLESS_MAIN(TestMotionProfile)
#include "test_motionprofile.moc"
