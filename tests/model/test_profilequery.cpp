// Profile queries (model/profile/profilequery.h) on hand-made grids, profiles and schedules:
// the sample behind a time (nearest, at or before, at or after; clamped; the 10⁻⁹ tolerance),
// a channel's value there, the active-task set of a sample, the tasks active at a time (half
// open windows, closed at the end of the plan) and the pose state with default poses for the
// DOFs the profile has no column of.

#include "io/library.h"
#include "modeltest.h"
#include "profile/compute.h"
#include "profile/profilequery.h"

#include "machinetest.h"

#include "machines/machine.h"
#include "schedule/scheduler.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace lpg;

namespace {

constexpr double kPi = std::numbers::pi;

//! Five samples 0.25 s apart (0 … 1 s): time, the boom angle [rad] (display in degrees) and
//! the payload [kg]; sample 2 onwards runs task 1, sample 4 tasks 1 and 2.
Profile handProfile() {
    Profile p;
    p.dt = 0.25;
    p.size = 5;
    p.layout.specs = {
        {"time_s", "Time", "s", 1.0, ChannelRole::Time, "", "", {}},
        {"boom_angle_deg", "Boom", "deg", 180 / kPi, ChannelRole::Position, "", "boom", {}},
        {"payload_kg", "Payload", "kg", 1.0, ChannelRole::Payload, "", "", {}},
    };
    p.layout.time = 0;
    p.layout.first_dof = 1;
    p.layout.payload = 2;
    Eigen::ArrayXd time(5), boom(5), payload(5);
    time << 0, 0.25, 0.5, 0.75, 1.0;
    boom << 0, kPi / 6, kPi / 4, kPi / 3, kPi / 2;
    payload << 0, 0, 350, 350, 120;
    p.columns = {time, boom, payload};
    p.active.sets = {"", "1", "1+2"};
    p.active.runs = {{0, 0}, {2, 1}, {4, 2}};
    return p;
}

TaskInstance instance(int task, double start, double end) {
    TaskInstance i;
    i.task = task;
    i.start_s = start;
    i.end_s = end;
    return i;
}

//! Three tasks: task 0 from 0 to 1 s and again from 2.5 to 3 s (listed first), task 1 from 1
//! to 2.5 s, task 2 in parallel from 1.5 to 2 s; an instance of a task that does not exist.
Schedule handSchedule() {
    Schedule s;
    s.tasks.resize(3);
    s.instances = {instance(0, 2.5, 3), instance(0, 0, 1), instance(1, 1, 2.5), instance(2, 1.5, 2),
                   instance(7, 0, 3)};
    return s;
}

} // namespace

class TestProfileQuery : public QObject {
    Q_OBJECT

private slots:
    void nearest_data();
    void nearest();
    void atOrBeforeAndAfter_data();
    void atOrBeforeAndAfter();
    void emptyGrid();
    void channelValues();
    void activeTaskSet();
    void taskWindows();
    void activeTasks_data();
    void activeTasks();
    void activeAtTheEndOfTheGrid();
    void poseState();
    void poseStateOfAnEmptyProfile();
    void cycleFiguresAddUp();
};

void TestProfileQuery::nearest_data() {
    QTest::addColumn<double>("t");
    QTest::addColumn<int>("sample");
    // dt = 0.25 s, samples 0 … 4 (0 … 1 s).
    QTest::newRow("before the start") << -0.2 << 0;
    QTest::newRow("start") << 0.0 << 0;
    QTest::newRow("just under half a step") << 0.12 << 0;
    QTest::newRow("half a step rounds up") << 0.125 << 1;
    QTest::newRow("1.2 steps") << 0.3 << 1;
    QTest::newRow("3.6 steps") << 0.9 << 4;
    QTest::newRow("end") << 1.0 << 4;
    QTest::newRow("after the end") << 5.0 << 4;
}

void TestProfileQuery::nearest() {
    QFETCH(double, t);
    QFETCH(int, sample);
    QCOMPARE(nearestSample(t, 0.25, 5), static_cast<std::size_t>(sample));
    const Profile p = handProfile();
    QCOMPARE(nearestSample(p, t), static_cast<std::size_t>(sample));
    QCOMPARE(sampleTime(p, nearestSample(p, t)), 0.25 * sample);
}

void TestProfileQuery::atOrBeforeAndAfter_data() {
    QTest::addColumn<double>("t");
    QTest::addColumn<double>("dt");
    QTest::addColumn<int>("before");
    QTest::addColumn<int>("after");
    QTest::newRow("between samples") << 0.3 << 0.25 << 1 << 2;
    QTest::newRow("on a sample") << 0.5 << 0.25 << 2 << 2;
    QTest::newRow("just before a sample") << 0.49 << 0.25 << 1 << 2;
    QTest::newRow("before the start") << -1.0 << 0.25 << 0 << 0;
    QTest::newRow("after the end") << 9.0 << 0.25 << 4 << 4;
    // 0.3 / 0.1 = 2.9999999999999996 in binary: still sample 3 both ways.
    QTest::newRow("0.3 on a 0.1 s grid") << 0.3 << 0.1 << 3 << 3;
    QTest::newRow("0.31 on a 0.1 s grid") << 0.31 << 0.1 << 3 << 4;
}

void TestProfileQuery::atOrBeforeAndAfter() {
    QFETCH(double, t);
    QFETCH(double, dt);
    QFETCH(int, before);
    QFETCH(int, after);
    QCOMPARE(sampleAtOrBefore(t, dt, 5), static_cast<std::size_t>(before));
    QCOMPARE(sampleAtOrAfter(t, dt, 5), static_cast<std::size_t>(after));
}

void TestProfileQuery::emptyGrid() {
    QCOMPARE(gridEnd(0.1, 0), 0.0);
    QCOMPARE(gridEnd(0.25, 5), 1.0);
    QCOMPARE(nearestSample(3.0, 0.1, 0), std::size_t(0));
    QCOMPARE(sampleAtOrBefore(3.0, 0.1, 0), std::size_t(0));
    QCOMPARE(sampleAtOrAfter(3.0, 0.1, 0), std::size_t(0));
    const Profile empty;
    QCOMPARE(profileEnd(empty), 0.0);
    QCOMPARE(profileEnd(handProfile()), 1.0);
}

void TestProfileQuery::channelValues() {
    const Profile p = handProfile();
    QCOMPARE(channelValue(p, 1, 3), kPi / 3);
    // Display unit: degrees.
    QCOMPARE(displayValue(p, 1, 1), 30.0);
    QCOMPARE(displayValue(p, 1, 4), 90.0);
    QCOMPARE(displayValue(p, 2, 2), 350.0);
    // 0.3 s is nearest to sample 1 (0.25 s), 0.4 s to sample 2 (0.5 s).
    QCOMPARE(channelValueAt(p, 1, 0.3), kPi / 6);
    QCOMPARE(channelValueAt(p, 1, 0.4), kPi / 4);
    QCOMPARE(channelValueAt(p, 2, 7.0), 120.0);
}

void TestProfileQuery::activeTaskSet() {
    const Profile p = handProfile();
    const char* expected[] = {"", "", "1", "1", "1+2"};
    for (std::size_t k = 0; k < 5; ++k)
        QCOMPARE(lpg::activeTaskSet(p, k), std::string(expected[k]));
    Profile none = p;
    none.active = {};
    QCOMPARE(lpg::activeTaskSet(none, 3), std::string());
}

void TestProfileQuery::taskWindows() {
    const TaskWindows w(handSchedule(), 3.0);
    QCOMPARE(w.taskCount(), std::size_t(3));
    const std::vector<TaskWindows::Window> first = {{0, 1}, {2.5, 3}};
    QCOMPARE(w.windows(0), first); // sorted by start
    const std::vector<TaskWindows::Window> second = {{1, 2.5}};
    QCOMPARE(w.windows(1), second);
    QVERIFY(w.windows(3).empty());
    QVERIFY(w.windows(7).empty()); // not a plan task: ignored
    QVERIFY(w.windows(-1).empty());
    QVERIFY(TaskWindows().activeAt(1).empty());
}

void TestProfileQuery::activeTasks_data() {
    QTest::addColumn<double>("t");
    QTest::addColumn<std::vector<int>>("tasks");
    QTest::newRow("before the plan") << -0.1 << std::vector<int>{};
    QTest::newRow("start") << 0.0 << std::vector<int>{0};
    QTest::newRow("inside the first task") << 0.5 << std::vector<int>{0};
    QTest::newRow("one ends, the next begins") << 1.0 << std::vector<int>{1};
    QTest::newRow("two in parallel") << 1.5 << std::vector<int>{1, 2};
    QTest::newRow("inside both") << 1.75 << std::vector<int>{1, 2};
    QTest::newRow("the parallel one ended") << 2.0 << std::vector<int>{1};
    QTest::newRow("second copy of task 0") << 2.5 << std::vector<int>{0};
    QTest::newRow("end of the plan") << 3.0 << std::vector<int>{0};
    QTest::newRow("after the plan") << 3.5 << std::vector<int>{};
}

void TestProfileQuery::activeTasks() {
    QFETCH(double, t);
    QFETCH(std::vector<int>, tasks);
    QCOMPARE(TaskWindows(handSchedule(), 3.0).activeAt(t), tasks);
}

// A task ending before the end of the grid is over at its end.
void TestProfileQuery::activeAtTheEndOfTheGrid() {
    const TaskWindows w(handSchedule(), 3.01);
    QVERIFY(w.activeAt(3.0).empty());
    QCOMPARE(w.activeAt(2.99), std::vector<int>{0});
}

void TestProfileQuery::poseState() {
    const Profile p = handProfile();
    // The forwarder crane: boom, arm, swing (angles), travel (metres); default pose 65°,
    // 120°, 0°, 0 m (resources/machines/forest_forwarder_crane.json).
    const auto machine = lpgtest::presets().find("forest_forwarder_crane");
    QVERIFY(machine);
    QCOMPARE(machine->dofs().size(), std::size_t(4));
    QCOMPARE(positionChannel(p.layout, "boom"), 1);
    QCOMPARE(positionChannel(p.layout, "arm"), -1);
    QCOMPARE(positionChannel(p.layout, "payload"), -1);

    const PoseState s = lpg::poseState(p, *machine, 2);
    QCOMPARE(s.q.size(), std::size_t(4));
    QCOMPARE(s.q[0], kPi / 4);                          // boom from its column
    QCOMPARE(s.q[1], 2 * kPi / 3);                      // arm: 120° default
    QCOMPARE(s.q[2] + 1, 1.0);                          // swing: 0
    QCOMPARE(s.q[3] + 1, 1.0);                          // travel: 0 m
    QCOMPARE(s.payload_kg, 350.0);                      // payload column
    const PoseState at = poseStateAt(p, *machine, 0.3); // nearest: sample 1
    QCOMPARE(at.q[0], kPi / 6);
    QCOMPARE(at.payload_kg + 1, 1.0);
    QCOMPARE(poseStateAt(p, *machine, 9.0).payload_kg, 120.0); // clamped to the last sample
}

void TestProfileQuery::poseStateOfAnEmptyProfile() {
    const auto machine = lpgtest::presets().find("forest_forwarder_crane");
    QVERIFY(machine);
    const PoseState s = lpg::poseState(Profile(), *machine, 0);
    QCOMPARE(s.q.size(), std::size_t(4));
    QCOMPARE(s.q[0], 65 * kPi / 180);
    QCOMPARE(s.q[1], 2 * kPi / 3);
    QCOMPARE(s.payload_kg + 1, 1.0);
}

// Per-cycle figures of a three-cycle plan: their energies add up to the plan's (every trapezoid
// interval counted once), the largest peak is the plan's, and the identical cycles 2 and 3
// (cycle 1 starts from the initial pose) agree to within one sample interval's energy.
void TestProfileQuery::cycleFiguresAddUp() {
    io::LoadedPlan l =
        io::loadPlanFile(lpgtest::examplePath("material_handler_cycle"), lpgtest::presets());
    QVERIFY(l.ok());
    l.plan.cycle_repeats = 3;
    const Computation c = compute(l.plan);
    QVERIFY(c.ok());
    const std::vector<CycleFigures> f =
        cycleFigures(c.profile, c.schedule.cycle_time_s, c.schedule.cycles);
    QCOMPARE(f.size(), std::size_t{3});
    double sum = 0, peak = 0;
    for (const CycleFigures& x : f) {
        sum += x.energy_demand_J;
        peak = std::max(peak, x.peak_demand_W);
    }
    QVERIFY(std::fabs(sum / c.summary.energy_demand_J - 1) < 1e-12);
    QCOMPARE(peak, c.summary.peak_total_demand.value);
    QCOMPARE(f[0].cycle, 1);
    QCOMPARE(f[2].cycle, 3);
    const double perSample = c.summary.peak_total_demand.value * c.schedule.dt;
    QVERIFY(std::fabs(f[1].energy_demand_J - f[2].energy_demand_J) < perSample);
    QVERIFY(std::fabs(f[1].energy_demand_J - c.summary.energy_per_cycle_J) < 2 * perSample);
    // One cycle: no trend.
    QVERIFY(cycleFigures(c.profile, c.schedule.cycle_time_s, 1).empty());
}

QTEST_GUILESS_MAIN(TestProfileQuery)
#include "test_profilequery.moc"
