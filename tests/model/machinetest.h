#pragma once

// Helpers of the machine tests (mechanics, energy, scaling, reports and one suite per machine
// type): plan text for a preset, parsing and computing it, reading the profile and the
// summary, the checks every machine suite makes the same way, and comparisons with a stated
// tolerance.
//
// Expected values in these tests never come from LPG itself: they are worked out by hand from
// model.md and machines.md (the arithmetic is in the comments) or follow from an independent
// route (energy, angular momentum, finite differences, law of cosines).

#include "modeltest.h"

#include "io/files.h"
#include "machines/machine.h"
#include "machines/pose.h"
#include "profile/compute.h"

#include <QtTest>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <set>
#include <string>
#include <string_view>

namespace lpgtest {

inline constexpr double kG = 9.81;                           //!< model.md: g = 9.81 m/s²
inline constexpr double kDeg = std::numbers::pi / 180.0;     //!< rad per degree
inline constexpr const char* kMH = "material_handler_35t";   //!< `direct` arm-cylinder layout
inline constexpr const char* kFF = "forest_forwarder_crane"; //!< `lever` arm-cylinder layout

// --- plan text ---------------------------------------------------------------------------------

//! {"preset": id} or {"preset": id, "overrides": {…}}.
inline std::string preset(const std::string& id, const std::string& overrides = {}) {
    std::string s = "{\"preset\": \"";
    s += id;
    s += '"';
    if (!overrides.empty()) {
        s += ", \"overrides\": ";
        s += overrides;
    }
    s += '}';
    return s;
}

//! A plan text: `machine` is a JSON value ("{\"preset\": …}"), `pose` the initial_pose object
//! ("" for none), `tasks` the comma-separated task objects, `extra` more top-level members.
inline std::string planText(const std::string& machine, const std::string& pose,
                            const std::string& tasks, double dt = 0.01,
                            const std::string& extra = {}) {
    std::string s = "{\"format\": \"lpg-plan\", \"version\": 1, \"name\": \"test\", \"machine\": ";
    s += machine;
    s += ", \"sample_interval_s\": ";
    s += QByteArray::number(dt, 'g', 17).toStdString();
    if (!pose.empty()) {
        s += ", \"initial_pose\": ";
        s += pose;
    }
    if (!extra.empty()) {
        s += ", ";
        s += extra;
    }
    s += ", \"task_list\": [";
    s += tasks;
    s += "]}";
    return s;
}

//! {"task": name, "params": {params}}.
inline std::string task(const std::string& name, const std::string& params) {
    return "{\"task\": \"" + name + "\", \"params\": {" + params + "}}";
}

// --- running a plan ----------------------------------------------------------------------------

//! A parsed plan and its computation.
struct Run {
    lpg::Plan plan;
    lpg::Messages messages; //!< load + compute messages
    lpg::Computation c;
    bool loaded = false;

    //! Parsed, computed without errors and evaluated.
    bool ok() const { return loaded && c.ok() && c.evaluated; }
    //! Parsed and evaluated, errors or not.
    bool evaluated() const { return loaded && c.evaluated; }

    //! A column by CSV name; a name the profile does not have ends the test program.
    const Eigen::ArrayXd& col(std::string_view name) const {
        if (c.profile.find(name) < 0)
            qFatal("no column %s", std::string(name).c_str());
        return c.profile.column(name);
    }
    double at(std::string_view name, std::size_t k) const {
        const Eigen::ArrayXd& a = col(name);
        if (static_cast<Eigen::Index>(k) >= a.size())
            qFatal("no sample %zu in %s", k, std::string(name).c_str());
        return a[static_cast<Eigen::Index>(k)];
    }
    //! The grid sample nearest to t.
    Eigen::Index sampleAt(double t) const {
        return static_cast<Eigen::Index>(std::llround(t / c.profile.dt));
    }

    //! ∫ x dt by the trapezoidal rule over the whole plan (model.md §3).
    double integral(const Eigen::ArrayXd& x) const {
        const double dt = c.profile.dt;
        double s = 0;
        for (Eigen::Index k = 1; k < x.size(); ++k)
            s += 0.5 * dt * (x[k - 1] + x[k]);
        return s;
    }
    double integral(std::string_view name) const { return integral(col(name)); }
    //! ∫ column dt by the trapezoidal rule over the samples in [t0, t1].
    double integral(std::string_view name, double t0, double t1) const {
        const Eigen::ArrayXd& x = col(name);
        const double dt = c.profile.dt;
        const auto a = static_cast<Eigen::Index>(std::ceil(t0 / dt - 1e-9));
        const auto b = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(t1 / dt + 1e-9)),
                                              x.size() - 1);
        double s = 0;
        for (Eigen::Index k = a; k < b; ++k)
            s += 0.5 * dt * (x[k] + x[k + 1]);
        return s;
    }

    //! Start of a task's first run and end of its last (0-based task index).
    double taskStart(int task) const {
        return c.schedule.tasks.at(static_cast<std::size_t>(task)).first_start_s;
    }
    double taskEnd(int task) const {
        return c.schedule.tasks.at(static_cast<std::size_t>(task)).last_end_s;
    }
    //! An actuator's summary; an id the machine does not have ends the test program.
    const lpg::ActuatorSummary& actuator(std::string_view id) const {
        const lpg::ActuatorSummary* a = c.summary.findActuator(id);
        if (!a)
            qFatal("no actuator %s", std::string(id).c_str());
        return *a;
    }
    //! The demand energy of one task on one actuator (the summary's per-task ledger).
    double taskEnergy(int task, std::string_view actuatorId) const {
        const lpg::Summary& s = c.summary;
        for (std::size_t a = 0; a < s.actuators.size(); ++a)
            if (s.actuators[a].id == actuatorId)
                return s.tasks.at(static_cast<std::size_t>(task)).energy_J[a];
        qFatal("no actuator %s", std::string(actuatorId).c_str());
        return 0;
    }
};

inline Run runLoaded(lpg::io::LoadedPlan l, const lpg::ComputeOptions& options = {}) {
    Run r;
    r.plan = std::move(l.plan);
    r.messages = l.messages;
    r.loaded = l.ok();
    if (!r.loaded)
        return r;
    r.c = lpg::compute(r.plan, options);
    r.messages.append(r.c.messages);
    return r;
}

//! Computes a plan built in the test (no load messages).
inline Run runPlan(const lpg::Plan& plan, const lpg::ComputeOptions& options = {}) {
    lpg::io::LoadedPlan l;
    l.plan = plan;
    return runLoaded(std::move(l), options);
}

inline Run runText(const std::string& text, const lpg::ComputeOptions& options = {}) {
    return runLoaded(lpg::io::parsePlanText(text, "test", presets()), options);
}

//! A bundled example by id, from the source tree.
inline Run runExample(const std::string& id, const lpg::ComputeOptions& options = {}) {
    return runLoaded(lpg::io::loadPlanFile(examplePath(id), presets()), options);
}

// --- what a machine has ------------------------------------------------------------------------

//! A numeric machine parameter by key ("boom_cylinder.bore_mm"); an unknown key ends the test
//! program.
inline double parameter(const lpg::Machine& m, const char* key) {
    const int i = m.findParameter(key);
    if (i < 0)
        qFatal("no parameter %s", key);
    return m.number(static_cast<std::size_t>(i));
}

//! The machine's DOF ids in order.
inline QStringList dofIds(const lpg::Machine& m) {
    QStringList out;
    for (const lpg::DofInfo& d : m.dofs())
        out << QString::fromUtf8(d.id.data(), static_cast<qsizetype>(d.id.size()));
    return out;
}

//! The machine's task kinds in order.
inline QStringList taskKindNames(const lpg::Machine& m) {
    QStringList out;
    for (const lpg::TaskKind& k : m.taskKinds())
        out << QString::fromUtf8(k.name.data(), static_cast<qsizetype>(k.name.size()));
    return out;
}

//! The colour keys a pose drawing may use: "" and the actuator ids of the machine's channels.
inline std::set<std::string> actuatorKeys(const lpg::Machine& m) {
    std::set<std::string> keys{""};
    for (const lpg::ChannelSpec& c : m.channels())
        keys.insert(c.actuator);
    return keys;
}

//! The profile's channel names in order.
inline QStringList channelNames(const Run& r) {
    QStringList names;
    for (const lpg::ChannelSpec& c : r.c.profile.layout.specs)
        names << QString::fromStdString(c.name);
    return names;
}

//! The channels of a list of CSV columns: active_tasks is not a channel (it is written from the
//! run-length encoded task sets).
inline QStringList channelsOfCsvColumns(QStringList csvColumns) {
    csvColumns.removeAll(QStringLiteral("active_tasks"));
    return csvColumns;
}

// --- comparisons -------------------------------------------------------------------------------

//! |actual − expected| ≤ rel·|expected| + abs.
inline bool near(double actual, double expected, double rel, double abs = 0) {
    return std::isfinite(actual) && std::fabs(actual - expected) <= rel * std::fabs(expected) + abs;
}

inline QByteArray describe(const char* what, double actual, double expected) {
    return QByteArray(what) + ": got " + QByteArray::number(actual, 'g', 12) + ", expected " +
           QByteArray::number(expected, 'g', 12) + " (difference " +
           QByteArray::number(actual - expected, 'g', 3) + ")";
}

//! Trapezoidal integral of x over the grid samples a … b (inclusive) with spacing h.
inline double trapezoid(const Eigen::ArrayXd& x, double h, Eigen::Index a, Eigen::Index b) {
    double s = 0;
    for (Eigen::Index k = a; k < b; ++k)
        s += 0.5 * h * (x[k] + x[k + 1]);
    return s;
}

//! Largest |x| (0 for an empty column).
inline double maxAbs(const Eigen::ArrayXd& x) {
    return x.size() ? x.abs().maxCoeff() : 0.0;
}

//! "" when column `name` has as many samples in b as in a and |b − a| ≤ rel·|a| at every
//! sample (with `toPeak`: ≤ rel·max |a|); else where it differs.
inline QString columnDifference(const Run& a, const Run& b, std::string_view name, double rel,
                                bool toPeak = false) {
    const QString id = QString::fromUtf8(name.data(), static_cast<qsizetype>(name.size()));
    const Eigen::ArrayXd& x = a.col(name);
    const Eigen::ArrayXd& y = b.col(name);
    if (x.size() != y.size())
        return QStringLiteral("%1: %2 samples, then %3").arg(id).arg(x.size()).arg(y.size());
    const double peak = maxAbs(x);
    for (Eigen::Index k = 0; k < x.size(); ++k)
        if (!(std::fabs(y[k] - x[k]) <= rel * (toPeak ? peak : std::fabs(x[k]))))
            return QStringLiteral("%1 at sample %2: %3, then %4 (changes by %5)")
                .arg(id)
                .arg(k)
                .arg(x[k], 0, 'g', 17)
                .arg(y[k], 0, 'g', 17)
                .arg(y[k] - x[k], 0, 'g', 3);
    return {};
}

//! "" when b has a's columns and each agrees within rel of its largest |value|.
inline QString profileDifference(const Run& a, const Run& b, double rel) {
    if (a.c.profile.columns.size() != b.c.profile.columns.size() ||
        a.c.profile.layout.specs.size() != a.c.profile.columns.size())
        return QStringLiteral("%1 columns, then %2")
            .arg(a.c.profile.columns.size())
            .arg(b.c.profile.columns.size());
    for (const lpg::ChannelSpec& s : a.c.profile.layout.specs)
        if (const QString d = columnDifference(a, b, s.name, rel, true); !d.isEmpty())
            return d;
    return {};
}

//! A message of `code` naming `field` with `severity` among `m`.
inline bool hasMessage(const lpg::Messages& m, std::string_view code, std::string_view field,
                       lpg::Severity severity) {
    for (const lpg::Message& msg : withCode(m, code))
        if (msg.field == field && msg.severity == severity)
            return true;
    return false;
}

// --- checks every machine suite makes --------------------------------------------------------

//! The machine type `typeId` (its name, category, selector variants and default preset) and
//! that the default preset's machine is of this type.
inline void checkMachineType(const char* typeId, const char* name, lpg::Category category,
                             const QStringList& variants, const char* defaultPreset) {
    const lpg::MachineType* t = lpg::findMachineType(typeId);
    QVERIFY(t);
    QCOMPARE(std::string(t->name), std::string(name));
    QVERIFY(t->category == category);
    QStringList typeVariants;
    for (const lpg::MachineVariant& v : t->variants)
        typeVariants << QString::fromUtf8(v.name.data(), static_cast<qsizetype>(v.name.size()));
    QCOMPARE(typeVariants, variants);
    QCOMPARE(std::string(t->default_preset), std::string(defaultPreset));
    const auto m = presets().find(defaultPreset);
    QVERIFY(m);
    QCOMPARE(&m->type(), t);
}

//! A bundled example's profile has exactly the channels of `csvColumns`, in order.
inline void checkColumns(const std::string& example, const QStringList& csvColumns) {
    const Run r = runExample(example);
    QVERIFY2(r.ok(), qPrintable(allTexts(r.messages)));
    QCOMPARE(channelNames(r), channelsOfCsvColumns(csvColumns));
}

//! "" when every shape of the drawing (side and top view) has one of `keys` as its colour key;
//! else the first that has not.
inline QString unknownColourKey(const lpg::PoseDrawing& d, const std::set<std::string>& keys) {
    for (const auto* view : {&d.side, &d.top})
        for (const lpg::PoseShape& s : *view)
            if (!keys.count(s.actuator))
                return QStringLiteral("colour key \"%1\"").arg(QString::fromStdString(s.actuator));
    return {};
}

//! Both runs computed, and each of `columns` the same in b as in a within `rel` (of each sample,
//! or with `toPeak` of the column's largest |value|): a scaled machine keeps its pressures (S7).
inline void checkSameColumns(const Run& a, const Run& b, std::initializer_list<const char*> columns,
                             double rel, bool toPeak = false) {
    QVERIFY2(a.ok(), qPrintable(allTexts(a.messages)));
    QVERIFY2(b.ok(), qPrintable(allTexts(b.messages)));
    for (const char* c : columns) {
        const QString d = columnDifference(a, b, c, rel, toPeak);
        QVERIFY2(d.isEmpty(), qPrintable(d));
    }
}

//! Check (a) of the digging machines (machines.md §1, §2) at one sample: "" when the joint
//! powers `lhs` (named `what`) equal g·Σ mᵢ·ẏᵢ + F_t·|v_T| = `rhs` within 1e-6·(1 + |lhs|).
inline QString powerBalanceDifference(double t, const char* what, double lhs, double rhs) {
    if (std::fabs(lhs - rhs) <= 1e-6 * (1 + std::fabs(lhs)))
        return {};
    return QStringLiteral("t = %1 s: %2 = %3 W, g·Σm·ẏ + F_t·|v_T| = %4 W")
        .arg(t)
        .arg(QLatin1String(what))
        .arg(lhs, 0, 'g', 12)
        .arg(rhs, 0, 'g', 12);
}

//! The example computed in blocks of 64 samples on two threads gives `whole`'s profile (its
//! computation in one piece): bit for bit but for the cumulative energy, whose block offsets add
//! in another order.
inline void checkBlocksAgree(const Run& whole, const std::string& example) {
    lpg::ComputeOptions o;
    o.block_size = 64;
    o.threads = 2;
    const Run blocks = runExample(example, o);
    QVERIFY2(whole.ok() && blocks.ok(), qPrintable(allTexts(blocks.messages)));
    const QString d = profileDifference(whole, blocks, 1e-12);
    QVERIFY2(d.isEmpty(), qPrintable(d));
}

// --- plan checks as data rows ------------------------------------------------------------------

//! The columns of a plan-check table: the plan (machine value, initial_pose object, tasks) and
//! the message it must give (code, field, severity as int).
inline void addPlanCheckColumns() {
    QTest::addColumn<QString>("machine");
    QTest::addColumn<QString>("pose");
    QTest::addColumn<QString>("tasks");
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("field");
    QTest::addColumn<int>("severity");
}

//! Computes the current row's plan and checks that it gives the row's message; `found` gets
//! the messages of the row's code.
inline void checkPlanMessage(std::vector<lpg::Message>* found = nullptr) {
    QFETCH(QString, machine);
    QFETCH(QString, pose);
    QFETCH(QString, tasks);
    QFETCH(QString, code);
    QFETCH(QString, field);
    QFETCH(int, severity);
    const Run r = runText(planText(machine.toStdString(), pose.toStdString(), tasks.toStdString()));
    QVERIFY2(hasMessage(r.messages, code.toStdString(), field.toStdString(),
                        static_cast<lpg::Severity>(severity)),
             qPrintable(allTexts(r.messages)));
    if (found)
        *found = withCode(r.messages, code.toStdString());
}

} // namespace lpgtest

//! Computes `text` into the Run `var`, failing the test if it does not parse, has errors or is
//! not evaluated.
#define LPG_RUN(var, text)                                                                         \
    const lpgtest::Run var = lpgtest::runText(text);                                               \
    QVERIFY2(var.ok(), qPrintable(lpgtest::allTexts(var.messages)))

//! Relative (plus absolute) comparison with a readable failure message.
#define LPG_NEAR(what, actual, expected, rel, abs)                                                 \
    do {                                                                                           \
        const double a_ = (actual);                                                                \
        const double e_ = (expected);                                                              \
        QVERIFY2(lpgtest::near(a_, e_, (rel), (abs)),                                              \
                 lpgtest::describe((what), a_, e_).constData());                                   \
    } while (false)

//! |actual − expected| ≤ tol·|expected|, with a message naming the expression and both values.
#define QNEAR_REL(actual, expected, tol)                                                           \
    do {                                                                                           \
        const double a_ = (actual);                                                                \
        const double e_ = (expected);                                                              \
        QVERIFY2(std::fabs(a_ - e_) <= (tol)*std::fabs(e_),                                        \
                 qPrintable(QStringLiteral("%1 = %2, expected %3 (±%4 %)")                         \
                                .arg(QStringLiteral(#actual))                                      \
                                .arg(a_, 0, 'g', 10)                                               \
                                .arg(e_, 0, 'g', 10)                                               \
                                .arg(100 * (tol))));                                               \
    } while (false)

//! |actual − expected| ≤ tol.
#define QNEAR_ABS(actual, expected, tol)                                                           \
    do {                                                                                           \
        const double a_ = (actual);                                                                \
        const double e_ = (expected);                                                              \
        QVERIFY2(std::fabs(a_ - e_) <= (tol),                                                      \
                 qPrintable(QStringLiteral("%1 = %2, expected %3 ± %4")                            \
                                .arg(QStringLiteral(#actual))                                      \
                                .arg(a_, 0, 'g', 12)                                               \
                                .arg(e_, 0, 'g', 12)                                               \
                                .arg((tol), 0, 'g', 3)));                                          \
    } while (false)
