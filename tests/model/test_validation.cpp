// Plan validation (model.md §1, §3): every bad input gives an exact message naming the task
// (1-based index and name) and the field, and all problems are reported at once.
//
// The path is the one lpg-cli takes: io::parsePlanText (syntax and structure), then compute()
// (validatePlan, the --dt/--repeat overrides, the scheduler's overlap check). The expected
// messages are written from the spec's wording and the numbers in each plan; listing imports
// go through importListing.

#include "modeltest.h"

#include "core/messages.h"
#include "io/library.h"
#include "plan/listingimport.h"
#include "plan/planvalidator.h"
#include "profile/compute.h"

#include <QtTest>

using namespace lpg;
using lpgtest::presets;

namespace {

//! "error: …" / "warning: …" for every error and warning (adjustments and infos are not
//! problems).
QStringList problems(const Messages& m) {
    QStringList out;
    for (const Message& msg : m.items()) {
        if (msg.severity == Severity::Error)
            out << QStringLiteral("error: ") + QString::fromStdString(msg.text);
        else if (msg.severity == Severity::Warning)
            out << QStringLiteral("warning: ") + QString::fromStdString(msg.text);
    }
    return out;
}

//! Loads plan text and, if it loads, computes it, as lpg-cli does.
Messages check(const QString& text, const ComputeOptions& options = {}) {
    io::LoadedPlan l = io::parsePlanText(text.toStdString(), "plan.lpg.json", presets());
    if (!l.ok())
        return l.messages;
    Messages m = l.messages;
    ComputeOptions o = options;
    o.keep_profile = false;
    m.append(compute(l.plan, o).messages);
    return m;
}

// Valid tasks of the paper's Table 1 (material handler); each on its own line.
const QString T1 = QStringLiteral(
    R"({"task": "boom_lower", "params": {"time_ini": 0, "duration": 3, "value_ini": 70, "value_fin": 45, "velocity_max": 15}})");
const QString T2 = QStringLiteral(
    R"({"task": "arm_lift_mh", "params": {"duration": 3, "value_ini": 60, "value_fin": 90, "velocity_max": 20}})");
const QString T3 = QStringLiteral(
    R"({"task": "boom_lift", "params": {"duration": 3, "value_ini": 45, "value_fin": 60, "velocity_max": 7.5}})");

//! A material handler plan; `extra` holds top-level members, each followed by ",".
QString plan(const QString& tasks, const QString& extra = {},
             const QString& machine = QStringLiteral(R"({"preset": "material_handler_35t"})")) {
    return QStringLiteral(R"({"format": "lpg-plan", "version": 1, "name": "t", "machine": )") +
           machine + QStringLiteral(", ") + extra + QStringLiteral("\n\"task_list\": [\n") + tasks +
           QStringLiteral("\n]}\n");
}

QString boomLower(const QString& params) {
    return QStringLiteral(R"({"task": "boom_lower", "params": {)") + params + QStringLiteral("}}");
}

} // namespace

class TestValidation : public QObject {
    Q_OBJECT

private slots:
    void validPlansHaveNoProblems();
    void badPlans_data();
    void badPlans();
    void badListings_data();
    void badListings();
    void everyProblemAtOnce();
    void everyStructuralProblemAtOnce();
    void fieldsOfMessages();
};

void TestValidation::validPlansHaveNoProblems() {
    QCOMPARE(problems(check(plan(T1 + ",\n" + T2 + ",\n" + T3))), QStringList());
    // Δt at both ends of 1e-4 … 1 s and "ramp %" 0.5 are allowed.
    QCOMPARE(problems(check(plan(T1, R"("sample_interval_s": 1,)"))), QStringList());
    QCOMPARE(problems(check(plan(T1, R"("sample_interval_s": 0.0001,)"))), QStringList());
    ComputeOptions o;
    o.schedule.sample_interval_s = 1.0;
    QCOMPARE(problems(check(plan(T1), o)), QStringList());
    QCOMPARE(
        problems(check(plan(QStringLiteral(
            R"({"task": "rotate", "params": {"duration": 5, "value_ini": 0, "value_fin": 50, "velocity_max": 18, "ramp %": 0.5}})")))),
        QStringList());
}

void TestValidation::badPlans_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<double>("dtOverride"); // ComputeOptions (lpg-cli --dt); < 0: none
    QTest::addColumn<QStringList>("expected");

    // Syntax: the reader names the line and column (1-based, in characters).
    const QString head = QStringLiteral("{\"format\": \"lpg-plan\", \"version\": 1,\n"
                                        " \"machine\": {\"preset\": \"material_handler_35t\"},\n"
                                        " \"task_list\": [\n");
    // Line 4 of the texts below is `  {"task": "wait", "params": {"duration": ` + …:
    // the "{" of params is column 30, the value starts in column 43.
    const QString line4 = QStringLiteral(R"(  {"task": "wait", "params": {"duration": )");
    QTest::newRow("malformed: missing comma")
        << QStringLiteral("{\"format\": \"lpg-plan\", \"version\": 1,\n"
                          " \"machine\": {\"preset\": \"material_handler_35t\"}\n"
                          " \"task_list\": []}\n")
        << -1.0
        << QStringList{
               R"(error: plan.lpg.json: line 3, column 2: expected ',' or '}' after the value of "machine", found '"task_list": []}')"};
    QTest::newRow("truncated in a value")
        << head + line4 << -1.0
        << QStringList{"error: plan.lpg.json: line 4, column 43: unexpected end of "
                       "file: a value is missing"};
    QTest::newRow("truncated after a value")
        << head + line4 + "3" << -1.0
        << QStringList{"error: plan.lpg.json: line 4, column 30: unexpected end of "
                       "file: the object opened here is not closed with '}'"};
    QTest::newRow("NaN")
        << head + line4 + "NaN}}]}" << -1.0
        << QStringList{"error: plan.lpg.json: line 4, column 43: 'NaN' is not a valid JSON number; "
                       "values must be finite"};
    QTest::newRow("Infinity")
        << head + line4 + "Infinity}}]}" << -1.0
        << QStringList{"error: plan.lpg.json: line 4, column 43: 'Infinity' is not a valid JSON "
                       "number; values must be finite"};
    QTest::newRow("1e400")
        << head + line4 + "1e400}}]}" << -1.0
        << QStringList{"error: plan.lpg.json: line 4, column 43: number 1e400 is out of range "
                       "(values must be finite)"};
    QTest::newRow("-1e400")
        << head + line4 + "-1e400}}]}" << -1.0
        << QStringList{"error: plan.lpg.json: line 4, column 43: number -1e400 is out of range "
                       "(values must be finite)"};

    // Wrong types.
    QTest::newRow("duration is a string")
        << plan(R"({"task": "wait", "params": {"duration": "3"}})") << -1.0
        << QStringList{R"(error: task 1 (wait): "duration" must be a number, got "3")"};
    QTest::newRow("task_repeats is a string")
        << plan(R"({"task": "wait", "task_repeats": "2", "params": {"duration": 3}})") << -1.0
        << QStringList{R"(error: task 1 (wait): "task_repeats" must be a whole number, got "2")"};
    QTest::newRow("task name is a number")
        << plan(R"({"task": 7, "params": {"duration": 3}})") << -1.0
        << QStringList{R"(error: task 1 (?): "task" must be a string, got 7)"};
    QTest::newRow("params is a list")
        << plan(R"({"task": "wait", "params": [3]})") << -1.0
        << QStringList{R"(error: task 1 (wait): "params" must be an object, got a list)"};
    QTest::newRow("params missing") << plan(R"({"task": "wait"})") << -1.0
                                    << QStringList{R"(error: task 1 (wait): "params" is missing)"};
    QTest::newRow("time_ini is an unknown word")
        << plan(R"({"task": "wait", "params": {"time_ini": "later", "duration": 3}})") << -1.0
        << QStringList{
               R"(error: task 1 (wait): "time_ini" must be a start time [s], "append" or "simultan", got "later")"};
    QTest::newRow("sample_interval_s is a string")
        << plan(T1, R"("sample_interval_s": "0.01",)") << -1.0
        << QStringList{R"(error: "sample_interval_s" must be a number, got "0.01")"};
    QTest::newRow("cycle_repeats 1.5")
        << plan(T1, R"("cycle_repeats": 1.5,)") << -1.0
        << QStringList{R"(error: "cycle_repeats" must be a whole number in [1, 1000000], got 1.5)"};
    QTest::newRow("initial_pose value is a string")
        << plan(T1, R"("initial_pose": {"boom": "70"},)") << -1.0
        << QStringList{R"(error: initial_pose "boom" must be a number, got "70")"};
    QTest::newRow("initial_pose of no joint")
        << plan(T1, R"("initial_pose": {"bom": 70},)") << -1.0
        << QStringList{
               R"(error: initial_pose: "bom" is not a joint of the Material handler (did you mean "boom"?) (joints: boom, arm, swing, travel))"};

    // Ranges (model.md §1: duration > 0, velocity_max > 0, 0 < ramp ≤ 0.5).
    QTest::newRow("duration 0")
        << plan(boomLower(R"("duration": 0, "value_ini": 70, "value_fin": 45, "velocity_max": 15)"))
        << -1.0 << QStringList{R"(error: task 1 (boom_lower): "duration" must be > 0 s, got 0)"};
    QTest::newRow("duration -2")
        << plan(
               boomLower(R"("duration": -2, "value_ini": 70, "value_fin": 45, "velocity_max": 15)"))
        << -1.0 << QStringList{R"(error: task 1 (boom_lower): "duration" must be > 0 s, got -2)"};
    QTest::newRow("velocity_max 0")
        << plan(boomLower(R"("duration": 3, "value_ini": 70, "value_fin": 45, "velocity_max": 0)"))
        << -1.0
        << QStringList{R"(error: task 1 (boom_lower): "velocity_max" must be > 0 deg/s, got 0)"};
    QTest::newRow("velocity_max -5")
        << plan(boomLower(R"("duration": 3, "value_ini": 70, "value_fin": 45, "velocity_max": -5)"))
        << -1.0
        << QStringList{R"(error: task 1 (boom_lower): "velocity_max" must be > 0 deg/s, got -5)"};
    const QString rotateWithRamp = QStringLiteral(
        R"({"task": "rotate", "params": {"duration": 5, "value_ini": 0, "value_fin": 50, "velocity_max": 18, "ramp %": %1}})");
    QTest::newRow("ramp 0.7 (task 4)")
        << plan(T1 + ",\n" + T2 + ",\n" + T3 + ",\n" + rotateWithRamp.arg(QStringLiteral("0.7")))
        << -1.0 << QStringList{R"(error: task 4 (rotate): "ramp %" must be in (0, 0.5], got 0.7)"};
    QTest::newRow("ramp 0")
        << plan(rotateWithRamp.arg(QStringLiteral("0"))) << -1.0
        << QStringList{R"(error: task 1 (rotate): "ramp %" must be in (0, 0.5], got 0)"};
    QTest::newRow("ramp -0.1")
        << plan(rotateWithRamp.arg(QStringLiteral("-0.1"))) << -1.0
        << QStringList{R"(error: task 1 (rotate): "ramp %" must be in (0, 0.5], got -0.1)"};
    QTest::newRow("ramp 0.5000001")
        << plan(rotateWithRamp.arg(QStringLiteral("0.5000001"))) << -1.0
        << QStringList{R"(error: task 1 (rotate): "ramp %" must be in (0, 0.5], got 0.5000001)"};
    QTest::newRow("load -5")
        << plan(R"({"task": "wait", "params": {"duration": 3, "load": -5}})") << -1.0
        << QStringList{R"(error: task 1 (wait): "load" must be a mass in [0, 1e7] kg, got -5)"};
    QTest::newRow("time_ini -1")
        << plan(R"({"task": "wait", "params": {"time_ini": -1, "duration": 3}})") << -1.0
        << QStringList{R"(error: task 1 (wait): "time_ini" must be a start time ≥ 0 s, got -1)"};
    QTest::newRow("value_fin missing")
        << plan(boomLower(R"("duration": 3, "value_ini": 70, "velocity_max": 15)")) << -1.0
        << QStringList{R"(error: task 1 (boom_lower): "value_fin" is missing)"};

    // Names.
    QTest::newRow("unknown task, did you mean")
        << plan(
               R"({"task": "boom_lfit", "params": {"duration": 3, "value_ini": 45, "value_fin": 60, "velocity_max": 7.5}})")
        << -1.0
        << QStringList{
               R"(error: task 1 (boom_lfit): unknown task "boom_lfit" for the Material handler (did you mean "boom_lift"?))"};
    QTest::newRow("unknown task, nothing close")
        << plan(R"({"task": "dig", "params": {"duration": 3}})") << -1.0
        << QStringList{R"(error: task 1 (dig): unknown task "dig" for the Material handler)"};
    QTest::newRow("unknown preset")
        << plan(T1, {}, QStringLiteral(R"({"preset": "material_handler_53t"})")) << -1.0
        << QStringList{
               R"(error: machine: unknown machine preset "material_handler_53t" (did you mean "material_handler_35t"?); available: %presets)"};
    QTest::newRow("typo in params: duraton")
        << plan(boomLower(R"("duraton": 3, "value_ini": 70, "value_fin": 45, "velocity_max": 15)"))
        << -1.0
        << QStringList{
               R"(error: task 1 (boom_lower): unknown parameter "duraton" (did you mean "duration"?))"};
    // A missing key without a likely typo is still reported.
    QTest::newRow("duration missing, unrelated unknown key")
        << plan(boomLower(R"("value_ini": 70, "value_fin": 45, "velocity_max": 15, "speed": 3)"))
        << -1.0
        << QStringList{R"(error: task 1 (boom_lower): "duration" is missing)",
                       R"(error: task 1 (boom_lower): unknown parameter "speed")"};
    QTest::newRow("typo: velocty_max")
        << plan(boomLower(R"("duration": 3, "value_ini": 70, "value_fin": 45, "velocty_max": 15)"))
        << -1.0
        << QStringList{
               R"(error: task 1 (boom_lower): unknown parameter "velocty_max" (did you mean "velocity_max"?))"};
    QTest::newRow("typo in a task: task_repeat")
        << plan(R"({"task": "wait", "task_repeat": 2, "params": {"duration": 3}})") << -1.0
        << QStringList{
               R"(error: task 1 (wait): unknown key "task_repeat" (did you mean "task_repeats"?) (a task has "task", "task_repeats" and "params"))"};
    QTest::newRow("typo in the plan: sample_intervall_s")
        << plan(T1, R"("sample_intervall_s": 0.01,)") << -1.0
        << QStringList{
               R"(error: unknown key "sample_intervall_s" in the plan (did you mean "sample_interval_s"?))"};
    QTest::newRow("value_ini on a wait")
        << plan(R"({"task": "wait", "params": {"duration": 3, "value_ini": 10}})") << -1.0
        << QStringList{R"(error: task 1 (wait): "value_ini" is not a parameter of wait)"};

    // Schedule: two tasks on one joint at once. Task 1 boom [0, 3]; task 2 boom from 2 s.
    QTest::newRow("overlapping tasks")
        << plan(
               T1 + ",\n" +
               R"({"task": "boom_lift", "params": {"time_ini": 2, "duration": 3, "value_ini": 45, "value_fin": 60, "velocity_max": 7.5}})")
        << -1.0
        << QStringList{"error: task 1 (boom_lower) and task 2 (boom_lift) both move the boom "
                       "between 2 s and 3 s"};

    // Δt (model.md §3: 1e-4 … 1 s), in the plan and as an override.
    QTest::newRow("sample_interval_s 0")
        << plan(T1, R"("sample_interval_s": 0,)") << -1.0
        << QStringList{R"(error: "sample_interval_s" must be in [0.0001, 1] s, got 0)"};
    QTest::newRow("sample_interval_s 2")
        << plan(T1, R"("sample_interval_s": 2,)") << -1.0
        << QStringList{R"(error: "sample_interval_s" must be in [0.0001, 1] s, got 2)"};
    QTest::newRow("sample_interval_s 5e-5")
        << plan(T1, R"("sample_interval_s": 5e-5,)") << -1.0
        << QStringList{R"(error: "sample_interval_s" must be in [0.0001, 1] s, got 5e-05)"};
    QTest::newRow("--dt 1.5")
        << plan(T1) << 1.5
        << QStringList{"error: the sample interval must be in [0.0001, 1] s, got 1.5"};
    QTest::newRow("--dt 0") << plan(T1) << 0.0
                            << QStringList{
                                   "error: the sample interval must be in [0.0001, 1] s, got 0"};
    QTest::newRow("--dt 0.00001")
        << plan(T1) << 0.00001
        << QStringList{"error: the sample interval must be in [0.0001, 1] s, got 1e-05"};

    // Lists.
    QTest::newRow("empty task list")
        << plan({}) << -1.0 << QStringList{R"(error: "task_list" is empty: add at least one task)"};
    QTest::newRow("task_list is an object")
        << QStringLiteral(
               R"({"format": "lpg-plan", "version": 1, "machine": {"preset": "material_handler_35t"}, "task_list": {"task": "wait"}})")
        << -1.0 << QStringList{R"(error: "task_list" must be a list of tasks, got an object)"};
    QTest::newRow("task_list of non-tasks")
        << plan(R"(1, "wait")") << -1.0
        << QStringList{
               R"(error: task 1 (?): a task must be an object {"task": …, "params": {…}}, got a number)",
               R"(error: task 2 (?): a task must be an object {"task": …, "params": {…}}, got a string)"};

    // Not an error: the values decide the direction.
    QTest::newRow("lift going down")
        << plan(
               R"({"task": "boom_lift", "params": {"duration": 3, "value_ini": 70, "value_fin": 45, "velocity_max": 15}})")
        << -1.0
        << QStringList{"warning: task 1 (boom_lift): boom_lift from 70 deg to 45 deg moves the "
                       "other way; the values decide the direction"};
}

void TestValidation::badPlans() {
    QFETCH(QString, text);
    QFETCH(double, dtOverride);
    QFETCH(QStringList, expected);
    ComputeOptions o;
    if (dtOverride >= 0)
        o.schedule.sample_interval_s = dtOverride;
    const Messages m = check(text, o);
    // "%presets": the ids of every bundled preset, in catalog order (machine types add presets).
    QStringList ids;
    for (const std::string& id : presets().ids())
        ids << QString::fromStdString(id);
    expected.replaceInStrings(QStringLiteral("%presets"), ids.join(QStringLiteral(", ")));
    QCOMPARE(problems(m), expected);
    const bool onlyWarnings = std::all_of(expected.begin(), expected.end(), [](const QString& s) {
        return s.startsWith(QLatin1String("warning:"));
    });
    QCOMPARE(m.hasErrors(), !onlyWarnings);
}

void TestValidation::badListings_data() {
    QTest::addColumn<QString>("listing");
    QTest::addColumn<QStringList>("expected");
    const QString shape =
        QStringLiteral("error: listing: expected a list of task dicts (task_list = [ {'task': …, "
                       "'params': {…}}, … ]), got %1");
    QTest::newRow("a dict") << "task_list = {'task': 'wait', 'params': {'duration': 1}}"
                            << QStringList{shape.arg("an object")};
    QTest::newRow("a number") << "task_list = 5" << QStringList{shape.arg("a number")};
    QTest::newRow("a string") << "'wait'" << QStringList{shape.arg("a string")};
    const QString entry = QStringLiteral(
        "error: listing: entry %1 must be a task dict {'task': …, 'params': {…}}, got %2");
    QTest::newRow("entries that are not dicts")
        << "task_list = [1, {'task': 'wait', 'params': {'duration': 1}}, 'x', [2]]"
        << QStringList{entry.arg("1", "a number"), entry.arg("3", "a string"),
                       entry.arg("4", "a list")};
    // `task_list = [` : the [ is column 13.
    QTest::newRow("not closed")
        << "task_list = [{'task': 'wait', 'params': {'duration': 1}}"
        << QStringList{"error: listing: line 1, column 13: unexpected end of file: the list "
                       "opened here is not closed with ']'"};
    QTest::newRow("code")
        << "import os\nos.remove('x')"
        << QStringList{
               "error: listing: line 1, column 1: 'import' is not a literal value (a listing may "
               "contain only numbers, strings, lists and dicts, not variables or code)"};
    QTest::newRow("nan") << "task_list = [{'task': 'wait', 'params': {'duration': nan}}]"
                         << QStringList{"error: listing: line 1, column 54: 'nan' is not allowed: "
                                        "values must be finite numbers"};
    // Read fine, but the plan check finds the bad value.
    QTest::newRow("ramp out of range")
        << "task_list = [{'task': 'rotate', 'params': {'duration': 5, 'value_ini': 0, 'value_fin': "
           "50, "
           "'velocity_max': 18, 'ramp %': 0.7}}]"
        << QStringList{R"(error: task 1 (rotate): "ramp %" must be in (0, 0.5], got 0.7)"};
    QTest::newRow("unknown key")
        << "task_list = [{'task': 'wait', 'parms': {'duration': 1}}]"
        << QStringList{
               R"(error: task 1 (wait): unknown key "parms" (did you mean "params"?) (a task has "task", "task_repeats" and "params"))"};
    // A missing "params" without a likely typo is still reported.
    QTest::newRow("params missing") << "task_list = [{'task': 'wait'}]"
                                    << QStringList{R"(error: task 1 (wait): "params" is missing)"};
    QTest::newRow("a dict holding task_list is fine")
        << "{'task_list': [{'task': 'wait', 'params': {'duration': 1}}]}" << QStringList();
}

void TestValidation::badListings() {
    QFETCH(QString, listing);
    QFETCH(QStringList, expected);
    MachineRef machine;
    machine.preset = "material_handler_35t";
    machine.machine = presets().find(machine.preset);
    machine.base = machine.machine;
    Messages m;
    const Plan plan = importListing(listing.toStdString(), machine, "listing", m);
    if (!m.hasErrors())
        m.append(validatePlan(plan));
    QCOMPARE(problems(m), expected);
}

// Three broken tasks in one plan: three messages, each naming its task and field.
void TestValidation::everyProblemAtOnce() {
    const QString tasks =
        boomLower(R"("duration": 0, "value_ini": 70, "value_fin": 45, "velocity_max": 15)") +
        ",\n" + T2 + ",\n" +
        R"({"task": "rotate", "params": {"duration": 5, "value_ini": 0, "value_fin": 50, "velocity_max": -1}},)" +
        "\n" +
        R"({"task": "arm_lift", "params": {"duration": 3, "value_ini": 90, "value_fin": 105, "velocity_max": 10, "ramp %": 0.7}})";
    const Messages m = check(plan(tasks, R"("sample_interval_s": 3,)"));
    QCOMPARE(problems(m),
             (QStringList{R"(error: "sample_interval_s" must be in [0.0001, 1] s, got 3)",
                          R"(error: task 1 (boom_lower): "duration" must be > 0 s, got 0)",
                          R"(error: task 3 (rotate): "velocity_max" must be > 0 deg/s, got -1)",
                          R"(error: task 4 (arm_lift): "ramp %" must be in (0, 0.5], got 0.7)"}));
    std::vector<std::pair<int, std::string>> where;
    for (const Message& msg : m.items())
        if (msg.severity == Severity::Error)
            where.emplace_back(msg.task, msg.field);
    const std::vector<std::pair<int, std::string>> expected = {
        {-1, "sample_interval_s"}, {0, "duration"}, {2, "velocity_max"}, {3, "ramp %"}};
    QVERIFY(where == expected);
}

void TestValidation::everyStructuralProblemAtOnce() {
    const QString tasks =
        QStringLiteral(R"({"task": "wait", "params": {"duration": "3"}},)"
                       "\n"
                       R"({"task": "wait", "params": {"duration": 1}, "task_repeats": 0},)"
                       "\n"
                       R"({"task": "wait", "params": {"duration": 1, "load": [1]}})");
    const Messages m = check(plan(tasks, R"("dynamics": "rigid",)"));
    QCOMPARE(
        problems(m),
        (QStringList{
            R"(error: "dynamics" must be "quasi_static" or "rigid_body", got "rigid")",
            R"(error: task 1 (wait): "duration" must be a number, got "3")",
            R"(error: task 2 (wait): "task_repeats" must be a whole number in [1, 1000000], got 0)",
            R"(error: task 3 (wait): "load" must be a number, got a list)"}));
}

void TestValidation::fieldsOfMessages() {
    // The GUI selects the cell a message is about: task index (0-based) and field.
    const Messages m = check(plan(
        T1 + ",\n" + T2 + ",\n" +
        R"({"task": "rotate", "params": {"duration": 5, "value_ini": 0, "value_fin": 50, "velocity_max": 18, "ramp %": 0.7}})"));
    QCOMPARE(m.count(Severity::Error), std::size_t(1));
    const Message& e = *std::find_if(m.items().begin(), m.items().end(), [](const Message& x) {
        return x.severity == Severity::Error;
    });
    QCOMPARE(e.task, 2);
    QCOMPARE(e.field, std::string("ramp %"));
    QCOMPARE(e.code, std::string("task.range"));
}

QTEST_APPLESS_MAIN(TestValidation)
#include "test_validation.moc"
