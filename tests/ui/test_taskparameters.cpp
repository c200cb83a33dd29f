// The Task Parameters panel: the machine-specific keys of the selected task with their units,
// undoable edits that reach the computation, clear messages for bad input (naming the task and
// the key), values outside the choices shown and kept, and the empty states.

#include "charts/chartpanel.h"
#include "mainwindow.h"
#include "plandocument.h"
#include "planeditor.h"
#include "settaskcommand.h"
#include "taskparameterspanel.h"
#include "uitestsupport.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

namespace {

const TaskValue* extra(const PlanDocument& doc, int task, const char* key) {
    return doc.task(task).findExtra(key);
}

double driveEnergy(const PlanDocument& doc) {
    const auto c = doc.computation();
    const ActuatorSummary* a = c ? c->summary.findActuator("drive") : nullptr;
    return a ? a->energy_demand_J : -1;
}

//! Types `text` into a line edit and finishes the edit (as Return does).
void enter(QLineEdit* edit, const QString& text) {
    edit->setFocus();
    edit->selectAll();
    edit->setText(text);
    emit edit->editingFinished();
}

QString allLabelText(const QWidget& w) {
    QString s;
    for (const QLabel* l : w.findChildren<QLabel*>())
        if (!l->isHidden())
            s += l->text() + QLatin1Char('\n');
    return s;
}

} // namespace

class TestTaskParameters : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { test::isolateSettings(); }
    void showsTheKeysOfTheTask();
    void numberEditIsUndoable();
    void badNumbersAreRejected();
    void choices();
    void emptyStates();
    void inTheMainWindow();
    void narrowWindow();
};

void TestTaskParameters::showsTheKeysOfTheTask() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "tractor_ploughing_pass"));
    TaskParametersPanel panel(&doc);
    panel.setTask(0); // plough, moldboard plough 2 m wide, 25 cm deep
    for (const char* key : {"implement", "width", "tools", "rows", "depth_cm", "texture", "surface",
                            "drive_type", "grade_percent"})
        QVERIFY2(panel.editor(QString::fromLatin1(key)), key);
    auto* depth = qobject_cast<QLineEdit*>(panel.editor(QStringLiteral("depth_cm")));
    QVERIFY(depth);
    QCOMPARE(depth->text(), QStringLiteral("25"));
    QVERIFY(depth->toolTip().contains(QStringLiteral("depth"))); // the help sentence
    // The unit next to the field.
    QVERIFY(allLabelText(panel).contains(QStringLiteral("cm")));
    auto* tools = qobject_cast<QLineEdit*>(panel.editor(QStringLiteral("tools")));
    QVERIFY(tools && tools->text().isEmpty()); // not set: the placeholder says "default"
    QCOMPARE(tools->placeholderText(), QStringLiteral("default"));
    auto* implement = qobject_cast<QComboBox*>(panel.editor(QStringLiteral("implement")));
    QVERIFY(implement);
    QCOMPARE(implement->currentText(), QStringLiteral("moldboard_plough"));
    QCOMPARE(implement->itemText(0), QStringLiteral("(default)"));
    // The focused field's help (with its unit) appears under the form.
    QVERIFY(panel.fieldHelpText().isEmpty());
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    depth->setFocus();
    QApplication::processEvents();
    QVERIFY2(panel.fieldHelpText().contains(QStringLiteral("depth_cm</b> [cm]: Working depth T.")),
             qPrintable(panel.fieldHelpText()));
    // The title names the task.
    QVERIFY(allLabelText(panel).contains(QStringLiteral("Task 1 · Plough")));
    // A drive task has its own keys.
    panel.setTask(2);
    QVERIFY(panel.editor(QStringLiteral("rolling_resistance")));
    QVERIFY(!panel.editor(QStringLiteral("depth_cm")));
    auto* surface = qobject_cast<QComboBox*>(panel.editor(QStringLiteral("surface")));
    QVERIFY(surface);
    QCOMPARE(surface->currentText(), QStringLiteral("field"));
}

void TestTaskParameters::numberEditIsUndoable() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "tractor_ploughing_pass"));
    const double before = driveEnergy(doc);
    QVERIFY(before > 0);
    TaskParametersPanel panel(&doc);
    panel.setTask(0);
    auto* depth = qobject_cast<QLineEdit*>(panel.editor(QStringLiteral("depth_cm")));
    enter(depth, QStringLiteral("30"));
    QCOMPARE(std::get<double>(*extra(doc, 0, "depth_cm")), 30.0);
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Change depth_cm of task 1"));
    QVERIFY(panel.errorText().isEmpty());
    // The same value again is no command.
    enter(depth, QStringLiteral("30"));
    QCOMPARE(doc.undoStack()->count(), 1);
    // The computation follows: D497 draft grows with the depth, so does the traction energy.
    QVERIFY(doc.waitForComputation());
    const double deeper = driveEnergy(doc);
    QVERIFY2(deeper > before * 1.05, qPrintable(QStringLiteral("%1 → %2").arg(before).arg(deeper)));
    // Cleared: the key is removed and the machine's default applies.
    enter(depth, QString());
    QVERIFY(!extra(doc, 0, "depth_cm"));
    QCOMPARE(depth->text(), QString());
    // Undo twice: 25 cm again, the panel shows it, the energy is what it was.
    doc.undoStack()->undo();
    QCOMPARE(std::get<double>(*extra(doc, 0, "depth_cm")), 30.0);
    QCOMPARE(depth->text(), QStringLiteral("30"));
    doc.undoStack()->undo();
    QCOMPARE(std::get<double>(*extra(doc, 0, "depth_cm")), 25.0);
    QCOMPARE(depth->text(), QStringLiteral("25"));
    QVERIFY(doc.waitForComputation());
    QCOMPARE(driveEnergy(doc), before);
    // The other keys kept their file order and values.
    const Task& t = doc.task(0);
    QCOMPARE(t.extra.front().key, std::string("implement"));
    QCOMPARE(std::get<std::string>(*t.findExtra("texture")), std::string("medium"));
}

void TestTaskParameters::badNumbersAreRejected() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "tractor_ploughing_pass"));
    TaskParametersPanel panel(&doc);
    panel.setTask(0);
    auto* depth = qobject_cast<QLineEdit*>(panel.editor(QStringLiteral("depth_cm")));
    enter(depth, QStringLiteral("deep"));
    QVERIFY2(panel.errorText().contains(QStringLiteral("Task 1, depth_cm")),
             qPrintable(panel.errorText()));
    QVERIFY(panel.errorText().contains(QStringLiteral("\"deep\" is not a number")));
    QCOMPARE(depth->text(), QStringLiteral("25")); // back to the plan's value
    QCOMPARE(doc.undoStack()->count(), 0);
    // Out of range: depth > 0 and ≤ 200 cm.
    enter(depth, QStringLiteral("-5"));
    QVERIFY2(panel.errorText().contains(QStringLiteral("-5 cm is out of range")),
             qPrintable(panel.errorText()));
    QVERIFY(panel.errorText().contains(QStringLiteral("above 0 cm and at most 200 cm")));
    enter(depth, QStringLiteral("0"));
    QVERIFY(panel.errorText().contains(QStringLiteral("out of range")));
    enter(depth, QStringLiteral("nan"));
    QVERIFY(!panel.errorText().isEmpty());
    QCOMPARE(std::get<double>(*extra(doc, 0, "depth_cm")), 25.0);
    QCOMPARE(doc.undoStack()->count(), 0);
    // A good value clears the message.
    enter(depth, QStringLiteral("27.5"));
    QVERIFY(panel.errorText().isEmpty());
    QCOMPARE(std::get<double>(*extra(doc, 0, "depth_cm")), 27.5);
}

void TestTaskParameters::choices() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "tractor_ploughing_pass"));
    TaskParametersPanel panel(&doc);
    panel.setTask(0);
    auto* texture = qobject_cast<QComboBox*>(panel.editor(QStringLiteral("texture")));
    QVERIFY(texture);
    QCOMPARE(texture->currentText(), QStringLiteral("medium"));
    const int fine = texture->findText(QStringLiteral("fine"));
    QVERIFY(fine > 0);
    texture->setCurrentIndex(fine);
    emit texture->activated(fine);
    QCOMPARE(std::get<std::string>(*extra(doc, 0, "texture")), std::string("fine"));
    // (default) removes the key.
    texture->setCurrentIndex(0);
    emit texture->activated(0);
    QVERIFY(!extra(doc, 0, "texture"));
    doc.undoStack()->undo();
    QCOMPARE(texture->currentText(), QStringLiteral("fine"));

    // A value the machine does not allow (written in the file): shown, marked, not lost.
    Task t = doc.task(0);
    for (TaskParam& p : t.extra)
        if (p.key == "texture")
            p.value = std::string("loam");
    doc.undoStack()->push(new SetTaskCommand(&doc, 0, t, TaskField::Whole));
    QCOMPARE(texture->currentText(), QStringLiteral("loam (not allowed)"));
    QCOMPARE(std::get<std::string>(*extra(doc, 0, "texture")), std::string("loam"));

    // A yes/no key (wheel loader: in_pile).
    PlanDocument loader(test::presets());
    QVERIFY(test::loadExample(loader, "wheel_loader_v_cycle"));
    int curl = -1;
    for (int i = 0; i < loader.taskCount(); ++i)
        if (const TaskKind* k = loader.machine()->findTaskKind(loader.task(i).name))
            for (const TaskParamSpec& s : k->params)
                if (s.key == "in_pile" && curl < 0)
                    curl = i;
    QVERIFY(curl >= 0);
    TaskParametersPanel lp(&loader);
    lp.setTask(curl);
    auto* inPile = qobject_cast<QComboBox*>(lp.editor(QStringLiteral("in_pile")));
    QVERIFY(inPile);
    const int yes = inPile->findText(QStringLiteral("yes"));
    inPile->setCurrentIndex(yes);
    emit inPile->activated(yes);
    QCOMPARE(std::get<bool>(*loader.task(curl).findExtra("in_pile")), true);
}

void TestTaskParameters::emptyStates() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    TaskParametersPanel panel(&doc);
    QVERIFY(allLabelText(panel).contains(QStringLiteral("Select a task")));
    QVERIFY(!panel.focusFirstEditor());
    panel.setTask(0); // boom lower: nothing beyond the table's columns
    QVERIFY(allLabelText(panel).contains(QStringLiteral("no machine-specific parameters")));
    QVERIFY(!panel.editor(QStringLiteral("surface")));
    // Keys the task carries that no field shows (paper context angles) are listed.
    PlanDocument listing(test::presets());
    QVERIFY(test::loadExample(listing, "material_handler_listing2"));
    TaskParametersPanel lp(&listing);
    int withContext = -1;
    for (int i = 0; i < listing.taskCount() && withContext < 0; ++i)
        if (!listing.task(i).extra.empty())
            withContext = i;
    QVERIFY(withContext >= 0);
    lp.setTask(withContext);
    const std::string key = listing.task(withContext).extra.front().key;
    QVERIFY2(allLabelText(lp).contains(QString::fromStdString(key) + QStringLiteral(" = ")),
             qPrintable(allLabelText(lp)));
    // Removing the shown task empties the panel.
    listing.undoStack()->clear();
    lp.setTask(listing.taskCount() - 1);
    Plan p = listing.plan();
    p.tasks.pop_back();
    listing.reset(std::move(p), {});
    QCOMPARE(lp.task(), -1);
}

void TestTaskParameters::inTheMainWindow() {
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadFile(test::examplePath("tractor_ploughing_pass"), error), qPrintable(error));
    w.resize(1400, 850);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.document()->waitForComputation());
    // Selecting one task shows it; two show none.
    w.planEditor()->selectRows({0});
    QCOMPARE(w.taskParametersPanel()->task(), 0);
    w.planEditor()->selectRows({0, 2});
    QCOMPARE(w.taskParametersPanel()->task(), -1);
    w.planEditor()->selectRows({0});
    // Edit → Task Parameters (Ctrl+T) raises the dock and focuses the first field.
    QAction* action = w.findChild<QAction*>(QStringLiteral("TaskParametersAction"));
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_T));
    action->trigger();
    QVERIFY(w.taskParametersDock()->isVisible());
    QTest::qWait(50);
    const QImage image = w.grab().toImage();
    const QString dir = QStringLiteral(LPG_BINARY_DIR "/screenshots");
    QDir().mkpath(dir);
    QVERIFY(image.save(dir + QStringLiteral("/task-parameters.png")));
}

// Below 1200 px the docks share the left side: Task Parameters is a tab next to the pose view
// (three tabs above stay readable), and the chart toolbar still fits without its chevron.
void TestTaskParameters::narrowWindow() {
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadFile(test::examplePath("material_handler_cycle"), error), qPrintable(error));
    w.resize(1024, 640);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.document()->waitForComputation());
    QTest::qWait(50);
    QVERIFY(w.tabifiedDockWidgets(w.poseDock()).contains(w.taskParametersDock()));
    QVERIFY(!w.tabifiedDockWidgets(w.taskSelectorDock()).contains(w.taskParametersDock()));
    QVERIFY(!test::toolBarOverflows(w.chartPanel()));
}

QTEST_MAIN(TestTaskParameters)
#include "test_taskparameters.moc"
