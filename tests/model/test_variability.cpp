// Operator variability and ensembles (variability.md): the generator against the spec's check
// values and the formulas, variant plans against a derivation written here from §2, statistics
// against type-7 percentiles computed by hand, thread-count independence and shard/merge
// equality.

#include "modeltest.h"

#include "io/library.h"
#include "plan/planjson.h"
#include "plan/planvalidator.h"
#include "profile/compute.h"
#include "schedule/scheduler.h"
#include "variability/ensemble.h"
#include "variability/variability.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

using namespace lpg;
using lpgtest::presets;

namespace {

//! The test's own SplitMix64 (variability.md §2), written from the spec's text: the whole stream
//! of a variant as a list of uniforms.
std::vector<double> uniforms(std::uint64_t seed, std::uint64_t variant, std::size_t count) {
    const std::uint64_t G = 0x9E3779B97F4A7C15ULL;
    auto mix = [](std::uint64_t z) {
        z ^= z >> 30;
        z *= 0xBF58476D1CE4E5B9ULL;
        z ^= z >> 27;
        z *= 0x94D049BB133111EBULL;
        z ^= z >> 31;
        return z;
    };
    std::uint64_t state = mix(seed + (variant + 1) * G);
    std::vector<double> u;
    for (std::size_t i = 0; i < count; ++i) {
        state += G;
        u.push_back(std::ldexp(static_cast<double>(mix(state) >> 11), -53));
    }
    return u;
}

double boxMuller(double u1, double u2) {
    return std::sqrt(-2 * std::log(1 - u1)) * std::cos(2 * std::numbers::pi * u2);
}

Plan parsePlan(const std::string& text) {
    io::LoadedPlan l = io::parsePlanText(text, "test", presets());
    if (!l.ok())
        qFatal("test plan does not load: %s", qPrintable(lpgtest::allTexts(l.messages)));
    return l.plan;
}

//! Five tasks over two cycles: an absolute start, an appended task with two copies, a
//! "simultan" task with a load, a wait and an appended task with a load.
const char* kPlan = R"({"format": "lpg-plan", "version": 1, "name": "variability test",
  "machine": {"preset": "material_handler_35t"}, "cycle_repeats": 2,
  "initial_pose": {"boom": 70, "arm": 60, "swing": 0},
  "task_list": [
    {"task": "boom_lower", "params": {"time_ini": 0, "duration": 3, "value_ini": 70, "value_fin": 45, "velocity_max": 15, "load": 0}},
    {"task": "arm_lift_mh", "task_repeats": 2, "params": {"time_ini": "append", "duration": 3, "value_ini": 60, "value_fin": 90, "velocity_max": 20}},
    {"task": "rotate", "params": {"time_ini": "simultan", "duration": 5, "value_ini": 0, "value_fin": 50, "velocity_max": 18, "load": 2000}},
    {"task": "wait", "params": {"time_ini": "append", "duration": 2}},
    {"task": "boom_lift", "params": {"time_ini": "append", "duration": 3, "value_ini": 45, "value_fin": 70, "velocity_max": 7.5, "load": 1500}}
  ]})";

struct Expected {
    int planTask;
    double f, pause, loadFactor, nx;
};

} // namespace

class TestVariability : public QObject {
    Q_OBJECT

private slots:
    void generatorCheckValues();
    void generatorNormal();
    void presetsAndResolution();
    void badSettings_data();
    void badSettings();
    void variantZeroIsTheNominalPlan();
    void variantAgainstTestDerivation();
    void percentilesByHand();
    void loadDurationCurveByHand();
    void bandsByHand();
    void threadCountIndependence();
    void shardsMergeToTheWholeEnsemble();
    void mergeRefusesMismatchedParts();
    void failingVariantsAreRecorded();
};

void TestVariability::generatorCheckValues() {
    // variability.md §2 "Check": seed 7.
    var::Generator g0(7, 0);
    QCOMPARE(std::round(g0.uniform() * 1e6) / 1e6, 0.721508);
    QCOMPARE(std::round(g0.uniform() * 1e6) / 1e6, 0.649704);
    QCOMPARE(std::round(g0.uniform() * 1e6) / 1e6, 0.549374);
    var::Generator g1(7, 1);
    QCOMPARE(std::round(g1.uniform() * 1e6) / 1e6, 0.509109);
    QCOMPARE(std::round(g1.uniform() * 1e6) / 1e6, 0.751263);
    QCOMPARE(std::round(g1.uniform() * 1e6) / 1e6, 0.902735);
    // The whole stream against the test's own implementation, bit for bit.
    const std::vector<double> u = uniforms(123456789, 41, 1000);
    var::Generator g(123456789, 41);
    for (double x : u)
        QCOMPARE(g.uniform(), x);
}

void TestVariability::generatorNormal() {
    // n = sqrt(−2 ln(1 − u1))·cos(2π u2) from the check values: 0.721508…, 0.649704….
    const std::vector<double> u = uniforms(7, 0, 4);
    var::Generator g(7, 0);
    const double n = g.normal();
    QCOMPARE(n, boxMuller(u[0], u[1]));
    // By hand: sqrt(−2 ln 0.278492) = 1.59898, cos(2π·0.649704) = −0.58929 → −0.94226.
    QVERIFY(std::fabs(n - (-0.94226)) < 1e-4);
    // A million normals: mean 0, variance 1 (within 5 standard errors).
    var::Generator h(1, 5);
    double sum = 0, sq = 0;
    const int N = 1000000;
    for (int i = 0; i < N; ++i) {
        const double x = h.normal();
        sum += x;
        sq += x * x;
    }
    QVERIFY(std::fabs(sum / N) < 5 / std::sqrt(double(N)));
    QVERIFY(std::fabs(sq / N - 1) < 5 * std::sqrt(2.0 / N));
}

void TestVariability::presetsAndResolution() {
    Messages m;
    // No key: the average preset.
    var::Settings s = var::resolve(nullptr, {}, m);
    QVERIFY(m.empty());
    QCOMPARE(s.speed_median, 0.90);
    QCOMPARE(s.speed_sigma, 0.10);
    QCOMPARE(s.pause_mean_s, 0.5);
    QCOMPARE(s.payload_cv, 0.10);
    QCOMPARE(s.position_sigma_deg, 1.0);
    QCOMPARE(s.position_sigma_m, 0.02);
    QCOMPARE(s.seed, std::uint64_t{1});
    // The plan's preset, one member overridden: the preset keeps the other member.
    const json::ParseResult r = json::parse(
        R"({"operator": "novice", "seed": 42, "speed": {"sigma": 0.2}, "operator_sigma": 0.3})");
    QVERIFY(r);
    s = var::resolve(&r.value, {}, m);
    QVERIFY2(m.empty(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(s.op, std::string("novice"));
    QCOMPARE(s.speed_median, 0.75);
    QCOMPARE(s.speed_sigma, 0.2);
    QCOMPARE(s.pause_mean_s, 1.0);
    QCOMPARE(s.payload_cv, 0.15);
    QCOMPARE(s.position_sigma_deg, 2.0);
    QCOMPARE(s.position_sigma_m, 0.05);
    QCOMPARE(s.operator_sigma, 0.3);
    QCOMPARE(s.seed, std::uint64_t{42});
    // --operator replaces the plan's preset, the plan's overrides still apply; --seed wins.
    s = var::resolve(&r.value, {std::string("expert"), 9, std::nullopt}, m);
    QCOMPARE(s.op, std::string("expert"));
    QCOMPARE(s.speed_median, 1.00);
    QCOMPARE(s.speed_sigma, 0.2);
    QCOMPARE(s.pause_mean_s, 0.2);
    QCOMPARE(s.seed, std::uint64_t{9});
    // The resolved settings read back as themselves.
    const json::Value written = var::toJson(s);
    QCOMPARE(var::resolve(&written, {}, m), s);
    QVERIFY(m.empty());
}

void TestVariability::badSettings_data() {
    QTest::addColumn<QString>("value");
    QTest::addColumn<QString>("field");
    QTest::newRow("median 0") << R"({"speed": {"median": 0}})"
                              << "variability.speed.median";
    QTest::newRow("median > 3") << R"({"speed": {"median": 3.5}})"
                                << "variability.speed.median";
    QTest::newRow("sigma < 0") << R"({"speed": {"sigma": -0.1}})"
                               << "variability.speed.sigma";
    QTest::newRow("operator_sigma") << R"({"operator_sigma": 1.5})"
                                    << "variability.operator_sigma";
    QTest::newRow("cv") << R"({"payload": {"cv": 2}})"
                        << "variability.payload.cv";
    QTest::newRow("sigma_deg") << R"({"position": {"sigma_deg": 11}})"
                               << "variability.position.sigma_deg";
    QTest::newRow("sigma_m") << R"({"position": {"sigma_m": -1}})"
                             << "variability.position.sigma_m";
    QTest::newRow("mean_s") << R"({"pause": {"mean_s": 61}})"
                            << "variability.pause.mean_s";
    QTest::newRow("seed fraction") << R"({"seed": 1.5})"
                                   << "variability.seed";
    QTest::newRow("seed negative") << R"({"seed": -1})"
                                   << "variability.seed";
    QTest::newRow("seed 2^53+2") << R"({"seed": 9007199254740994})"
                                 << "variability.seed";
    QTest::newRow("operator") << R"({"operator": "pro"})"
                              << "variability.operator";
    QTest::newRow("unknown key") << R"({"speeed": {}})"
                                 << "variability.speeed";
    QTest::newRow("unknown member") << R"({"speed": {"mean": 1}})"
                                    << "variability.speed.mean";
    QTest::newRow("string") << R"({"payload": {"cv": "0.1"}})"
                            << "variability.payload.cv";
    QTest::newRow("not an object") << R"([1])"
                                   << "variability";
}

void TestVariability::badSettings() {
    QFETCH(QString, value);
    QFETCH(QString, field);
    // In a plan file: the plan does not load, the message names the key.
    std::string text = kPlan;
    text.insert(text.find("\"task_list\""), "\"variability\": " + value.toStdString() + ",\n");
    const io::LoadedPlan l = io::parsePlanText(text, "test", presets());
    QVERIFY(!l.ok());
    bool named = false;
    for (const Message& m : l.messages.items())
        named |= m.severity == Severity::Error && m.field == field.toStdString() &&
                 m.text.find(field.toStdString()) != std::string::npos;
    QVERIFY2(named, qPrintable(lpgtest::allTexts(l.messages)));
    // The largest seed is accepted.
    Messages ok;
    const json::ParseResult r = json::parse(R"({"seed": 9007199254740992})");
    QCOMPARE(var::resolve(&r.value, {}, ok).seed, std::uint64_t{1} << 53);
    QVERIFY(ok.empty());
}

void TestVariability::variantZeroIsTheNominalPlan() {
    for (const char* example : {"material_handler_cycle", "excavator_truck_loading",
                                "tractor_ploughing_pass", "forest_forwarder_cycle"}) {
        io::LoadedPlan l = io::loadPlanFile(lpgtest::examplePath(example), presets());
        QVERIFY(l.ok());
        Plan plan = l.plan;
        plan.cycle_repeats = 3;
        const Schedule nominal = schedulePlan(plan);
        QVERIFY(nominal.ok());
        const var::DerivedVariant v0 = var::deriveVariant(plan, nominal, var::Settings{}, 0);
        QCOMPARE(v0.pauses, 0);
        QCOMPARE(v0.plan.cycle_repeats, 1);
        QCOMPARE(v0.plan.tasks.size(), nominal.instances.size());
        ComputeOptions o;
        o.keep_profile = false;
        const Computation a = compute(plan, o);
        const Computation b = compute(v0.plan, o);
        QVERIFY2(b.ok(), qPrintable(lpgtest::allTexts(b.messages)));
        QVERIFY(std::fabs(b.summary.duration_s - a.summary.duration_s) < 1e-9);
        QVERIFY(std::fabs(b.summary.energy_demand_J / a.summary.energy_demand_J - 1) < 1e-9);
        QVERIFY(std::fabs(b.summary.peak_total_demand.value / a.summary.peak_total_demand.value -
                          1) < 1e-9);
        // Every instance starts where the nominal one does.
        const Schedule sv = schedulePlan(v0.plan);
        for (std::size_t n = 0; n < nominal.instances.size(); ++n)
            QVERIFY(std::fabs(sv.instances[n].start_s - nominal.instances[n].start_s) < 1e-9);
    }
}

void TestVariability::variantAgainstTestDerivation() {
    const Plan plan = parsePlan(kPlan);
    QVERIFY(validatePlan(plan).count(Severity::Error) == 0);
    const Schedule nominal = schedulePlan(plan);
    QVERIFY(nominal.ok());
    var::Settings s; // average, with a between-operator spread
    s.operator_sigma = 0.2;
    s.seed = 2024;
    const std::uint64_t v = 3;
    const var::DerivedVariant d = var::deriveVariant(plan, nominal, s, v);

    // The test's derivation (§2): f_op from uniforms 0, 1; instance n from 2 + 7n … 8 + 7n.
    const std::vector<double> u = uniforms(s.seed, v, 2 + 7 * 12);
    const double fop = std::exp(0.2 * boxMuller(u[0], u[1]));
    QCOMPARE(d.operator_factor, fop);
    const int order[] = {0, 1, 1, 2, 3, 4}; // plan task of each instance of a cycle
    std::vector<Expected> e;
    for (int n = 0; n < 12; ++n) {
        const double* x = u.data() + 2 + 7 * n;
        Expected ex;
        ex.planTask = order[n % 6];
        ex.f = 0.9 * fop * std::exp(0.1 * boxMuller(x[0], x[1]));
        ex.pause = -0.5 * std::log(1 - x[2]);
        ex.loadFactor = std::clamp(1 + 0.1 * boxMuller(x[3], x[4]), 0.5, 1.5);
        ex.nx = 1.0 * boxMuller(x[5], x[6]); // sigma_deg 1: every joint here is an angle
        e.push_back(ex);
    }
    // Pauses: before copy 1 of the appended tasks (1, 3, 4), none before the absolute task 0,
    // the second copy of task 1 or the "simultan" task 2.
    const bool pausedBefore[] = {false, true, false, false, true, true};
    std::vector<int> instanceAt; // derived task index of each instance
    std::size_t k = 0;
    for (int n = 0; n < 12; ++n) {
        if (pausedBefore[n % 6]) {
            const Task& w = d.plan.tasks.at(k++);
            QCOMPARE(w.name, std::string("wait"));
            QCOMPARE(*w.duration_s, e[static_cast<std::size_t>(n)].pause);
            QCOMPARE(w.start, StartMode::Append);
        }
        instanceAt.push_back(static_cast<int>(k++));
    }
    QCOMPARE(d.plan.tasks.size(), k);
    QCOMPARE(d.pauses, 6);

    // Position offsets along each joint in time order: boom = instances 0, 5, 6, 11; arm = 1,
    // 2, 7, 8; swing = 3, 9. value_fin + own d, value_ini + the previous instance's d.
    const std::vector<std::vector<int>> joints = {{0, 5, 6, 11}, {1, 2, 7, 8}, {3, 9}};
    std::vector<double> iniOffset(12, 0), finOffset(12, 0);
    for (const auto& list : joints)
        for (std::size_t j = 0; j < list.size(); ++j) {
            finOffset[static_cast<std::size_t>(list[j])] = e[static_cast<std::size_t>(list[j])].nx;
            if (j > 0)
                iniOffset[static_cast<std::size_t>(list[j])] =
                    e[static_cast<std::size_t>(list[j - 1])].nx;
        }

    for (int n = 0; n < 12; ++n) {
        const Expected& ex = e[static_cast<std::size_t>(n)];
        const Task& nominalTask = plan.tasks[static_cast<std::size_t>(ex.planTask)];
        const Task& t =
            d.plan.tasks[static_cast<std::size_t>(instanceAt[static_cast<std::size_t>(n)])];
        QCOMPARE(t.name, nominalTask.name);
        QCOMPARE(t.repeats, 1);
        QCOMPARE(*t.duration_s, *nominalTask.duration_s / ex.f);
        if (nominalTask.velocity_max)
            QCOMPARE(*t.velocity_max, *nominalTask.velocity_max * ex.f);
        if (nominalTask.load_kg && *nominalTask.load_kg > 0)
            QCOMPARE(*t.load_kg, *nominalTask.load_kg * ex.loadFactor);
        else
            QCOMPARE(t.load_kg.has_value(), nominalTask.load_kg.has_value());
        if (nominalTask.value_fin) {
            QCOMPARE(*t.value_fin, *nominalTask.value_fin + finOffset[static_cast<std::size_t>(n)]);
            QCOMPARE(*t.value_ini, *nominalTask.value_ini + iniOffset[static_cast<std::size_t>(n)]);
        }
    }

    // Starts (§2.3/2.4) on the derived plan's own schedule: the second copy follows the first,
    // "simultan" starts with the previous task's first copy, cycle 2 starts at the latest end
    // of cycle 1 with task 0's time_ini 0 relative to it; appended tasks after their pause.
    const Schedule sv = schedulePlan(d.plan);
    QVERIFY2(sv.ok(), qPrintable(lpgtest::allTexts(sv.messages)));
    auto inst = [&](int n) {
        return sv.instances[static_cast<std::size_t>(instanceAt[static_cast<std::size_t>(n)])];
    };
    double cycle1End = 0;
    for (int n = 0; n < 6; ++n)
        cycle1End = std::max(cycle1End, inst(n).end_s);
    for (int n0 : {0, 6}) {
        const double cycleStart = n0 == 0 ? 0.0 : cycle1End;
        QCOMPARE(inst(n0).start_s, cycleStart);
        QCOMPARE(inst(n0 + 1).start_s, inst(n0).end_s + e[static_cast<std::size_t>(n0 + 1)].pause);
        QCOMPARE(inst(n0 + 2).start_s, inst(n0 + 1).end_s);
        QCOMPARE(inst(n0 + 3).start_s, inst(n0 + 1).start_s);
        const double latest = std::max({inst(n0 + 2).end_s, inst(n0 + 3).end_s});
        QCOMPARE(inst(n0 + 4).start_s, latest + e[static_cast<std::size_t>(n0 + 4)].pause);
        QCOMPARE(inst(n0 + 5).start_s,
                 inst(n0 + 4).end_s + e[static_cast<std::size_t>(n0 + 5)].pause);
    }
    // The same variant twice is the same plan; another variant differs.
    const var::DerivedVariant again = var::deriveVariant(plan, nominal, s, v);
    QCOMPARE(json::write(planToJson(again.plan)), json::write(planToJson(d.plan)));
    const var::DerivedVariant other = var::deriveVariant(plan, nominal, s, v + 1);
    QVERIFY(json::write(planToJson(other.plan)) != json::write(planToJson(d.plan)));
}

void TestVariability::percentilesByHand() {
    // NumPy: np.percentile([10, 1, 4, 2, 3], [5, 50, 95]) = [1.2, 3, 8.8]; std(ddof=1) =
    // sqrt(50/4).
    const var::Stats s = var::statistics({10, 1, 4, 2, 3});
    QCOMPARE(s.n, std::size_t{5});
    QCOMPARE(s.mean, 4.0);
    QVERIFY(std::fabs(s.std - std::sqrt(12.5)) < 1e-15);
    QCOMPARE(s.min, 1.0);
    QCOMPARE(s.max, 10.0);
    QVERIFY(std::fabs(s.p5 - 1.2) < 1e-15);
    QCOMPARE(s.p50, 3.0);
    QVERIFY(std::fabs(s.p95 - 8.8) < 1e-14);
    // Even count: p50 halfway; NaN (null) values are left out.
    const var::Stats t = var::statistics({4, std::nan(""), 1, 2, 3});
    QCOMPARE(t.n, std::size_t{4});
    QCOMPARE(t.p50, 2.5);
    QVERIFY(std::fabs(t.p5 - 1.15) < 1e-15); // h = 3·0.05 = 0.15
    // One value: every percentile is it, std undefined.
    const var::Stats one = var::statistics({7});
    QCOMPARE(one.p5, 7.0);
    QCOMPARE(one.p95, 7.0);
    QVERIFY(std::isnan(one.std));
    QVERIFY(std::isnan(var::statistics({}).mean));
}

void TestVariability::loadDurationCurveByHand() {
    // Samples 0 … 4: at q the (1 − q) quantile: q = 0 → 4, 0.25 → 3, 0.5 → 2, 1 → 0, q = 0.1
    // → h = 4·0.9 = 3.6 → 3.6.
    const std::vector<double> ldc = var::loadDurationCurve({2, 0, 4, 1, 3});
    QCOMPARE(ldc.size(), std::size_t{var::kLdcPoints});
    QCOMPARE(ldc[0], 4.0);
    QCOMPARE(ldc[25], 3.0);
    QCOMPARE(ldc[50], 2.0);
    QCOMPARE(ldc[100], 0.0);
    QVERIFY(std::fabs(ldc[10] - 3.6) < 1e-15);
    // Thousands of samples with both signs and ties (the radix sort) against std::sort.
    std::mt19937_64 rng(5);
    std::normal_distribution<double> dist(20, 30);
    std::vector<double> x(20000);
    for (double& v : x)
        v = std::max(-5.0, dist(rng));
    std::vector<double> sorted = x;
    std::sort(sorted.begin(), sorted.end());
    const std::vector<double> curve = var::loadDurationCurve(x);
    for (int i = 0; i < var::kLdcPoints; ++i)
        QCOMPARE(curve[static_cast<std::size_t>(i)], var::percentile(sorted, 1 - i / 100.0));
    // Non-increasing.
    for (int i = 1; i < var::kLdcPoints; ++i)
        QVERIFY(curve[static_cast<std::size_t>(i)] <= curve[static_cast<std::size_t>(i - 1)]);
}

void TestVariability::bandsByHand() {
    QCOMPARE(var::bandWindow(599, std::nullopt), 1.0);
    QCOMPARE(var::bandWindow(600, std::nullopt), 60.0);
    QCOMPARE(var::bandWindow(30, 5.0), 5.0);
    // A plan of a constant 2-s hold per task: the time bands of an ensemble with no variability
    // (every sigma 0, median 1, no pauses) are the nominal plan's window means, all variants
    // alike: p5 = p50 = p95.
    const Plan plan = parsePlan(kPlan);
    var::Settings s;
    s.speed_median = 1, s.speed_sigma = 0, s.pause_mean_s = 0, s.payload_cv = 0;
    s.position_sigma_deg = 0, s.position_sigma_m = 0;
    var::EnsembleOptions o;
    o.variants = 3;
    o.window_s = 2.0;
    Messages m;
    const var::Ensemble e = var::runEnsemble(plan, s, o, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(e.failed(), std::size_t{0});
    std::vector<double> total;
    ComputeOptions co;
    co.keep_profile = false;
    co.total_demand = &total;
    const Computation c = compute(plan, co);
    // Windows [0, 2), [2, 4) …: samples k·0.01 with k in [200j, 200j + 200).
    const auto windows = static_cast<std::size_t>(std::floor(c.summary.duration_s / 2));
    const var::Curve bands = var::ensembleBands(e);
    QCOMPARE(bands.p50.size(), windows);
    for (std::size_t j = 0; j < windows; ++j) {
        double sum = 0;
        for (std::size_t k = 200 * j; k < 200 * j + 200; ++k)
            sum += total[k] / 1e3;
        QVERIFY(std::fabs(bands.p50[j] - sum / 200) <= 1e-9 * (1 + std::fabs(sum / 200)));
        QCOMPARE(bands.p5[j], bands.p50[j]);
        QCOMPARE(bands.p95[j], bands.p50[j]);
        QCOMPARE(bands.x[j], 2.0 * static_cast<double>(j));
    }
    // Every record equals variant 0's (no variability).
    for (const var::Record& r : e.records)
        QCOMPARE(r.values, e.records[0].values);
}

void TestVariability::threadCountIndependence() {
    io::LoadedPlan l = io::loadPlanFile(lpgtest::examplePath("material_handler_cycle"), presets());
    QVERIFY(l.ok());
    var::Settings s;
    s.seed = 11;
    var::EnsembleOptions o;
    o.variants = 24;
    std::string first;
    for (unsigned threads : {1u, 2u, 5u}) {
        o.threads = threads;
        Messages m;
        const var::Ensemble e = var::runEnsemble(l.plan, s, o, m);
        QVERIFY(!m.hasErrors());
        QCOMPARE(e.records.size(), std::size_t{24});
        const std::string text = json::write(var::ensembleJson(e));
        if (first.empty())
            first = text;
        else
            QCOMPARE(text, first);
    }
}

void TestVariability::shardsMergeToTheWholeEnsemble() {
    io::LoadedPlan l = io::loadPlanFile(lpgtest::examplePath("excavator_truck_loading"), presets());
    QVERIFY(l.ok());
    var::Settings s = *var::preset("novice");
    s.operator_sigma = 0.1;
    var::EnsembleOptions o;
    o.variants = 17;
    Messages m;
    const std::string whole = json::write(var::ensembleJson(var::runEnsemble(l.plan, s, o, m)));
    std::vector<var::Ensemble> parts;
    std::vector<std::string> names;
    for (int k = 1; k <= 4; ++k) {
        o.shard_k = k;
        o.shard_m = 4;
        const var::Ensemble part = var::runEnsemble(l.plan, s, o, m);
        for (const var::Record& r : part.records)
            QCOMPARE(r.variant % 4, std::uint64_t(k - 1));
        // Through the file format, as the command line does.
        const json::ParseResult r = json::parse(json::write(var::ensembleJson(part)));
        QVERIFY(r);
        auto back = var::ensembleFromJson(r.value, "part" + std::to_string(k), m);
        QVERIFY2(back, qPrintable(lpgtest::allTexts(m)));
        parts.push_back(*back);
        names.push_back("part" + std::to_string(k));
    }
    // In any order of the parts.
    std::swap(parts[0], parts[2]);
    std::swap(names[0], names[2]);
    const auto merged = var::mergeEnsembles(parts, names, m);
    QVERIFY2(merged, qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(json::write(var::ensembleJson(*merged)), whole);
}

void TestVariability::mergeRefusesMismatchedParts() {
    io::LoadedPlan l = io::loadPlanFile(lpgtest::examplePath("material_handler_cycle"), presets());
    QVERIFY(l.ok());
    var::Settings s;
    var::EnsembleOptions o;
    o.variants = 6;
    o.shard_m = 2;
    auto part = [&](int k, std::uint64_t seed) {
        o.shard_k = k;
        s.seed = seed;
        Messages m;
        return var::runEnsemble(l.plan, s, o, m);
    };
    const var::Ensemble a = part(1, 1), b = part(2, 1), c = part(2, 2);
    {
        Messages m; // missing variants 1, 3, 5
        QVERIFY(!var::mergeEnsembles({a}, {"a.json"}, m));
        const Message* missing = lpgtest::findCode(m, "ensemble.missing");
        QVERIFY(missing);
        QVERIFY2(missing->text.find("1, 3, 5") != std::string::npos, missing->text.c_str());
    }
    {
        Messages m; // doubled
        QVERIFY(!var::mergeEnsembles({a, b, b}, {"a.json", "b.json", "b2.json"}, m));
        const Message* doubled = lpgtest::findCode(m, "ensemble.doubled");
        QVERIFY(doubled);
        QVERIFY2(doubled->text.find("b.json and b2.json") != std::string::npos,
                 doubled->text.c_str());
    }
    {
        Messages m; // another seed
        QVERIFY(!var::mergeEnsembles({a, c}, {"a.json", "c.json"}, m));
        const Message* other = lpgtest::findCode(m, "ensemble.mismatch");
        QVERIFY(other);
        QVERIFY2(other->text.find("seed") != std::string::npos, other->text.c_str());
    }
    {
        Messages m; // another plan
        Plan changed = l.plan;
        changed.tasks[0].duration_s = 4;
        o.shard_k = 2;
        s.seed = 1;
        const var::Ensemble d = var::runEnsemble(changed, s, o, m);
        QVERIFY(!var::mergeEnsembles({a, d}, {"a.json", "d.json"}, m));
        const Message* other = lpgtest::findCode(m, "ensemble.mismatch");
        QVERIFY(other);
        QVERIFY2(other->text.find("plan") != std::string::npos, other->text.c_str());
    }
    {
        Messages m; // a complete summary is not a part
        o.shard_m = 0;
        const json::Value whole = var::ensembleJson(var::runEnsemble(l.plan, s, o, m));
        QVERIFY(!var::ensembleFromJson(whole, "whole.json", m));
        QVERIFY(lpgtest::findCode(m, "ensemble.format"));
    }
}

void TestVariability::failingVariantsAreRecorded() {
    // Two absolute-timed boom tasks 0.2 s apart: a slower operator makes them overlap.
    const Plan plan = parsePlan(R"({"format": "lpg-plan", "version": 1, "name": "tight",
      "machine": {"preset": "material_handler_35t"},
      "task_list": [
        {"task": "boom_lower", "params": {"time_ini": 0, "duration": 3, "value_ini": 70, "value_fin": 45, "velocity_max": 15}},
        {"task": "boom_lift", "params": {"time_ini": 3.2, "duration": 3, "value_ini": 45, "value_fin": 60, "velocity_max": 15}}
      ]})");
    var::Settings s = *var::preset("novice");
    var::EnsembleOptions o;
    o.variants = 12;
    Messages m;
    const var::Ensemble e = var::runEnsemble(plan, s, o, m);
    QVERIFY(!m.hasErrors());
    QVERIFY(e.records[0].error.empty()); // the nominal plan runs
    const std::size_t failed = e.failed();
    QVERIFY(failed >= 6); // f = 0.75·exp(0.15 n) < 3/3.2 unless n > 1.49
    QVERIFY(failed < e.records.size());
    for (const var::Record& r : e.records) {
        if (r.error.empty())
            continue;
        QVERIFY2(r.error.find("boom") != std::string::npos, r.error.c_str());
        QVERIFY(std::isnan(r.values[0]));
    }
    const json::Value j = var::ensembleJson(e);
    QCOMPARE(j.find("failed")->toNumber(), double(failed));
    QCOMPARE(j.find("variants")->toArray()[1].find("error")->isString(),
             !e.records[1].error.empty());
    // The statistics leave the failed variants out: the min duration is a successful one's.
    std::vector<double> durations;
    for (const var::Record& r : e.records)
        if (r.error.empty())
            durations.push_back(r.values[0]);
    QCOMPARE(j.find("stats")->find("duration_s")->find("min")->toNumber(),
             *std::min_element(durations.begin(), durations.end()));
}

QTEST_GUILESS_MAIN(TestVariability)
#include "test_variability.moc"
