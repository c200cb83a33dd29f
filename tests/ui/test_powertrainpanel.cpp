// The powertrain panel and the variant table (issue 14): the machine type's default powertrain
// offered and undone, parameter edits that recompute (one merging command each), variants added,
// duplicated, renamed and removed (undoable, duplicate names refused), the plan file keeping
// the keys, and the variant table equal to the computed VariantResults, sortable and copied as
// tab-separated rows. Screenshots of the panel and the table.

#include "charts/chartpanel.h"
#include "language.h"
#include "mainwindow.h"
#include "plandocument.h"
#include "planeditor.h"
#include "powertrainpanel.h"
#include "powertrainparametermodel.h"
#include "powertrainvariants.h"
#include "preferences.h"
#include "quantityspinbox.h"
#include "uitestsupport.h"
#include "varianttable.h"
#include "varianttablemodel.h"

#include "io/library.h"
#include "profile/compute.h"
#include "json/jsonparser.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QHeaderView>
#include <QListWidget>
#include <QPushButton>
#include <QScrollBar>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QTreeView>
#include <QtTest>

#include <cmath>
#include <set>

using namespace lpg;
using namespace lpg::ui;

using Column = VariantTableModel::Column;

namespace {

json::Value parse(const char* text) {
    json::ParseResult r = json::parse(text);
    if (!r)
        qFatal("bad JSON in the test: %s", text);
    return r.value;
}

using lpg::ui::test::screenshotDir;

} // namespace

class TestPowertrainPanel : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();
    void emptyStateAndDefault();
    void parameterModel();
    void editRecomputesAndUndoes();
    void editsMerge();
    void choicesAndAuto();
    void combinationErrorsAreShown();
    void powertrainWithErrors();
    void variants();
    void duplicateNameRefused();
    void editInAComparison();
    void savedInThePlanFile();
    void variantTableEqualsTheResults();
    void variantTableSorts();
    void copyAsTabSeparatedRows();
    void german();
    void mainWindow();
    void narrowWindow();
    void screenshots();

private:
    //! The three variants of the screenshots: LS + diesel, EH + diesel-electric, EH + battery.
    void threeVariants(PowertrainPanel& panel);
    const std::vector<pt::VariantResult>& results() { return doc_->computation()->powertrain; }
    int undoCount() { return doc_->undoStack()->count(); }

    std::unique_ptr<PlanDocument> doc_;
    std::unique_ptr<PowertrainPanel> panel_;
    QTemporaryDir tmp_;
};

void TestPowertrainPanel::initTestCase() {
    test::isolateSettings();
    QSettings().clear();
    QVERIFY(tmp_.isValid());
}

void TestPowertrainPanel::init() {
    doc_ = std::make_unique<PlanDocument>(test::presets());
    QVERIFY(test::loadExample(*doc_, "material_handler_cycle"));
    panel_ = std::make_unique<PowertrainPanel>(doc_.get());
}

void TestPowertrainPanel::cleanup() {
    panel_.reset();
    doc_.reset();
}

void TestPowertrainPanel::threeVariants(PowertrainPanel& panel) {
    QString error;
    if (panel.model()->variants().hasPowertrain() == false)
        panel.addDefaultPowertrain();
    QVERIFY2(panel.renameVariant(0, QStringLiteral("load_sensing:diesel"), error),
             qPrintable(error));
    QVERIFY2(panel.addVariant(pt::Supply::ElectroHydraulic, pt::Drive::DieselElectric,
                              QStringLiteral("electro_hydraulic:diesel_electric"), error),
             qPrintable(error));
    QVERIFY2(panel.addVariant(pt::Supply::ElectroHydraulic, pt::Drive::Battery,
                              QStringLiteral("electro_hydraulic:battery"), error),
             qPrintable(error));
}

// Without a powertrain the panel explains and offers the machine type's default; adding it is
// one command, and undo returns the plan to the actuator level.
void TestPowertrainPanel::emptyStateAndDefault() {
    QVERIFY(doc_->plan().powertrain.isNull());
    QVERIFY(panel_->showsEmptyState());
    QVERIFY(panel_->title().contains(QStringLiteral("No powertrain")));
    QVERIFY(panel_->title().contains(QStringLiteral("Load sensing · Diesel engine")));
    QVERIFY(panel_->addDefaultButton()->isEnabled());
    QVERIFY(results().empty());

    panel_->addDefaultButton()->click();
    QCOMPARE(undoCount(), 1);
    QVERIFY(doc_->plan().powertrain == parse("{}")); // everything from the defaults
    QVERIFY(doc_->plan().compare.isNull());
    QVERIFY(!panel_->showsEmptyState());
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(results().size(), std::size_t(1));
    QCOMPARE(results()[0].config.id, std::string("default"));
    QCOMPARE(results()[0].config.supply, pt::Supply::LoadSensing);
    QCOMPARE(results()[0].config.engine.P_r_kW, 140.0); // material_handler_default.json
    QVERIFY(results()[0].figures.fuel_l > 0);
    QCOMPARE(panel_->variantList()->count(), 1);
    QVERIFY(panel_->title().contains(QStringLiteral("material_handler_default")));
    // The §3.1 channels of the first variant are in the profile.
    QVERIFY(doc_->computation()->profile.layout.find("fuel_l_h") >= 0);

    doc_->undoStack()->undo();
    QVERIFY(doc_->plan().powertrain.isNull());
    QVERIFY(panel_->showsEmptyState());
    QVERIFY(doc_->waitForComputation());
    QVERIFY(results().empty());
    doc_->undoStack()->redo();
    QVERIFY(!panel_->showsEmptyState());

    // Remove Powertrain: back to the actuator level, undoable too.
    panel_->removePowertrainButton()->click();
    QVERIFY(doc_->plan().powertrain.isNull() && doc_->plan().compare.isNull());
    QVERIFY(panel_->showsEmptyState());
    QCOMPARE(undoCount(), 2);
    doc_->undoStack()->undo();
    QVERIFY(doc_->plan().powertrain == parse("{}"));
}

void TestPowertrainPanel::parameterModel() {
    PowertrainParameterModel* model = panel_->model();
    QAbstractItemModelTester tester(model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model->rowCount(), 0); // nothing to edit without a powertrain
    panel_->addDefaultPowertrain();
    // Every parameter once, grouped as the table's groups, in the table's order.
    std::set<std::string> keys;
    std::vector<std::string> groups;
    for (const pt::PowertrainParam& p : pt::powertrainParams())
        if (std::find(groups.begin(), groups.end(), std::string(p.spec.group)) == groups.end())
            groups.emplace_back(p.spec.group);
    QCOMPARE(model->rowCount(), static_cast<int>(groups.size()));
    int rows = 0;
    for (int g = 0; g < model->rowCount(); ++g) {
        const QModelIndex group = model->index(g, 0);
        QCOMPARE(group.data().toString(), QString::fromStdString(groups[std::size_t(g)]));
        for (int r = 0; r < model->rowCount(group); ++r) {
            const pt::PowertrainParam* p = model->paramAt(model->index(r, 1, group));
            QVERIFY(p);
            QCOMPARE(std::string(p->spec.group), groups[std::size_t(g)]);
            QVERIFY(keys.insert(std::string(p->spec.key)).second);
            ++rows;
        }
    }
    QCOMPARE(rows, static_cast<int>(pt::powertrainParams().size()));
    // Units, ranges, help and the key in the tooltip; the values with their units.
    const QModelIndex dp = model->indexOfKey(QStringLiteral("ls.dp_bar"));
    QCOMPARE(dp.data().toString(), QStringLiteral("20 bar"));
    QCOMPARE(model->index(dp.row(), 0, dp.parent()).data().toString(), QStringLiteral("Margin"));
    const QString tip = dp.data(Qt::ToolTipRole).toString();
    for (const char* needle :
         {"Pump pressure above the highest load", "unit bar", "[0, 100]", "key ls.dp_bar", "Δp_LS"})
        QVERIFY2(tip.contains(QString::fromUtf8(needle)), qPrintable(tip));
    QCOMPARE(model->indexOfKey(QStringLiteral("engine.P_r_kW")).data().toString(),
             QStringLiteral("140 kW"));
    QCOMPARE(model->indexOfKey(QStringLiteral("supply")).data().toString(),
             QStringLiteral("Load sensing"));
    QCOMPARE(model->indexOfKey(QStringLiteral("supply")).data(Qt::EditRole).toString(),
             QStringLiteral("load_sensing"));
    // "auto" for the automatic sizes.
    const QModelIndex battery = model->indexOfKey(QStringLiteral("battery.E_nom_kWh"));
    QCOMPARE(battery.data().toString(), QStringLiteral("auto"));
    QCOMPARE(battery.data(Qt::EditRole).toDouble(), 0.0);
    QVERIFY(battery.data(Qt::ToolTipRole).toString().contains(QStringLiteral("0 = auto")));
    // Nothing is bold at the defaults.
    QVERIFY(!dp.data(Qt::FontRole).isValid());
    QVERIFY(model->flags(dp) & Qt::ItemIsEditable);
    QVERIFY(!(model->flags(model->index(dp.row(), 0, dp.parent())) & Qt::ItemIsEditable));
    // The tester follows a change of the structure (back to no powertrain and again).
    panel_->removePowertrain();
    QCOMPARE(model->rowCount(), 0);
    doc_->undoStack()->undo();
    QCOMPARE(model->rowCount(), static_cast<int>(groups.size()));
}

// A larger load-sensing margin burns more in the valves: more throttling loss and more fuel.
void TestPowertrainPanel::editRecomputesAndUndoes() {
    panel_->addDefaultPowertrain();
    QVERIFY(doc_->waitForComputation());
    const double fuel20 = results()[0].figures.fuel_l;
    const double throttling20 =
        results()[0].ledger.loss[static_cast<std::size_t>(pt::Loss::Throttling)];
    PowertrainParameterModel* model = panel_->model();
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("ls.dp_bar")), 40.0));
    QCOMPARE(undoCount(), 2);
    QVERIFY(doc_->plan().powertrain == parse(R"({"ls": {"dp_bar": 40}})"));
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(results()[0].config.ls.dp_bar, 40.0);
    const double fuel40 = results()[0].figures.fuel_l;
    const double throttling40 =
        results()[0].ledger.loss[static_cast<std::size_t>(pt::Loss::Throttling)];
    QVERIFY2(fuel40 > fuel20, qPrintable(QStringLiteral("%1 → %2").arg(fuel20).arg(fuel40)));
    QVERIFY(throttling40 > throttling20);
    QVERIFY(doc_->undoStack()->undoText().contains(QStringLiteral("Margin")));
    // §1.3 (b): throttling = Σ (p_max + Δp_LS − p_i)·Q_i over the moving actuators, linear in
    // Δp_LS with the same flows: 0 → 20 bar adds as much as 20 → 40 bar.
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("ls.dp_bar")), 0.0));
    QCOMPARE(undoCount(), 2); // merged with the edit before
    QVERIFY(doc_->waitForComputation());
    const double throttling0 =
        results()[0].ledger.loss[static_cast<std::size_t>(pt::Loss::Throttling)];
    QVERIFY(results()[0].figures.fuel_l < fuel20);
    QVERIFY2(std::abs((throttling40 - throttling20) - (throttling20 - throttling0)) <
                 1e-9 * throttling40,
             qPrintable(
                 QStringLiteral("%1 %2 %3").arg(throttling0).arg(throttling20).arg(throttling40)));
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("ls.dp_bar")), 40.0));
    // Bold where changed, and the header counts it.
    const QModelIndex dp = model->indexOfKey(QStringLiteral("ls.dp_bar"));
    QCOMPARE(dp.data().toString(), QStringLiteral("40 bar"));
    QVERIFY(dp.data(Qt::FontRole).value<QFont>().bold());
    QVERIFY(panel_->title().contains(QStringLiteral("1 parameter(s) changed")));

    doc_->undoStack()->undo();
    QVERIFY(doc_->plan().powertrain == parse("{}"));
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(results()[0].figures.fuel_l, fuel20);
    QVERIFY(!model->indexOfKey(QStringLiteral("ls.dp_bar")).data(Qt::FontRole).isValid());
    // An out-of-range value is refused (the spin box cannot give it either).
    const int before = undoCount();
    QVERIFY(!model->setData(model->indexOfKey(QStringLiteral("ls.dp_bar")), 150.0));
    QCOMPARE(undoCount(), before);
    QVERIFY(doc_->plan().powertrain == parse("{}"));
}

void TestPowertrainPanel::editsMerge() {
    panel_->addDefaultPowertrain();
    PowertrainParameterModel* model = panel_->model();
    const QModelIndex power = model->indexOfKey(QStringLiteral("engine.P_r_kW"));
    QVERIFY(model->setData(power, 150.0));
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("engine.P_r_kW")), 160.0));
    QCOMPARE(undoCount(), 2); // the default, one merged edit
    QVERIFY(doc_->plan().powertrain == parse(R"({"engine": {"P_r_kW": 160}})"));
    // Back to the default value: the key goes, and the merged edit leaves the stack.
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("engine.P_r_kW")), 140.0));
    QVERIFY(doc_->plan().powertrain == parse("{}"));
    QCOMPARE(undoCount(), 1);
    // Another parameter does not merge.
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("engine.P_r_kW")), 150.0));
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("aux_kW")), 5.0));
    QCOMPARE(undoCount(), 3);
    QVERIFY(doc_->plan().powertrain == parse(R"({"engine": {"P_r_kW": 150}, "aux_kW": 5})"));
}

void TestPowertrainPanel::choicesAndAuto() {
    panel_->addDefaultPowertrain();
    PowertrainParameterModel* model = panel_->model();
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("drive")), QStringLiteral("battery")));
    QVERIFY(!model->setData(model->indexOfKey(QStringLiteral("drive")), QStringLiteral("steam")));
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("battery.E_nom_kWh")), 300.0));
    QVERIFY(doc_->plan().powertrain ==
            parse(R"({"drive": "battery", "battery": {"E_nom_kWh": 300}})"));
    QCOMPARE(model->indexOfKey(QStringLiteral("drive")).data().toString(),
             QStringLiteral("Battery"));
    QVERIFY(doc_->waitForComputation());
    const pt::ShiftFigures& f = results()[0].figures;
    QVERIFY(std::isnan(f.fuel_l));       // no fuel for a battery machine
    QVERIFY(f.battery_chemical_kWh > 0); // but energy from the battery
    QCOMPARE(results()[0].config.battery.E_nom_kWh, 300.0);
    // 0 is "auto": the default, so the key goes again.
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("battery.E_nom_kWh")), 0.0));
    QVERIFY(doc_->plan().powertrain == parse(R"({"drive": "battery"})"));
    QCOMPARE(model->indexOfKey(QStringLiteral("battery.E_nom_kWh")).data().toString(),
             QStringLiteral("auto"));
    // The delegate: a spin box with the unit and "auto" at its minimum; a combo box with names.
    QTreeView* view = panel_->view();
    QStyleOptionViewItem option;
    const QModelIndex battery = model->indexOfKey(QStringLiteral("battery.E_nom_kWh"));
    std::unique_ptr<QWidget> editor(view->itemDelegate()->createEditor(view, option, battery));
    auto* spin = qobject_cast<QuantitySpinBox*>(editor.get());
    QVERIFY(spin);
    view->itemDelegate()->setEditorData(spin, battery);
    QCOMPARE(spin->suffix(), QStringLiteral(" kWh"));
    QVERIFY(spin->isUnset());
    QCOMPARE(spin->text(), QStringLiteral("auto"));
    const QModelIndex drive = model->indexOfKey(QStringLiteral("drive"));
    std::unique_ptr<QWidget> combo(view->itemDelegate()->createEditor(view, option, drive));
    auto* box = qobject_cast<QComboBox*>(combo.get());
    QVERIFY(box);
    QCOMPARE(box->count(), static_cast<int>(pt::allDrives().size()));
    view->itemDelegate()->setEditorData(box, drive);
    QCOMPARE(box->currentText(), QStringLiteral("Battery"));
    box->setCurrentIndex(box->findData(QStringLiteral("grid")));
    view->itemDelegate()->setModelData(box, model, drive);
    QVERIFY(doc_->plan().powertrain == parse(R"({"drive": "grid"})"));
}

// An electro-hydraulic supply needs a DC bus: the plan check says so, and so does the panel.
void TestPowertrainPanel::combinationErrorsAreShown() {
    panel_->addDefaultPowertrain();
    PowertrainParameterModel* model = panel_->model();
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("supply")),
                           QStringLiteral("electro_hydraulic")));
    QVERIFY(doc_->waitForComputation());
    QVERIFY(results().empty()); // computed at the actuators
    QVERIFY2(panel_->problems().contains(QStringLiteral("DC bus")), qPrintable(panel_->problems()));
    const QModelIndex supply = model->indexOfKey(QStringLiteral("supply"));
    QVERIFY(supply.data(Qt::BackgroundRole).isValid());
    QVERIFY(supply.data(Qt::ToolTipRole).toString().contains(QStringLiteral("DC bus")));
    doc_->undoStack()->undo();
    QVERIFY(doc_->waitForComputation());
    QVERIFY(panel_->problems().isEmpty());
}

// A plan file with a broken comparison: the panel says why, and Remove Powertrain still works.
void TestPowertrainPanel::powertrainWithErrors() {
    Plan plan = doc_->plan();
    plan.compare = parse(R"([{"id": "a"}, {"id": "a", "drive": "hvo"}])");
    doc_->reset(std::move(plan), {});
    QVERIFY(doc_->waitForComputation());
    QVERIFY(results().empty());
    QVERIFY(!panel_->showsEmptyState());
    QVERIFY2(panel_->problems().contains(QStringLiteral("used twice")),
             qPrintable(panel_->problems()));
    QVERIFY(panel_->title().contains(QStringLiteral("errors")));
    QCOMPARE(panel_->model()->rowCount(), 0);
    QVERIFY(!panel_->addButton()->isEnabled());
    QVERIFY(!panel_->duplicateButton()->isEnabled());
    QVERIFY(panel_->removePowertrainButton()->isEnabled());
    panel_->removePowertrainButton()->click();
    QVERIFY(doc_->plan().compare.isNull());
    QVERIFY(panel_->showsEmptyState());
    doc_->undoStack()->undo();
    QCOMPARE(doc_->plan().compare.toArray().size(), std::size_t(2));
}

void TestPowertrainPanel::variants() {
    panel_->addDefaultPowertrain();
    QString error;
    // Add: "compare" from the single variant and the new one; "powertrain" stays the layer.
    QVERIFY2(panel_->addVariant(pt::Supply::ElectroHydraulic, pt::Drive::Battery,
                                QStringLiteral("eh_battery"), error),
             qPrintable(error));
    QVERIFY(doc_->plan().powertrain == parse("{}"));
    QVERIFY(doc_->plan().compare ==
            parse(R"([{"id": "default"}, {"id": "eh_battery", "supply": "electro_hydraulic",
                      "drive": "battery"}])"));
    QCOMPARE(panel_->variantList()->count(), 2);
    QCOMPARE(panel_->currentVariant(), 1); // the new one is selected
    QVERIFY(panel_->removeButton()->isEnabled());
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(results().size(), std::size_t(2));
    QCOMPARE(results()[1].config.drive, pt::Drive::Battery);
    QVERIFY(results()[1].saving_carrier.has_value());
    const int afterAdd = undoCount();

    // Duplicate: a copy after it, with a name of its own.
    QVERIFY(panel_->duplicateVariant(1, error));
    QCOMPARE(undoCount(), afterAdd + 1);
    QVERIFY(doc_->plan().compare == parse(R"([{"id": "default"},
                      {"id": "eh_battery", "supply": "electro_hydraulic", "drive": "battery"},
                      {"id": "eh_battery_2", "supply": "electro_hydraulic", "drive": "battery"}])"));
    QCOMPARE(panel_->currentVariant(), 2);

    // Rename.
    QVERIFY(panel_->renameVariant(2, QStringLiteral("eh_copy"), error));
    QCOMPARE(doc_->plan().compare.toArray()[2].find("id")->toString(), std::string("eh_copy"));
    QCOMPARE(panel_->variantList()->item(2)->data(Qt::UserRole).toString(),
             QStringLiteral("eh_copy"));
    doc_->undoStack()->undo();
    QCOMPARE(doc_->plan().compare.toArray()[2].find("id")->toString(), std::string("eh_battery_2"));
    doc_->undoStack()->redo();

    // Remove the first: the next is the reference now.
    QVERIFY(panel_->removeVariant(0, error));
    QVERIFY(doc_->plan().compare ==
            parse(R"([{"id": "eh_battery", "supply": "electro_hydraulic", "drive": "battery"},
                      {"id": "eh_copy", "supply": "electro_hydraulic", "drive": "battery"}])"));
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(results()[0].config.id, std::string("eh_battery"));
    QCOMPARE(*results()[0].saving_carrier, 0.0);
    // Remove down to one: back to a single "powertrain" with that variant's keys and name.
    QVERIFY(panel_->removeVariant(1, error));
    QVERIFY(doc_->plan().compare.isNull());
    QVERIFY(doc_->plan().powertrain ==
            parse(R"({"id": "eh_battery", "supply": "electro_hydraulic", "drive": "battery"})"));
    QCOMPARE(doc_->plan().powertrain.toObject().front().first, std::string("id"));
    QVERIFY(!panel_->removeButton()->isEnabled());
    QVERIFY(!panel_->removeVariant(0, error)); // the only one: Remove Powertrain does that
    QVERIFY(error.contains(QStringLiteral("Remove Powertrain")));
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(results().size(), std::size_t(1));
    QCOMPARE(results()[0].config.id, std::string("eh_battery"));

    // Every step undoes, back to the single default.
    while (doc_->undoStack()->canUndo() && undoCount() > 1 && doc_->undoStack()->index() > 1)
        doc_->undoStack()->undo();
    QVERIFY(doc_->plan().powertrain == parse("{}"));
    QVERIFY(doc_->plan().compare.isNull());
    QCOMPARE(panel_->variantList()->count(), 1);
}

void TestPowertrainPanel::duplicateNameRefused() {
    panel_->addDefaultPowertrain();
    QString error;
    QVERIFY(
        panel_->addVariant(pt::Supply::LoadSensing, pt::Drive::Hvo, QStringLiteral("hvo"), error));
    const int before = undoCount();
    QVERIFY(!panel_->renameVariant(1, QStringLiteral("default"), error));
    QVERIFY2(error.contains(QStringLiteral("“default”")), qPrintable(error));
    QVERIFY(
        !panel_->addVariant(pt::Supply::LoadSensing, pt::Drive::Hvo, QStringLiteral("hvo"), error));
    QVERIFY(error.contains(QStringLiteral("already")));
    QVERIFY(!panel_->renameVariant(1, QString(), error));
    QVERIFY(!panel_->renameVariant(1, QStringLiteral(" hvo2"), error));
    QCOMPARE(undoCount(), before);
    // Its own name again is fine (nothing changes).
    QVERIFY(panel_->renameVariant(1, QStringLiteral("hvo"), error));
    QCOMPARE(undoCount(), before);
    // The single variant can take the name "default" back (its implicit id).
    PowertrainPanel single(doc_.get());
    doc_->undoStack()->undo(); // no "compare" any more
    QVERIFY(single.renameVariant(0, QStringLiteral("ls_diesel"), error));
    QVERIFY(doc_->plan().powertrain == parse(R"({"id": "ls_diesel"})"));
    QVERIFY(single.renameVariant(0, QStringLiteral("default"), error));
    QVERIFY(doc_->plan().powertrain == parse("{}"));
}

// In a comparison an edit goes into that variant's entry, over the shared "powertrain".
void TestPowertrainPanel::editInAComparison() {
    panel_->addDefaultPowertrain();
    PowertrainParameterModel* model = panel_->model();
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("aux_kW")), 4.0)); // shared
    QString error;
    QVERIFY(panel_->duplicateVariant(0, error));
    QVERIFY(doc_->plan().powertrain == parse(R"({"aux_kW": 4})"));
    panel_->setCurrentVariant(1);
    QCOMPARE(model->variant(), 1);
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("ls.dp_bar")), 30.0));
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("aux_kW")), 3.0)); // the preset's
    QVERIFY(doc_->plan().compare ==
            parse(R"([{"id": "default"}, {"id": "default_2", "ls": {"dp_bar": 30},
                      "aux_kW": 3}])"));
    QVERIFY(model->indexOfKey(QStringLiteral("ls.dp_bar")).data(Qt::FontRole).isValid());
    QVERIFY(!model->indexOfKey(QStringLiteral("aux_kW")).data(Qt::FontRole).isValid());
    panel_->setCurrentVariant(0);
    QCOMPARE(model->indexOfKey(QStringLiteral("ls.dp_bar")).data().toString(),
             QStringLiteral("20 bar"));
    QVERIFY(model->indexOfKey(QStringLiteral("aux_kW")).data(Qt::FontRole).isValid());
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(results()[0].config.aux_kW, 4.0);
    QCOMPARE(results()[1].config.aux_kW, 3.0);
    QCOMPARE(results()[1].config.ls.dp_bar, 30.0);
    // Removing the first folds the second into "powertrain": keys equal to the preset go.
    QVERIFY(panel_->removeVariant(0, error));
    QVERIFY(doc_->plan().powertrain == parse(R"({"id": "default_2", "ls": {"dp_bar": 30}})"));
}

void TestPowertrainPanel::savedInThePlanFile() {
    threeVariants(*panel_);
    PowertrainParameterModel* model = panel_->model();
    panel_->setCurrentVariant(2);
    QVERIFY(model->setData(model->indexOfKey(QStringLiteral("battery.chemistry")),
                           QStringLiteral("nmc")));
    const QString path = tmp_.filePath(QStringLiteral("powertrain.lpg.json"));
    std::string why;
    QVERIFY2(io::savePlanFile(path.toStdString(), doc_->plan(), why), why.c_str());
    io::LoadedPlan loaded = io::loadPlanFile(path.toStdString(), doc_->presets());
    QVERIFY(loaded.ok());
    QVERIFY(loaded.plan.powertrain == doc_->plan().powertrain);
    QVERIFY(loaded.plan.compare == doc_->plan().compare);
    QVERIFY(loaded.plan.compare == parse(R"([{"id": "load_sensing:diesel"},
                      {"id": "electro_hydraulic:diesel_electric", "supply": "electro_hydraulic",
                       "drive": "diesel_electric"},
                      {"id": "electro_hydraulic:battery", "supply": "electro_hydraulic",
                       "drive": "battery", "battery": {"chemistry": "nmc"}}])"));
    // Opened again, the panel shows the same variants.
    doc_->reset(std::move(loaded.plan), path);
    QCOMPARE(panel_->variantList()->count(), 3);
    QCOMPARE(panel_->variantList()->item(2)->data(Qt::UserRole).toString(),
             QStringLiteral("electro_hydraulic:battery"));
}

void TestPowertrainPanel::variantTableEqualsTheResults() {
    VariantTable table(doc_.get());
    VariantTableModel* model = table.model();
    QAbstractItemModelTester tester(model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model->rowCount(), 0);
    QVERIFY(table.caption().contains(QStringLiteral("No powertrain")));
    threeVariants(*panel_);
    QVERIFY(doc_->waitForComputation());
    QCOMPARE(model->rowCount(), 3);
    QVERIFY(table.caption().contains(QStringLiteral("3 variant(s)")));
    QVERIFY(table.caption().contains(QStringLiteral("8 h")));
    QVERIFY(table.caption().contains(QStringLiteral("“load_sensing:diesel”")));
    const auto& r = results();
    auto text = [model](int row, Column c) {
        return model->index(row, VariantTableModel::column(c)).data().toString();
    };
    auto fixed = [](double v, int decimals) { return QLocale().toString(v, 'f', decimals); };
    for (int row = 0; row < 3; ++row) {
        const pt::VariantResult& v = r[std::size_t(row)];
        const pt::ShiftFigures& f = v.figures;
        QCOMPARE(text(row, Column::Variant), QString::fromStdString(v.config.id));
        const std::pair<Column, double> expected[] = {
            {Column::FuelPerHour, f.fuel_l},
            {Column::Co2PerHour, f.co2_fossil_kg},
            {Column::BatteryPerHour, f.battery_chemical_kWh},
            {Column::GridPerHour, f.grid_kWh},
            {Column::H2PerHour, f.h2_kg},
            {Column::MeanPower, f.prime_mover_mean_kW},
            {Column::FuelPerShift, f.shift_fuel_l},
            {Column::BatteryBol, f.battery_kWh_bol},
            {Column::BatteryEol, f.battery_kWh_eol},
            {Column::BatteryMass, f.battery_mass_kg},
            {Column::BatteryVolume, f.battery_volume_l},
            {Column::PeakCRate, f.peak_c_rate},
            {Column::MinSoc, 100 * f.soc_min},
            {Column::H2PerShift, f.shift_h2_kg},
            {Column::H2TankMass, f.h2_tank_mass_kg},
            {Column::H2TankVolume, f.h2_tank_volume_l},
            {Column::SavingEnergy, 100 * v.saving_carrier.value_or(std::nan(""))},
            {Column::SavingFuel, 100 * v.saving_fuel.value_or(std::nan(""))},
        };
        for (const auto& [c, value] : expected) {
            const double shown = model->value(row, c);
            if (std::isnan(value)) {
                QVERIFY(std::isnan(shown));
                QCOMPARE(text(row, c), QStringLiteral("–"));
            } else {
                QCOMPARE(shown, value);
            }
        }
    }
    // What applies to which powertrain: fuel for the engines, the battery for the battery.
    QVERIFY(r[0].figures.fuel_l > 0 && r[1].figures.fuel_l > 0);
    QCOMPARE(text(2, Column::FuelPerHour), QStringLiteral("–"));
    QCOMPARE(text(0, Column::BatteryBol), QStringLiteral("–"));
    QCOMPARE(text(1, Column::BatteryBol), QStringLiteral("–"));
    QCOMPARE(text(2, Column::BatteryBol), fixed(r[2].figures.battery_kWh_bol, 1));
    QVERIFY(r[2].figures.battery_kWh_eol > r[2].figures.battery_kWh_bol); // 80 % SoH
    QCOMPARE(text(0, Column::FuelPerHour), fixed(r[0].figures.fuel_l, 2));
    QCOMPARE(text(0, Column::SavingEnergy), fixed(0, 1)); // the reference
    QCOMPARE(text(0, Column::Supply), QStringLiteral("Load sensing"));
    QCOMPARE(text(2, Column::Drive), QStringLiteral("Battery"));
    // The diesel-electric EH machine saves fuel against load sensing (no throttling).
    QVERIFY(r[1].saving_fuel.has_value());
    QCOMPARE(text(1, Column::SavingFuel), fixed(100 * *r[1].saving_fuel, 1));
    // Units in the headers.
    QCOMPARE(model->headerData(VariantTableModel::column(Column::FuelPerHour), Qt::Horizontal)
                 .toString(),
             QStringLiteral("Fuel\n[l/h]"));
    QCOMPARE(model->headerText(Column::H2TankVolume), QStringLiteral("H₂ tank volume [l]"));
    for (int c = VariantTableModel::column(Column::FuelPerHour);
         c < VariantTableModel::column(Column::Count); ++c)
        QVERIFY(model->headerText(static_cast<Column>(c)).contains(QLatin1Char('[')));
}

void TestPowertrainPanel::variantTableSorts() {
    VariantTable table(doc_.get());
    threeVariants(*panel_);
    QVERIFY(doc_->waitForComputation());
    QSortFilterProxyModel* proxy = table.proxy();
    auto ids = [proxy] {
        QStringList out;
        for (int r = 0; r < proxy->rowCount(); ++r)
            out << proxy->index(r, 0).data().toString();
        return out;
    };
    QCOMPARE(ids(), (QStringList{QStringLiteral("load_sensing:diesel"),
                                 QStringLiteral("electro_hydraulic:diesel_electric"),
                                 QStringLiteral("electro_hydraulic:battery")}));
    const auto& r = results();
    QVERIFY(r[1].figures.fuel_l < r[0].figures.fuel_l);
    // By fuel: the figures in order, the battery machine (no fuel) last either way.
    table.view()->sortByColumn(VariantTableModel::column(Column::FuelPerHour), Qt::AscendingOrder);
    QCOMPARE(ids(), (QStringList{QStringLiteral("electro_hydraulic:diesel_electric"),
                                 QStringLiteral("load_sensing:diesel"),
                                 QStringLiteral("electro_hydraulic:battery")}));
    table.view()->sortByColumn(VariantTableModel::column(Column::FuelPerHour), Qt::DescendingOrder);
    QCOMPARE(ids(), (QStringList{QStringLiteral("load_sensing:diesel"),
                                 QStringLiteral("electro_hydraulic:diesel_electric"),
                                 QStringLiteral("electro_hydraulic:battery")}));
    // By name.
    table.view()->sortByColumn(VariantTableModel::column(Column::Variant), Qt::AscendingOrder);
    QCOMPARE(ids(), (QStringList{QStringLiteral("electro_hydraulic:battery"),
                                 QStringLiteral("electro_hydraulic:diesel_electric"),
                                 QStringLiteral("load_sensing:diesel")}));
}

void TestPowertrainPanel::copyAsTabSeparatedRows() {
    VariantTable table(doc_.get());
    threeVariants(*panel_);
    QVERIFY(doc_->waitForComputation());
    const VariantTableModel* model = table.model();
    const int columns = model->columnCount();
    // Nothing selected: every row.
    QStringList lines = table.selectedRowsText().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 4);
    const QStringList header = lines[0].split(QLatin1Char('\t'));
    QCOMPARE(header.size(), columns);
    QCOMPARE(header[0], QStringLiteral("Variant"));
    QCOMPARE(header[VariantTableModel::column(Column::FuelPerHour)], QStringLiteral("Fuel [l/h]"));
    QCOMPARE(header[VariantTableModel::column(Column::MinSoc)],
             QStringLiteral("Min. state of charge [%]"));
    // Two rows selected: the header and those two, in the order shown.
    table.view()->selectRow(2);
    table.view()->selectionModel()->select(table.proxy()->index(0, 0),
                                           QItemSelectionModel::Select | QItemSelectionModel::Rows);
    table.copySelectedRows();
    const QString copied = QApplication::clipboard()->text();
    QCOMPARE(copied, table.selectedRowsText());
    lines = copied.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    const QStringList first = lines[1].split(QLatin1Char('\t'));
    const QStringList battery = lines[2].split(QLatin1Char('\t'));
    QCOMPARE(first.size(), columns);
    QCOMPARE(battery.size(), columns);
    QCOMPARE(first[0], QStringLiteral("load_sensing:diesel"));
    QCOMPARE(battery[0], QStringLiteral("electro_hydraulic:battery"));
    const auto& r = results();
    QCOMPARE(first[VariantTableModel::column(Column::FuelPerHour)],
             QLocale().toString(r[0].figures.fuel_l, 'f', 2));
    // A figure that does not apply is an empty cell, not "–".
    QCOMPARE(battery[VariantTableModel::column(Column::FuelPerHour)], QString());
    QCOMPARE(battery[VariantTableModel::column(Column::BatteryBol)],
             QLocale().toString(r[2].figures.battery_kWh_bol, 'f', 1));
    QCOMPARE(first[VariantTableModel::column(Column::Supply)], QStringLiteral("Load sensing"));
    // Ctrl+C on the table is the copy action.
    QCOMPARE(table.copyAction()->shortcut(), QKeySequence(QKeySequence::Copy));
    QVERIFY(table.view()->actions().contains(table.copyAction()));
}

void TestPowertrainPanel::german() {
    QVERIFY(installTranslations(QStringLiteral("de")));
    struct English { // also when a check below fails
        ~English() { installTranslations(QStringLiteral("en")); }
    } english;
    {
        PlanDocument doc(test::presets());
        QVERIFY(test::loadExample(doc, "material_handler_cycle"));
        PowertrainPanel panel(&doc);
        VariantTable table(&doc);
        QCOMPARE(panel.addDefaultButton()->text(),
                 QStringLiteral("Standard-Antriebsstrang hinzufügen"));
        QVERIFY2(panel.title().contains(QStringLiteral("Load-Sensing · Dieselmotor")),
                 qPrintable(panel.title()));
        panel.addDefaultPowertrain();
        QVERIFY(doc.waitForComputation());
        PowertrainParameterModel* model = panel.model();
        QStringList labels;
        for (int g = 0; g < model->rowCount(); ++g) {
            const QModelIndex group = model->index(g, 0);
            labels << group.data().toString();
            for (int r = 0; r < model->rowCount(group); ++r)
                labels << model->index(r, 0, group).data().toString();
        }
        const QString all = labels.join(QLatin1Char('|'));
        for (const char* word : {"Motor", "Pumpe", "Load-Sensing", "Nennleistung", "Batterie",
                                 "Brennstoffzelle", "Schicht"})
            QVERIFY2(all.contains(QString::fromUtf8(word)), qPrintable(all));
        const QModelIndex aux = model->indexOfKey(QStringLiteral("aux_kW"));
        QCOMPARE(aux.data().toString(), QStringLiteral("3 kW"));
        QCOMPARE(model->indexOfKey(QStringLiteral("shift.work_share")).data().toString(),
                 QStringLiteral("1"));
        QCOMPARE(model->indexOfKey(QStringLiteral("battery.E_nom_kWh")).data().toString(),
                 QStringLiteral("auto"));
        QVERIFY(model->indexOfKey(QStringLiteral("ls.dp_bar"))
                    .data(Qt::ToolTipRole)
                    .toString()
                    .contains(QStringLiteral("Einheit bar")));
        QCOMPARE(table.model()->headerText(VariantTableModel::Column::FuelPerHour),
                 QStringLiteral("Kraftstoff [l/h]"));
        QCOMPARE(table.model()->headerText(VariantTableModel::Column::BatteryMass),
                 QStringLiteral("Batteriemasse [kg]"));
        QCOMPARE(table.model()->headerText(VariantTableModel::Column::PeakCRate),
                 QStringLiteral("Spitzen-C-Rate [C]"));
        QCOMPARE(panel.addButton()->text(), QStringLiteral("Hinzufügen…"));
        QCOMPARE(model->indexOfKey(QStringLiteral("supply")).data().toString(),
                 QStringLiteral("Load-Sensing"));
        // Decimal comma in the table.
        const QString fuel =
            table.model()
                ->index(0, VariantTableModel::column(VariantTableModel::Column::FuelPerHour))
                .data()
                .toString();
        QVERIFY2(fuel.contains(QLatin1Char(',')), qPrintable(fuel));
    }
}

void TestPowertrainPanel::mainWindow() {
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadFile(test::examplePath("material_handler_cycle"), error), qPrintable(error));
    QVERIFY(w.powertrainPanel() && w.variantTable());
    QCOMPARE(w.powertrainDock()->widget(), w.powertrainPanel());
    QCOMPARE(w.variantDock()->widget(), w.variantTable());
    QVERIFY(w.tabifiedDockWidgets(w.taskSelectorDock()).contains(w.powertrainDock()));
    QVERIFY(w.tabifiedDockWidgets(w.checkDock()).contains(w.variantDock()));
    auto* action = w.findChild<QAction*>(QStringLiteral("PowertrainAction"));
    QVERIFY(action);
    QCOMPARE(action->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_W));
    // No other action of the window has that shortcut.
    int same = 0;
    for (const QAction* a : w.findChildren<QAction*>())
        same += a->shortcut() == action->shortcut();
    QCOMPARE(same, 1);
    // The panel edits the window's document.
    w.powertrainPanel()->addDefaultPowertrain();
    QVERIFY(!w.document()->plan().powertrain.isNull());
    QVERIFY(w.isWindowModified() || !w.document()->undoStack()->isClean());
}

// At 1024 px the powertrain shares the lower left tabs with the pose view and the task
// parameters; the variant table is a tab of the bottom area.
void TestPowertrainPanel::narrowWindow() {
    preferences::mainWindowState.clear();
    preferences::mainWindowGeometry.clear();
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadFile(test::examplePath("material_handler_cycle"), error), qPrintable(error));
    w.resize(1024, 640);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QTest::qWait(50);
    QVERIFY(w.tabifiedDockWidgets(w.poseDock()).contains(w.powertrainDock()));
    QVERIFY(w.tabifiedDockWidgets(w.checkDock()).contains(w.variantDock()));
    QCOMPARE(w.size(), QSize(1024, 640)); // the docks do not make the window taller
    QVERIFY(!test::toolBarOverflows(w.chartPanel()));
    w.findChild<QAction*>(QStringLiteral("PowertrainAction"))->trigger();
    QTest::qWait(20);
    QVERIFY(w.powertrainPanel()->isVisible());
    QVERIFY(w.variantTable()->isVisible());
    QVERIFY(w.powertrainPanel()->addDefaultButton()->isVisible());
    threeVariants(*w.powertrainPanel());
    QVERIFY(w.document()->waitForComputation());
    w.powertrainPanel()->setCurrentVariant(1);
    QTest::qWait(20);
    QCOMPARE(w.size(), QSize(1024, 640));
    QVERIFY(w.grab().toImage().save(screenshotDir() + QStringLiteral("/powertrain-small.png")));
}

void TestPowertrainPanel::screenshots() {
    preferences::mainWindowState.clear();
    preferences::mainWindowGeometry.clear();
    MainWindow w(test::presets());
    QString error;
    QVERIFY2(w.loadFile(test::examplePath("material_handler_cycle"), error), qPrintable(error));
    w.resize(1400, 850);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    threeVariants(*w.powertrainPanel());
    QVERIFY(w.document()->waitForComputation());
    QCOMPARE(w.document()->computation()->powertrain.size(), std::size_t(3));
    w.findChild<QAction*>(QStringLiteral("PowertrainAction"))->trigger();
    w.powertrainPanel()->setCurrentVariant(2);
    w.planEditor()->selectRows({3});
    QTest::qWait(100);
    const QImage image = w.grab().toImage();
    QVERIFY(image.save(screenshotDir() + QStringLiteral("/powertrain-panel.png")));
    // The whole table: every column at its width.
    VariantTable table(w.document());
    table.resize(900, 200);
    table.show();
    QVERIFY(QTest::qWaitForWindowExposed(&table));
    QTableView* view = table.view();
    const int width = view->horizontalHeader()->length() + 2 * view->frameWidth() + 4;
    table.resize(width, view->horizontalHeader()->height() + 4 * view->rowHeight(0) +
                            table.view()->y() + 2 * view->frameWidth());
    QTest::qWait(50);
    QVERIFY(!view->horizontalScrollBar()->isVisible());
    QVERIFY(table.grab().toImage().save(screenshotDir() + QStringLiteral("/variant-table.png")));
}

QTEST_MAIN(TestPowertrainPanel)
#include "test_powertrainpanel.moc"
