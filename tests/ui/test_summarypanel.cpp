// The summary panel: key figures with units, the per-actuator table and the task × actuator
// energy ledger (model tester, values equal the core's summary, numeric sorting).

#include "actuatorsummarymodel.h"
#include "ledgermodel.h"
#include "plandocument.h"
#include "summarypanel.h"
#include "uitestsupport.h"

#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QtTest>

using namespace lpg;
using namespace lpg::ui;

class TestSummaryPanel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void figuresHaveUnits();
    void ledgerEqualsTheSummary();
    void ledgerSortsByNumber();
    void actuatorTable();
    void planWithErrors();
};

void TestSummaryPanel::initTestCase() {
    test::isolateSettings();
}

void TestSummaryPanel::figuresHaveUnits() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    SummaryPanel panel(&doc);
    const QString all = panel.figures().join(QLatin1Char('\n'));
    for (const char* needle :
         {"Cycle time:", "Peak total demand:", "Mean total demand:", "Energy per cycle:",
          "Energy per operating hour:", "Recoverable energy", " s", " kW", " kJ", " kWh/h"})
        QVERIFY2(all.contains(QString::fromUtf8(needle)), needle);
}

void TestSummaryPanel::ledgerEqualsTheSummary() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    SummaryPanel panel(&doc);
    LedgerModel* m = panel.ledgerModel();
    QAbstractItemModelTester tester(m, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester proxyTester(panel.ledgerProxy(),
                                         QAbstractItemModelTester::FailureReportingMode::QtTest);
    const Summary& s = doc.computation()->summary;
    QCOMPARE(m->rowCount(), static_cast<int>(s.tasks.size()));
    const int A = static_cast<int>(s.actuators.size());
    QCOMPARE(m->columnCount(), LedgerModel::kFixedColumns + A + 1);
    QVERIFY(m->headerData(LedgerModel::kFixedColumns, Qt::Horizontal)
                .toString()
                .contains(QStringLiteral("[kJ]")));
    for (int r = 0; r < m->rowCount(); ++r) {
        for (int a = 0; a < A; ++a)
            QCOMPARE(
                m->index(r, LedgerModel::kFixedColumns + a).data(LedgerModel::SortRole).toDouble(),
                s.tasks[static_cast<std::size_t>(r)].energy_J[static_cast<std::size_t>(a)] / 1e3);
        QCOMPARE(m->index(r, LedgerModel::kFixedColumns + A).data(LedgerModel::SortRole).toDouble(),
                 s.tasks[static_cast<std::size_t>(r)].energy_total_J / 1e3);
    }
    // A new computation refreshes it.
    QSignalSpy reset(m, &QAbstractItemModel::modelReset);
    Task t = doc.task(0);
    t.duration_s = *t.duration_s + 1;
    doc.setTask(0, t);
    QVERIFY(doc.waitForComputation());
    QVERIFY(reset.count() >= 1);
    // Clicking a row names its task.
    QSignalSpy activated(&panel, &SummaryPanel::taskActivated);
    panel.tabs()->setCurrentIndex(2);
    panel.resize(800, 300);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QTableView* v = panel.ledgerView();
    const QRect cell = v->visualRect(v->model()->index(2, 1));
    QTest::mouseClick(v->viewport(), Qt::LeftButton, {}, cell.center());
    QCOMPARE(activated.count(), 1);
    QCOMPARE(activated.front().front().toInt(),
             v->model()->index(2, 0).data(LedgerModel::TaskRole).toInt());
}

void TestSummaryPanel::ledgerSortsByNumber() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    SummaryPanel panel(&doc);
    QSortFilterProxyModel* proxy = panel.ledgerProxy();
    const int total = proxy->columnCount() - 1;
    panel.ledgerView()->sortByColumn(total, Qt::DescendingOrder);
    double last = INFINITY;
    for (int r = 0; r < proxy->rowCount(); ++r) {
        const double v = proxy->index(r, total).data(LedgerModel::SortRole).toDouble();
        QVERIFY(v <= last);
        last = v;
    }
    // Back to plan order by the # column.
    panel.ledgerView()->sortByColumn(0, Qt::AscendingOrder);
    for (int r = 0; r < proxy->rowCount(); ++r)
        QCOMPARE(proxy->index(r, 0).data(LedgerModel::TaskRole).toInt(), r);
}

void TestSummaryPanel::actuatorTable() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    SummaryPanel panel(&doc);
    ActuatorSummaryModel* m = panel.actuatorModel();
    QAbstractItemModelTester tester(m, QAbstractItemModelTester::FailureReportingMode::QtTest);
    const Summary& s = doc.computation()->summary;
    QCOMPARE(m->rowCount(), static_cast<int>(s.actuators.size()));
    using C = ActuatorSummaryModel::Column;
    for (int c = 1; c < ActuatorSummaryModel::column(C::Count); ++c)
        QVERIFY(m->headerData(c, Qt::Horizontal).toString().contains(QLatin1Char('[')));
    const int boom = 0;
    QCOMPARE(m->index(boom, ActuatorSummaryModel::column(C::PeakForce))
                 .data(ActuatorSummaryModel::SortRole)
                 .toDouble(),
             s.actuators[0].peak_force->value / 1e3);
    QCOMPARE(m->index(boom, ActuatorSummaryModel::column(C::PeakPressure))
                 .data(ActuatorSummaryModel::SortRole)
                 .toDouble(),
             s.actuators[0].peak_pressure->value / 1e5);
    QCOMPARE(m->index(boom, ActuatorSummaryModel::column(C::Energy))
                 .data(ActuatorSummaryModel::SortRole)
                 .toDouble(),
             s.actuators[0].energy_demand_J / 1e3);
}

void TestSummaryPanel::planWithErrors() {
    PlanDocument doc(test::presets());
    QVERIFY(test::loadExample(doc, "material_handler_cycle"));
    SummaryPanel panel(&doc);
    Task t = doc.task(0);
    t.ramp = 0.9;
    doc.setTask(0, t);
    QVERIFY(doc.waitForComputation());
    QCOMPARE(panel.ledgerModel()->rowCount(), 0);
    QVERIFY(panel.figures().join(QString()).contains(QStringLiteral("errors")));
}

QTEST_MAIN(TestSummaryPanel)
#include "test_summarypanel.moc"
