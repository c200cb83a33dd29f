// The machine editor: every parameter from parameterSpecs(), grouped, with units and ranges;
// undoable, merging edits that recompute; blocks, reset to preset and scaling.

#include "boxtablemodel.h"
#include "machineeditor.h"
#include "machineparameterdelegate.h"
#include "machineparametermodel.h"
#include "plandocument.h"
#include "quantityspinbox.h"
#include "uitestsupport.h"

#include "io/library.h"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QPushButton>
#include <QTreeView>
#include <QtTest>

#include <cmath>
#include <set>

using namespace lpg;
using namespace lpg::ui;

using Column = MachineParameterModel::Column;

class TestMachineEditor : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void modelTesters();
    void everyParameterOnce();
    void editRecomputesAndUndoes();
    void editsMerge();
    void choices();
    void blocks();
    void delegate();
    void resetToPreset();
    void scaling();

private:
    std::unique_ptr<PlanDocument> doc_;
    std::unique_ptr<MachineEditor> editor_;
    MachineParameterModel* model() { return editor_->model(); }
};

void TestMachineEditor::initTestCase() {
    test::isolateSettings();
}

void TestMachineEditor::init() {
    doc_ = std::make_unique<PlanDocument>(test::presets());
    QVERIFY(test::loadExample(*doc_, "material_handler_cycle"));
    editor_ = std::make_unique<MachineEditor>(doc_.get());
}

void TestMachineEditor::cleanup() {
    editor_.reset();
    doc_.reset();
}

void TestMachineEditor::modelTesters() {
    QAbstractItemModelTester tester(model(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(editor_->boxModels().size(), std::size_t(1));
    BoxTableModel* boxes = editor_->boxModels().front();
    QAbstractItemModelTester boxTester(boxes,
                                       QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(boxes->rowCount(), 2);
    QVERIFY(model()->setData(model()->indexOfKey(QStringLiteral("L_boom")), 8.5));
    boxes->addBox();
    QCOMPARE(boxes->rowCount(), 3);
    boxes->removeBox(0);
    QVERIFY(test::loadExample(*doc_, "forest_forwarder_cycle")); // no blocks
    QCOMPARE(boxes->rowCount(), 0);
    doc_->undoStack()->clear();
    QVERIFY(doc_->waitForComputation());
}

void TestMachineEditor::everyParameterOnce() {
    const Machine* m = doc_->machine();
    const auto specs = m->parameterSpecs();
    std::set<int> seen;
    QStringList groups;
    for (int g = 0; g < model()->rowCount(); ++g) {
        const QModelIndex gi = model()->index(g, 0);
        groups << gi.data().toString();
        QVERIFY(model()->rowCount(gi) > 0);
        for (int r = 0; r < model()->rowCount(gi); ++r) {
            const QModelIndex pi = model()->index(r, 0, gi);
            const int p = model()->parameterAt(pi);
            QVERIFY(p >= 0);
            QVERIFY(seen.insert(p).second);
            const ParamSpec& s = specs[static_cast<std::size_t>(p)];
            QCOMPARE(gi.data().toString().toStdString(), std::string(s.group));
            const QString tip = pi.data(Qt::ToolTipRole).toString();
            QVERIFY2(
                tip.contains(QString::fromUtf8(s.key.data(), static_cast<qsizetype>(s.key.size()))),
                qPrintable(tip));
            if (s.type == ParamType::Number) {
                QVERIFY(tip.contains(QStringLiteral("valid")));
                if (!s.unit.empty())
                    QVERIFY2(
                        model()
                            ->index(r, MachineParameterModel::column(Column::Value), gi)
                            .data()
                            .toString()
                            .contains(QString::fromUtf8(s.unit.data(),
                                                        static_cast<qsizetype>(s.unit.size()))
                                          .replace(QStringLiteral("deg"), QStringLiteral("°"))),
                        s.key.data());
            }
        }
    }
    QCOMPARE(seen.size(), specs.size());
    // Geometry before masses before cylinders …, as an engineer reads a machine.
    QCOMPARE(groups.front(), QStringLiteral("Geometry"));
    QVERIFY(groups.indexOf(QStringLiteral("Masses")) < groups.indexOf(QStringLiteral("Cylinders")));
    QCOMPARE(groups.back(), QStringLiteral("Default pose"));
    QCOMPARE(model()->indexOfKey(QStringLiteral("L_boom")).data().toString(),
             QStringLiteral("8 m"));
    QCOMPARE(model()->indexOfKey(QStringLiteral("boom_cylinder.bore_mm")).data().toString(),
             QStringLiteral("150 mm"));
}

void TestMachineEditor::editRecomputesAndUndoes() {
    const double endBefore = doc_->computation()->schedule.end_time_s;
    const QModelIndex aSwing = model()->indexOfKey(QStringLiteral("a_max.swing"));
    QVERIFY(aSwing.isValid());
    QVERIFY(model()->flags(aSwing) & Qt::ItemIsEditable);
    QVERIFY(model()->setData(aSwing, 2.0));
    QCOMPARE(doc_->machine()->number(
                 static_cast<std::size_t>(doc_->machine()->findParameter("a_max.swing"))),
             2.0);
    QVERIFY(doc_->waitForComputation());
    QVERIFY(doc_->computation()->schedule.end_time_s > endBefore + 1);
    QCOMPARE(aSwing.data(Qt::FontRole).value<QFont>().bold(), true); // differs from the preset
    QCOMPARE(editor_->changedParameterCount(), 1);
    doc_->undoStack()->undo();
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(doc_->computation()->schedule.end_time_s, endBefore);
    QCOMPARE(editor_->changedParameterCount(), 0);
    // A cross-parameter error shows on the parameter.
    QVERIFY(model()->setData(model()->indexOfKey(QStringLiteral("arm_cylinder.rod_mm")), 170.0));
    QVERIFY(doc_->waitForComputation());
    QVERIFY(!doc_->computation()->ok());
    QVERIFY(model()
                ->indexOfKey(QStringLiteral("arm_cylinder.rod_mm"))
                .data(Qt::BackgroundRole)
                .isValid());
    QVERIFY(model()
                ->indexOfKey(QStringLiteral("arm_cylinder.rod_mm"))
                .data(Qt::ToolTipRole)
                .toString()
                .contains(QStringLiteral("smaller than the bore")));
}

void TestMachineEditor::editsMerge() {
    const QModelIndex grapple = model()->indexOfKey(QStringLiteral("m_grapple"));
    QVERIFY(model()->setData(grapple, 1600.0));
    QVERIFY(model()->setData(grapple, 1700.0));
    QVERIFY(model()->setData(grapple, 1800.0));
    QCOMPARE(doc_->undoStack()->count(), 1);
    QVERIFY(model()->setData(model()->indexOfKey(QStringLiteral("m_arm")), 1700.0));
    QCOMPARE(doc_->undoStack()->count(), 2);
    doc_->undoStack()->undo();
    doc_->undoStack()->undo();
    QCOMPARE(grapple.data().toString(), QStringLiteral("1500 kg"));
    QVERIFY(model()->setData(grapple, 1500.0)); // unchanged: nothing to undo
    QCOMPARE(doc_->undoStack()->index(), 0);
}

void TestMachineEditor::choices() {
    const QModelIndex u = model()->indexOfKey(QStringLiteral("undercarriage"));
    QCOMPARE(u.data().toString(), QStringLiteral("wheels"));
    QVERIFY(!model()->setData(u, QStringLiteral("hovercraft")));
    QVERIFY(model()->setData(u, QStringLiteral("tracks")));
    QCOMPARE(doc_->machine()->choice(
                 static_cast<std::size_t>(doc_->machine()->findParameter("undercarriage"))),
             std::string("tracks"));
    doc_->undoStack()->undo();
    QCOMPARE(u.data().toString(), QStringLiteral("wheels"));
}

void TestMachineEditor::blocks() {
    BoxTableModel* boxes = editor_->boxModels().front();
    const int p = boxes->parameter();
    const auto original = doc_->machine()->boxes(static_cast<std::size_t>(p));
    const QModelIndex mass = boxes->index(1, BoxTableModel::column(BoxTableModel::Column::Mass));
    QCOMPARE(mass.data().toString(), QStringLiteral("6500 kg"));
    QVERIFY(boxes->setData(mass, 7000.0));
    QVERIFY(boxes->setData(mass, 7500.0));
    QCOMPARE(doc_->undoStack()->count(), 1);
    QCOMPARE(doc_->machine()->boxes(static_cast<std::size_t>(p))[1].mass, 7500.0);
    QVERIFY(!boxes->setData(mass, -1.0));
    QVERIFY(boxes->setData(boxes->index(1, BoxTableModel::column(BoxTableModel::Column::Offset)),
                           -3.5));
    QVERIFY(boxes->setData(boxes->index(0, BoxTableModel::column(BoxTableModel::Column::Name)),
                           QStringLiteral("frame")));
    boxes->addBox();
    QCOMPARE(boxes->rowCount(), 3);
    boxes->removeBox(0);
    QCOMPARE(boxes->rowCount(), 2);
    while (doc_->undoStack()->canUndo())
        doc_->undoStack()->undo();
    QCOMPARE(doc_->machine()->boxes(static_cast<std::size_t>(p)), original);
    QCOMPARE(boxes->rowCount(), 2);
}

void TestMachineEditor::delegate() {
    MachineParameterDelegate d;
    QStyleOptionViewItem option;
    QWidget parent;
    std::unique_ptr<QWidget> w(
        d.createEditor(&parent, option, model()->indexOfKey(QStringLiteral("L_boom"))));
    auto* spin = qobject_cast<QuantitySpinBox*>(w.get());
    QVERIFY(spin);
    QCOMPARE(spin->suffix(), QStringLiteral(" m"));
    QVERIFY(spin->minimum() > 0); // lengths are > 0
    QVERIFY(spin->toolTip().contains(QStringLiteral("L_b")));
    d.setEditorData(spin, model()->indexOfKey(QStringLiteral("L_boom")));
    QCOMPARE(spin->value(), 8.0);
    spin->setValue(9);
    d.setModelData(spin, model(), model()->indexOfKey(QStringLiteral("L_boom")));
    QCOMPARE(model()->indexOfKey(QStringLiteral("L_boom")).data().toString(),
             QStringLiteral("9 m"));
    w.reset(
        d.createEditor(&parent, option, model()->indexOfKey(QStringLiteral("boom_cylinder.n"))));
    QCOMPARE(qobject_cast<QuantitySpinBox*>(w.get())->decimals(), 0);
    w.reset(d.createEditor(&parent, option, model()->indexOfKey(QStringLiteral("a_max.swing"))));
    QCOMPARE(qobject_cast<QuantitySpinBox*>(w.get())->suffix(), QStringLiteral("°/s²"));
    w.reset(d.createEditor(&parent, option,
                           model()->indexOfKey(QStringLiteral("arm_cylinder.layout"))));
    auto* combo = qobject_cast<QComboBox*>(w.get());
    QVERIFY(combo);
    QCOMPARE(combo->count(), 2);
    // Opening and closing an editor does not round a value with more digits than it shows.
    QVERIFY(model()->setData(model()->indexOfKey(QStringLiteral("boom_cylinder.x_c")), 0.70710678));
    const int commands = doc_->undoStack()->count();
    w.reset(
        d.createEditor(&parent, option, model()->indexOfKey(QStringLiteral("boom_cylinder.x_c"))));
    d.setEditorData(w.get(), model()->indexOfKey(QStringLiteral("boom_cylinder.x_c")));
    d.setModelData(w.get(), model(), model()->indexOfKey(QStringLiteral("boom_cylinder.x_c")));
    QCOMPARE(doc_->undoStack()->count(), commands);
}

void TestMachineEditor::resetToPreset() {
    QVERIFY(!editor_->resetButton()->isEnabled());
    QVERIFY(model()->setData(model()->indexOfKey(QStringLiteral("L_arm")), 7.0));
    QVERIFY(model()->setData(model()->indexOfKey(QStringLiteral("m_arm")), 1800.0));
    QVERIFY(editor_->resetButton()->isEnabled());
    const std::string edited = io::planText(doc_->plan());
    editor_->resetToPreset();
    QCOMPARE(editor_->changedParameterCount(), 0);
    QVERIFY(io::planText(doc_->plan()).find("overrides") == std::string::npos);
    doc_->undoStack()->undo();
    QCOMPARE(io::planText(doc_->plan()), edited);
}

void TestMachineEditor::scaling() {
    const Machine* before = doc_->machine();
    const double L = before->number(static_cast<std::size_t>(before->findParameter("L_boom")));
    const double bore =
        before->number(static_cast<std::size_t>(before->findParameter("boom_cylinder.bore_mm")));
    QVERIFY(editor_->scaleTo(17500)); // k = 0.5
    const Machine* m = doc_->machine();
    QCOMPARE(m->operatingMass(), 17500.0);
    QVERIFY(std::fabs(m->number(static_cast<std::size_t>(m->findParameter("L_boom"))) -
                      L * std::cbrt(0.5)) < 1e-9);
    QVERIFY(
        std::fabs(m->number(static_cast<std::size_t>(m->findParameter("boom_cylinder.bore_mm"))) -
                  bore * std::sqrt(0.5)) < 1e-9);
    QCOMPARE(*doc_->machineRef().scale_to_mass, 17500.0);
    QVERIFY(doc_->machineRef().base);
    QCOMPARE(editor_->changedParameterCount(), 0); // the scaled preset is the new base
    const std::string text = io::planText(doc_->plan());
    QVERIFY(text.find("\"scale_to_mass\": 17500") != std::string::npos);
    QVERIFY(text.find("overrides") == std::string::npos);
    // It reads back as the same machine.
    const io::LoadedPlan back = io::parsePlanText(text, "scaled", doc_->presets());
    QVERIFY(back.ok());
    QCOMPARE(io::planText(back.plan), text);
    QVERIFY(doc_->waitForComputation());
    QVERIFY(doc_->computation()->ok());
    QVERIFY(editor_->resetButton()->isEnabled());
    doc_->undoStack()->undo();
    QCOMPARE(doc_->machine(), before);
}

QTEST_MAIN(TestMachineEditor)
#include "test_machineeditor.moc"
