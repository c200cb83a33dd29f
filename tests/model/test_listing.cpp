// The paper's listings (model.md §1: Python literal syntax, imported as they are printed) and
// the plan file format: import → task list, plan → JSON → plan, and canonical example files.
// The example tests run on every resources/examples/*.lpg.json (a new example needs no entry
// here), and the build tree's data directory holds exactly those examples.

#include "modeltest.h"

#include "core/messages.h"
#include "io/files.h"
#include "io/library.h"
#include "plan/listingimport.h"
#include "plan/planjson.h"
#include "plan/planvalidator.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <QtTest>

#include <cmath>

using namespace lpg;
using lpgtest::allTexts;
using lpgtest::presets;

namespace {

std::string resource(const QString& relative) {
    return std::string(LPG_SOURCE_DIR "/resources/") + relative.toStdString();
}

QString describe(const TaskValue& v) {
    if (const double* d = std::get_if<double>(&v))
        return QString::number(*d, 'g', 17);
    if (const std::string* s = std::get_if<std::string>(&v))
        return QStringLiteral("\"%1\"").arg(QString::fromStdString(*s));
    return std::get<bool>(v) ? QStringLiteral("true") : QStringLiteral("false");
}

//! Field-by-field comparison; returns "" or the first difference.
QString taskDifference(const Task& a, const Task& b) {
    auto opt = [](const std::optional<double>& x) {
        return x ? QString::number(*x, 'g', 17) : QStringLiteral("-");
    };
    if (a.name != b.name)
        return QStringLiteral("task: %1 vs %2")
            .arg(QString::fromStdString(a.name), QString::fromStdString(b.name));
    if (a.repeats != b.repeats)
        return QStringLiteral("task_repeats: %1 vs %2").arg(a.repeats).arg(b.repeats);
    if (a.start != b.start)
        return QStringLiteral("time_ini mode: %1 vs %2").arg(int(a.start)).arg(int(b.start));
    if (a.start == StartMode::Absolute && a.time_ini_s != b.time_ini_s)
        return QStringLiteral("time_ini: %1 vs %2").arg(a.time_ini_s).arg(b.time_ini_s);
    const std::pair<const char*, std::pair<std::optional<double>, std::optional<double>>>
        numbers[] = {{"duration", {a.duration_s, b.duration_s}},
                     {"value_ini", {a.value_ini, b.value_ini}},
                     {"value_fin", {a.value_fin, b.value_fin}},
                     {"velocity_max", {a.velocity_max, b.velocity_max}},
                     {"ramp %", {a.ramp, b.ramp}},
                     {"load", {a.load_kg, b.load_kg}}};
    for (const auto& [key, pair] : numbers)
        if (pair.first != pair.second)
            return QStringLiteral("%1: %2 vs %3")
                .arg(QLatin1String(key), opt(pair.first), opt(pair.second));
    if (a.extra.size() != b.extra.size())
        return QStringLiteral("%1 vs %2 extra params").arg(a.extra.size()).arg(b.extra.size());
    for (std::size_t i = 0; i < a.extra.size(); ++i)
        if (a.extra[i].key != b.extra[i].key || a.extra[i].value != b.extra[i].value)
            return QStringLiteral("extra %1: %2 = %3 vs %4 = %5")
                .arg(i)
                .arg(QString::fromStdString(a.extra[i].key), describe(a.extra[i].value),
                     QString::fromStdString(b.extra[i].key), describe(b.extra[i].value));
    return {};
}

QString planDifference(const Plan& a, const Plan& b) {
    if (a.name != b.name)
        return QStringLiteral("name");
    if (!a.machine.machine || !b.machine.machine)
        return QStringLiteral("machine missing");
    if (a.machine.preset != b.machine.preset || a.machine.scale_to_mass != b.machine.scale_to_mass)
        return QStringLiteral("machine preset or scale");
    if (!(machineRefToJson(a.machine) == machineRefToJson(b.machine)))
        return QStringLiteral("machine: %1 vs %2")
            .arg(QString::fromStdString(json::writeCompact(machineRefToJson(a.machine))),
                 QString::fromStdString(json::writeCompact(machineRefToJson(b.machine))));
    if (!(machineToJson(*a.machine.machine) == machineToJson(*b.machine.machine)))
        return QStringLiteral("machine parameters");
    if (a.sample_interval_s != b.sample_interval_s || a.default_ramp != b.default_ramp ||
        a.cycle_repeats != b.cycle_repeats || a.dynamics != b.dynamics)
        return QStringLiteral("plan settings");
    if (a.initial_pose.size() != b.initial_pose.size())
        return QStringLiteral("initial_pose size");
    for (std::size_t i = 0; i < a.initial_pose.size(); ++i)
        if (a.initial_pose[i].dof != b.initial_pose[i].dof ||
            a.initial_pose[i].value != b.initial_pose[i].value)
            return QStringLiteral("initial_pose %1").arg(i);
    if (a.tasks.size() != b.tasks.size())
        return QStringLiteral("%1 vs %2 tasks").arg(a.tasks.size()).arg(b.tasks.size());
    for (std::size_t i = 0; i < a.tasks.size(); ++i)
        if (const QString d = taskDifference(a.tasks[i], b.tasks[i]); !d.isEmpty())
            return QStringLiteral("task %1: ").arg(i + 1) + d;
    return {};
}

Plan roundTrip(const Plan& plan, Messages& messages) {
    const std::string text = json::write(planToJson(plan));
    const json::ParseResult r = json::parse(text);
    if (!r) {
        messages.add({Severity::Error, r.error->toString(), -1, "", std::nullopt, "test"});
        return {};
    }
    return planFromJson(r.value, presets(), messages);
}

} // namespace

class TestListing : public QObject {
    Q_OBJECT

private slots:
    void importEqualsExample_data();
    void importEqualsExample();
    void listingValuesAsPrinted();
    void planRoundTrip();
    void examplesRoundTrip_data();
    void examplesRoundTrip();
    void examplesAreCanonical_data();
    void examplesAreCanonical();
    void defaultExampleIsBundled();
    void examplesAreInstalled();
};

void TestListing::importEqualsExample_data() {
    QTest::addColumn<QString>("listing");
    QTest::addColumn<QString>("preset");
    QTest::addColumn<QString>("example");
    QTest::addColumn<int>("tasks");
    QTest::newRow("Listing 2") << "listings/paper_listing2.txt"
                               << "material_handler_35t"
                               << "examples/material_handler_listing2.lpg.json" << 9;
    QTest::newRow("Listing 3") << "listings/paper_listing3.txt"
                               << "forest_forwarder_crane"
                               << "examples/forest_forwarder_listing3.lpg.json" << 7;
}

void TestListing::importEqualsExample() {
    QFETCH(QString, listing);
    QFETCH(QString, preset);
    QFETCH(QString, example);
    QFETCH(int, tasks);
    const io::LoadedPlan imported =
        io::importListingFile(resource(listing), preset.toStdString(), presets());
    QVERIFY2(imported.ok(), qPrintable(allTexts(imported.messages)));
    QVERIFY2(imported.messages.empty(), qPrintable(allTexts(imported.messages)));
    const io::LoadedPlan file = io::loadPlanFile(resource(example), presets());
    QVERIFY2(file.ok(), qPrintable(allTexts(file.messages)));
    QCOMPARE(int(imported.plan.tasks.size()), tasks);
    QCOMPARE(int(file.plan.tasks.size()), tasks);
    for (std::size_t i = 0; i < imported.plan.tasks.size(); ++i) {
        const QString d = taskDifference(imported.plan.tasks[i], file.plan.tasks[i]);
        QVERIFY2(d.isEmpty(), qPrintable(QStringLiteral("task %1: ").arg(i + 1) + d));
    }
    QCOMPARE(imported.plan.machine.preset, preset.toStdString());
    QCOMPARE(imported.plan.machine.machine->id, preset.toStdString());
    // Named after the file.
    QCOMPARE(imported.plan.name, QFileInfo(listing).completeBaseName().toStdString());
    // An imported plan survives saving and loading.
    Messages m;
    const Plan again = roundTrip(imported.plan, m);
    QVERIFY2(!m.hasErrors(), qPrintable(allTexts(m)));
    QVERIFY2(planDifference(imported.plan, again).isEmpty(),
             qPrintable(planDifference(imported.plan, again)));
}

// Values read off the printed listings (resources/listings/*.txt), independently of the
// example files.
void TestListing::listingValuesAsPrinted() {
    const io::LoadedPlan l2 = io::importListingFile(
        resource(QStringLiteral("listings/paper_listing2.txt")), "material_handler_35t", presets());
    QVERIFY(l2.ok());
    const Task& rotate =
        l2.plan.tasks[3]; // {'task':'rotate', 'time_ini':'append', 'duration':5, 0 → 50, v 6, 'ramp
                          // %':0.45, load 2000, ang_arm 90, ang_boom 60}
    QCOMPARE(rotate.name, std::string("rotate"));
    QCOMPARE(rotate.start, StartMode::Append);
    QCOMPARE(rotate.repeats, 1);
    QCOMPARE(*rotate.duration_s, 5.0);
    QCOMPARE(*rotate.value_ini, 0.0);
    QCOMPARE(*rotate.value_fin, 50.0);
    QCOMPARE(*rotate.velocity_max, 6.0);
    QCOMPARE(*rotate.ramp, 0.45);
    QCOMPARE(*rotate.load_kg, 2000.0);
    QCOMPARE(rotate.extra.size(), std::size_t(2));
    QCOMPARE(rotate.extra[0].key, std::string("ang_arm"));
    QCOMPARE(std::get<double>(rotate.extra[0].value), 90.0);
    QCOMPARE(rotate.extra[1].key, std::string("ang_boom"));
    QCOMPARE(std::get<double>(rotate.extra[1].value), 60.0);
    const Task& first = l2.plan.tasks[0]; // 'time_ini':0 … 'value_ini': 70, 'value_fin':45, 'load':
                                          // 0, 'velocity_max': 8
    QCOMPARE(first.start, StartMode::Absolute);
    QCOMPARE(first.time_ini_s, 0.0);
    QCOMPARE(*first.value_ini, 70.0);
    QCOMPARE(*first.load_kg, 0.0);
    QCOMPARE(*first.velocity_max, 8.0);
    QVERIFY(!first.ramp);
    const Task& armLower = l2.plan.tasks[7]; // arm_lower_mh 105 → 60, v 7, boom_fin_ang 15, no load
    QCOMPARE(armLower.name, std::string("arm_lower_mh"));
    QVERIFY(!armLower.load_kg);
    QCOMPARE(std::get<double>(armLower.extra.at(0).value), 15.0);

    const io::LoadedPlan l3 =
        io::importListingFile(resource(QStringLiteral("listings/paper_listing3.txt")),
                              "forest_forwarder_crane", presets());
    QVERIFY(l3.ok());
    const Task& wait = l3.plan.tasks[1]; // {'task': 'wait', 'task_repeats': 1, 'params':
                                         // {'time_ini': 'append', 'duration': 3}}
    QCOMPARE(wait.name, std::string("wait"));
    QCOMPARE(*wait.duration_s, 3.0);
    QVERIFY(!wait.value_ini && !wait.velocity_max && wait.extra.empty());
    const Task& boomDown = l3.plan.tasks[0]; // … "arm_fin_ang" : 120 (double quotes in the listing)
    QCOMPARE(boomDown.extra.at(0).key, std::string("arm_fin_ang"));
    QCOMPARE(std::get<double>(boomDown.extra.at(0).value), 120.0);
    QCOMPARE(*l3.plan.tasks[4].ramp, 0.4);
}

// planToJson → json::write → parse → planFromJson gives the same plan, for every field.
void TestListing::planRoundTrip() {
    json::Value machineRef =
        json::parse(R"({"preset": "material_handler_35t", "scale_to_mass": 25000,
        "overrides": {"m_grapple": 2200, "boom_cylinder": {"bore_mm": 160}}})")
            .value;
    Messages m;
    Plan plan;
    plan.name = "Round \"trip\" \\ test\twith ünïcödé\n2nd line";
    plan.machine = resolveMachine(machineRef, presets(), m);
    QVERIFY2(!m.hasErrors() && plan.machine.machine, qPrintable(allTexts(m)));
    plan.sample_interval_s = 0.1 + 0.2; // 0.30000000000000004: needs all 17 digits
    plan.default_ramp = 1.0 / 3;
    plan.cycle_repeats = 4;
    plan.dynamics = Dynamics::RigidBody;
    plan.initial_pose = {{"swing", -12.5}, {"boom", 70}, {"travel", 1e-7}};
    Task a;
    a.name = "boom_lower";
    a.start = StartMode::Absolute;
    a.time_ini_s = 2.0 / 3;
    a.duration_s = 3;
    a.value_ini = 70;
    a.value_fin = 45.123456789012345;
    a.velocity_max = 15;
    a.load_kg = 0;
    a.extra = {{"boom_fin_ang", 45.0}};
    Task b;
    b.name = "drive";
    b.repeats = 3;
    b.start = StartMode::Simultaneous;
    b.duration_s = 12;
    b.velocity_max = 1.5;
    b.ramp = 0.2;
    b.extra = {{"surface", std::string("gravel")}, {"grade_percent", -4.5}, {"flag", true}};
    Task c;
    c.name = "wait";
    c.duration_s = 1e-3;
    c.load_kg = 123456789.125;
    plan.tasks = {a, b, c};

    Messages read;
    const Plan again = roundTrip(plan, read);
    QVERIFY2(read.empty(), qPrintable(allTexts(read)));
    QVERIFY2(planDifference(plan, again).isEmpty(), qPrintable(planDifference(plan, again)));
    QCOMPARE(again.machine.machine->operatingMass(), 25000.0);
    // The writer is a fixed point.
    QCOMPARE(io::planText(again), io::planText(plan));
}

void TestListing::examplesRoundTrip_data() {
    lpgtest::addExampleRows();
}

void TestListing::examplesRoundTrip() {
    QFETCH(QString, example);
    const io::LoadedPlan l =
        io::loadPlanFile(lpgtest::examplePath(example.toStdString()), presets());
    QVERIFY2(l.ok(), qPrintable(allTexts(l.messages)));
    Messages m;
    const Plan again = roundTrip(l.plan, m);
    QVERIFY2(m.empty(), qPrintable(allTexts(m)));
    QVERIFY2(planDifference(l.plan, again).isEmpty(), qPrintable(planDifference(l.plan, again)));
}

void TestListing::examplesAreCanonical_data() {
    examplesRoundTrip_data();
}

// Every example file is in canonical form (what lpg-cli format writes): load → planText gives
// the file byte for byte; and it passes the plan checks without errors.
void TestListing::examplesAreCanonical() {
    QFETCH(QString, example);
    const std::string path = lpgtest::examplePath(example.toStdString());
    std::string error;
    const auto bytes = io::readFile(path, error);
    QVERIFY2(bytes, error.c_str());
    const io::LoadedPlan l = io::loadPlanFile(path, presets());
    QVERIFY2(l.ok(), qPrintable(allTexts(l.messages)));
    QCOMPARE(QString::fromStdString(io::planText(l.plan)), QString::fromStdString(*bytes));
    const Messages checks = validatePlan(l.plan);
    QVERIFY2(!checks.hasErrors(), qPrintable(allTexts(checks)));
}

// The data directory of the build tree (what resources/CMakeLists.txt copies and installs)
// holds every bundled example and no other.
void TestListing::examplesAreInstalled() {
    QStringList installed;
    for (const std::string& p : io::examplePlanPaths())
        installed << QFileInfo(QString::fromStdString(p)).fileName().chopped(9);
    QStringList bundled = lpgtest::exampleIds();
    installed.sort();
    bundled.sort();
    QCOMPARE(installed, bundled);
}

// The plan the desktop application opens when started without one (and the help texts name) is
// a bundled example: the material handler's cycle, 9 tasks on the 35 t preset.
void TestListing::defaultExampleIsBundled() {
    const std::string id = io::defaultExampleId();
    QCOMPARE(id, std::string("material_handler_cycle"));
    const std::string path = io::examplePlanPath(id);
    QVERIFY2(!path.empty(), "the default example is not in the data directory's examples/");
    const io::LoadedPlan l = io::loadPlanFile(path, presets());
    QVERIFY2(l.ok(), qPrintable(allTexts(l.messages)));
    QCOMPARE(l.plan.machine.preset, std::string("material_handler_35t"));
    QCOMPARE(l.plan.tasks.size(), std::size_t(9));
}

QTEST_APPLESS_MAIN(TestListing)
#include "test_listing.moc"
