// The plan table: the model over the document (QAbstractItemModelTester), cell edits as undo
// commands, units per cell, delegates, and the editor's row operations and shortcuts.

#include "plandocument.h"
#include "planeditor.h"
#include "plantabledelegate.h"
#include "plantablemodel.h"
#include "quantityspinbox.h"
#include "startedit.h"
#include "taskclipboard.h"
#include "taskdefaults.h"
#include "uitestsupport.h"

#include "io/library.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QMimeData>
#include <QSpinBox>
#include <QTableView>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

using Column = PlanTableModel::Column;

namespace {
QModelIndex cell(const PlanTableModel& m, int row, Column c) {
    return m.index(row, PlanTableModel::column(c));
}
} // namespace

class TestPlanTableModel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void modelTester();
    void displayCarriesUnits();
    void editingACellChangesPlanAndProfile();
    void editsMerge();
    void startAndTaskEdits();
    void unsetAndInvalidValues();
    void statusAndTints();
    void delegates();
    void addTaskContinuesThePlan();
    void newTaskBeforeTasksOutOfTimeOrder();
    void rowOperations();
    void shortcuts();
    void copyPaste();
    void pasteSpreadsheetRows();
    void dropTaskKind();

private:
    std::unique_ptr<PlanDocument> doc_;
    std::unique_ptr<PlanEditor> editor_;
    PlanTableModel* model() { return editor_->model(); }
};

void TestPlanTableModel::initTestCase() {
    test::isolateSettings();
}

void TestPlanTableModel::init() {
    doc_ = std::make_unique<PlanDocument>(test::presets());
    QVERIFY(test::loadExample(*doc_, "material_handler_cycle"));
    editor_ = std::make_unique<PlanEditor>(doc_.get());
    editor_->resize(1000, 400);
}

void TestPlanTableModel::cleanup() {
    editor_.reset();
    doc_.reset();
}

void TestPlanTableModel::modelTester() {
    QAbstractItemModelTester tester(model(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model()->rowCount(), 9);
    QCOMPARE(model()->columnCount(), PlanTableModel::column(Column::Count));
    // Every kind of change while the tester watches.
    QVERIFY(model()->setData(cell(*model(), 0, Column::Duration), 4.0));
    editor_->selectRows({1, 2});
    editor_->duplicateSelection();
    editor_->selectRows({0, 5});
    editor_->moveSelection(+1);
    editor_->moveSelection(-1);
    editor_->deleteSelection();
    doc_->undoStack()->undo();
    doc_->undoStack()->redo();
    QVERIFY(doc_->waitForComputation());
    QVERIFY(test::loadExample(*doc_, "forest_forwarder_cycle")); // a reset
    QCOMPARE(model()->rowCount(), 6);
    QVERIFY(editor_->addTask(QStringLiteral("drive")));
    QVERIFY(doc_->waitForComputation());
}

void TestPlanTableModel::displayCarriesUnits() {
    PlanTableModel* m = model();
    QCOMPARE(cell(*m, 3, Column::Task).data().toString(), QStringLiteral("Rotate"));
    QCOMPARE(cell(*m, 3, Column::Task).data(Qt::EditRole).toString(), QStringLiteral("rotate"));
    QCOMPARE(cell(*m, 1, Column::Task).data(Qt::EditRole).toString(),
             QStringLiteral("arm_lift_mh"));
    QCOMPARE(cell(*m, 3, Column::From).data().toString(), QStringLiteral("0°"));
    QCOMPARE(cell(*m, 3, Column::To).data().toString(), QStringLiteral("50°"));
    QCOMPARE(cell(*m, 3, Column::VelocityMax).data().toString(), QStringLiteral("18°/s"));
    QCOMPARE(cell(*m, 3, Column::Start).data().toString(), QStringLiteral("append"));
    QCOMPARE(cell(*m, 0, Column::Start).data().toString(), QStringLiteral("at 0 s"));
    QCOMPARE(cell(*m, 3, Column::Ramp).data().toString(), QStringLiteral("0.45"));
    QCOMPARE(cell(*m, 0, Column::Ramp).data().toString(), QStringLiteral("auto (0.444)"));
    QCOMPARE(cell(*m, 7, Column::Load).data().toString(), QStringLiteral("keep"));
    QCOMPARE(cell(*m, 3, Column::EffectiveEnd).data().toString(), QStringLiteral("14.0505"));
    QVERIFY(m->headerData(PlanTableModel::column(Column::Duration), Qt::Horizontal)
                .toString()
                .contains(QStringLiteral("[s]")));
    QVERIFY(m->headerData(PlanTableModel::column(Column::Load), Qt::Horizontal)
                .toString()
                .contains(QStringLiteral("[kg]")));
    // A travel task shows metres.
    QVERIFY(editor_->addTask(QStringLiteral("drive")));
    const int row = doc_->taskCount() - 1;
    QCOMPARE(doc_->task(row).name, std::string("drive"));
    QVERIFY(cell(*m, row, Column::VelocityMax).data().toString().endsWith(QStringLiteral(" m/s")));
    QCOMPARE(cell(*m, row, Column::From).data().toString(), QStringLiteral("auto"));
    QVERIFY(m->setData(cell(*m, row, Column::From), 2.0));
    QVERIFY(m->setData(cell(*m, row, Column::To), 12.0));
    QCOMPARE(cell(*m, row, Column::To).data().toString(), QStringLiteral("12 m"));
}

void TestPlanTableModel::editingACellChangesPlanAndProfile() {
    PlanTableModel* m = model();
    const auto before = doc_->computation();
    const double boomAt2s = before->profile.display("boom_angle_deg")(200);
    QVERIFY(m->setData(cell(*m, 0, Column::To), 40.0));
    QCOMPARE(*doc_->task(0).value_fin, 40.0);
    QVERIFY(doc_->waitForComputation());
    const auto after = doc_->computation();
    QVERIFY(after != before);
    QVERIFY(after->profile.display("boom_angle_deg")(200) < boomAt2s); // lowers further
    QCOMPARE(cell(*m, 0, Column::To).data().toString(), QStringLiteral("40°"));
    doc_->undoStack()->undo();
    QCOMPARE(*doc_->task(0).value_fin, 45.0);
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(doc_->computation()->profile.display("boom_angle_deg")(200), boomAt2s);
    doc_->undoStack()->redo();
    QCOMPARE(*doc_->task(0).value_fin, 40.0);
}

void TestPlanTableModel::editsMerge() {
    PlanTableModel* m = model();
    QVERIFY(m->setData(cell(*m, 2, Column::Duration), 4.0));
    QVERIFY(m->setData(cell(*m, 2, Column::Duration), 4.5));
    QVERIFY(m->setData(cell(*m, 2, Column::Duration), 5.0));
    QCOMPARE(doc_->undoStack()->count(), 1);
    QVERIFY(m->setData(cell(*m, 2, Column::Load), 1500.0));
    QCOMPARE(doc_->undoStack()->count(), 2);
    doc_->undoStack()->undo();
    QCOMPARE(*doc_->task(2).duration_s, 5.0);
    doc_->undoStack()->undo();
    QCOMPARE(*doc_->task(2).duration_s, 3.0);
    QVERIFY(doc_->undoStack()->isClean());
}

void TestPlanTableModel::startAndTaskEdits() {
    PlanTableModel* m = model();
    QVERIFY(m->setData(cell(*m, 4, Column::Start), QStringLiteral("simultan")));
    QCOMPARE(doc_->task(4).start, StartMode::Simultaneous);
    QCOMPARE(cell(*m, 4, Column::Start).data().toString(), QStringLiteral("simultaneous"));
    QVERIFY(m->setData(cell(*m, 4, Column::Start), 12.5));
    QCOMPARE(doc_->task(4).start, StartMode::Absolute);
    QCOMPARE(doc_->task(4).time_ini_s, 12.5);
    QCOMPARE(cell(*m, 4, Column::Start).data().toString(), QStringLiteral("at 12.5 s"));
    QVERIFY(m->setData(cell(*m, 4, Column::Start), QStringLiteral("append")));
    QCOMPARE(doc_->task(4).start, StartMode::Append);
    QVERIFY(!m->setData(cell(*m, 4, Column::Start), QStringLiteral("later")));
    // The same function under its canonical name keeps the alias as written.
    QVERIFY(m->setData(cell(*m, 1, Column::Task), QStringLiteral("arm_lift")));
    QCOMPARE(doc_->task(1).name, std::string("arm_lift_mh"));
    // A wait has no joint values.
    QVERIFY(m->setData(cell(*m, 1, Column::Task), QStringLiteral("wait")));
    QCOMPARE(doc_->task(1).name, std::string("wait"));
    QVERIFY(!doc_->task(1).value_ini && !doc_->task(1).velocity_max);
    QVERIFY(!(m->flags(cell(*m, 1, Column::From)) & Qt::ItemIsEditable));
    QVERIFY(doc_->waitForComputation());
    QVERIFY(doc_->computation()->ok());
    doc_->undoStack()->undo();
    QCOMPARE(*doc_->task(1).value_fin, 90.0);
}

void TestPlanTableModel::unsetAndInvalidValues() {
    PlanTableModel* m = model();
    QVERIFY(m->setData(cell(*m, 3, Column::Ramp), QVariant()));
    QVERIFY(!doc_->task(3).ramp);
    QVERIFY(m->setData(cell(*m, 2, Column::Load), QVariant()));
    QVERIFY(!doc_->task(2).load_kg);
    QVERIFY(!m->setData(cell(*m, 2, Column::Repeats), 0));
    QVERIFY(!m->setData(cell(*m, 2, Column::Duration), QStringLiteral("abc")));
    QVERIFY(m->setData(cell(*m, 2, Column::Repeats), 3));
    QCOMPARE(doc_->task(2).repeats, 3);
    QCOMPARE(cell(*m, 2, Column::Repeats).data().toString(), QStringLiteral("×3"));
    QVERIFY(!m->setData(cell(*m, 2, Column::EffectiveStart), 1.0)); // read-only
}

void TestPlanTableModel::statusAndTints() {
    PlanTableModel* m = model();
    const QString tip = cell(*m, 3, Column::Status).data(Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains(QStringLiteral("duration extended")), qPrintable(tip));
    QVERIFY(!cell(*m, 3, Column::Status).data(Qt::DecorationRole).value<QIcon>().isNull());
    QVERIFY(cell(*m, 3, Column::Duration).data(Qt::BackgroundRole).isValid()); // adjusted
    QVERIFY(!cell(*m, 3, Column::From).data(Qt::BackgroundRole).isValid());
    // An error names its cell.
    QVERIFY(m->setData(cell(*m, 5, Column::Ramp), 0.8));
    QVERIFY(doc_->waitForComputation());
    QVERIFY(!doc_->computation()->ok());
    QVERIFY(cell(*m, 5, Column::Ramp).data(Qt::BackgroundRole).isValid());
    QVERIFY(cell(*m, 5, Column::Ramp)
                .data(Qt::ToolTipRole)
                .toString()
                .contains(QStringLiteral("ramp %")));
    QCOMPARE(cell(*m, 5, Column::Status).data().toString(), QStringLiteral("error"));
    QCOMPARE(cell(*m, 5, Column::EffectiveStart).data().toString(), QString()); // not computed
}

void TestPlanTableModel::delegates() {
    QTableView* view = editor_->view();
    QAbstractItemDelegate* delegate = view->itemDelegate();
    QVERIFY(qobject_cast<PlanTableDelegate*>(delegate));
    QStyleOptionViewItem option;
    PlanTableModel* m = model();
    auto editorFor = [&](int row, Column c) {
        return delegate->createEditor(view->viewport(), option, cell(*m, row, c));
    };
    // Task: the machine's functions.
    std::unique_ptr<QWidget> w(editorFor(3, Column::Task));
    auto* combo = qobject_cast<QComboBox*>(w.get());
    QVERIFY(combo);
    QCOMPARE(combo->count(), static_cast<int>(doc_->machine()->taskKinds().size()));
    delegate->setEditorData(combo, cell(*m, 3, Column::Task));
    QCOMPARE(combo->currentData().toString(), QStringLiteral("rotate"));
    combo->setCurrentIndex(combo->findData(QStringLiteral("wait")));
    delegate->setModelData(combo, m, cell(*m, 3, Column::Task));
    QCOMPARE(doc_->task(3).name, std::string("wait"));
    doc_->undoStack()->undo();
    // Start: mode and time.
    w.reset(editorFor(4, Column::Start));
    auto* start = qobject_cast<StartEdit*>(w.get());
    QVERIFY(start);
    delegate->setEditorData(start, cell(*m, 4, Column::Start));
    QCOMPARE(start->value().toString(), QStringLiteral("append"));
    start->modeBox()->setCurrentIndex(2);
    start->timeBox()->setValue(20);
    delegate->setModelData(start, m, cell(*m, 4, Column::Start));
    QCOMPARE(doc_->task(4).start, StartMode::Absolute);
    QCOMPARE(doc_->task(4).time_ini_s, 20.0);
    doc_->undoStack()->undo();
    // Numbers: the joint's unit, ranges, "keep"/"auto" for no value.
    w.reset(editorFor(3, Column::From));
    auto* from = qobject_cast<QuantitySpinBox*>(w.get());
    QVERIFY(from);
    QCOMPARE(from->suffix(), QStringLiteral("°"));
    w.reset(editorFor(3, Column::VelocityMax));
    QCOMPARE(qobject_cast<QuantitySpinBox*>(w.get())->suffix(), QStringLiteral("°/s"));
    QVERIFY(qobject_cast<QuantitySpinBox*>(w.get())->minimum() > 0);
    w.reset(editorFor(7, Column::Load));
    auto* load = qobject_cast<QuantitySpinBox*>(w.get());
    QCOMPARE(load->suffix(), QStringLiteral(" kg"));
    delegate->setEditorData(load, cell(*m, 7, Column::Load));
    QVERIFY(load->isUnset());
    QCOMPARE(load->text(), QStringLiteral("keep"));
    load->setValue(1200);
    delegate->setModelData(load, m, cell(*m, 7, Column::Load));
    QCOMPARE(*doc_->task(7).load_kg, 1200.0);
    w.reset(editorFor(3, Column::Ramp));
    auto* ramp = qobject_cast<QuantitySpinBox*>(w.get());
    QCOMPARE(ramp->maximum(), 0.5);
    delegate->setEditorData(ramp, cell(*m, 3, Column::Ramp));
    ramp->setUnset();
    delegate->setModelData(ramp, m, cell(*m, 3, Column::Ramp));
    QVERIFY(!doc_->task(3).ramp);
    // Opening and closing an editor does not round the stored value.
    Task t = doc_->task(0);
    t.duration_s = 3.14159265;
    doc_->setTask(0, t);
    const int commands = doc_->undoStack()->count();
    w.reset(editorFor(0, Column::Duration));
    delegate->setEditorData(w.get(), cell(*m, 0, Column::Duration));
    delegate->setModelData(w.get(), m, cell(*m, 0, Column::Duration));
    QCOMPARE(*doc_->task(0).duration_s, 3.14159265);
    QCOMPARE(doc_->undoStack()->count(), commands);
    w.reset(editorFor(2, Column::Repeats));
    QVERIFY(qobject_cast<QSpinBox*>(w.get()));
}

void TestPlanTableModel::addTaskContinuesThePlan() {
    // After task 4 (rotate 0 → 50°): a new rotate starts at 50° and returns to 0 at 18°/s.
    editor_->selectRows({3});
    QVERIFY(editor_->addTask(QStringLiteral("rotate")));
    const Task& t = doc_->task(4);
    QCOMPARE(t.name, std::string("rotate"));
    QCOMPARE(t.start, StartMode::Append);
    QCOMPARE(*t.value_ini, 50.0);
    QCOMPARE(*t.value_fin, 0.0);
    QCOMPARE(*t.velocity_max, 18.0);
    QVERIFY(*t.duration_s >= 50.0 / 18.0);
    QCOMPARE(editor_->selectedRows(), std::vector<int>{4});
    // At the end: the boom is at 70°, a lift raises it.
    editor_->selectRows({doc_->taskCount() - 1});
    QVERIFY(editor_->addTask(QStringLiteral("boom_lift")));
    const Task& b = doc_->task(doc_->taskCount() - 1);
    QCOMPARE(*b.value_ini, 70.0);
    QVERIFY(*b.value_fin > 70.0);
    QVERIFY(doc_->waitForComputation());
    QVERIFY(doc_->computation()->ok());
    // No jump warnings about the new tasks: they start where the joints are. (The plan's own
    // second rotation now starts away from where the new one left the swing; that warning is
    // about task 8.)
    const int last = doc_->taskCount() - 1;
    for (const Message& msg : doc_->computation()->messages.items())
        if (msg.severity == Severity::Warning)
            QVERIFY2(msg.task != 4 && msg.task != last, msg.text.c_str());
    QVERIFY(!editor_->addTask(QStringLiteral("dig"))); // not a function of this machine
}

// A task inserted first starts where the joint starts: the scheduler's initial value (the
// value_ini of the first task in time, here the second in the list), with or without a current
// computation; its duration covers the typical step with the plan's default ramp.
void TestPlanTableModel::newTaskBeforeTasksOutOfTimeOrder() {
    const std::string text = R"({"format": "lpg-plan", "version": 1, "name": "out of order",
        "machine": {"preset": "material_handler_35t"}, "default_ramp": 0.5, "task_list": [
        {"task": "boom_lift", "params": {"time_ini": 10, "duration": 5, "value_ini": 30, "value_fin": 40, "velocity_max": 3}},
        {"task": "boom_lift", "params": {"time_ini": 0, "duration": 5, "value_ini": 20, "value_fin": 30, "velocity_max": 3}}]})";
    io::LoadedPlan loaded = io::parsePlanText(text, "test", *test::presets());
    QVERIFY(loaded.ok());
    doc_->reset(std::move(loaded.plan), {});
    const TaskKind* lift = doc_->machine()->findTaskKind("boom_lift");
    QVERIFY(lift);
    // Boom lift from 20° by the typical 20° at the plan's 3°/s: 20/(3·(1 − 0.5)) = 13.33 s,
    // rounded up to 13.4 s (with a ramp of 0.25 it would be 8.9 s).
    auto check = [&] {
        const Task t = defaultTask(*doc_, *lift, 0);
        QCOMPARE(*t.value_ini, 20.0);
        QCOMPARE(*t.value_fin, 40.0);
        QCOMPARE(*t.velocity_max, 3.0);
        QCOMPARE(*t.duration_s, 13.4);
    };
    QVERIFY(!doc_->isComputationCurrent()); // from the plan's own numbers
    check();
    QVERIFY(doc_->waitForComputation()); // from the schedule
    QVERIFY(doc_->computation()->ok());
    QCOMPARE(doc_->computation()->schedule.timelines[0].initial, 20.0);
    check();
}

void TestPlanTableModel::rowOperations() {
    const std::string before = io::planText(doc_->plan());
    editor_->selectRows({1, 2});
    editor_->duplicateSelection();
    QCOMPARE(doc_->taskCount(), 11);
    QCOMPARE(doc_->task(3).name, doc_->task(1).name);
    QCOMPARE(doc_->task(4).value_fin, doc_->task(2).value_fin);
    QCOMPARE(editor_->selectedRows(), (std::vector<int>{3, 4}));
    editor_->moveSelection(-1);
    QCOMPARE(editor_->selectedRows(), (std::vector<int>{2, 3}));
    editor_->deleteSelection();
    QCOMPARE(doc_->taskCount(), 9);
    for (int i = 0; i < 4; ++i)
        doc_->undoStack()->undo();
    QCOMPARE(doc_->taskCount(), 9);
    QCOMPARE(io::planText(doc_->plan()), before);
    editor_->selectRows({0});
    QVERIFY(!editor_->moveUpAction()->isEnabled());
    QVERIFY(editor_->moveDownAction()->isEnabled());
}

void TestPlanTableModel::shortcuts() {
    editor_->show();
    QVERIFY(QTest::qWaitForWindowExposed(editor_.get()));
    QTableView* view = editor_->view();
    view->setFocus();
    editor_->selectRows({2});
    QTest::keyClick(view, Qt::Key_D, Qt::ControlModifier); // duplicate
    QCOMPARE(doc_->taskCount(), 10);
    QTest::keyClick(view, Qt::Key_Up, Qt::ControlModifier); // move up
    QCOMPARE(editor_->selectedRows(), std::vector<int>{2});
    QTest::keyClick(view, Qt::Key_Down, Qt::ControlModifier);
    QCOMPARE(editor_->selectedRows(), std::vector<int>{3});
    QTest::keyClick(view, Qt::Key_Delete);
    QCOMPARE(doc_->taskCount(), 9);
    QTest::keyClick(view, Qt::Key_Insert); // add a task like the current one
    QCOMPARE(doc_->taskCount(), 10);
    QCOMPARE(doc_->undoStack()->count(), 5);
}

void TestPlanTableModel::copyPaste() {
    editor_->selectRows({3, 4});
    editor_->copySelection();
    const QMimeData* data = QGuiApplication::clipboard()->mimeData();
    QVERIFY(data);
    QVERIFY(data->hasFormat(QString::fromLatin1(kTasksMimeType)));
    QVERIFY(data->hasFormat(QStringLiteral("application/json")));
    const QString tsv = data->text();
    QCOMPARE(tsv.count(QLatin1Char('\n')), 2);
    QVERIFY(tsv.startsWith(QStringLiteral("rotate\tappend\t5\t0\t50\t18\t0.45\t2000\t1\n")));
    editor_->selectRows({8});
    QVERIFY(editor_->paste());
    QCOMPARE(doc_->taskCount(), 11);
    QCOMPARE(doc_->task(9).name, std::string("rotate"));
    QCOMPARE(*doc_->task(10).value_fin, *doc_->task(4).value_fin);
    doc_->undoStack()->undo();
    QCOMPARE(doc_->taskCount(), 9);
    editor_->selectRows({0});
    editor_->cutSelection();
    QCOMPARE(doc_->taskCount(), 8);
    editor_->selectRows({7});
    QVERIFY(editor_->paste());
    QCOMPARE(doc_->task(8).name, std::string("boom_lower"));
    QCOMPARE(doc_->task(8).start, StartMode::Absolute); // JSON keeps "time_ini": 0
}

void TestPlanTableModel::pasteSpreadsheetRows() {
    // As a spreadsheet puts rows on the clipboard: text only, tabs, CRLF, empty cells.
    QGuiApplication::clipboard()->setText(
        QStringLiteral("wait\t\t2,5\r\n"
                       "Boom lift\tsimultan\t4\t45\t60\t8\t\t500\t2\r\n"));
    editor_->selectRows({0});
    QVERIFY(editor_->paste());
    QCOMPARE(doc_->taskCount(), 11);
    const Task& w = doc_->task(1);
    QCOMPARE(w.name, std::string("wait"));
    QCOMPARE(w.start, StartMode::Append);
    QCOMPARE(*w.duration_s, 2.5);
    const Task& b = doc_->task(2);
    QCOMPARE(b.name, std::string("boom_lift"));
    QCOMPARE(b.start, StartMode::Simultaneous);
    QCOMPARE(*b.velocity_max, 8.0);
    QVERIFY(!b.ramp);
    QCOMPARE(*b.load_kg, 500.0);
    QCOMPARE(b.repeats, 2);
    QCOMPARE(doc_->undoStack()->count(), 1);
}

void TestPlanTableModel::dropTaskKind() {
    PlanTableModel* m = model();
    QMimeData data;
    data.setData(QString::fromLatin1(kTaskKindMimeType), QByteArrayLiteral("arm_lower"));
    QVERIFY(m->canDropMimeData(&data, Qt::CopyAction, 6, -1, {}));
    QVERIFY(m->dropMimeData(&data, Qt::CopyAction, 6, -1, {}));
    const Task& t = doc_->task(6);
    QCOMPARE(t.name, std::string("arm_lower"));
    QCOMPARE(*t.value_ini, 105.0); // the arm after task 6 (arm lift 90 → 105)
    QVERIFY(*t.value_fin < 105.0);
    // Below the last row.
    QVERIFY(m->dropMimeData(&data, Qt::CopyAction, -1, -1, {}));
    QCOMPARE(doc_->task(doc_->taskCount() - 1).name, std::string("arm_lower"));
    QMimeData foreign;
    foreign.setData(QString::fromLatin1(kTaskKindMimeType), QByteArrayLiteral("bucket_curl"));
    QVERIFY(!m->canDropMimeData(&foreign, Qt::CopyAction, 0, -1, {}));
}

QTEST_MAIN(TestPlanTableModel)
#include "test_plantablemodel.moc"
