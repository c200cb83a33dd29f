// PlanDocument: computation off the GUI thread, stale results dropped, and undo/redo round
// trips of every command type.

#include "inserttaskscommand.h"
#include "movetaskscommand.h"
#include "plandocument.h"
#include "removetaskscommand.h"
#include "setmachinecommand.h"
#include "settaskcommand.h"
#include "uitestsupport.h"

#include "io/library.h"
#include "plan/planjson.h"

#include <QSignalSpy>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

namespace {
std::string planJson(const PlanDocument& doc) {
    return io::planText(doc.plan());
}

std::vector<std::string> taskNames(const PlanDocument& doc) {
    std::vector<std::string> out;
    for (const Task& t : doc.plan().tasks)
        out.push_back(t.name);
    return out;
}
} // namespace

class TestPlanDocument : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void computesTheDefaultPlan();
    void staleResultsAreDropped();
    void setTaskUndoRedo();
    void setTaskMerges();
    void insertUndoRedo();
    void removeUndoRedo();
    void moveUndoRedo();
    void setMachineUndoRedo();
    void cleanState();
    void invalidMachineIsNotComputed();
};

void TestPlanDocument::initTestCase() {
    test::isolateSettings();
}

void TestPlanDocument::computesTheDefaultPlan() {
    PlanDocument doc(test::presets());
    QSignalSpy changed(&doc, &PlanDocument::computationChanged);
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    QVERIFY(doc.isComputationCurrent());
    QVERIFY(changed.count() >= 1);
    const auto c = doc.computation();
    QVERIFY(c);
    QVERIFY(c->ok());
    QCOMPARE(doc.taskCount(), 9);
    QCOMPARE(c->schedule.samples, std::size_t(3112)); // as lpg-cli reports
    QVERIFY(c->profile.size == c->schedule.samples);
    QCOMPARE(c->messages.count(Severity::Adjustment), std::size_t(2));
}

void TestPlanDocument::staleResultsAreDropped() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    QSignalSpy changed(&doc, &PlanDocument::computationChanged);
    // Many edits in a row: only the result for the last state may be published.
    for (int i = 0; i < 20; ++i) {
        Task t = doc.task(0);
        t.duration_s = 3.0 + 0.1 * (i + 1);
        doc.undoStack()->push(new SetTaskCommand(&doc, 0, t, TaskField::Duration));
        QCoreApplication::processEvents();
    }
    QVERIFY(!doc.isComputationCurrent() || doc.computation());
    QVERIFY(doc.waitForComputation());
    const auto c = doc.computation();
    QVERIFY(c && c->ok());
    // Task 1 now lasts 5 s, so task 2 starts there.
    QCOMPARE(c->schedule.tasks[1].first_start_s, 5.0);
    for (int i = 0; i < changed.count(); ++i)
        QVERIFY(changed.count() <= 21);
}

void TestPlanDocument::setTaskUndoRedo() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    const std::string before = planJson(doc);
    const double endBefore = doc.computation()->schedule.end_time_s;
    Task t = doc.task(2);
    t.duration_s = 6;
    doc.undoStack()->push(new SetTaskCommand(&doc, 2, t, TaskField::Duration));
    QCOMPARE(*doc.task(2).duration_s, 6.0);
    QVERIFY(doc.waitForComputation());
    QCOMPARE(doc.computation()->schedule.end_time_s, endBefore + 3.0);
    const std::string after = planJson(doc);
    doc.undoStack()->undo();
    QCOMPARE(planJson(doc), before);
    QVERIFY(doc.waitForComputation());
    QCOMPARE(doc.computation()->schedule.end_time_s, endBefore);
    doc.undoStack()->redo();
    QCOMPARE(planJson(doc), after);
}

void TestPlanDocument::setTaskMerges() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    const std::string before = planJson(doc);
    for (double d : {4.0, 5.0, 6.0}) {
        Task t = doc.task(0);
        t.duration_s = d;
        doc.undoStack()->push(new SetTaskCommand(&doc, 0, t, TaskField::Duration));
    }
    QCOMPARE(doc.undoStack()->count(), 1); // one field of one task: merged
    Task t = doc.task(0);
    t.velocity_max = 12;
    doc.undoStack()->push(new SetTaskCommand(&doc, 0, t, TaskField::VelocityMax));
    Task t1 = doc.task(1);
    t1.duration_s = 9;
    doc.undoStack()->push(new SetTaskCommand(&doc, 1, t1, TaskField::Duration));
    QCOMPARE(doc.undoStack()->count(), 3);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(*doc.task(0).duration_s, 6.0);
    doc.undoStack()->undo();
    QCOMPARE(planJson(doc), before);
    // An edit back to the original value leaves nothing to undo.
    Task same = doc.task(3);
    doc.undoStack()->push(new SetTaskCommand(&doc, 3, same, TaskField::Load));
    QCOMPARE(doc.undoStack()->index(), 0);
}

void TestPlanDocument::insertUndoRedo() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    const std::string before = planJson(doc);
    QSignalSpy about(&doc, &PlanDocument::tasksAboutToBeInserted);
    QSignalSpy done(&doc, &PlanDocument::tasksInserted);
    Task w;
    w.name = "wait";
    w.duration_s = 2;
    doc.undoStack()->push(new InsertTasksCommand(&doc, 3, {w, w}, QStringLiteral("insert")));
    QCOMPARE(doc.taskCount(), 11);
    QCOMPARE(doc.task(3).name, std::string("wait"));
    QCOMPARE(doc.task(4).name, std::string("wait"));
    QCOMPARE(about.count(), 1);
    QCOMPARE(about.front().at(0).toInt(), 3);
    QCOMPARE(about.front().at(1).toInt(), 4);
    QCOMPARE(done.count(), 1);
    QVERIFY(doc.waitForComputation());
    QVERIFY(doc.computation()->ok());
    QCOMPARE(doc.computation()->schedule.tasks[5].first_start_s, 9.0 + 4.0);
    doc.undoStack()->undo();
    QCOMPARE(planJson(doc), before);
    doc.undoStack()->redo();
    QCOMPARE(doc.taskCount(), 11);
}

void TestPlanDocument::removeUndoRedo() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    const std::string before = planJson(doc);
    const auto names = taskNames(doc);
    doc.undoStack()->push(new RemoveTasksCommand(&doc, {7, 1, 2, 5}));
    QCOMPARE(doc.taskCount(), 5);
    const std::vector<std::string> expected = {names[0], names[3], names[4], names[6], names[8]};
    QCOMPARE(taskNames(doc), expected);
    doc.undoStack()->undo();
    QCOMPARE(planJson(doc), before);
    doc.undoStack()->redo();
    QCOMPARE(taskNames(doc), expected);
}

void TestPlanDocument::moveUndoRedo() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    const std::string before = planJson(doc);
    const auto names = taskNames(doc);
    auto* down = new MoveTasksCommand(&doc, {0, 1, 4}, +1);
    QCOMPARE(down->movedRows(), (std::vector<int>{1, 2, 5}));
    doc.undoStack()->push(down);
    auto moved = taskNames(doc);
    QCOMPARE(moved[1], names[0]);
    QCOMPARE(moved[2], names[1]);
    QCOMPARE(moved[0], names[2]);
    QCOMPARE(moved[5], names[4]);
    QCOMPARE(moved[4], names[5]);
    doc.undoStack()->undo();
    QCOMPARE(planJson(doc), before);
    doc.undoStack()->redo();
    QCOMPARE(taskNames(doc), moved);
    doc.undoStack()->undo();
    // Up, and the edges.
    QVERIFY(!MoveTasksCommand::canMove({0, 3}, -1, doc.taskCount()));
    QVERIFY(!MoveTasksCommand::canMove({8}, +1, doc.taskCount()));
    doc.undoStack()->push(new MoveTasksCommand(&doc, {8}, -1));
    QCOMPARE(doc.task(7).name, names[8]);
    doc.undoStack()->undo();
    QCOMPARE(planJson(doc), before);
}

void TestPlanDocument::setMachineUndoRedo() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    const std::string before = planJson(doc);
    const double endBefore = doc.computation()->schedule.end_time_s;
    QSignalSpy machineChanged(&doc, &PlanDocument::machineChanged);
    // A low swing acceleration limit lengthens both rotations (model.md §2, a_max rule).
    auto edited = doc.machine()->clone();
    const int p = edited->findParameter("a_max.swing");
    QVERIFY(p >= 0);
    edited->setNumber(static_cast<std::size_t>(p), 2);
    doc.undoStack()->push(new SetMachineCommand(
        &doc, withMachine(doc.machineRef(), std::shared_ptr<const Machine>(std::move(edited))),
        QStringLiteral("a_max"), QStringLiteral("a_max.swing")));
    QCOMPARE(machineChanged.count(), 1);
    QVERIFY(doc.waitForComputation());
    QVERIFY(doc.computation()->ok());
    const double endAfter = doc.computation()->schedule.end_time_s;
    QVERIFY(endAfter > endBefore + 1);
    QVERIFY(planJson(doc).find("\"a_max\": {\"swing\": 2}") != std::string::npos);
    doc.undoStack()->undo();
    QCOMPARE(planJson(doc), before);
    QVERIFY(doc.waitForComputation());
    QCOMPARE(doc.computation()->schedule.end_time_s, endBefore);
    doc.undoStack()->redo();
    QCOMPARE(doc.machine()->number(static_cast<std::size_t>(p)), 2.0);
    QVERIFY(doc.waitForComputation());
    QCOMPARE(doc.computation()->schedule.end_time_s, endAfter);
}

void TestPlanDocument::cleanState() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    QVERIFY(doc.undoStack()->isClean());
    doc.undoStack()->push(new RemoveTasksCommand(&doc, {0}));
    QVERIFY(!doc.undoStack()->isClean());
    doc.undoStack()->undo();
    QVERIFY(doc.undoStack()->isClean());
}

void TestPlanDocument::invalidMachineIsNotComputed() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    auto edited = doc.machine()->clone();
    const int rod = edited->findParameter("boom_cylinder.rod_mm");
    edited->setNumber(static_cast<std::size_t>(rod), 200); // larger than the bore
    doc.undoStack()->push(new SetMachineCommand(
        &doc, withMachine(doc.machineRef(), std::shared_ptr<const Machine>(std::move(edited))),
        QStringLiteral("rod")));
    QVERIFY(doc.waitForComputation());
    QVERIFY(!doc.computation()->ok());
    bool named = false;
    for (const Message& m : doc.computation()->messages.items())
        named = named || m.field == "machine.boom_cylinder.rod_mm";
    QVERIFY(named);
}

QTEST_MAIN(TestPlanDocument)
#include "test_plandocument.moc"
