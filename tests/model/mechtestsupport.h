#pragma once

// Helpers shared by the mechanics, energy, scaling and report tests: the bundled presets, plan
// text for a preset, running compute() on it, and comparisons with a stated tolerance.
//
// Expected values in these tests never come from LPG itself: they are worked out by hand from
// model.md (the arithmetic is in the comments) or follow from an independent route (energy,
// angular momentum, finite differences, law of cosines).

#include "io/files.h"
#include "io/library.h"
#include "profile/compute.h"

#include <QtTest>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace lpgtest {

inline constexpr double kG = 9.81;                           //!< model.md: g = 9.81 m/s²
inline constexpr double kDeg = std::numbers::pi / 180.0;     //!< rad per degree
inline constexpr const char* kMH = "material_handler_35t";   //!< `direct` arm-cylinder layout
inline constexpr const char* kFF = "forest_forwarder_crane"; //!< `lever` arm-cylinder layout

//! The presets of the build tree's data directory (LPG_DATA_DIR is set by CTest).
inline const lpg::PresetCatalog& presets() {
    static const lpg::PresetCatalog catalog = [] {
        lpg::Messages m;
        lpg::PresetCatalog c = lpg::io::loadPresets(m);
        if (m.hasErrors())
            qFatal("cannot load the machine presets: %s", m.items().front().text.c_str());
        return c;
    }();
    return catalog;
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

//! A parsed plan and its computation (kept together: the summary writers need the plan).
struct Run {
    lpg::io::LoadedPlan loaded;
    lpg::Computation c;
    const lpg::Plan& plan() const { return loaded.plan; }
    const Eigen::ArrayXd& col(std::string_view name) const { return c.profile.column(name); }
};

//! Every message as text, for failure output.
inline std::string messageText(const lpg::Messages& m) {
    std::string s;
    for (const lpg::Message& x : m.items()) {
        s += lpg::severityName(x.severity);
        s += ": ";
        s += x.text;
        s += '\n';
    }
    return s;
}

//! Parses and computes a plan text. `why` is set when parsing failed or (with `requireOk`) the
//! computation reported errors.
inline std::unique_ptr<Run> compute(const std::string& text, std::string& why,
                                    bool requireOk = true,
                                    const lpg::ComputeOptions& options = {}) {
    auto r = std::make_unique<Run>();
    r->loaded = lpg::io::parsePlanText(text, "test plan", presets());
    if (!r->loaded.ok()) {
        why = "plan does not parse:\n" + messageText(r->loaded.messages);
        return nullptr;
    }
    r->c = lpg::compute(r->loaded.plan, options);
    if (requireOk && !r->c.ok()) {
        why = "plan has errors:\n" + messageText(r->c.messages);
        return nullptr;
    }
    if (!r->c.evaluated) {
        why = "plan was not evaluated:\n" + messageText(r->c.messages);
        return nullptr;
    }
    return r;
}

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

} // namespace lpgtest

//! Computes `text` into the unique_ptr<Run> `var`, failing the test on errors.
#define LPG_RUN(var, text)                                                                         \
    std::string var##_why;                                                                         \
    const std::unique_ptr<lpgtest::Run> var = lpgtest::compute((text), var##_why);                 \
    QVERIFY2(var, var##_why.c_str())

//! Relative (plus absolute) comparison with a readable failure message.
#define LPG_NEAR(what, actual, expected, rel, abs)                                                 \
    do {                                                                                           \
        const double a_ = (actual);                                                                \
        const double e_ = (expected);                                                              \
        QVERIFY2(lpgtest::near(a_, e_, (rel), (abs)),                                              \
                 lpgtest::describe((what), a_, e_).constData());                                   \
    } while (false)
