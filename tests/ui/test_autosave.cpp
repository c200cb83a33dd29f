// Autosave and recovery: unsaved changes are written to the state directory; a session that
// ends without the clean-exit marker (a crash) leaves an autosave the next start can restore.

#include "autosave.h"
#include "mainwindow.h"
#include "plandocument.h"
#include "settaskcommand.h"
#include "uitestsupport.h"

#include "io/library.h"

#include <QFile>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

namespace {
//! An edit as the plan editor makes it: an undo command.
void edit(PlanDocument& doc, int row, const Task& t, TaskField field) {
    doc.undoStack()->push(new SetTaskCommand(&doc, row, t, field));
}

//! A session that edits the forwarder example and dies without a clean exit (QVERIFY failures
//! here show up as the missing recovery in the test that called it).
void crashedSession(const QString& dir) {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "forest_forwarder_cycle"));
    Autosave a(&doc, dir);
    a.start(60'000);
    Task t = doc.task(1);
    t.load_kg = 650;
    edit(doc, 1, t, TaskField::Load);
    QVERIFY(a.saveNow());
}
} // namespace

class TestAutosave : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void writesOnlyUnsavedChanges();
    void crashLeavesARecoverableAutosave();
    void cleanExitLeavesNothing();
    void saveDiscardsTheAutosave();
    void mainWindowRestoresAfterACrash();
    void mainWindowDeclinedRestore();

private:
    QTemporaryDir state_;
};

void TestAutosave::initTestCase() {
    test::isolateSettings();
    QVERIFY(state_.isValid());
}

void TestAutosave::writesOnlyUnsavedChanges() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    Autosave a(&doc, state_.filePath(QStringLiteral("w")));
    a.start(60'000);
    QVERIFY(!a.saveNow()); // nothing changed yet
    QVERIFY(!QFile::exists(a.autosavePath()));
    Task t = doc.task(0);
    t.duration_s = 4.5;
    edit(doc, 0, t, TaskField::Duration);
    QVERIFY(a.saveNow());
    QVERIFY(QFile::exists(a.autosavePath()));
    QVERIFY(!a.saveNow()); // no change since the last autosave
    // The autosave is the plan as edited.
    io::LoadedPlan back = io::loadPlanFile(a.autosavePath().toStdString(), doc.presets());
    QVERIFY(back.ok());
    QCOMPARE(*back.plan.tasks[0].duration_s, 4.5);
    // A further edit of the same field merges into the same undo command and is saved too.
    const int index = doc.undoStack()->index();
    t.duration_s = 4.75;
    edit(doc, 0, t, TaskField::Duration);
    QCOMPARE(doc.undoStack()->index(), index);
    QVERIFY(a.saveNow());
    back = io::loadPlanFile(a.autosavePath().toStdString(), doc.presets());
    QVERIFY(back.ok());
    QCOMPARE(*back.plan.tasks[0].duration_s, 4.75);
    a.markCleanExit();
}

void TestAutosave::crashLeavesARecoverableAutosave() {
    const QString dir = state_.filePath(QStringLiteral("crash"));
    crashedSession(dir);
    PlanDocument next(test::presets());
    Autosave b(&next, dir);
    QVERIFY(b.recoveryAvailable());
    io::LoadedPlan back = io::loadPlanFile(b.autosavePath().toStdString(), next.presets());
    QVERIFY(back.ok());
    QCOMPARE(*back.plan.tasks[1].load_kg, 650.0);
    QCOMPARE(back.plan.machine.preset, std::string("forest_forwarder_crane"));
    b.markCleanExit();
    QVERIFY(!b.recoveryAvailable());
}

void TestAutosave::cleanExitLeavesNothing() {
    const QString dir = state_.filePath(QStringLiteral("clean"));
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    Autosave a(&doc, dir);
    a.start(60'000);
    Task t = doc.task(2);
    t.velocity_max = 9;
    edit(doc, 2, t, TaskField::VelocityMax);
    QVERIFY(a.saveNow());
    a.markCleanExit();
    QVERIFY(!QFile::exists(a.autosavePath()));
    Autosave b(&doc, dir);
    QVERIFY(!b.recoveryAvailable());
    // The next session clears the marker when it starts, so a later crash is detected again.
    b.start(60'000);
    t.velocity_max = 8;
    edit(doc, 2, t, TaskField::VelocityMax);
    QVERIFY(b.saveNow());
    Autosave c(&doc, dir);
    QVERIFY(c.recoveryAvailable());
    // Undoing back to the saved state leaves nothing unsaved: the autosave goes, none is
    // written.
    doc.undoStack()->undo();
    QVERIFY(doc.undoStack()->isClean());
    QVERIFY(!c.recoveryAvailable());
    QVERIFY(!b.saveNow());
    c.markCleanExit();
}

void TestAutosave::saveDiscardsTheAutosave() {
    const QString dir = state_.filePath(QStringLiteral("save"));
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    Autosave a(&doc, dir);
    a.start(60'000);
    Task t = doc.task(0);
    t.value_fin = 40;
    edit(doc, 0, t, TaskField::ValueFin);
    QVERIFY(a.saveNow());
    doc.setSaved(state_.filePath(QStringLiteral("saved.lpg.json"))); // the undo stack becomes clean
    QVERIFY(!QFile::exists(a.autosavePath()));
    a.markCleanExit();
}

// The next start finds the autosave without the clean-exit marker and offers it; restored,
// the plan is the edited one, unsaved (the title says so), and a clean exit removes it.
void TestAutosave::mainWindowRestoresAfterACrash() {
    const QString dir = state_.filePath(QStringLiteral("window"));
    crashedSession(dir);
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadDefaultPlan(error), qPrintable(error));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QString question;
    test::answerNextMessageBox(QMessageBox::Yes, &question);
    QVERIFY(w.startAutosave(dir, 60'000));
    QVERIFY2(question.contains(QStringLiteral("did not exit cleanly")), qPrintable(question));
    PlanDocument* doc = w.document();
    QCOMPARE(doc->machineRef().preset, std::string("forest_forwarder_crane"));
    QCOMPARE(*doc->task(1).load_kg, 650.0);
    QVERIFY(!doc->undoStack()->isClean());
    QVERIFY(w.isWindowModified());
    // Until the next edit the autosave stays (a second crash loses nothing).
    QVERIFY(QFile::exists(w.autosave()->autosavePath()));
    // An edit is autosaved again.
    Task t = doc->task(0);
    t.duration_s = *t.duration_s + 1;
    edit(*doc, 0, t, TaskField::Duration);
    QVERIFY(w.autosave()->saveNow());
    // Closing with Discard is a clean exit: no autosave, nothing offered next time.
    test::answerNextMessageBox(QMessageBox::Discard, nullptr);
    QVERIFY(w.close());
    QVERIFY(!QFile::exists(w.autosave()->autosavePath()));
    QVERIFY(!Autosave(doc, dir).recoveryAvailable());
}

void TestAutosave::mainWindowDeclinedRestore() {
    const QString dir = state_.filePath(QStringLiteral("declined"));
    crashedSession(dir);
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadDefaultPlan(error), qPrintable(error));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    test::answerNextMessageBox(QMessageBox::Discard, nullptr);
    QVERIFY(!w.startAutosave(dir, 60'000));
    // The default plan stays, clean; the autosave is gone.
    QCOMPARE(w.document()->machineRef().preset, std::string("material_handler_35t"));
    QVERIFY(w.document()->undoStack()->isClean());
    QVERIFY(!QFile::exists(w.autosave()->autosavePath()));
    QVERIFY(w.close());
}

QTEST_MAIN(TestAutosave)
#include "test_autosave.moc"
