// Display decimation (model/profile/decimate.h): the min/max per pixel column keeps every
// local extreme of the full profile visible, in time order, on random profiles and sub-ranges;
// the sample window of a time range; the trapezoid energy against the core's summary.

#include "profile/decimate.h"

#include "modeltest.h"

#include "io/library.h"
#include "profile/compute.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>

using namespace lpg;

namespace {

//! A random profile: a few sines of random frequency, steps, spikes one sample wide and
//! plateaus (equal neighbours), so extremes come in every shape.
std::vector<double> randomProfile(std::mt19937_64& rng, std::size_t n) {
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> v(n, 0.0);
    const int waves = 1 + static_cast<int>(u(rng) * 4);
    for (int w = 0; w < waves; ++w) {
        const double f = std::pow(10.0, -3 + 3 * u(rng)); // cycles per sample
        const double a = 10 * u(rng);
        const double p = 6.3 * u(rng);
        for (std::size_t k = 0; k < n; ++k)
            v[k] += a * std::sin(2 * M_PI * f * static_cast<double>(k) + p);
    }
    const int spikes = static_cast<int>(u(rng) * 20);
    for (int s = 0; s < spikes; ++s)
        v[static_cast<std::size_t>(u(rng) * static_cast<double>(n - 1))] += 40 * (u(rng) - 0.5);
    if (u(rng) < 0.5) { // a plateau and a step
        const std::size_t a = static_cast<std::size_t>(u(rng) * static_cast<double>(n / 2));
        const std::size_t b = std::min(n, a + 1 + static_cast<std::size_t>(u(rng) * 200));
        std::fill(v.begin() + static_cast<std::ptrdiff_t>(a),
                  v.begin() + static_cast<std::ptrdiff_t>(b), 3.0);
        for (std::size_t k = b; k < n; ++k)
            v[k] += 5;
    }
    return v;
}

//! Bucket of sample k, as decimateMinMax splits [first, last) into `columns` buckets.
std::size_t bucketOf(std::size_t k, SampleRange r, std::size_t columns) {
    const std::size_t n = r.size();
    // The largest c with first + ⌊c·n/columns⌋ ≤ k.
    std::size_t c = (k - r.first) * columns / n;
    while (c + 1 < columns && r.first + (c + 1) * n / columns <= k)
        ++c;
    while (c > 0 && r.first + c * n / columns > k)
        --c;
    return c;
}

} // namespace

class TestDecimate : public QObject {
    Q_OBJECT

private slots:
    void keepsEveryLocalExtreme();
    void smallRangesAreKeptWhole();
    void sampleRangeCoversTheWindow_data();
    void sampleRangeCoversTheWindow();
    void trapezoidMatchesTheSummary();
};

// Property test: for random profiles, sub-ranges and widths, the kept samples are strictly
// increasing, include both ends, are at most 2·columns + 2, and every local minimum and
// maximum of the full profile inside the range is drawn: its pixel column holds a kept
// sample at least as extreme (the drawn envelope of each column is the full one).
void TestDecimate::keepsEveryLocalExtreme() {
    std::mt19937_64 rng(20250301);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<std::size_t> kept;
    for (int trial = 0; trial < 400; ++trial) {
        const std::size_t n = 3 + static_cast<std::size_t>(std::pow(10.0, 1 + 4.5 * u(rng)));
        const std::vector<double> v = randomProfile(rng, n);
        SampleRange r{0, n};
        if (u(rng) < 0.6) { // a zoomed sub-range
            const std::size_t a = static_cast<std::size_t>(u(rng) * static_cast<double>(n - 2));
            const std::size_t b =
                a + 2 + static_cast<std::size_t>(u(rng) * static_cast<double>(n - a - 2));
            r = {a, b};
        }
        const std::size_t columns = 1 + static_cast<std::size_t>(u(rng) * 2000);
        decimateMinMax(v, r, columns, kept);

        QVERIFY(!kept.empty());
        QCOMPARE(kept.front(), r.first);
        QCOMPARE(kept.back(), r.last - 1);
        QVERIFY(kept.size() <= 2 * columns + 2);
        QVERIFY(std::is_sorted(kept.begin(), kept.end()));
        QVERIFY(std::adjacent_find(kept.begin(), kept.end()) == kept.end()); // strictly

        if (r.size() <= 2 * columns) {
            QCOMPARE(kept.size(), r.size());
            continue;
        }
        // Envelope per column: the minimum and maximum of the kept samples of each column.
        std::vector<double> lo(columns, INFINITY), hi(columns, -INFINITY);
        std::vector<double> fullLo(columns, INFINITY), fullHi(columns, -INFINITY);
        for (std::size_t k : kept) {
            QVERIFY(k >= r.first && k < r.last);
            const std::size_t c = bucketOf(k, r, columns);
            lo[c] = std::min(lo[c], v[k]);
            hi[c] = std::max(hi[c], v[k]);
        }
        for (std::size_t k = r.first; k < r.last; ++k) {
            const std::size_t c = bucketOf(k, r, columns);
            fullLo[c] = std::min(fullLo[c], v[k]);
            fullHi[c] = std::max(fullHi[c], v[k]);
        }
        for (std::size_t c = 0; c < columns; ++c) {
            QCOMPARE(lo[c], fullLo[c]);
            QCOMPARE(hi[c], fullHi[c]);
        }
        // Every local extreme (≥/≤ both neighbours, not constant there) is drawn.
        for (std::size_t k = std::max<std::size_t>(r.first, 1); k + 1 < std::min(r.last, n); ++k) {
            const bool isMax = v[k] >= v[k - 1] && v[k] >= v[k + 1];
            const bool isMin = v[k] <= v[k - 1] && v[k] <= v[k + 1];
            const std::size_t c = bucketOf(k, r, columns);
            if (isMax)
                QVERIFY2(hi[c] >= v[k], qPrintable(QStringLiteral("max at %1 lost").arg(k)));
            if (isMin)
                QVERIFY2(lo[c] <= v[k], qPrintable(QStringLiteral("min at %1 lost").arg(k)));
        }
        // The global extremes of the range are kept as samples, not just bounded.
        const auto [mn, mx] = std::minmax_element(v.begin() + static_cast<std::ptrdiff_t>(r.first),
                                                  v.begin() + static_cast<std::ptrdiff_t>(r.last));
        const auto has = [&](double x) {
            return std::any_of(kept.begin(), kept.end(), [&](std::size_t k) { return v[k] == x; });
        };
        QVERIFY(has(*mn));
        QVERIFY(has(*mx));
    }
}

void TestDecimate::smallRangesAreKeptWhole() {
    const std::vector<double> v = {0, 1, 0, 1, 0, 1, 0};
    QCOMPARE(decimateMinMax(v, {0, 7}, 4), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
    QCOMPARE(decimateMinMax(v, {2, 5}, 10), (std::vector<std::size_t>{2, 3, 4}));
    QCOMPARE(decimateMinMax(v, {5, 99}, 10), (std::vector<std::size_t>{5, 6})); // clamped
    QVERIFY(decimateMinMax(v, {4, 4}, 10).empty());
    QVERIFY(decimateMinMax({}, {0, 10}, 10).empty());
    // One column: first, the extremes in time order, last.
    const std::vector<double> w = {5, 9, 7, 1, 6, 4};
    QCOMPARE(decimateMinMax(w, {0, 6}, 1), (std::vector<std::size_t>{0, 1, 3, 5}));
}

void TestDecimate::sampleRangeCoversTheWindow_data() {
    QTest::addColumn<double>("t0");
    QTest::addColumn<double>("t1");
    QTest::addColumn<int>("first");
    QTest::addColumn<int>("last");
    // Grid: 101 samples, dt = 0.1 s (0 … 10 s).
    QTest::newRow("all") << 0.0 << 10.0 << 0 << 101;
    QTest::newRow("beyond both ends") << -5.0 << 50.0 << 0 << 101;
    QTest::newRow("on samples") << 2.0 << 3.0 << 20 << 31;
    QTest::newRow("between samples") << 2.05 << 2.95 << 20 << 31;
    QTest::newRow("inside one interval") << 2.01 << 2.02 << 20 << 22;
    QTest::newRow("after the end") << 20.0 << 30.0 << 100 << 101;
    QTest::newRow("reversed") << 3.0 << 2.0 << 0 << 0;
}

void TestDecimate::sampleRangeCoversTheWindow() {
    QFETCH(double, t0);
    QFETCH(double, t1);
    QFETCH(int, first);
    QFETCH(int, last);
    const SampleRange r = sampleRange(t0, t1, 0.1, 101);
    QCOMPARE(static_cast<int>(r.first), first);
    QCOMPARE(static_cast<int>(r.last), last);
    QVERIFY(sampleRange(0, 1, 0.1, 0).empty());
}

// The energy between two cursors is the trapezoid over the full-resolution samples; over the
// whole plan it is the summary's energy (same rule), in total and per actuator.
void TestDecimate::trapezoidMatchesTheSummary() {
    io::LoadedPlan l =
        io::loadPlanFile(io::examplePlanPath("material_handler_cycle"), lpgtest::presets());
    QVERIFY(l.ok());
    const Computation c = compute(l.plan);
    QVERIFY(c.ok());
    const Profile& p = c.profile;
    const auto& total = p.columns[p.layout.total_demand];
    const double all = trapezoid(std::span(total.data(), static_cast<std::size_t>(total.size())), 0,
                                 p.size - 1, p.dt);
    QVERIFY(std::abs(all - c.summary.energy_demand_J) <= 1e-9 * std::abs(all) + 1e-9);
    for (std::size_t a = 0; a < p.layout.demands.size(); ++a) {
        const auto& col = p.columns[p.layout.demands[a]];
        const double e = trapezoid(std::span(col.data(), static_cast<std::size_t>(col.size())), 0,
                                   p.size - 1, p.dt);
        const ActuatorSummary* s =
            c.summary.findActuator(p.layout.specs[p.layout.demands[a]].actuator);
        QVERIFY(s);
        QVERIFY2(std::abs(e - s->energy_demand_J) <= 1e-9 * std::abs(e) + 1e-6,
                 qPrintable(QString::number(e - s->energy_demand_J)));
    }
    QCOMPARE(trapezoid(std::span(total.data(), 3), 2, 1, p.dt), 0.0);
    const std::vector<double> ramp = {0, 1, 2, 3};
    QCOMPARE(trapezoid(ramp, 0, 3, 0.5), 2.25);
    QCOMPARE(trapezoid(ramp, 1, 99, 1.0), 4.0); // clamped to the last sample
}

QTEST_MAIN(TestDecimate)
#include "test_decimate.moc"
