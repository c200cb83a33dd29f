// The scheduler (model.md §1, §3): start modes, repeats, cycles, joint tracking, jump and
// overlap messages, payload, the sampling grid, active tasks, and the fast block sampler.
//
// Every expected number below is derived by hand from model.md §2's table:
//   S = value_fin − value_ini, σ = sign S, Ta = r·D, a = v/Ta,
//   0 ≤ τ < Ta:        q = q0 + σ·a·τ²/2
//   Ta ≤ τ < D − Ta:   q = q0 + σ·v·(τ − Ta/2)
//   D − Ta ≤ τ ≤ D:    q = q0 + σ·(|S| − a·(D − τ)²/2)
// Most tasks are chosen "as set" (ramp given and v·D·(1 − r) = |S|) so that D, v and r are
// exactly the plan's values; the forest forwarder preset has no acceleration limits (a_max 0).

#include "modeltest.h"

#include "core/messages.h"
#include "io/library.h"
#include "plan/planvalidator.h"
#include "profile/compute.h"
#include "schedule/scheduler.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace lpg;
using lpgtest::allTexts;
using lpgtest::presets;

namespace {

constexpr int kBoom = 0, kArm = 1, kSwing = 2, kTravel = 3; // DOF order of both presets
constexpr double kDeg = std::numbers::pi / 180;

//! A plan document around a task list; `extra` holds further top-level members ending in ",".
//! `machine` is a preset id or, starting with "{", a whole "machine" value.
std::string planText(const std::string& tasks, const std::string& extra = {},
                     const std::string& machine = "forest_forwarder_crane") {
    std::string s = R"({"format": "lpg-plan", "version": 1, "name": "test", "machine": )";
    if (machine.starts_with('{')) {
        s.append(machine);
    } else {
        s.append(R"({"preset": ")");
        s.append(machine);
        s.append(R"("})");
    }
    s.append(", ");
    s.append(extra);
    s.append(R"( "task_list": [)");
    s.append(tasks);
    s.append("]}");
    return s;
}

struct Scheduled {
    Plan plan;
    Messages messages; //!< load + validation messages
    Schedule s;
    bool ok = false;
};

Scheduled scheduleText(const std::string& text, const ScheduleOptions& options = {}) {
    Scheduled r;
    io::LoadedPlan loaded = io::parsePlanText(text, "test", presets());
    r.plan = std::move(loaded.plan);
    r.messages = loaded.messages;
    if (!loaded.ok())
        return r;
    r.messages.append(validatePlan(r.plan));
    if (r.messages.hasErrors())
        return r;
    r.s = schedulePlan(r.plan, options);
    r.ok = r.s.ok();
    return r;
}

QStringList texts(const Messages& m, const std::string& code) {
    QStringList out;
    for (const Message& msg : m.items())
        if (msg.code == code)
            out << QString::fromStdString(msg.text);
    return out;
}

#define SCHEDULE(var, text)                                                                        \
    const Scheduled var = scheduleText(text);                                                      \
    QVERIFY2(var.ok, qPrintable(allTexts(var.messages) + allTexts(var.s.messages)))

double value(const Schedule& s, int dof, double t) {
    return s.timelines[static_cast<std::size_t>(dof)].valueAt(t);
}

void state(const Schedule& s, int dof, double t, double& q, double& qd, double& qdd) {
    s.timelines[static_cast<std::size_t>(dof)].evaluate(t, q, qd, qdd);
}

bool near(double a, double b, double tol = 1e-9) {
    return std::fabs(a - b) <= tol * std::max(1.0, std::fabs(b));
}

#define QNEAR(actual, expected)                                                                    \
    QVERIFY2(near((actual), (expected)), qPrintable(QStringLiteral("%1 = %2, expected %3")         \
                                                        .arg(QStringLiteral(#actual))              \
                                                        .arg((actual), 0, 'g', 17)                 \
                                                        .arg((expected), 0, 'g', 17)))

// Tasks used by several tests (forest forwarder, all "as set"):
//  boom 65→35: D 5, v 8, r 0.25 → 8·5·0.75 = 30 = |S|; Ta = 1.25, a = 6.4
const char* kBoomDown =
    R"({"task": "boom_lower", "params": {"time_ini": 0, "duration": 5, "value_ini": 65, "value_fin": 35, "velocity_max": 8, "ramp %": 0.25}})";

} // namespace

class TestScheduler : public QObject {
    Q_OBJECT

private slots:
    void appendAfterSimultaneous();
    void absoluteStartWithGap();
    void taskRepeats();
    void cycleRepeats();
    void cycleThatDoesNotClose();
    void jumpWarning_data();
    void jumpWarning();
    void overlapError_data();
    void overlapError();
    void initialValues_data();
    void initialValues();
    void initialValuesOutOfTimeOrder();
    void payloadTimeline();
    void grid_data();
    void grid();
    void gridOfAPlan();
    void laterStartGoverns();
    void activeTasks();
    void activeTasksRepeatsAndIdle();
    void blockSamplingOfExamples_data();
    void blockSamplingOfExamples();
    void blockSamplingOfRandomPlans();
};

// "append" starts when ALL earlier tasks have ended (the latest end so far, adjustments
// included), not when the previous task has ended.
void TestScheduler::appendAfterSimultaneous() {
    const std::string tasks =
        std::string(kBoomDown) + "," +
        // arm 90→120, D 4, v 10, r 0.25: 10·4·0.75 = 30 → [0, 4] together with task 1 [0, 5]
        R"({"task": "arm_lift", "params": {"time_ini": "simultan", "duration": 4, "value_ini": 90, "value_fin": 120, "velocity_max": 10, "ramp %": 0.25}},)"
        // rotate 0→45, D 3, v 20, r 0.25: 20·3·0.75 = 45. Starts at max(5, 4) = 5, not at 4.
        R"({"task": "rotate", "params": {"time_ini": "append", "duration": 3, "value_ini": 0, "value_fin": 45, "velocity_max": 20, "ramp %": 0.25}},)"
        // arm 120→90, D 2, v 10, r 0.25: 10·2·0.75 = 15 < 30 → Eq. 2: D' = 30/(10·0.75) = 4 → [8,
        // 12]
        R"({"task": "arm_lower", "params": {"time_ini": "append", "duration": 2, "value_ini": 120, "value_fin": 90, "velocity_max": 10, "ramp %": 0.25}},)"
        // starts at the extended end 12, not at 8 + 2 = 10
        R"({"task": "wait", "params": {"duration": 1}})";
    SCHEDULE(r, planText(tasks));
    const auto& t = r.s.tasks;
    QCOMPARE(t.size(), std::size_t(5));
    const double starts[] = {0, 0, 5, 8, 12};
    const double ends[] = {5, 4, 8, 12, 13};
    for (int i = 0; i < 5; ++i) {
        QNEAR(t[i].first_start_s, starts[i]);
        QNEAR(t[i].last_end_s, ends[i]);
    }
    QCOMPARE(int(t[3].motion.rule), int(MotionRule::Extended));
    QNEAR(r.s.cycle_time_s, 13.0);
    QNEAR(r.s.end_time_s, 13.0);
    // Swing at t = 6: rotate τ = 1, Ta = 0.75, a = 20/0.75 = 80/3: cruise 20·(1 − 0.375) = 12.5
    QNEAR(value(r.s, kSwing, 6.0), 12.5);
}

// An absolute start after a gap: the joint holds its value, at rest, in the gap.
void TestScheduler::absoluteStartWithGap() {
    const std::string tasks =
        std::string(kBoomDown) + "," +
        // boom 35→50, D 2, v 10, r 0.25: 10·2·0.75 = 15 → Ta = 0.5, a = 20, [7, 9]
        R"({"task": "boom_lift", "params": {"time_ini": 7, "duration": 2, "value_ini": 35, "value_fin": 50, "velocity_max": 10, "ramp %": 0.25}},)"
        R"({"task": "wait", "params": {"time_ini": "append", "duration": 1}})";
    SCHEDULE(r, planText(tasks));
    QNEAR(r.s.tasks[1].first_start_s, 7.0);
    QNEAR(r.s.tasks[2].first_start_s, 9.0);
    QNEAR(r.s.cycle_time_s, 10.0);
    // t = 5 still belongs to task 1 (closed interval, decelerating); the hold starts after it.
    QNEAR(value(r.s, kBoom, 5.0), 35.0);
    for (double t : {5.01, 5.5, 6.0, 6.99}) {
        double q = 0, qd = 1, qdd = 1;
        state(r.s, kBoom, t, q, qd, qdd);
        QNEAR(q, 35.0);
        QCOMPARE(qd, 0.0);
        QCOMPARE(qdd, 0.0);
    }
    QNEAR(value(r.s, kBoom, 7.25), 35.0 + 20 * 0.25 * 0.25 / 2); // τ = 0.25 < Ta: 35.625
    QNEAR(value(r.s, kBoom, 8.0), 35.0 + 10 * (1.0 - 0.25));     // cruise: 42.5
    QNEAR(value(r.s, kBoom, 8.75), 50.0 - 20 * 0.25 * 0.25 / 2); // decel, D − τ = 0.25: 49.375
    QNEAR(value(r.s, kBoom, 9.5), 50.0);
    // Before the gap, task 1 at τ = 2.5 (cruise): 65 − 8·(2.5 − 0.625) = 50
    QNEAR(value(r.s, kBoom, 2.5), 50.0);
}

// task_repeats: copy k starts at the end of copy k − 1; "simultan" after a repeated task
// starts with its first copy.
void TestScheduler::taskRepeats() {
    const std::string tasks =
        std::string(kBoomDown) + "," +
        // copies [1, 3], [3, 5], [5, 7]
        R"({"task": "wait", "task_repeats": 3, "params": {"time_ini": 1, "duration": 2}},)"
        // with the wait's first copy: [1, 4]
        R"({"task": "rotate", "params": {"time_ini": "simultan", "duration": 3, "value_ini": 0, "value_fin": 45, "velocity_max": 20, "ramp %": 0.25}},)"
        // latest end so far max(5, 7, 4) = 7; arm 90→100, D 2, v 10, r 0.5: 10·2·0.5 = 10
        // → Ta = 1, a = 10; copies [7, 9], [9, 11], [11, 13]
        R"({"task": "arm_lift", "task_repeats": 3, "params": {"time_ini": "append", "duration": 2, "value_ini": 90, "value_fin": 100, "velocity_max": 10, "ramp %": 0.5}})";
    SCHEDULE(r, planText(tasks));
    QNEAR(r.s.tasks[2].first_start_s, 1.0);
    QNEAR(r.s.tasks[2].last_end_s, 4.0);
    QNEAR(r.s.tasks[3].first_start_s, 7.0);
    QNEAR(r.s.tasks[3].last_end_s, 13.0);
    QNEAR(r.s.cycle_time_s, 13.0);
    // Instances in plan order: 1 + 3 + 1 + 3.
    QCOMPARE(r.s.instances.size(), std::size_t(8));
    const double expected[][3] = {// task, copy, start
                                  {0, 0, 0}, {1, 0, 1}, {1, 1, 3}, {1, 2, 5},
                                  {2, 0, 1}, {3, 0, 7}, {3, 1, 9}, {3, 2, 11}};
    for (std::size_t n = 0; n < 8; ++n) {
        QCOMPARE(r.s.instances[n].task, int(expected[n][0]));
        QCOMPARE(r.s.instances[n].copy, int(expected[n][1]));
        QNEAR(r.s.instances[n].start_s, expected[n][2]);
    }
    // Copy 1 at τ = 1.5 (decel, D − τ = 0.5): 100 − 10·0.25/2 = 98.75; copy 2 restarts at 90.
    QNEAR(value(r.s, kArm, 8.5), 98.75);
    QNEAR(value(r.s, kArm, 9.0), 90.0);
    QNEAR(value(r.s, kArm, 9.5), 90.0 + 10 * 0.25 / 2); // 91.25
    QNEAR(value(r.s, kArm, 13.0), 100.0);
    // Copies 2 and 3 start at 90 while the arm is at 100: ONE warning for the task.
    QCOMPARE(texts(r.s.messages, "schedule.jump"),
             QStringList{
                 QStringLiteral("task 4 (arm_lift): starts the arm at 90 deg but it is at 100 deg; "
                                "the joint jumps")});
}

// cycle_repeats: cycle c is the schedule shifted by c·T_cycle; absolute starts are relative to
// the cycle; joint values carry over (a drive without end values keeps adding its distance).
void TestScheduler::cycleRepeats() {
    const std::string tasks =
        std::string(kBoomDown) + "," +
        R"({"task": "boom_lift", "params": {"time_ini": "append", "duration": 5, "value_ini": 35, "value_fin": 65, "velocity_max": 8, "ramp %": 0.25}},)"
        // distance v·D·(1 − r) = 1·4·0.75 = 3 m, Ta = 1, a = 1 m/s², [2, 6] in each cycle
        R"({"task": "drive", "params": {"time_ini": 2, "duration": 4, "velocity_max": 1, "ramp %": 0.25}})";
    SCHEDULE(r, planText(tasks, R"("cycle_repeats": 3,)"));
    QNEAR(r.s.cycle_time_s, 10.0);
    QCOMPARE(r.s.cycles, 3);
    QNEAR(r.s.end_time_s, 30.0);
    QCOMPARE(r.s.samples, std::size_t(3001)); // ⌈30/0.01⌉ + 1
    QCOMPARE(r.s.instances.size(), std::size_t(9));
    // Cycle-major: instance 3c + i is task i of cycle c.
    for (int c = 0; c < 3; ++c) {
        const double startOf[] = {0, 5, 2};
        for (int i = 0; i < 3; ++i) {
            const TaskInstance& in = r.s.instances[static_cast<std::size_t>(3 * c + i)];
            QCOMPARE(in.cycle, c);
            QCOMPARE(in.task, i);
            QNEAR(in.start_s, 10.0 * c + startOf[i]);
        }
    }
    // Travel carries over: 3 m per cycle.
    QNEAR(value(r.s, kTravel, 10.0), 3.0);
    QNEAR(value(r.s, kTravel, 12.5), 3.0 + 1 * 0.25 / 2); // cycle 2, τ = 0.5: 3.125
    QNEAR(value(r.s, kTravel, 20.0), 6.0);
    QNEAR(value(r.s, kTravel, 23.0), 6.0 + 0.5); // cycle 3, τ = Ta = 1
    QNEAR(value(r.s, kTravel, 30.0), 9.0);
    // Boom in cycle 3 at τ = 2.5 (cruise): 65 − 8·(2.5 − 0.625) = 50
    QNEAR(value(r.s, kBoom, 22.5), 50.0);
    QNEAR(value(r.s, kBoom, 27.5), 50.0); // boom lift τ = 2.5: 35 + 15
    // The cycle ends where it starts (boom 65): no jump.
    QVERIFY(texts(r.s.messages, "schedule.jump").isEmpty());
}

void TestScheduler::cycleThatDoesNotClose() {
    // swing 0→90, D 6, v 20, r 0.25: 20·6·0.75 = 90; then a wait: T_cycle = 8
    const std::string tasks =
        R"({"task": "rotate", "params": {"time_ini": 0, "duration": 6, "value_ini": 0, "value_fin": 90, "velocity_max": 20, "ramp %": 0.25}},)"
        R"({"task": "wait", "params": {"duration": 2}})";
    SCHEDULE(r, planText(tasks, R"("cycle_repeats": 3,)"));
    QNEAR(r.s.end_time_s, 24.0);
    QNEAR(value(r.s, kSwing, 7.9), 90.0);
    QNEAR(value(r.s, kSwing, 8.0), 0.0);   // cycle 2 starts the swing at 0 again
    QNEAR(value(r.s, kSwing, 11.0), 45.0); // τ = 3 = D/2: half way
    const QStringList jumps = texts(r.s.messages, "schedule.jump");
    QCOMPARE(jumps, QStringList{QStringLiteral(
                        "task 1 (rotate): starts the swing at 0 deg but it is at 90 deg; "
                        "the joint jumps (from cycle 2 on: the cycle does not end where "
                        "it starts)")});
    for (const Message& m : r.s.messages.items())
        if (m.code == "schedule.jump") {
            QCOMPARE(m.severity, Severity::Warning);
            QCOMPARE(m.task, 0);
            QCOMPARE(m.field, std::string("value_ini"));
            QVERIFY(m.time_s && near(*m.time_s, 8.0));
        }
}

// A value_ini that differs from the tracked value by more than 0.01° is a warning.
void TestScheduler::jumpWarning_data() {
    QTest::addColumn<double>("valueIni");
    QTest::addColumn<QString>("warning"); // empty: none
    // Task 1 leaves the boom at 35.
    QTest::newRow("equal") << 35.0 << QString();
    QTest::newRow("0.009 above") << 35.009 << QString();
    QTest::newRow("0.009 below") << 34.991 << QString();
    QTest::newRow("0.011 above")
        << 35.011
        << "task 2 (boom_lift): starts the boom at 35.011 deg but it is at 35 deg; "
           "the joint jumps";
    QTest::newRow("0.011 below")
        << 34.989
        << "task 2 (boom_lift): starts the boom at 34.989 deg but it is at 35 deg; "
           "the joint jumps";
    QTest::newRow("far")
        << 60.0
        << "task 2 (boom_lift): starts the boom at 60 deg but it is at 35 deg; the joint jumps";
}

void TestScheduler::jumpWarning() {
    QFETCH(double, valueIni);
    QFETCH(QString, warning);
    std::string tasks = kBoomDown;
    tasks.append(R"(, {"task": "boom_lift", "params": {"duration": 5, "value_ini": )");
    tasks.append(QByteArray::number(valueIni, 'g', 17).toStdString());
    tasks.append(R"(, "value_fin": 65, "velocity_max": 10}})");
    SCHEDULE(r, planText(tasks));
    QCOMPARE(texts(r.s.messages, "schedule.jump"),
             warning.isEmpty() ? QStringList() : QStringList{warning});
    // Either way the joint starts task 2 at its value_ini.
    QNEAR(value(r.s, kBoom, 5.0), valueIni);
}

void TestScheduler::overlapError_data() {
    QTest::addColumn<QString>("secondStart");
    QTest::addColumn<double>("secondDuration");
    QTest::addColumn<QString>("error"); // empty: none
    // Task 1 moves the boom over [0, 5].
    QTest::newRow("overlap [3, 5]")
        << "3" << 5.0
        << "task 1 (boom_lower) and task 2 (boom_lift) both move the boom between 3 s and 5 s";
    QTest::newRow("inside [1, 2]")
        << "1" << 1.0
        << "task 1 (boom_lower) and task 2 (boom_lift) both move the boom between 1 s and 2 s";
    QTest::newRow("simultan")
        << "\"simultan\"" << 5.0
        << "task 1 (boom_lower) and task 2 (boom_lift) both move the boom between 0 s and 5 s";
    QTest::newRow("meeting at 5 is no overlap") << "5" << 5.0 << QString();
    QTest::newRow("append") << "\"append\"" << 5.0 << QString();
}

void TestScheduler::overlapError() {
    QFETCH(QString, secondStart);
    QFETCH(double, secondDuration);
    QFETCH(QString, error);
    std::string tasks = kBoomDown;
    tasks.append(R"(, {"task": "boom_lift", "params": {"time_ini": )");
    tasks.append(secondStart.toStdString());
    tasks.append(R"(, "duration": )");
    tasks.append(QByteArray::number(secondDuration).toStdString());
    tasks.append(R"(, "value_ini": 35, "value_fin": 40, "velocity_max": 10}})");
    const Scheduled r = scheduleText(planText(tasks));
    QVERIFY2(!r.messages.hasErrors(), qPrintable(allTexts(r.messages)));
    QCOMPARE(texts(r.s.messages, "schedule.overlap"),
             error.isEmpty() ? QStringList() : QStringList{error});
    QCOMPARE(r.s.ok(), error.isEmpty());
    for (const Message& m : r.s.messages.items())
        if (m.code == "schedule.overlap") {
            QCOMPARE(m.severity, Severity::Error);
            QCOMPARE(m.task, 1);
        }
}

// Initial value of a joint: initial_pose > value_ini of the first task that moves it > preset.
void TestScheduler::initialValues_data() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<QString>("extra");
    QTest::addColumn<QString>("tasks");
    QTest::addColumn<int>("dof");
    QTest::addColumn<double>("initial");
    QTest::addColumn<QStringList>("jumps"); // the observable effect of the initial value

    const QString boomLower60 = QStringLiteral(
        R"({"task": "boom_lower", "params": {"duration": 5, "value_ini": 60, "value_fin": 35, "velocity_max": 8}})");
    const QString rotate = QStringLiteral(
        R"({"task": "rotate", "params": {"duration": 5, "value_ini": 10, "value_fin": 40, "velocity_max": 8}})");
    QTest::newRow("initial_pose beats value_ini")
        << "forest_forwarder_crane"
        << R"("initial_pose": {"boom": 50},)" << boomLower60 << kBoom << 50.0
        << QStringList{"task 1 (boom_lower): starts the boom at 60 deg but it is at 50 deg; the "
                       "joint jumps"};
    QTest::newRow("value_ini of the first task")
        << "forest_forwarder_crane"
        << ""
        << R"({"task": "wait", "params": {"duration": 1}},)" + boomLower60 << kBoom << 60.0
        << QStringList();
    QTest::newRow("first in time, not in list order")
        << "forest_forwarder_crane"
        << ""
        << R"({"task": "boom_lift", "params": {"time_ini": 10, "duration": 5, "value_ini": 40, "value_fin": 65, "velocity_max": 8}},
              {"task": "boom_lower", "params": {"time_ini": 0, "duration": 5, "value_ini": 62, "value_fin": 40, "velocity_max": 8}})"
        << kBoom << 62.0 << QStringList();
    // forest_forwarder_crane default_pose: boom 65, arm 120, swing 0; material_handler_35t: 45, 90,
    // 0
    QTest::newRow("preset default (forwarder arm)")
        << "forest_forwarder_crane"
        << "" << boomLower60 << kArm << 120.0 << QStringList();
    QTest::newRow("preset default (handler boom)")
        << "material_handler_35t"
        << "" << rotate << kBoom << 45.0 << QStringList();
    QTest::newRow("preset default (handler arm)") << "material_handler_35t"
                                                  << "" << rotate << kArm << 90.0 << QStringList();
    QTest::newRow("value_ini (handler swing)") << "material_handler_35t"
                                               << "" << rotate << kSwing << 10.0 << QStringList();
    QTest::newRow("initial_pose of an idle joint")
        << "material_handler_35t"
        << R"("initial_pose": {"arm": 70},)" << rotate << kArm << 70.0 << QStringList();
    QTest::newRow("overridden default, drive without values")
        << R"({"preset": "forest_forwarder_crane", "overrides": {"default_pose": {"travel": 5}}})"
        << ""
        << R"({"task": "drive", "params": {"duration": 4, "velocity_max": 1}})" << kTravel << 5.0
        << QStringList();
}

void TestScheduler::initialValues() {
    QFETCH(QString, machine);
    QFETCH(QString, extra);
    QFETCH(QString, tasks);
    QFETCH(int, dof);
    QFETCH(double, initial);
    QFETCH(QStringList, jumps);
    SCHEDULE(r, planText(tasks.toStdString(), extra.toStdString(), machine.toStdString()));
    QCOMPARE(r.s.timelines[static_cast<std::size_t>(dof)].initial, initial);
    QCOMPARE(texts(r.s.messages, "schedule.jump"), jumps);
}

// The rule of the timelines as a function (the GUI uses it for a task inserted first): start
// times by the start modes, then per joint the value_ini of the first task in time — not in
// the list — or the default pose when that task has none.
void TestScheduler::initialValuesOutOfTimeOrder() {
    const std::string tasks =
        R"({"task": "boom_lift", "params": {"time_ini": 10, "duration": 5, "value_ini": 40, "value_fin": 65, "velocity_max": 8}},
           {"task": "boom_lower", "params": {"time_ini": 0, "duration": 5, "value_ini": 62, "value_fin": 40, "velocity_max": 8}},
           {"task": "arm_lift", "params": {"duration": 4, "value_ini": 100, "value_fin": 110, "velocity_max": 5}},
           {"task": "rotate", "params": {"time_ini": "simultan", "duration": 5, "value_ini": 10, "value_fin": 40, "velocity_max": 8}},
           {"task": "drive", "params": {"time_ini": 0, "duration": 4, "velocity_max": 1}},
           {"task": "drive", "params": {"duration": 5, "value_ini": 30, "value_fin": 35, "velocity_max": 2}})";
    const std::string machine =
        R"({"preset": "forest_forwarder_crane", "overrides": {"default_pose": {"travel": 5}}})";
    SCHEDULE(r, planText(tasks, "", machine));
    const Plan& plan = r.plan;
    // Starts: 10 and 0 as given; "append" after the latest end so far, max(10 + 5, 0 + 5) = 15;
    // "simultan" with it, 15; 0 as given; "append" after max(15, 5, 15 + 4, 15 + 5, 0 + 4) = 20.
    const std::vector<double> durations{5, 5, 4, 5, 4, 5};
    const std::vector<double> starts = taskStartTimes(plan, durations);
    QCOMPARE(starts, (std::vector<double>{10, 0, 15, 15, 0, 20}));
    const std::vector<int> dofs{kBoom, kBoom, kArm, kSwing, kTravel, kTravel};
    // Boom: task 2 (t = 0) before task 1 (t = 10), so 62, not 40. Arm and swing: their only
    // task. Travel: the first drive in time (t = 0) has no value_ini, so the default pose 5 —
    // not the 30 of the later drive.
    const std::vector<double> expected{62, 100, 10, 5};
    QCOMPARE(initialDofValues(plan, dofs, starts), expected);
    // The scheduler's timelines start there (its durations are the set ones: no rule applies).
    for (std::size_t d = 0; d < expected.size(); ++d)
        QCOMPARE(r.s.timelines[d].initial, expected[d]);
    // On a tie the earlier task in the list wins: all at t = 0 gives the boom 40, and the travel
    // still the default (its first task has no value_ini).
    QCOMPARE(initialDofValues(plan, dofs, std::vector<double>(6, 0.0)),
             (std::vector<double>{40, 100, 10, 5}));
    // initial_pose beats every task.
    Plan posed = plan;
    posed.initial_pose = {{"boom", 50}, {"travel", 2}};
    QCOMPARE(initialDofValues(posed, dofs, starts), (std::vector<double>{50, 100, 10, 2}));
    // A DOF no task moves: the default pose (forwarder boom 65, arm 120, swing 0).
    QCOMPARE(initialDofValues(plan, std::vector<int>(6, -1), starts),
             (std::vector<double>{65, 120, 0, 5}));
}

// load sets the payload from the task's start on until a later task sets it again; initial 0.
void TestScheduler::payloadTimeline() {
    const std::string tasks =
        R"({"task": "wait", "params": {"duration": 1}},)"              // [0, 1]
        R"({"task": "wait", "params": {"duration": 2, "load": 500}},)" // [1, 3]
        R"({"task": "wait", "params": {"duration": 2}},)"              // [3, 5] keeps 500
        R"({"task": "boom_lower", "params": {"duration": 5, "value_ini": 65, "value_fin": 35, "velocity_max": 8, "ramp %": 0.25, "load": 0}},)" // [5, 10]
        // starts at the same instant; the later task in the list wins: 300 from t = 5
        R"({"task": "arm_lift", "params": {"time_ini": "simultan", "duration": 4, "value_ini": 90, "value_fin": 120, "velocity_max": 10, "ramp %": 0.25, "load": 300}},)"
        R"({"task": "wait", "params": {"duration": 1}})"; // [10, 11]
    SCHEDULE(r, planText(tasks, R"("cycle_repeats": 2,)"));
    QNEAR(r.s.cycle_time_s, 11.0);
    const PayloadTimeline& p = r.s.payload;
    const double expected[][2] = {{0.0, 0},
                                  {0.5, 0},
                                  {0.999, 0},
                                  {1.0, 500},
                                  {2.0, 500},
                                  {3.0, 500},
                                  {4.0, 500},
                                  {5.0, 300},
                                  {7.0, 300},
                                  {10.5, 300},
                                  // cycle 2: the payload carries over until task 2 sets 500 again
                                  {11.0, 300},
                                  {11.5, 300},
                                  {12.0, 500},
                                  {14.0, 500},
                                  {16.0, 300},
                                  {22.0, 300}};
    for (const auto& [t, m] : expected)
        QVERIFY2(
            p.valueAt(t) == m,
            qPrintable(QStringLiteral("t = %1: %2, expected %3").arg(t).arg(p.valueAt(t)).arg(m)));
    // The sampled payload equals the step function at every grid time, for any block split.
    const std::size_t N = r.s.samples;
    QCOMPARE(N, std::size_t(2201)); // ⌈22/0.01⌉ + 1
    for (std::size_t B : {N, std::size_t(1), std::size_t(64), std::size_t(333)}) {
        std::vector<double> out(N, -1);
        for (std::size_t k0 = 0; k0 < N; k0 += B)
            p.sample(k0, std::min(B, N - k0), r.s.dt, out.data() + k0);
        for (std::size_t k = 0; k < N; ++k)
            QVERIFY2(out[k] == p.valueAt(static_cast<double>(k) * r.s.dt),
                     qPrintable(QStringLiteral("B %1, k %2").arg(B).arg(k)));
    }
    QCOMPARE(p.valueAt(0.99), 0.0);
    // At the grid: k = 99 (t 0.99) → 0, k = 100 (t = 1.0) → 500.
    double two[2];
    p.sample(99, 2, 0.01, two);
    QCOMPARE(two[0], 0.0);
    QCOMPARE(two[1], 500.0);
}

// Sampling grid: ⌈T_end/Δt⌉ + 1 samples.
void TestScheduler::grid_data() {
    QTest::addColumn<double>("end");
    QTest::addColumn<double>("dt");
    QTest::addColumn<int>("samples");
    // 3 + 3 + 3 + 5.0505 + 2 + 3 + 5.0505 + 4 + 3 = 31.101 s (material_handler_cycle)
    QTest::newRow("31.101 / 0.01") << 21.0 + 2 * 50 / (18 * 0.55) << 0.01 << 3112; // ⌈3110.1⌉ + 1
    QTest::newRow("10 / 0.01") << 10.0 << 0.01 << 1001;
    QTest::newRow("0.3 / 0.1") << 0.3 << 0.1 << 4;   // 0.3/0.1 is 2.9999999999999996 in binary
    QTest::newRow("0.35 / 0.1") << 0.35 << 0.1 << 5; // ⌈3.5⌉ + 1
    QTest::newRow("1 / 0.3") << 1.0 << 0.3 << 5;     // ⌈3.33⌉ + 1
    QTest::newRow("8 / 0.5") << 8.0 << 0.5 << 17;
    QTest::newRow("0.0003 / 0.0001") << 0.0003 << 0.0001 << 4;
    QTest::newRow("short end") << 1e-5 << 0.01 << 2;
}

void TestScheduler::grid() {
    QFETCH(double, end);
    QFETCH(double, dt);
    QFETCH(int, samples);
    QCOMPARE(sampleCount(end, dt), std::size_t(samples));
}

void TestScheduler::gridOfAPlan() {
    const std::string tasks =
        std::string(kBoomDown) + R"(, {"task": "wait", "params": {"duration": 8}})"; // T = 13
    const std::string text = planText(tasks);
    Scheduled r = scheduleText(text);
    QVERIFY(r.ok);
    QCOMPARE(r.s.dt, 0.01);
    QCOMPARE(r.s.samples, std::size_t(1301));
    ScheduleOptions o;
    o.sample_interval_s = 0.05;
    r = scheduleText(text, o);
    QCOMPARE(r.s.dt, 0.05);
    QCOMPARE(r.s.samples, std::size_t(261)); // 13/0.05 = 260
    o.cycle_repeats = 2;
    r = scheduleText(text, o);
    QNEAR(r.s.end_time_s, 26.0);
    QCOMPARE(r.s.samples, std::size_t(521));
    r = scheduleText(planText(tasks, R"("sample_interval_s": 0.3,)"));
    QCOMPARE(r.s.samples, std::size_t(45)); // ⌈43.33⌉ + 1
    // The computed time column is t_k = k·Δt (multiplied, not accumulated), in every block.
    ComputeOptions c;
    c.block_size = 64; // the minimum: several blocks
    c.schedule.sample_interval_s = 0.01;
    const Computation comp = compute(r.plan, c);
    QVERIFY(comp.ok());
    QCOMPARE(comp.profile.size, std::size_t(1301));
    const Eigen::ArrayXd& time = comp.profile.columns[comp.profile.layout.time];
    for (std::size_t k = 0; k < comp.profile.size; ++k)
        QVERIFY2(time[Eigen::Index(k)] == static_cast<double>(k) * 0.01,
                 qPrintable(QString::number(k)));
    QCOMPARE(time[1300], 13.0);
}

// Where one task on a joint ends at the instant the next starts, the later one governs.
void TestScheduler::laterStartGoverns() {
    const std::string tasks =
        std::string(kBoomDown) +
        // boom 40→55 at 5 (a jump from 35), D 2, v 10, r 0.25: Ta = 0.5, a = 20
        R"(, {"task": "boom_lift", "params": {"time_ini": 5, "duration": 2, "value_ini": 40, "value_fin": 55, "velocity_max": 10, "ramp %": 0.25}})";
    SCHEDULE(r, planText(tasks));
    double q = 0, qd = 0, qdd = 0;
    // Just before 5: task 1 decelerates a lowering, acceleration +6.4, almost at 35.
    state(r.s, kBoom, 5.0 - 1e-6, q, qd, qdd);
    QVERIFY(near(q, 35.0, 1e-8));
    QNEAR(qdd, 6.4);
    // At 5: task 2 at τ = 0.
    state(r.s, kBoom, 5.0, q, qd, qdd);
    QCOMPARE(q, 40.0);
    QCOMPARE(qd, 0.0);
    QNEAR(qdd, 20.0);
    // The end of the last task still belongs to it (closed interval): decelerating, −20.
    state(r.s, kBoom, 7.0, q, qd, qdd);
    QCOMPARE(q, 55.0);
    QCOMPARE(qd, 0.0);
    QNEAR(qdd, -20.0);
    state(r.s, kBoom, 7.01, q, qd, qdd);
    QCOMPARE(qdd, 0.0);
    // The block sampler agrees at the grid point t = 5 (k = 500) and t = 7 (k = 700).
    double bq[201], bqd[201], bqdd[201];
    r.s.timelines[kBoom].sample(500, 201, 0.01, bq, bqd, bqdd);
    QNEAR(bq[0], 40.0 * kDeg);
    QNEAR(bqdd[0], 20.0 * kDeg);
    QNEAR(bq[200], 55.0 * kDeg);
    QNEAR(bqdd[200], -20.0 * kDeg);
}

// active_tasks: 1-based indices joined by "+", closed intervals, copies and cycles reuse
// their task's index.
void TestScheduler::activeTasks() {
    const std::string tasks =
        std::string(kBoomDown) + "," + // [0, 5]
        R"({"task": "arm_lift", "params": {"time_ini": "simultan", "duration": 4, "value_ini": 90, "value_fin": 120, "velocity_max": 10, "ramp %": 0.25}},)" // [0, 4]
        R"({"task": "rotate", "params": {"time_ini": "append", "duration": 3, "value_ini": 0, "value_fin": 45, "velocity_max": 20, "ramp %": 0.25}})"; // [5, 8]
    SCHEDULE(r, planText(tasks, R"("sample_interval_s": 0.5, "cycle_repeats": 2,)"));
    QCOMPARE(r.s.samples, std::size_t(33)); // T_end 16, Δt 0.5
    // t = k/2. Cycle 2 repeats at +8; at t = 5, 8 and 13 two intervals meet and both count.
    QStringList expected;
    for (int k = 0; k <= 32; ++k) {
        const int j = k % 16;
        QString set;
        if (k == 16)
            set = QStringLiteral("1+2+3");
        else if (j <= 8)
            set = QStringLiteral("1+2");
        else if (j == 9)
            set = QStringLiteral("1");
        else if (j == 10)
            set = QStringLiteral("1+3");
        else
            set = QStringLiteral("3");
        expected << set;
    }
    expected[32] = QStringLiteral("3"); // t = 16: only the end of cycle 2's rotate
    const ActiveTasks a = r.s.activeTasks();
    QStringList actual;
    for (std::size_t k = 0; k < r.s.samples; ++k)
        actual << QString::fromStdString(a.sets[a.setAt(k)]);
    QCOMPARE(actual, expected);
}

void TestScheduler::activeTasksRepeatsAndIdle() {
    const std::string tasks =
        R"({"task": "wait", "task_repeats": 2, "params": {"duration": 1}},)" // [0, 2]
        R"({"task": "wait", "params": {"time_ini": 3, "duration": 1}})";     // [3, 4]
    SCHEDULE(r, planText(tasks, R"("sample_interval_s": 0.5,)"));
    const ActiveTasks a = r.s.activeTasks();
    QStringList actual;
    for (std::size_t k = 0; k < r.s.samples; ++k)
        actual << QString::fromStdString(a.sets[a.setAt(k)]);
    // t = 0 … 2: "1" (the copies meet at 1 and still count once); 2.5: idle; 3 … 4: "2"
    QCOMPARE(actual, (QStringList{"1", "1", "1", "1", "1", "", "2", "2", "2"}));
}

namespace {

//! Compares DofTimeline::sample over the grid, cut into blocks of `B`, with evaluate().
bool compareBlocks(const Schedule& s, std::size_t B, QString& why) {
    const std::size_t N = s.samples;
    std::vector<double> q(N), qd(N), qdd(N);
    for (const DofTimeline& tl : s.timelines) {
        std::fill(q.begin(), q.end(), std::nan(""));
        for (std::size_t k0 = 0; k0 < N; k0 += B) {
            const std::size_t n = std::min(B, N - k0);
            tl.sample(k0, n, s.dt, q.data() + k0, qd.data() + k0, qdd.data() + k0);
        }
        for (std::size_t k = 0; k < N; ++k) {
            double eq = 0, eqd = 0, eqdd = 0;
            const double t = static_cast<double>(k) * s.dt;
            tl.evaluate(t, eq, eqd, eqdd);
            eq *= tl.to_si;
            eqd *= tl.to_si;
            eqdd *= tl.to_si;
            const auto close = [](double a, double b) {
                return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(b));
            };
            if (!close(q[k], eq) || !close(qd[k], eqd) || !close(qdd[k], eqdd)) {
                why = QStringLiteral("dof %1, B %2, k %3 (t = %4): sample (%5, %6, %7) vs evaluate "
                                     "(%8, %9, %10)")
                          .arg(tl.dof)
                          .arg(B)
                          .arg(k)
                          .arg(t, 0, 'g', 17)
                          .arg(q[k], 0, 'g', 17)
                          .arg(qd[k], 0, 'g', 17)
                          .arg(qdd[k], 0, 'g', 17)
                          .arg(eq, 0, 'g', 17)
                          .arg(eqd, 0, 'g', 17)
                          .arg(eqdd, 0, 'g', 17);
                return false;
            }
        }
    }
    return true;
}

//! Irregular block sizes, as a sink might see them.
bool compareRandomSplit(const Schedule& s, std::mt19937_64& rng, QString& why) {
    const std::size_t N = s.samples;
    std::vector<double> q(N), qd(N), qdd(N);
    std::uniform_int_distribution<std::size_t> len(1, 300);
    for (const DofTimeline& tl : s.timelines) {
        for (std::size_t k0 = 0; k0 < N;) {
            const std::size_t n = std::min(len(rng), N - k0);
            tl.sample(k0, n, s.dt, q.data() + k0, qd.data() + k0, qdd.data() + k0);
            k0 += n;
        }
        for (std::size_t k = 0; k < N; ++k) {
            double eq = 0, eqd = 0, eqdd = 0;
            tl.evaluate(static_cast<double>(k) * s.dt, eq, eqd, eqdd);
            if (std::fabs(q[k] - eq * tl.to_si) > 1e-12 * std::max(1.0, std::fabs(eq)) ||
                std::fabs(qd[k] - eqd * tl.to_si) > 1e-12 * std::max(1.0, std::fabs(eqd)) ||
                std::fabs(qdd[k] - eqdd * tl.to_si) > 1e-12 * std::max(1.0, std::fabs(eqdd))) {
                why = QStringLiteral("random split: dof %1, k %2").arg(tl.dof).arg(k);
                return false;
            }
        }
    }
    return true;
}

} // namespace

void TestScheduler::blockSamplingOfExamples_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<double>("dt"); // 0: the plan's
    for (const QString& e : lpgtest::exampleIds()) {
        for (double dt : {0.0, 0.001, 0.05, 0.37})
            QTest::newRow(qPrintable(QStringLiteral("%1 dt %2").arg(e).arg(dt))) << e << dt;
    }
}

void TestScheduler::blockSamplingOfExamples() {
    QFETCH(QString, example);
    QFETCH(double, dt);
    io::LoadedPlan l = io::loadPlanFile(lpgtest::examplePath(example.toStdString()), presets());
    QVERIFY(l.ok());
    QVERIFY(!validatePlan(l.plan).hasErrors());
    ScheduleOptions o;
    if (dt > 0)
        o.sample_interval_s = dt;
    const Schedule s = schedulePlan(l.plan, o);
    QVERIFY(s.ok());
    QString why;
    for (std::size_t B :
         {s.samples, std::size_t(1), std::size_t(7), std::size_t(64), std::size_t(1000)})
        QVERIFY2(compareBlocks(s, B, why), qPrintable(why));
    std::mt19937_64 rng(7);
    QVERIFY2(compareRandomSplit(s, rng, why), qPrintable(why));
}

// Seeded random plans on both machines: every start mode, repeats, cycles, drives without
// values, starts and durations on and off the grid.
void TestScheduler::blockSamplingOfRandomPlans() {
    std::mt19937_64 rng(20240611);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const char* kinds[] = {"boom_lift", "boom_lower", "arm_lift", "arm_lower",
                           "rotate",    "drive",      "wait"};
    const double dts[] = {0.01, 0.02, 0.05, 0.1, 0.0137};
    int scheduled = 0;
    for (int n = 0; n < 1000; ++n) {
        Plan plan;
        const std::string presetId =
            u(rng) < 0.5 ? "material_handler_35t" : "forest_forwarder_crane";
        plan.machine.preset = presetId;
        plan.machine.machine = presets().find(presetId);
        plan.machine.base = plan.machine.machine;
        plan.sample_interval_s = dts[std::size_t(u(rng) * 5)];
        plan.cycle_repeats = 1 + int(u(rng) * 3);
        const int count = 1 + int(u(rng) * 8);
        for (int i = 0; i < count; ++i) {
            Task t;
            t.name = kinds[std::size_t(u(rng) * 7)];
            const double mode = u(rng);
            if (mode < 0.5) {
                t.start = StartMode::Append;
            } else if (mode < 0.75) {
                t.start = StartMode::Simultaneous;
            } else {
                t.start = StartMode::Absolute;
                t.time_ini_s = u(rng) < 0.5 ? std::round(u(rng) * 100) / 10 : u(rng) * 10;
            }
            t.repeats = u(rng) < 0.8 ? 1 : 2 + int(u(rng) * 2);
            t.duration_s = u(rng) < 0.5 ? 0.05 * (1 + std::floor(u(rng) * 60)) : 0.05 + u(rng) * 3;
            if (t.name != "wait") {
                t.velocity_max = 1 + u(rng) * 30;
                if (t.name != "drive" || u(rng) < 0.5) {
                    t.value_ini = std::round(u(rng) * 120);
                    t.value_fin = u(rng) < 0.1 ? *t.value_ini : std::round(u(rng) * 120);
                }
                if (u(rng) < 0.5)
                    t.ramp = 0.05 + u(rng) * 0.45;
            }
            if (u(rng) < 0.3)
                t.load_kg = std::round(u(rng) * 3000);
            plan.tasks.push_back(t);
        }
        if (validatePlan(plan).hasErrors())
            continue;
        const Schedule s = schedulePlan(plan);
        if (!s.ok())
            continue; // overlaps
        ++scheduled;
        QString why;
        if (qEnvironmentVariableIsSet("LPG_DUMP_PLAN") &&
            n == qEnvironmentVariableIntValue("LPG_DUMP_PLAN"))
            qDebug("%s", io::planText(plan).c_str());
        for (std::size_t B : {s.samples, std::size_t(1), std::size_t(5), std::size_t(64)})
            QVERIFY2(compareBlocks(s, B, why),
                     qPrintable(QStringLiteral("plan %1: ").arg(n) + why));
        QVERIFY2(compareRandomSplit(s, rng, why),
                 qPrintable(QStringLiteral("plan %1: ").arg(n) + why));
        if (qEnvironmentVariableIsSet("LPG_DUMP_PLAN") &&
            n == qEnvironmentVariableIntValue("LPG_DUMP_PLAN"))
            qDebug("%s", io::planText(plan).c_str());
    }
    QVERIFY2(scheduled > 375, qPrintable(QString::number(scheduled)));
}

QTEST_APPLESS_MAIN(TestScheduler)
#include "test_scheduler.moc"
