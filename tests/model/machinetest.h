#pragma once

// Helpers for the machine tests (test_excavator, test_wheelloader): load the presets, build
// and compute a plan, read the profile, compare within a tolerance.

#include "core/messages.h"
#include "io/library.h"
#include "profile/compute.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <string>

namespace lpg::test {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kG = 9.81;

inline const PresetCatalog& presets() {
    static const PresetCatalog catalog = [] {
        Messages m;
        PresetCatalog c = io::loadPresets(m);
        if (m.hasErrors())
            qFatal("cannot load the presets: %s", m.items().front().text.c_str());
        return c;
    }();
    return catalog;
}

inline QString allTexts(const Messages& m) {
    QStringList out;
    for (const Message& msg : m.items())
        out << QString::fromStdString(severityName(msg.severity) + ": " + msg.text);
    return out.join(QLatin1Char('\n'));
}

//! Messages of one code.
inline std::vector<Message> withCode(const Messages& m, std::string_view code) {
    std::vector<Message> out;
    for (const Message& msg : m.items())
        if (msg.code == code)
            out.push_back(msg);
    return out;
}

inline std::size_t countSeverity(const Messages& m, Severity s) {
    return m.count(s);
}

//! A loaded and computed plan.
struct Run {
    Plan plan;
    Messages messages; //!< load + compute messages
    Computation c;
    bool loaded = false;

    bool ok() const { return loaded && c.ok() && c.evaluated; }
    const Eigen::ArrayXd& col(std::string_view name) const { return c.profile.column(name); }
    double at(std::string_view name, std::size_t k) const {
        const Eigen::ArrayXd& a = col(name);
        if (static_cast<Eigen::Index>(k) >= a.size())
            qFatal("no column %s or sample %zu", std::string(name).c_str(), k);
        return a[static_cast<Eigen::Index>(k)];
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
};

inline Run runLoaded(io::LoadedPlan l, const ComputeOptions& options = {}) {
    Run r;
    r.plan = std::move(l.plan);
    r.messages = l.messages;
    r.loaded = l.ok();
    if (!r.loaded)
        return r;
    r.c = compute(r.plan, options);
    r.messages.append(r.c.messages);
    return r;
}

inline Run runText(const std::string& text, const ComputeOptions& options = {}) {
    return runLoaded(io::parsePlanText(text, "test", presets()), options);
}

inline std::string examplePath(const std::string& id) {
    return std::string(LPG_SOURCE_DIR "/resources/examples/") + id + ".lpg.json";
}

inline Run runExample(const std::string& id, const ComputeOptions& options = {}) {
    return runLoaded(io::loadPlanFile(examplePath(id), presets()), options);
}

//! A plan document: `machine` is the "machine" value, `pose` the initial_pose object's
//! members, `tasks` the task_list entries.
inline std::string planText(const std::string& machine, const std::string& pose,
                            const std::string& tasks, double dt = 0.01) {
    std::string s = R"({"format": "lpg-plan", "version": 1, "name": "test", "machine": )";
    s.append(machine);
    s.append(R"(, "sample_interval_s": )");
    s.append(std::to_string(dt));
    s.append(R"(, "initial_pose": {)");
    s.append(pose);
    s.append(R"(}, "task_list": [)");
    s.append(tasks);
    s.append("]}");
    return s;
}

//! |actual − expected| ≤ tol·max(1, |expected|) (relative, or absolute below 1).
inline bool near(double actual, double expected, double tol) {
    return std::fabs(actual - expected) <= tol * std::max(1.0, std::fabs(expected));
}

} // namespace lpg::test

//! Relative comparison with a message naming the expression and both values.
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

//! Absolute comparison.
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
