// The ensemble panel (variability issue): the form shows the plan's resolved settings, each
// edit is one undoable command saved in the plan, Run computes off the GUI thread with
// progress and equals runEnsemble() on the same plan, Cancel keeps the previous results, the
// table sorts by value and opens a variant as an untitled plan, the plots hold the curves of
// the ensemble (and the plan's own load-duration curve). Screenshots of the panel.

#include "charts/chartpanel.h"
#include "ensemblepanel.h"
#include "ensembleplot.h"
#include "ensembletablemodel.h"
#include "mainwindow.h"
#include "plandocument.h"
#include "quantityspinbox.h"
#include "uitestsupport.h"

#include "plan/planjson.h"
#include "profile/profilequery.h"
#include "variability/ensemble.h"
#include "json/jsonwriter.h"

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTabWidget>
#include <QTableView>
#include <QtTest>

#include <cmath>

using namespace lpg;
using namespace lpg::ui;

namespace {

using lpg::ui::test::screenshotDir;

QuantitySpinBox* spinAt(EnsemblePanel& panel, int i) {
    return panel.findChildren<QuantitySpinBox*>().at(i);
}

} // namespace

class TestEnsemblePanel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void formShowsThePlanSettings();
    void editsAreUndoableAndSaved();
    void runEqualsTheCore();
    void tableSortsAndOpensAVariant();
    void cancelKeepsThePreviousResults();
    void singlePlanLoadDuration();
    void perCycleTrend();
    void mainWindowDock();
    void screenshots();

private:
    std::unique_ptr<PlanDocument> doc_;
    std::unique_ptr<EnsemblePanel> panel_;
};

void TestEnsemblePanel::initTestCase() {
    test::isolateSettings();
}

void TestEnsemblePanel::init() {
    doc_ = std::make_unique<PlanDocument>(test::presets());
    QVERIFY(test::loadExample(*doc_, "material_handler_cycle"));
    QVERIFY(doc_->waitForComputation());
    panel_ = std::make_unique<EnsemblePanel>(doc_.get());
    panel_->resize(1100, 420);
}

void TestEnsemblePanel::cleanup() {
    panel_.reset();
    doc_.reset();
}

void TestEnsemblePanel::formShowsThePlanSettings() {
    // No key: the average preset (variability.md §1).
    QCOMPARE(panel_->operatorBox()->currentData().toString(), QStringLiteral("average"));
    QCOMPARE(spinAt(*panel_, 0)->editValue(), 0.90); // speed median
    QCOMPARE(spinAt(*panel_, 3)->editValue(), 0.5);  // pause mean [s]
    QCOMPARE(spinAt(*panel_, 3)->suffix().trimmed(), QStringLiteral("s"));
    QCOMPARE(spinAt(*panel_, 5)->suffix().trimmed(), QStringLiteral("°"));
    QCOMPARE(spinAt(*panel_, 6)->suffix().trimmed(), QStringLiteral("m"));
    QCOMPARE(spinAt(*panel_, 0)->maximum(), 3.0);
    QCOMPARE(spinAt(*panel_, 3)->maximum(), 60.0);
    QVERIFY(panel_->statusText().contains(QStringLiteral("Run")));
    // A plan with the key: its preset and overrides.
    Plan p = doc_->plan();
    var::Settings s = *var::preset("novice");
    s.speed_sigma = 0.3;
    p.variability = var::toPlanJson(s);
    doc_->reset(p, {});
    QCOMPARE(panel_->operatorBox()->currentData().toString(), QStringLiteral("novice"));
    QCOMPARE(spinAt(*panel_, 0)->editValue(), 0.75);
    QCOMPARE(spinAt(*panel_, 1)->editValue(), 0.3);
}

void TestEnsemblePanel::editsAreUndoableAndSaved() {
    QuantitySpinBox* sigma = spinAt(*panel_, 1);
    sigma->setValue(0.2);
    sigma->setValue(0.25); // the same setting: one merged command
    QCOMPARE(doc_->undoStack()->count(), 1);
    QCOMPARE(panel_->settings().speed_sigma, 0.25);
    // Saved as the preset plus what differs from it.
    const json::Value saved = planToJson(doc_->plan());
    const json::Value* v = saved.find("variability");
    QVERIFY(v);
    QCOMPARE(v->find("operator")->toString(), std::string("average"));
    QCOMPARE(v->find("speed")->find("sigma")->toNumber(), 0.25);
    QVERIFY(!v->find("speed")->find("median")); // the preset's value is not repeated
    // A preset replaces the values, keeps the seed.
    panel_->findChildren<QDoubleSpinBox*>().last()->setValue(42); // seed
    panel_->operatorBox()->setCurrentIndex(2);
    emit panel_->operatorBox()->activated(2);
    QCOMPARE(panel_->settings().op, std::string("expert"));
    QCOMPARE(panel_->settings().speed_sigma, 0.05);
    QCOMPARE(panel_->settings().seed, std::uint64_t{42});
    QCOMPARE(doc_->undoStack()->count(), 3);
    doc_->undoStack()->undo();
    QCOMPARE(panel_->operatorBox()->currentData().toString(), QStringLiteral("average"));
    QCOMPARE(spinAt(*panel_, 1)->editValue(), 0.25);
    doc_->undoStack()->undo();
    doc_->undoStack()->undo();
    QVERIFY(doc_->plan().variability.isNull());
}

void TestEnsemblePanel::runEqualsTheCore() {
    var::Settings s = panel_->settings();
    s.variants = 12;
    s.seed = 3;
    panel_->setSettings(s, QStringLiteral("test"), {});
    QSignalSpy status(panel_.get(), &EnsemblePanel::statusMessage);
    panel_->run();
    QVERIFY(panel_->isRunning() || panel_->ensemble());
    QVERIFY(!panel_->runButton()->isEnabled() || !panel_->isRunning());
    QVERIFY(panel_->waitForFinished());
    QVERIFY(panel_->ensemble());
    QCOMPARE(panel_->progressBar()->value(), 12);
    QCOMPARE(panel_->model()->rowCount(), 12);
    QVERIFY(panel_->runButton()->isEnabled());
    QVERIFY(!panel_->cancelButton()->isEnabled());
    QCOMPARE(status.count(), 1);
    // The same records as the core's own run of the plan.
    Messages m;
    var::EnsembleOptions o;
    o.variants = 12;
    const var::Ensemble core = var::runEnsemble(doc_->plan(), s, o, m);
    QCOMPARE(json::write(var::ensembleJson(*panel_->ensemble())),
             json::write(var::ensembleJson(core)));
    // Curves: the band and P50 of the LDC plus this plan's; the time bands; the histograms.
    QCOMPARE(panel_->ldcPlot()->bandCount(), 1);
    QCOMPARE(panel_->ldcPlot()->lineCount(), 2);
    QCOMPARE(panel_->ldcPlot()->band(0).x.size(), 101);
    QCOMPARE(panel_->bandPlot()->bandCount(), 1);
    QCOMPARE(panel_->bandPlot()->lineCount(), 2); // P50, nominal
    int total = 0;
    for (int c : panel_->energyHistogram()->bars().counts)
        total += c;
    QCOMPARE(total, 12);
    QVERIFY(panel_->statusText().contains(QStringLiteral("12 variants, 0 failed, seed 3")));
    // An edit of the plan marks the results as stale.
    Task t = doc_->task(0);
    t.duration_s = 3.5;
    doc_->setTask(0, t);
    QVERIFY(doc_->waitForComputation());
    QVERIFY(panel_->statusText().contains(QStringLiteral("changed")));
}

void TestEnsemblePanel::tableSortsAndOpensAVariant() {
    var::Settings s = panel_->settings();
    s.variants = 8;
    panel_->setSettings(s, QStringLiteral("test"), {});
    panel_->run();
    QVERIFY(panel_->waitForFinished());
    QAbstractItemModelTester tester(panel_->model(),
                                    QAbstractItemModelTester::FailureReportingMode::QtTest);
    const var::Ensemble& e = *panel_->ensemble();
    const int energyColumn = 1 + 2; // variant, duration_s, cycle_time_mean_s, energy_demand_kWh
    QCOMPARE(panel_->model()->headerData(energyColumn, Qt::Horizontal).toString(),
             QStringLiteral("Energy demand [kWh]"));
    panel_->table()->sortByColumn(energyColumn, Qt::DescendingOrder);
    double previous = INFINITY;
    for (int r = 0; r < panel_->proxy()->rowCount(); ++r) {
        const double v = panel_->proxy()->index(r, energyColumn).data(Qt::UserRole).toDouble();
        QVERIFY(v <= previous);
        previous = v;
    }
    // Open the top row: the variant's own plan, untitled.
    const QModelIndex top = panel_->proxy()->index(0, 0);
    const auto v = panel_->proxy()->data(top, Qt::UserRole).toULongLong();
    int opened = 0;
    Plan plan;
    QString name;
    connect(panel_.get(), &EnsemblePanel::openPlanRequested, this,
            [&](const Plan& p, const QString& n) {
                ++opened;
                plan = p;
                name = n;
            });
    emit panel_->table()->activated(top);
    QCOMPARE(opened, 1);
    Messages m;
    const std::optional<Plan> expected = var::emitVariant(doc_->plan(), e.settings, v, m);
    QVERIFY(expected);
    QCOMPARE(plan.tasks.size(), expected->tasks.size());
    QCOMPARE(json::write(planToJson(plan)), json::write(planToJson(*expected)));
    QVERIFY(name.contains(QStringLiteral("variant %1").arg(v)));
}

void TestEnsemblePanel::cancelKeepsThePreviousResults() {
    var::Settings s = panel_->settings();
    s.variants = 4;
    panel_->setSettings(s, QStringLiteral("test"), {});
    panel_->run();
    QVERIFY(panel_->waitForFinished());
    const auto first = panel_->ensemble();
    s.variants = 200000;
    panel_->setSettings(s, QStringLiteral("test"), {});
    panel_->run();
    QVERIFY(panel_->cancelButton()->isEnabled());
    panel_->cancel();
    QVERIFY(panel_->waitForFinished());
    QCOMPARE(panel_->ensemble(), first);
    QCOMPARE(panel_->model()->rowCount(), 4);
    QVERIFY(panel_->statusText().contains(QStringLiteral("4 variants")));
}

void TestEnsemblePanel::singlePlanLoadDuration() {
    // Without an ensemble: the plan's own curve, from its total demand (type-7 quantiles).
    QCOMPARE(panel_->ldcPlot()->bandCount(), 0);
    QCOMPARE(panel_->ldcPlot()->lineCount(), 1);
    const auto c = doc_->computation();
    const Eigen::ArrayXd& total = c->profile.columns[c->profile.layout.total_demand];
    std::vector<double> kW(total.data(), total.data() + total.size());
    for (double& x : kW)
        x /= 1e3;
    std::sort(kW.begin(), kW.end());
    const QList<QPointF>& pts = panel_->ldcPlot()->line(0).points;
    QCOMPARE(pts.size(), 101);
    QCOMPARE(pts.front().y(), kW.back()); // q = 0: the peak
    QCOMPARE(pts.back().y(), kW.front()); // q = 1: the minimum
    QCOMPARE(pts[50].y(), var::percentile(kW, 0.5));
    QCOMPARE(panel_->ldcPlot()->xTitle(), QStringLiteral("Share of the time [%]"));
    QCOMPARE(panel_->ldcPlot()->yTitle(), QStringLiteral("Total demand [kW]"));
}

// A plan of one cycle has no trend; of three, one point per cycle: cycleFigures() in kWh, kW.
void TestEnsemblePanel::perCycleTrend() {
    QVERIFY(panel_->cycleEnergyPlot()->isEmpty());
    Plan p = doc_->plan();
    p.cycle_repeats = 3;
    doc_->reset(p, {});
    QVERIFY(doc_->waitForComputation());
    const auto c = doc_->computation();
    const std::vector<CycleFigures> f =
        cycleFigures(c->profile, c->schedule.cycle_time_s, c->schedule.cycles);
    QCOMPARE(f.size(), std::size_t{3});
    QCOMPARE(panel_->cycleEnergyPlot()->lineCount(), 1);
    const QList<QPointF>& e = panel_->cycleEnergyPlot()->line(0).points;
    const QList<QPointF>& pk = panel_->cyclePeakPlot()->line(0).points;
    QCOMPARE(e.size(), 3);
    for (int i = 0; i < 3; ++i) {
        QCOMPARE(e[i].x(), double(i + 1));
        QCOMPARE(e[i].y(), f[std::size_t(i)].energy_demand_J / 3.6e6);
        QCOMPARE(pk[i].y(), f[std::size_t(i)].peak_demand_W / 1e3);
    }
    QCOMPARE(panel_->cycleEnergyPlot()->yTitle(), QStringLiteral("Energy demand [kWh]"));
}

// In the main window: the dock, and the finished ensemble's time bands over the power chart
// (removed with the plan); a row opens its variant as the untitled document.
void TestEnsemblePanel::mainWindowDock() {
    MainWindow w(test::presets());
    QVERIFY(w.ensembleDock());
    QCOMPARE(w.ensembleDock()->windowTitle(), QStringLiteral("Ensemble"));
    EnsemblePanel* panel = w.ensemblePanel();
    QVERIFY(panel);
    QVERIFY(test::loadExample(*w.document(), "material_handler_cycle"));
    QVERIFY(w.document()->waitForComputation());
    QVERIFY(!w.chartPanel()->ensembleBand());
    var::Settings s = *var::preset("novice");
    s.variants = 200;
    panel->setSettings(s, QStringLiteral("test"), {});
    panel->run();
    QVERIFY(panel->waitForFinished());
    const auto& band = w.chartPanel()->ensembleBand();
    QVERIFY(band);
    const var::Curve c = var::ensembleBands(*panel->ensemble());
    QCOMPARE(band->p50, c.p50);
    QCOMPARE(band->p95, c.p95);
    QCOMPARE(band->window_s, 1.0);
    QVERIFY(band->label.contains(QStringLiteral("200 variants")));
    // Screenshot: the main window with the band over the power chart.
    w.resize(1400, 850);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.ensembleDock()->raise();
    QCoreApplication::processEvents();
    QVERIFY(w.grab().save(screenshotDir() + QStringLiteral("/ensemble-main-window.png")));
    QString error;
    QVERIFY2(
        w.chartPanel()->exportImage(screenshotDir() + QStringLiteral("/ensemble-power-chart.png"),
                                    QSize(1000, 820), error),
        qPrintable(error));
    // Opening a variant replaces the plan (untitled; the edited settings are discarded) and
    // drops the band.
    QString question;
    test::answerNextMessageBox(QMessageBox::Discard, &question);
    emit panel->table()->activated(panel->proxy()->index(3, 0));
    QVERIFY(w.document()->filePath().isEmpty());
    QVERIFY(w.document()->displayName().contains(QStringLiteral("variant")));
    QVERIFY(!w.chartPanel()->ensembleBand());
    QVERIFY(!panel->ensemble());
    QVERIFY(!question.isEmpty()); // it asked first
}

// docs/screenshots/ensemble-*.png: 300 novice variants of the material-handler cycle.
void TestEnsemblePanel::screenshots() {
    var::Settings s = *var::preset("novice");
    s.variants = 300;
    s.seed = 7;
    panel_->setSettings(s, QStringLiteral("test"), {});
    panel_->run();
    QVERIFY(panel_->waitForFinished());
    QCOMPARE(panel_->model()->rowCount(), 300);
    panel_->show();
    QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
    const QStringList names = {QStringLiteral("ensemble-table"), QStringLiteral("ensemble-ldc"),
                               QStringLiteral("ensemble-bands"),
                               QStringLiteral("ensemble-histograms")};
    for (int i = 0; i < names.size(); ++i) {
        panel_->tabs()->setCurrentIndex(i);
        QCoreApplication::processEvents();
        QVERIFY(panel_->grab().save(screenshotDir() + QLatin1Char('/') + names[i] +
                                    QStringLiteral(".png")));
    }
}

QTEST_MAIN(TestEnsemblePanel)
#include "test_ensemblepanel.moc"
