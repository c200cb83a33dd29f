// Edit → Plan Settings…: the dialog shows the plan's settings with units, its result is one
// undoable command, and the computation follows (Δt, cycle repeats, initial pose, dynamics).

#include "plandocument.h"
#include "plansettingsdialog.h"
#include "quantityspinbox.h"
#include "setsettingscommand.h"
#include "uitestsupport.h"

#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using namespace lpg;
using namespace lpg::ui;

class TestPlanSettings : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }
    void showsThePlan();
    void editIsOneUndoableCommand();
    void unchangedIsNoCommand();
};

void TestPlanSettings::showsThePlan() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    PlanSettingsDialog d(&doc);
    QCOMPARE(d.nameEdit()->text().toStdString(), doc.plan().name);
    QCOMPARE(d.sampleIntervalBox()->editValue(), doc.plan().sample_interval_s);
    QVERIFY(d.sampleIntervalBox()->text().endsWith(QStringLiteral(" s")));
    QCOMPARE(d.defaultRampBox()->editValue(), doc.plan().default_ramp);
    QCOMPARE(d.cycleRepeatsBox()->value(), doc.plan().cycle_repeats);
    // A box per joint, starting at the plan's initial pose, with the joint's unit.
    const auto dofs = doc.machine()->dofs();
    QCOMPARE(d.poseBoxes().size(), dofs.size());
    for (std::size_t i = 0; i < dofs.size(); ++i) {
        const PoseValue* p = doc.plan().findInitialPose(dofs[i].id);
        const double expected = p ? p->value : doc.machine()->defaultPose(static_cast<int>(i));
        QCOMPARE(d.poseBoxes()[i]->editValue(), expected);
        QVERIFY(d.poseBoxes()[i]->text().contains(
            dofs[i].kind == DofKind::Angle ? QStringLiteral("°") : QStringLiteral("m")));
    }
    // 929 cycles of the 31.101-s cycle: 8.03 h of operation.
    d.cycleRepeatsBox()->setValue(929);
    const QLabel* label = nullptr;
    for (const QLabel* l : d.findChildren<QLabel*>())
        if (l->text().contains(QStringLiteral("of operation")))
            label = l;
    QVERIFY(label);
    QVERIFY2(label->text().contains(QStringLiteral("8.026 h")), qPrintable(label->text()));
    d.show();
    QVERIFY(QTest::qWaitForWindowExposed(&d));
    const QString dir = QStringLiteral(LPG_BINARY_DIR "/screenshots");
    QDir().mkpath(dir);
    QVERIFY(d.grab().toImage().save(dir + QStringLiteral("/plan-settings.png")));
}

void TestPlanSettings::editIsOneUndoableCommand() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    const PlanSettings before = doc.plan().settings();
    const auto machine = doc.plan().machine.machine;
    const std::size_t tasks = doc.plan().tasks.size();
    const double cycle = doc.computation()->schedule.cycle_time_s;
    PlanSettingsDialog d(&doc);
    d.nameEdit()->setText(QStringLiteral("Three cycles"));
    d.sampleIntervalBox()->setValue(0.02);
    d.cycleRepeatsBox()->setValue(3);
    d.dynamicsBox()->setCurrentIndex(1);
    const int swing = doc.machine()->findDof("swing");
    QVERIFY(swing >= 0);
    d.poseBoxes()[static_cast<std::size_t>(swing)]->setValue(10);
    const int count = doc.undoStack()->count();
    doc.undoStack()->push(new SetSettingsCommand(&doc, d.settings()));
    QCOMPARE(doc.undoStack()->count(), count + 1);
    QVERIFY(doc.waitForComputation());
    const Plan& p = doc.plan();
    QCOMPARE(p.name, std::string("Three cycles"));
    QCOMPARE(p.sample_interval_s, 0.02);
    QCOMPARE(p.cycle_repeats, 3);
    QCOMPARE(p.dynamics, Dynamics::RigidBody);
    QVERIFY(p.findInitialPose("swing"));
    QCOMPARE(p.findInitialPose("swing")->value, 10.0);
    // The settings are the plan minus its machine and task list: those stay.
    QCOMPARE(p.machine.machine, machine);
    QCOMPARE(p.tasks.size(), tasks);
    // The computation follows: three cycles on the 0.02-s grid.
    const Schedule& s = doc.computation()->schedule;
    QCOMPARE(s.cycles, 3);
    QCOMPARE(s.dt, 0.02);
    QCOMPARE(s.samples, static_cast<std::size_t>(std::ceil(3 * cycle / 0.02 - 1e-9)) + 1);
    // Undo brings every field back; redo repeats it.
    doc.undoStack()->undo();
    QVERIFY(doc.plan().settings() == before);
    doc.undoStack()->redo();
    QCOMPARE(doc.plan().cycle_repeats, 3);
}

void TestPlanSettings::unchangedIsNoCommand() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "forest_forwarder_cycle"));
    const PlanSettings before = doc.plan().settings();
    PlanSettingsDialog d(&doc);
    // Opening and closing never rounds or adds anything (the initial pose keeps its entries).
    QVERIFY(d.settings() == before);
    const int count = doc.undoStack()->count();
    doc.undoStack()->push(new SetSettingsCommand(&doc, d.settings()));
    QCOMPARE(doc.undoStack()->count(), count); // obsolete: dropped
}

QTEST_MAIN(TestPlanSettings)
#include "test_plansettings.moc"
