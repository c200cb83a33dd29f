// Measured logs (measurements.md §1, §2): logs whose truth is known — written by the test from a
// plan it computed, with a known lag, seeded Gaussian noise, unit conversions and German column
// names — give the lag back to one sample and metrics equal to the test's own computation over
// its own arrays; the reader's variants (delimiters, decimal comma, BOM, quoted headers, units
// row, s / ms / ISO 8601, any column order, gaps, CRLF); every error of §1 with file, line and
// column and nothing read; the mapping file's errors; resample() and laggedCorrelation() on tiny
// hand-made arrays.

#include "checknear.h"
#include "modeltest.h"

#include "io/library.h"
#include "measure/compare.h"
#include "measure/logmap.h"
#include "measure/logreader.h"
#include "profile/compute.h"
#include "json/jsonparser.h"

#include <QtTest>

#include <QDate>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTime>
#include <QTimeZone>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace lpg;
using namespace lpg::meas;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json::Value parseJson(const std::string& t) {
    const json::ParseResult r = json::parse(t);
    if (!r)
        qFatal("test JSON does not parse: %s", r.error->toString().c_str());
    return r.value;
}

//! A mapping document read without errors.
LogMap mapFrom(const std::string& t) {
    Messages m;
    LogMap map = logMapFromJson(parseJson(t), m);
    if (!m.empty())
        qFatal("test mapping has messages: %s", qPrintable(lpgtest::allTexts(m)));
    return map;
}

//! material_handler_cycle computed with its profile (once).
const Computation& plan() {
    static const Computation c = [] {
        io::LoadedPlan l =
            io::loadPlanFile(io::examplePlanPath("material_handler_cycle"), lpgtest::presets());
        if (!l.ok())
            qFatal("cannot load material_handler_cycle");
        ComputeOptions opt;
        opt.keep_profile = true;
        Computation r = compute(l.plan, opt);
        if (!r.ok())
            qFatal("material_handler_cycle has errors");
        return r;
    }();
    return c;
}

//! A plan channel in display units, as a plain vector.
std::vector<double> simulated(const std::string& name) {
    const Eigen::ArrayXd d = plan().profile.display(name);
    if (d.size() == 0)
        qFatal("no channel %s", name.c_str());
    return std::vector<double>(d.data(), d.data() + d.size());
}

//! The channel's unit as the profile declares it (for resolveUnits).
std::optional<std::string> channelUnit(const std::string& name) {
    const int i = plan().profile.find(name);
    if (i < 0)
        return std::nullopt;
    return plan().profile.layout.specs[static_cast<std::size_t>(i)].unit;
}

//! Shortest round-trip text of a number, with a decimal comma if asked.
std::string num(double v, char decimal = '.') {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    std::string s(buf);
    if (decimal == ',')
        std::replace(s.begin(), s.end(), '.', ',');
    return s;
}

void writeBytes(const QString& path, const std::string& content) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    f.write(content.data(), static_cast<qint64>(content.size()));
}

//! One logged column: the plan channel it mirrors, its header, the log's unit and the
//! conversion from the channel's display unit into the log's (the inverse of the mapping's).
struct LogColumn {
    std::string channel, header, mapping; //!< mapping: the JSON of its "channels" entry
    std::function<double(double)> toLog;
    double sigma; //!< noise [display unit]
};

const std::vector<LogColumn>& truthColumns() {
    static const std::vector<LogColumn> c = {
        {"boom_angle_deg", "Winkel Ausleger [rad]",
         R"({"column": "Winkel Ausleger [rad]", "unit": "rad"})",
         [](double deg) { return deg * std::numbers::pi / 180; }, 0.05},
        {"boom_cyl_pressure_bar", "Druck Auslegerzylinder",
         R"({"column": "Druck Auslegerzylinder", "unit": "MPa"})",
         [](double bar) { return bar / 10; }, 0.5},
        {"total_demand_kW", "Hydraulikleistung gesamt",
         R"({"column": "Hydraulikleistung gesamt", "unit": "W"})",
         [](double kW) { return kW * 1000; }, 0.3},
        {"boom_cyl_length_m", "Zylinderlänge Ausleger",
         R"({"column": "Zylinderlänge Ausleger", "unit": "mm"})", [](double m) { return m * 1000; },
         0.0005},
        {"arm_angle_deg", "Winkel Stiel roh",
         R"({"column": "Winkel Stiel roh", "scale": 2, "offset": -10})",
         [](double deg) { return (deg + 10) / 2; }, 0.05},
        {"boom_cyl_force_kN", "Kraft Zylinder", R"({"column": "Kraft Zylinder", "unit": "N"})",
         [](double kN) { return kN * 1000; }, 0.5},
    };
    return c;
}

//! A log written from the plan: row j at log time j·dt_log holds the plan at j·dt_log − τ
//! (linear between plan samples, the first / last sample outside the plan) plus noise.
struct TruthLog {
    std::string text, mapping;
    std::vector<std::vector<double>> values; //!< per column, display units, NaN in gaps
    std::vector<double> time;
};

struct TruthOptions {
    double lag_s = 1.37;
    double dt_log = 0.01;
    std::size_t extra_rows = 50; //!< rows after the plan's end (at the last value)
    //! Blank rows [first, last] of a column index (empty cell or "NaN").
    struct Blank {
        std::size_t column, first, last;
        bool nan_text;
    };
    std::vector<Blank> blanks;
};

TruthLog truthLog(const TruthOptions& o) {
    const std::vector<LogColumn>& cols = truthColumns();
    const double dt = plan().profile.dt;
    const std::size_t Ns = plan().profile.size;
    const std::size_t rows =
        static_cast<std::size_t>(std::llround((o.lag_s + (Ns - 1) * dt) / o.dt_log)) + 1 +
        o.extra_rows;
    std::mt19937_64 rng(20261218);
    std::normal_distribution<double> gauss(0, 1);
    TruthLog t;
    t.values.assign(cols.size(), std::vector<double>(rows));
    // Columns in another order than the mapping, and an unmapped one ("Öltemperatur").
    const std::vector<std::size_t> order = {3, 1, 5, 0, 4, 2};
    std::vector<std::vector<double>> sim;
    for (const LogColumn& c : cols)
        sim.push_back(simulated(c.channel));
    t.text = "Öltemperatur;Zeit [s]";
    for (std::size_t i : order)
        t.text += ";" + cols[i].header;
    t.text += "\n";
    for (std::size_t j = 0; j < rows; ++j) {
        const double u = static_cast<double>(j) * o.dt_log;
        t.time.push_back(u);
        const double p = std::clamp((u - o.lag_s) / dt, 0.0, static_cast<double>(Ns - 1));
        const std::size_t p0 = std::min(static_cast<std::size_t>(p), Ns - 1);
        const std::size_t p1 = std::min(p0 + 1, Ns - 1);
        const double w = p - static_cast<double>(p0);
        for (std::size_t i = 0; i < cols.size(); ++i) {
            const double exact = w == 0 ? sim[i][p0] : sim[i][p0] + w * (sim[i][p1] - sim[i][p0]);
            t.values[i][j] = exact + cols[i].sigma * gauss(rng);
        }
        for (const TruthOptions::Blank& b : o.blanks)
            if (j >= b.first && j <= b.last)
                t.values[b.column][j] = kNaN;
        t.text += num(20 + 0.001 * static_cast<double>(j), ',') + ";" + num(u, ',');
        for (std::size_t i : order) {
            t.text += ';';
            const double v = t.values[i][j];
            bool nanText = false;
            for (const TruthOptions::Blank& b : o.blanks)
                if (b.column == i && j >= b.first && j <= b.last)
                    nanText = b.nan_text;
            if (std::isfinite(v))
                t.text += num(cols[i].toLog(v), ',');
            else if (nanText)
                t.text += "NaN";
        }
        t.text += "\r\n";
    }
    t.mapping = R"({"format": "lpg-log-map", "version": 1, "delimiter": "auto", "decimal": "auto",
      "time": {"column": "Zeit [s]", "unit": "s"}, "channels": {)";
    for (std::size_t i = 0; i < cols.size(); ++i)
        t.mapping += (i ? ", \"" : "\"") + cols[i].channel + "\": " + cols[i].mapping;
    t.mapping += "}}";
    return t;
}

//! The test's own metrics over s (simulated) and y (measured, NaN = left out).
ChannelMetrics ownMetrics(const std::vector<double>& s, const std::vector<double>& y, double dt,
                          bool power) {
    ChannelMetrics m;
    std::vector<double> S, Y;
    for (std::size_t k = 0; k < s.size(); ++k)
        if (std::isfinite(y[k])) {
            S.push_back(s[k]);
            Y.push_back(y[k]);
        }
    const std::size_t n = S.size();
    m.n = n;
    long double see = 0, sae = 0, sbe = 0, sy = 0, ss = 0;
    double maxe = 0, ymin = Y[0], ymax = Y[0];
    for (std::size_t k = 0; k < n; ++k) {
        const long double e = static_cast<long double>(S[k]) - Y[k];
        see += e * e;
        sae += std::fabs(e);
        sbe += e;
        maxe = std::max(maxe, static_cast<double>(std::fabs(e)));
        sy += Y[k];
        ss += S[k];
        ymin = std::min(ymin, Y[k]);
        ymax = std::max(ymax, Y[k]);
        m.peak_sim = std::max(m.peak_sim, std::fabs(S[k]));
        m.peak_meas = std::max(m.peak_meas, std::fabs(Y[k]));
    }
    m.rmse = static_cast<double>(std::sqrt(see / n));
    m.mae = static_cast<double>(sae / n);
    m.bias = static_cast<double>(sbe / n);
    m.max_abs_error = maxe;
    m.nrmse = m.rmse / (ymax - ymin);
    const long double my = sy / n, ms = ss / n;
    long double syy = 0, sss = 0, ssy = 0;
    for (std::size_t k = 0; k < n; ++k) {
        syy += (Y[k] - my) * (Y[k] - my);
        sss += (S[k] - ms) * (S[k] - ms);
        ssy += (S[k] - ms) * (Y[k] - my);
    }
    m.r = static_cast<double>(ssy / std::sqrt(sss * syy));
    m.r2 = static_cast<double>(1 - see / syy);
    if (power) {
        // Trapezoids of the signed power where both ends are measured [kWh].
        long double es = 0, em = 0;
        for (std::size_t k = 0; k + 1 < s.size(); ++k)
            if (std::isfinite(y[k]) && std::isfinite(y[k + 1])) {
                es += (s[k] + s[k + 1]) / 2 * dt;
                em += (y[k] + y[k + 1]) / 2 * dt;
            }
        m.energy_sim_kWh = static_cast<double>(es / 3600);
        m.energy_meas_kWh = static_cast<double>(em / 3600);
        m.energy_error = static_cast<double>((es - em) / em);
    }
    return m;
}

void checkMetrics(const ChannelMetrics& got, const ChannelMetrics& want) {
    const QByteArray ch = QByteArray::fromStdString(got.channel);
    QVERIFY2(got.n == want.n, ch + ": n " + QByteArray::number(qulonglong(got.n)) + " vs " +
                                  QByteArray::number(qulonglong(want.n)));
    const double tol = 1e-9;
    CHECK_NEAR(got.rmse, want.rmse, tol);
    CHECK_NEAR(got.mae, want.mae, tol);
    CHECK_NEAR(got.max_abs_error, want.max_abs_error, tol);
    CHECK_NEAR(got.bias, want.bias, tol);
    CHECK_NEAR(got.nrmse, want.nrmse, tol);
    CHECK_NEAR(got.r, want.r, tol);
    CHECK_NEAR(got.r2, want.r2, tol);
    CHECK_NEAR(got.peak_sim, want.peak_sim, tol);
    CHECK_NEAR(got.peak_meas, want.peak_meas, tol);
    QCOMPARE(got.energy_sim_kWh.has_value(), want.energy_sim_kWh.has_value());
    if (want.energy_sim_kWh) {
        CHECK_NEAR(*got.energy_sim_kWh, *want.energy_sim_kWh, tol);
        CHECK_NEAR(*got.energy_meas_kWh, *want.energy_meas_kWh, tol);
        QVERIFY(got.energy_error.has_value());
        CHECK_NEAR(*got.energy_error, *want.energy_error, 1e-7);
    }
}

//! Writes `content` into `dir` and reads it with `map`.
Log readText(const QTemporaryDir& dir, const QString& name, const std::string& content,
             const LogMap& map, Messages& m) {
    const QString path = dir.filePath(name);
    writeBytes(path, content);
    return readLog(path.toStdString(), map, m);
}

struct Compared {
    Log log;
    LogMap map;
    Comparison cmp;
    Messages messages;
};

Compared compareTruth(const QTemporaryDir& dir, const TruthLog& t, CompareOptions opt = {}) {
    Compared r;
    r.map = mapFrom(t.mapping);
    resolveUnits(r.map, channelUnit, r.messages);
    if (r.messages.hasErrors())
        return r;
    r.log = readText(dir, QStringLiteral("truth.csv"), t.text, r.map, r.messages);
    if (r.messages.hasErrors())
        return r;
    r.cmp = compareLog(plan().profile, r.log, r.map, opt, r.messages);
    return r;
}

//! The measured series aligned at a whole lag L: y[k] = values[k + L], NaN past the log.
std::vector<double> aligned(const std::vector<double>& v, std::size_t L, std::size_t n) {
    std::vector<double> y(n, kNaN);
    for (std::size_t k = 0; k < n && k + L < v.size(); ++k)
        y[k] = v[k + L];
    return y;
}

const char* kSmallMap = R"({"format": "lpg-log-map", "version": 1,
  "time": {"column": "t", "unit": "s"},
  "channels": {"a_deg": {"column": "A", "scale": 1}, "b_bar": {"column": "B", "scale": 1}}})";

std::string withTimeUnit(const std::string& unit, const std::string& column = "t") {
    std::string s = kSmallMap;
    s.replace(s.find(R"("column": "t", "unit": "s")"), 26,
              "\"column\": \"" + column + "\", \"unit\": \"" + unit + "\"");
    return s;
}

} // namespace

class TestLogCompare : public QObject {
    Q_OBJECT

private slots:
    void lagOfWholeSamples();
    void lagNotAMultiple();
    void gapsInTheTruth();
    void fixedLagAndAlignment();
    void readerVariants_data();
    void readerVariants();
    void timeUnits();
    void iso8601();
    void gapsInTheReader();
    void previewDetects();
    void logErrors_data();
    void logErrors();
    void unitErrors();
    void mappingErrors_data();
    void mappingErrors();
    void mappingRoundTrip();
    void laggedCorrelationByHand();
    void resampleByHand();
};

void TestLogCompare::lagOfWholeSamples() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    TruthOptions o;
    o.lag_s = 1.37; // 137 samples
    const TruthLog t = truthLog(o);
    const Compared r = compareTruth(dir, t);
    QVERIFY2(!r.messages.hasErrors(), qPrintable(lpgtest::allTexts(r.messages)));
    QCOMPARE(r.log.delimiter, ';');
    QCOMPARE(r.log.decimal, ',');
    QVERIFY(!r.log.units_row);
    const double dt = plan().profile.dt;
    const std::size_t Ns = plan().profile.size;
    CHECK_NEAR(r.cmp.lag_s, 1.37, 1e-12);
    // The whole plan is inside the log: the window is the plan.
    CHECK_NEAR(r.cmp.t0, 0, 1e-12);
    CHECK_NEAR(r.cmp.t1, static_cast<double>(Ns - 1) * dt, 1e-12);
    QVERIFY(r.cmp.gaps.empty());
    QCOMPARE(r.cmp.channels.size(), truthColumns().size());
    for (std::size_t i = 0; i < truthColumns().size(); ++i) {
        const LogColumn& c = truthColumns()[i];
        QCOMPARE(r.cmp.channels[i].channel, c.channel);
        QCOMPARE(r.cmp.channels[i].column, c.header);
        const ChannelMetrics want = ownMetrics(simulated(c.channel), aligned(t.values[i], 137, Ns),
                                               dt, c.channel == "total_demand_kW");
        checkMetrics(r.cmp.channels[i], want);
        // The noise is the error: σ back within a few percent, r close to 1.
        QVERIFY2(std::fabs(r.cmp.channels[i].rmse / c.sigma - 1) < 0.05,
                 qPrintable(lpgtest::gotExpected(r.cmp.channels[i].rmse, c.sigma)));
        QVERIFY(r.cmp.channels[i].r > 0.99);
    }
    // The aligned series the CSV writes are the test's own.
    QCOMPARE(r.cmp.measured[0].size(), Ns);
    for (std::size_t k = 0; k < Ns; k += 97)
        CHECK_NEAR(r.cmp.measured[2][k], t.values[2][k + 137], 1e-12);
}

void TestLogCompare::lagNotAMultiple() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const double dt = plan().profile.dt;
    // 1.374 s at the plan's rate, and −0.8333 s on a 200 Hz log.
    for (auto [lag, dtLog] : {std::pair{1.374, 0.01}, std::pair{-0.8333, 0.005}}) {
        TruthOptions o;
        o.lag_s = lag;
        o.dt_log = dtLog;
        o.extra_rows = lag < 0 ? 400 : 50;
        const TruthLog t = truthLog(o);
        const Compared r = compareTruth(dir, t);
        QVERIFY2(!r.messages.hasErrors(), qPrintable(lpgtest::allTexts(r.messages)));
        QVERIFY2(std::fabs(r.cmp.lag_s - lag) <= dt + 1e-12,
                 qPrintable(lpgtest::gotExpected(r.cmp.lag_s, lag)));
        // A lag of −0.8333 s: the plan's first 0.84 s are before the log.
        if (lag < 0) {
            CHECK_NEAR(r.cmp.t0, -r.cmp.lag_s, 1e-12);
            QCOMPARE(r.cmp.channels[0].n,
                     plan().profile.size - static_cast<std::size_t>(std::lround(r.cmp.t0 / dt)));
        }
        for (const ChannelMetrics& m : r.cmp.channels)
            QVERIFY2(m.r > 0.99, m.channel.c_str());
    }
}

void TestLogCompare::gapsInTheTruth() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const double dt = plan().profile.dt;
    const std::size_t Ns = plan().profile.size;
    const std::size_t L = 137;
    TruthOptions o;
    o.lag_s = 1.37;
    // Pressure: 49 empty rows (0.5 s between the rows around them): interpolated.
    // Power: 200 "NaN" rows (2.01 s): a gap. Arm: 99 empty rows, exactly 1 s: interpolated.
    // Force: 120 empty rows (1.21 s) overlapping the power's gap: one merged gap.
    o.blanks = {{1, 800, 848, false},
                {2, 1500, 1699, true},
                {4, 2200, 2298, false},
                {5, 1650, 1769, false}};
    const TruthLog t = truthLog(o);
    const Compared r = compareTruth(dir, t);
    QVERIFY2(!r.messages.hasErrors(), qPrintable(lpgtest::allTexts(r.messages)));
    CHECK_NEAR(r.cmp.lag_s, 1.37, 1e-12);
    // The gaps in plan time: from the last row before to the first after, minus τ, merged.
    QCOMPARE(r.cmp.gaps.size(), std::size_t(1));
    CHECK_NEAR(r.cmp.gaps[0].first, 1499 * 0.01 - 1.37, 1e-9);
    CHECK_NEAR(r.cmp.gaps[0].second, 1770 * 0.01 - 1.37, 1e-9);
    // Interpolated across the short gaps: linear between the rows around them.
    std::vector<std::vector<double>> y(truthColumns().size());
    for (std::size_t i = 0; i < y.size(); ++i)
        y[i] = aligned(t.values[i], L, Ns);
    for (auto [col, a, b] : {std::tuple{1, 799, 849}, std::tuple{4, 2199, 2299}}) {
        const std::size_t c = static_cast<std::size_t>(col);
        for (int j = a + 1; j < b; ++j) {
            const double w = static_cast<double>(j - a) / (b - a);
            y[c][static_cast<std::size_t>(j) - L] = t.values[c][static_cast<std::size_t>(a)] +
                                                    w * (t.values[c][static_cast<std::size_t>(b)] -
                                                         t.values[c][static_cast<std::size_t>(a)]);
        }
    }
    for (std::size_t i = 0; i < y.size(); ++i) {
        const LogColumn& c = truthColumns()[i];
        checkMetrics(r.cmp.channels[i],
                     ownMetrics(simulated(c.channel), y[i], dt, c.channel == "total_demand_kW"));
    }
    QCOMPARE(r.cmp.channels[1].n, Ns);
    QCOMPARE(r.cmp.channels[2].n, Ns - 200);
    QCOMPARE(r.cmp.channels[4].n, Ns);
    QCOMPARE(r.cmp.channels[5].n, Ns - 120);
    for (std::size_t k = 1500 - L; k <= 1699 - L; ++k)
        QVERIFY(std::isnan(r.cmp.measured[2][k]));
}

void TestLogCompare::fixedLagAndAlignment() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const double dt = plan().profile.dt;
    const std::size_t Ns = plan().profile.size;
    TruthOptions o;
    o.lag_s = 1.37;
    const TruthLog t = truthLog(o);
    // --lag fixes τ: 1.00 s, the metrics at that lag.
    CompareOptions fixed;
    fixed.lag_s = 1.0;
    const Compared r = compareTruth(dir, t, fixed);
    QVERIFY2(!r.messages.hasErrors(), qPrintable(lpgtest::allTexts(r.messages)));
    CHECK_NEAR(r.cmp.lag_s, 1.0, 1e-12);
    for (std::size_t i = 0; i < truthColumns().size(); ++i) {
        const LogColumn& c = truthColumns()[i];
        checkMetrics(r.cmp.channels[i],
                     ownMetrics(simulated(c.channel), aligned(t.values[i], 100, Ns), dt,
                                c.channel == "total_demand_kW"));
    }
    // Another reference channel finds the same lag; an unknown one is an error.
    CompareOptions byPressure;
    byPressure.align = "boom_cyl_pressure_bar";
    const Compared p = compareTruth(dir, t, byPressure);
    QVERIFY2(!p.messages.hasErrors(), qPrintable(lpgtest::allTexts(p.messages)));
    CHECK_NEAR(p.cmp.lag_s, 1.37, 1e-12);
    CompareOptions bad;
    bad.align = "boom_cyl_presure_bar";
    const Compared b = compareTruth(dir, t, bad);
    QVERIFY(b.messages.hasErrors());
    QVERIFY(b.cmp.channels.empty());
    QVERIFY2(b.messages.items().front().text.find("did you mean \"boom_cyl_pressure_bar\"") !=
                 std::string::npos,
             b.messages.items().front().text.c_str());
    // A narrow search range that does not hold the lag: the best inside it (its edge).
    CompareOptions narrow;
    narrow.max_lag_s = 0.5;
    const Compared n = compareTruth(dir, t, narrow);
    QVERIFY2(!n.messages.hasErrors(), qPrintable(lpgtest::allTexts(n.messages)));
    CHECK_NEAR(n.cmp.lag_s, 0.5, 1e-12);
}

void TestLogCompare::readerVariants_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("a");
    QTest::addColumn<QString>("b");
    QTest::addColumn<char>("delimiter");
    QTest::addColumn<char>("decimal");
    QTest::addColumn<bool>("unitsRow");
    // Every variant holds t = 0, 0.1, 0.2; A = 1.5, −2.25, 1e3; B = 7, 8, 9.5.
    QTest::newRow("comma, point, LF")
        << QByteArray("t,A,B\n0,1.5,7\n0.1,-2.25,8\n0.2,1e3,9.5\n") << "A"
        << "B" << ',' << '.' << false;
    QTest::newRow("semicolon, comma, CRLF")
        << QByteArray("t;A;B\r\n0;1,5;7\r\n0,1;-2,25;8\r\n0,2;1000;9,5\r\n") << "A"
        << "B" << ';' << ',' << false;
    QTest::newRow("tab, point") << QByteArray("t\tA\tB\n0\t1.5\t7\n0.1\t-2.25\t8\n0.2\t1000\t9.5")
                                << "A"
                                << "B" << '\t' << '.' << false;
    QTest::newRow("tab, comma, CRLF, no final newline")
        << QByteArray("t\tA\tB\r\n0\t1,5\t7\r\n0,1\t-2,25\t8\r\n0,2\t1000\t9,5") << "A"
        << "B" << '\t' << ',' << false;
    QTest::newRow("BOM, quoted headers with a quote inside")
        << QByteArray("\xEF\xBB\xBF\"t\",\"Druck \"\"A\"\" [bar]\",\"B, roh\"\r\n0,1.5,7\r\n"
                      "0.1,-2.25,8\r\n0.2,1000,9.5\r\n")
        << "Druck \"A\" [bar]"
        << "B, roh" << ',' << '.' << false;
    QTest::newRow("units row, semicolon, comma")
        << QByteArray("t;A;B\ns;°;bar\n0;1,5;7\n0,1;-2,25;8\n0,2;1000;9,5\n") << "A"
        << "B" << ';' << ',' << true;
    QTest::newRow("BOM, quoted units row, CRLF")
        << QByteArray("\xEF\xBB\xBF\"t\";\"A\";\"B\"\r\n\"[s]\";\"[deg]\";\"[bar]\"\r\n0;1,5;7\r\n"
                      "0,1;-2,25;8\r\n0,2;1000;9,5\r\n")
        << "A"
        << "B" << ';' << ',' << true;
    QTest::newRow("any order, unmapped columns, spaces")
        << QByteArray("x, B ,y,A,t,z\n9, 7 ,a,1.5,0,\n9,8,b, -2.25 ,0.1,\n9,9.5,c,+1000,0.2,q\n")
        << "A"
        << "B" << ',' << '.' << false;
    QTest::newRow("blank lines and a trailing blank line")
        << QByteArray("t,A,B\n0,1.5,7\n\n0.1,-2.25,8\n0.2,1000,9.5\n\n") << "A"
        << "B" << ',' << '.' << false;
}

void TestLogCompare::readerVariants() {
    QFETCH(QByteArray, content);
    QFETCH(QString, a);
    QFETCH(QString, b);
    QFETCH(char, delimiter);
    QFETCH(char, decimal);
    QFETCH(bool, unitsRow);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    LogMap map = mapFrom(kSmallMap);
    map.channels[0].column = a.toStdString();
    map.channels[1].column = b.toStdString();
    Messages m;
    const Log log = readText(dir, QStringLiteral("v.csv"), content.toStdString(), map, m);
    QVERIFY2(m.empty(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(log.delimiter, delimiter);
    QCOMPARE(log.decimal, decimal);
    QCOMPARE(log.units_row, unitsRow);
    QCOMPARE(log.rows(), std::size_t(3));
    QCOMPARE(log.time, (std::vector<double>{0, 0.1, 0.2}));
    QCOMPARE(log.values.size(), std::size_t(2));
    QCOMPARE(log.values[0], (std::vector<double>{1.5, -2.25, 1000}));
    QCOMPARE(log.values[1], (std::vector<double>{7, 8, 9.5}));
    // The mapping's delimiter and decimal mark given instead of "auto": the same.
    LogMap fixed = map;
    fixed.delimiter = delimiter;
    fixed.decimal = decimal;
    Messages m2;
    const Log again = readText(dir, QStringLiteral("v2.csv"), content.toStdString(), fixed, m2);
    QVERIFY2(m2.empty(), qPrintable(lpgtest::allTexts(m2)));
    QCOMPARE(again.values, log.values);
    // Scale and offset: value·scale + offset.
    map.channels[0].scale = 2;
    map.channels[0].offset = -1;
    Messages m3;
    const Log scaled = readText(dir, QStringLiteral("v3.csv"), content.toStdString(), map, m3);
    QCOMPARE(scaled.values[0], (std::vector<double>{2, -5.5, 1999}));
}

void TestLogCompare::timeUnits() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // Milliseconds, not starting at 0: t = 0 at the first data row.
    {
        Messages m;
        const Log log =
            readText(dir, QStringLiteral("ms.csv"), "ms;A;B\n1500;1;2\n1750;3;4\n2500;5;6\n",
                     mapFrom(withTimeUnit("ms", "ms")), m);
        QVERIFY2(m.empty(), qPrintable(lpgtest::allTexts(m)));
        QCOMPARE(log.time.size(), std::size_t(3));
        CHECK_NEAR(log.time[1], 0.25, 1e-15);
        CHECK_NEAR(log.time[2], 1.0, 1e-15);
        QCOMPARE(log.time[0], 0.0);
    }
    // Seconds with a decimal comma, starting at 100 s.
    {
        Messages m;
        const Log log = readText(dir, QStringLiteral("s.csv"), "t;A;B\n100,5;1;2\n101;3;4\n",
                                 mapFrom(kSmallMap), m);
        QVERIFY2(m.empty(), qPrintable(lpgtest::allTexts(m)));
        QCOMPARE(log.time, (std::vector<double>{0, 0.5}));
    }
}

void TestLogCompare::iso8601() {
    // Absolute values against Qt's calendar.
    const auto epoch = [](int y, int mo, int d, int h, int mi, int s) {
        return static_cast<double>(
            QDateTime(QDate(y, mo, d), QTime(h, mi, s), QTimeZone::utc()).toSecsSinceEpoch());
    };
    struct Case {
        const char* text;
        double want;
    };
    const Case cases[] = {
        {"2026-05-04T10:00:00Z", epoch(2026, 5, 4, 10, 0, 0)},
        {"2026-05-04T10:00:00.125Z", epoch(2026, 5, 4, 10, 0, 0) + 0.125},
        {"2026-05-04 10:00:00", epoch(2026, 5, 4, 10, 0, 0)},
        {"2026-05-04T12:00:00+02:00", epoch(2026, 5, 4, 10, 0, 0)},
        {"2026-05-04T12:30:00.5+0230", epoch(2026, 5, 4, 10, 0, 0) + 0.5},
        {"2026-05-04T08:00:00-02:00", epoch(2026, 5, 4, 10, 0, 0)},
        {"2024-02-29T23:59:59,75Z", epoch(2024, 2, 29, 23, 59, 59) + 0.75},
        {"1970-01-01T00:00:00Z", 0},
        {" 2000-03-01T00:00:00Z ", epoch(2000, 3, 1, 0, 0, 0)},
    };
    for (const Case& c : cases) {
        double s = -1;
        QVERIFY2(parseIso8601(c.text, s), c.text);
        QVERIFY2(std::fabs(s - c.want) < 1e-6,
                 qPrintable(QString(c.text) + ": " + lpgtest::gotExpected(s, c.want)));
    }
    for (const char* bad : {"", "2026-05-04", "2026-05-04T10:00", "2026-13-04T10:00:00Z",
                            "2026-05-04T24:00:00Z", "2026-05-04X10:00:00", "2026-05-04T10:00:00.Z",
                            "2026-05-04T10:00:00+2", "2026-05-04T10:00:00ZZ", "20260504T100000Z",
                            "2026-05-04T10:00:00 Z", "abcd-05-04T10:00:00Z"}) {
        double s = 0;
        QVERIFY2(!parseIso8601(bad, s), bad);
    }
    // A log with ISO 8601 times, mixed offsets, fractions, 'T' and ' ': t from the first row.
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Messages m;
    const Log log = readText(dir, QStringLiteral("iso.csv"),
                             "Zeitstempel,A,B\r\n"
                             "2026-05-04T10:00:00Z,1,2\r\n"
                             "2026-05-04T12:00:00.25+02:00,3,4\r\n"
                             "2026-05-04 10:00:01.5,5,6\r\n"
                             "2026-05-04T10:00:02.000Z,7,8\r\n",
                             mapFrom(withTimeUnit("iso8601", "Zeitstempel")), m);
    QVERIFY2(m.empty(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(log.time.size(), std::size_t(4));
    CHECK_NEAR(log.time[1], 0.25, 1e-9);
    CHECK_NEAR(log.time[2], 1.5, 1e-9);
    CHECK_NEAR(log.time[3], 2.0, 1e-9);
    QCOMPARE(log.values[1], (std::vector<double>{2, 4, 6, 8}));
}

void TestLogCompare::gapsInTheReader() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Messages m;
    const Log log =
        readText(dir, QStringLiteral("gaps.csv"),
                 "t;A;B\n0;1;NaN\n1;;nan\n2; ;2\n3;NAN;\n4;5;\"\"\n", mapFrom(kSmallMap), m);
    QVERIFY2(m.empty(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(log.rows(), std::size_t(5));
    const std::vector<bool> aGap = {false, true, true, true, false};
    const std::vector<bool> bGap = {true, true, false, true, true};
    for (std::size_t k = 0; k < 5; ++k) {
        QCOMPARE(std::isnan(log.values[0][k]), bool(aGap[k]));
        QCOMPARE(std::isnan(log.values[1][k]), bool(bGap[k]));
    }
}

void TestLogCompare::previewDetects() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("p.csv"));
    writeBytes(path, "\xEF\xBB\xBF\"Zeit\";\"Druck \"\"A\"\"\";Leistung\r\ns;MPa;W\r\n0;8,5;-1\r\n"
                     "0,01;8,25;2\r\n0,02;8;3\r\n");
    Messages m;
    const LogPreview p = previewLog(path.toStdString(), 2, m);
    QVERIFY(m.empty());
    QCOMPARE(p.delimiter, ';');
    QCOMPARE(p.decimal, ',');
    QCOMPARE(p.headers, (std::vector<std::string>{"Zeit", "Druck \"A\"", "Leistung"}));
    QCOMPARE(p.units, (std::vector<std::string>{"s", "MPa", "W"}));
    QCOMPARE(p.rows.size(), std::size_t(2));
    QCOMPARE(p.rows[1], (std::vector<std::string>{"0,01", "8,25", "2"}));
    Messages missing;
    previewLog(dir.filePath(QStringLiteral("none.csv")).toStdString(), 5, missing);
    QVERIFY(lpgtest::findCode(missing, "io.read"));
    writeBytes(dir.filePath(QStringLiteral("empty.csv")), "");
    Messages empty;
    previewLog(dir.filePath(QStringLiteral("empty.csv")).toStdString(), 5, empty);
    QVERIFY(lpgtest::findCode(empty, "log.empty"));
}

void TestLogCompare::logErrors_data() {
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("map");
    QTest::addColumn<QString>("code");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("column");
    QTest::addColumn<QString>("says");
    const QString small = QString::fromUtf8(kSmallMap);
    // Header and units row are lines 1 and 2: the bad row below is line 5.
    QTest::newRow("time repeats") << QByteArray("t;A;B\ns;deg;bar\n0;1;2\n0,1;1;2\n0,1;1;2\n")
                                  << small << "log.time_order" << 5 << "t"
                                  << "does not increase";
    QTest::newRow("time goes back, LF, no units row")
        << QByteArray("t,A,B\n0,1,2\n0.2,1,2\n0.1,1,2\n0.3,1,2\n") << small << "log.time_order" << 4
        << "t"
        << "does not increase";
    QTest::newRow("time goes back after a blank line, CRLF")
        << QByteArray("t,A,B\r\n0,1,2\r\n\r\n0.2,1,2\r\n0.1,1,2\r\n") << small << "log.time_order"
        << 5 << "t"
        << "does not increase";
    QString longA = small;
    longA.replace(QStringLiteral(R"("column": "A")"),
                  QStringLiteral(R"("column": "Winkel Ausleger")"));
    QTest::newRow("a mapped column missing")
        << QByteArray("t;Winkel Auslegr;B\n0;1;2\n1;1;2\n") << longA << "log.column" << 1
        << "Winkel Ausleger"
        << "channels.a_deg.column names a column the log does not have (did you mean \"Winkel "
           "Auslegr\"?)";
    QTest::newRow("the time column missing")
        << QByteArray("Zeit [ms];A;B\n0;1;2\n1;1;2\n")
        << QString::fromStdString(withTimeUnit("s", "Zeit [s]")) << "log.column" << 1 << "Zeit [s]"
        << "time.column names a column the log does not have (did you mean \"Zeit [ms]\"?)";
    QTest::newRow("a non-numeric cell")
        << QByteArray("t;A;B\ns;deg;bar\n0;1;2\n1;1;zwei\n") << small << "log.number" << 4 << "B"
        << "\"zwei\" is not a number";
    QTest::newRow("a point and a comma: the point is the mark")
        << QByteArray("t;A;B\n0;1,5;2\n1;1.5;2\n") << small << "log.number" << 2 << "A"
        << "\"1,5\" is not a number";
    QTest::newRow("a non-numeric time")
        << QByteArray("t,A,B\n0,1,2\nx,1,2\n") << small << "log.time" << 3 << "t"
        << "is not a number";
    QTest::newRow("a bad ISO time")
        << QByteArray("t,A,B\n2026-05-04T10:00:00Z,1,2\n2026-05-04T10:00,1,2\n")
        << QString::fromStdString(withTimeUnit("iso8601")) << "log.time" << 3 << "t"
        << "ISO 8601";
    QTest::newRow("a short row") << QByteArray("t,A,B\n0,1,2\n1,1\n") << small << "log.columns" << 3
                                 << ""
                                 << "2 columns";
    QTest::newRow("one data row") << QByteArray("t,A,B\n0,1,2\n") << small << "log.empty" << 0 << ""
                                  << "fewer than two";
}

void TestLogCompare::logErrors() {
    QFETCH(QByteArray, content);
    QFETCH(QString, map);
    QFETCH(QString, code);
    QFETCH(int, line);
    QFETCH(QString, column);
    QFETCH(QString, says);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Messages m;
    const std::string path = dir.filePath(QStringLiteral("bad.csv")).toStdString();
    const Log log = readText(dir, QStringLiteral("bad.csv"), content.toStdString(),
                             mapFrom(map.toStdString()), m);
    QCOMPARE(m.items().size(), std::size_t(1));
    const Message& msg = m.items().front();
    QCOMPARE(QString::fromStdString(msg.code), code);
    QCOMPARE(msg.severity, Severity::Error);
    // One line, naming the file, the line and the column.
    const QString t = QString::fromStdString(msg.text);
    QVERIFY2(!t.contains(QLatin1Char('\n')), qPrintable(t));
    QVERIFY2(t.startsWith(QString::fromStdString(path)), qPrintable(t));
    if (line > 0)
        QVERIFY2(t.contains(QStringLiteral(", line %1").arg(line)), qPrintable(t));
    if (!column.isEmpty())
        QVERIFY2(t.contains(QStringLiteral("column \"%1\"").arg(column)), qPrintable(t));
    QVERIFY2(t.contains(says), qPrintable(t));
    // Nothing read.
    QVERIFY(log.time.empty());
    QVERIFY(log.values.empty());
    // And nothing compared.
    Messages cm;
    const Comparison c = compareLog(plan().profile, log, mapFrom(map.toStdString()), {}, cm);
    QVERIFY(c.channels.empty());
}

void TestLogCompare::unitErrors() {
    // A unit of another dimension and an unknown channel key: errors naming the key, no scale.
    LogMap map = mapFrom(R"({"format": "lpg-log-map", "version": 1,
      "time": {"column": "t", "unit": "s"},
      "channels": {"boom_angle_deg": {"column": "A", "unit": "MPa"},
                   "boom_cyl_pressure_bar": {"column": "B", "unit": "psi"},
                   "boom_angel_deg": {"column": "C", "unit": "deg"},
                   "total_demand_kW": {"column": "P", "unit": "kWh"}}})");
    Messages m;
    resolveUnits(map, channelUnit, m);
    QCOMPARE(m.items().size(), std::size_t(3));
    QCOMPARE(m.items()[0].field, std::string("channels.boom_angle_deg.unit"));
    QCOMPARE(m.items()[0].code, std::string("logmap.unit"));
    QVERIFY2(m.items()[0].text.find("MPa does not fit the channel, whose unit is deg") !=
                 std::string::npos,
             m.items()[0].text.c_str());
    QCOMPARE(m.items()[1].field, std::string("channels.boom_angel_deg"));
    QCOMPARE(m.items()[1].code, std::string("logmap.channel"));
    QCOMPARE(m.items()[2].field, std::string("channels.total_demand_kW.unit"));
    // psi → bar: 6894.757293168361 Pa / 1e5 Pa.
    CHECK_NEAR(map.channels[1].scale, 0.06894757293168361, 1e-15);
    // The conversions of §1, each against the factor worked out here.
    const struct {
        const char* channel;
        const char* unit;
        double scale;
    } conversions[] = {
        {"boom_cyl_pressure_bar", "MPa", 10},
        {"boom_cyl_pressure_bar", "kPa", 0.01},
        {"boom_cyl_pressure_bar", "Pa", 1e-5},
        {"boom_cyl_pressure_bar", "bar", 1},
        {"boom_angle_deg", "rad", 180 / std::numbers::pi},
        {"boom_angle_deg", "°", 1},
        {"boom_cyl_length_m", "mm", 1e-3},
        {"boom_cyl_speed_m_s", "mm/s", 1e-3},
        {"boom_rate_deg_s", "rad/s", 180 / std::numbers::pi},
        {"boom_cyl_force_kN", "N", 1e-3},
        {"boom_torque_kNm", "Nm", 1e-3},
        {"boom_torque_kNm", "kN·m", 1},
        {"total_demand_kW", "W", 1e-3},
        {"payload_kg", "t", 1000},
    };
    for (const auto& c : conversions) {
        LogMap one;
        one.time_column = "t";
        one.channels.push_back({c.channel, "X", c.unit, 1, 0});
        Messages mm;
        resolveUnits(one, channelUnit, mm);
        QVERIFY2(mm.empty(), qPrintable(QString(c.unit) + ": " + lpgtest::allTexts(mm)));
        QVERIFY2(lpgtest::nearRel(one.channels[0].scale, c.scale, 1e-14),
                 qPrintable(QString(c.unit) + ": " +
                            lpgtest::gotExpected(one.channels[0].scale, c.scale)));
    }
}

void TestLogCompare::mappingErrors_data() {
    QTest::addColumn<QString>("doc");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("says");
    const QString head = QStringLiteral(R"({"format": "lpg-log-map", "version": 1, )");
    const QString time = QStringLiteral(R"("time": {"column": "t", "unit": "s"}, )");
    const QString channels = QStringLiteral(R"("channels": {"a_deg": {"column": "A"}})");
    QTest::newRow("unknown top key") << head + time + channels + R"(, "chanels": 1})"
                                     << "chanels"
                                     << "logmap.key"
                                     << "did you mean \"channels\"";
    QTest::newRow("unknown time key")
        << head + R"("time": {"column": "t", "unti": "s"}, )" + channels + "}"
        << "time.unti"
        << "logmap.key"
        << "did you mean \"unit\"";
    QTest::newRow("unknown channel key")
        << head + time + R"("channels": {"a_deg": {"column": "A", "sclae": 2}}})"
        << "channels.a_deg.sclae"
        << "logmap.key"
        << "did you mean \"scale\"";
    QTest::newRow("bad delimiter") << head + R"("delimiter": "|", )" + time + channels + "}"
                                   << "delimiter"
                                   << "logmap.delimiter"
                                   << "|";
    QTest::newRow("bad decimal") << head + R"("decimal": ";", )" + time + channels + "}"
                                 << "decimal"
                                 << "logmap.decimal"
                                 << ";";
    QTest::newRow("bad time unit")
        << head + R"("time": {"column": "t", "unit": "min"}, )" + channels + "}"
        << "time.unit"
        << "logmap.unit"
        << "min";
    QTest::newRow("unknown unit")
        << head + time + R"("channels": {"a_deg": {"column": "A", "unit": "furlong"}}})"
        << "channels.a_deg.unit"
        << "logmap.unit"
        << "unknown unit";
    QTest::newRow("unit and scale")
        << head + time + R"("channels": {"a_deg": {"column": "A", "unit": "rad", "scale": 2}}})"
        << "channels.a_deg"
        << "logmap.unit"
        << "either";
    QTest::newRow("scale not a number")
        << head + time + R"("channels": {"a_deg": {"column": "A", "scale": "2"}}})"
        << "channels.a_deg.scale"
        << "logmap.type"
        << "must be a number";
    QTest::newRow("no column") << head + time + R"("channels": {"a_deg": {"unit": "deg"}}})"
                               << "channels.a_deg.column"
                               << "logmap.column"
                               << "";
    QTest::newRow("no channels") << head + time + R"("channels": {}})"
                                 << "channels"
                                 << "logmap.channels"
                                 << "";
    QTest::newRow("no time") << head + channels + "}"
                             << "time"
                             << "logmap.time"
                             << "";
    QTest::newRow("wrong format") << QStringLiteral(R"({"format": "lpg-plan", "version": 1, )") +
                                         time + channels + "}"
                                  << "format"
                                  << "logmap.format"
                                  << "";
    QTest::newRow("wrong version")
        << QStringLiteral(R"({"format": "lpg-log-map", "version": 2, )") + time + channels + "}"
        << "version"
        << "logmap.version"
        << "";
}

void TestLogCompare::mappingErrors() {
    QFETCH(QString, doc);
    QFETCH(QString, field);
    QFETCH(QString, code);
    QFETCH(QString, says);
    Messages m;
    logMapFromJson(parseJson(doc.toStdString()), m);
    QVERIFY2(m.items().size() == 1, qPrintable(lpgtest::allTexts(m)));
    const Message& msg = m.items().front();
    QCOMPARE(QString::fromStdString(msg.field), field);
    QCOMPARE(QString::fromStdString(msg.code), code);
    QVERIFY2(QString::fromStdString(msg.text).startsWith(field + ": "), msg.text.c_str());
    QVERIFY2(QString::fromStdString(msg.text).contains(says), msg.text.c_str());
}

void TestLogCompare::mappingRoundTrip() {
    const LogMap a = mapFrom(R"({"format": "lpg-log-map", "version": 1, "delimiter": "tab",
      "decimal": ",", "time": {"column": "Zeit", "unit": "iso8601"},
      "channels": {"z_kW": {"column": "P", "unit": "W"},
                   "a_deg": {"column": "Winkel", "scale": 0.5, "offset": 3}}})");
    QCOMPARE(a.delimiter, '\t');
    QCOMPARE(a.decimal, ',');
    QCOMPARE(a.time_unit, TimeUnit::Iso8601);
    // The mapping's order, not the keys' alphabetical one (the first is the reference).
    QCOMPARE(a.channels.size(), std::size_t(2));
    QCOMPARE(a.channels[0].channel, std::string("z_kW"));
    QCOMPARE(a.channels[1].scale, 0.5);
    QCOMPARE(a.channels[1].offset, 3.0);
    Messages m;
    const LogMap b = logMapFromJson(logMapToJson(a), m);
    QVERIFY(m.empty());
    QCOMPARE(b.delimiter, a.delimiter);
    QCOMPARE(b.decimal, a.decimal);
    QCOMPARE(b.time_column, a.time_column);
    QCOMPARE(b.channels[0].channel, std::string("z_kW"));
    QCOMPARE(b.channels[0].unit, std::string("W"));
    QCOMPARE(b.channels[1].offset, 3.0);
}

void TestLogCompare::laggedCorrelationByHand() {
    // b is a delayed by one sample: at lag 1 they are the same series.
    const std::vector<double> a = {1, 3, 2, 5, 4};
    const std::vector<double> b = {0, 1, 3, 2, 5, 4};
    CHECK_NEAR(laggedCorrelation(a, b, 1), 1.0, 1e-15);
    CHECK_NEAR(laggedCorrelation(b, a, -1), 1.0, 1e-15);
    // Lag 0: x = 1 3 2 5 4, y = 0 1 3 2 5; x̄ = 3, ȳ = 2.2; Σdxdy = 6, Σdx² = 10, Σdy² = 14.8.
    CHECK_NEAR(laggedCorrelation(a, b, 0), 6 / std::sqrt(148.0), 1e-15);
    // Lag 2: x = 1 3 2 5 with y = 3 2 5 4: x̄ = 2.75, ȳ = 3.5; Σdxdy = 0.875 − 0.375 − 1.125 + 1.125
    // = 0.5, Σdx² = 8.75, Σdy² = 5.
    CHECK_NEAR(laggedCorrelation(a, b, 2), 0.5 / std::sqrt(8.75 * 5), 1e-15);
    // Anti-correlated.
    CHECK_NEAR(laggedCorrelation({1, 2, 3}, {6, 4, 2}, 0), -1.0, 1e-15);
    // NaN pairs are skipped: (1,0) (3,1) (5,2) … with the NaN pair out: x = 1 3 5 4, y = 0 1 2 5.
    const std::vector<double> an = {1, 3, kNaN, 5, 4};
    // x̄ = 3.25, ȳ = 2; dx = −2.25 −0.25 1.75 0.75, dy = −2 −1 0 3;
    // Σdxdy = 4.5 + 0.25 + 0 + 2.25 = 7, Σdx² = 5.0625 + 0.0625 + 3.0625 + 0.5625 = 8.75, Σdy²
    // = 14.
    CHECK_NEAR(laggedCorrelation(an, {0, 1, 3, 2, 5}, 0), 7 / std::sqrt(8.75 * 14), 1e-15);
    // Fewer than 3 pairs, a constant series, no overlap: NaN.
    QVERIFY(std::isnan(laggedCorrelation({1, 2}, {1, 2}, 0)));
    QVERIFY(std::isnan(laggedCorrelation(a, b, 4)));
    QVERIFY(std::isnan(laggedCorrelation({1, 1, 1, 1}, {1, 2, 3, 4}, 0)));
    QVERIFY(std::isnan(laggedCorrelation(a, b, 10)));
    QVERIFY(std::isnan(laggedCorrelation(a, b, -10)));
    QVERIFY(std::isnan(laggedCorrelation({}, {}, 0)));
}

void TestLogCompare::resampleByHand() {
    // Valid (0, 0) (0.25, 1) (1, 3) (2.5, 6) (3, 5); 0.75 s between 0.25 and 1 (interpolated),
    // 1.5 s between 1 and 2.5 (a gap).
    const std::vector<double> t = {0, 0.25, 0.75, 1.0, 2.5, 3.0};
    const std::vector<double> v = {0, 1, kNaN, 3, 6, 5};
    std::vector<std::pair<double, double>> gaps;
    const std::vector<double> r = resample(t, v, 0.5, 8, 1.0, &gaps);
    QCOMPARE(r.size(), std::size_t(8));
    CHECK_NEAR(r[0], 0, 1e-15);
    CHECK_NEAR(r[1], 1 + 2.0 / 3, 1e-15); // 1 + (0.25/0.75)·2
    CHECK_NEAR(r[2], 3, 1e-15);
    QVERIFY(std::isnan(r[3]));
    QVERIFY(std::isnan(r[4]));
    CHECK_NEAR(r[5], 6, 1e-15);
    CHECK_NEAR(r[6], 5, 1e-15);
    QVERIFY(std::isnan(r[7])); // past the log
    QCOMPARE(gaps.size(), std::size_t(1));
    QCOMPARE(gaps[0], (std::pair<double, double>{1.0, 2.5}));
    // Finer than the log: linear between its rows.
    const std::vector<double> f = resample({0, 1, 2}, {0, 10, 0}, 0.25, 9, 1.0);
    const std::vector<double> want = {0, 2.5, 5, 7.5, 10, 7.5, 5, 2.5, 0};
    for (std::size_t k = 0; k < 9; ++k)
        CHECK_NEAR(f[k], want[k], 1e-15);
    // Leading and trailing gaps longer than maxGap: reported from the log's first / to its last
    // time.
    std::vector<std::pair<double, double>> g2;
    const std::vector<double> lead = resample(
        {0, 0.5, 1, 1.5, 2, 2.5, 4}, {kNaN, kNaN, kNaN, 1, 2, kNaN, kNaN}, 0.5, 9, 1.0, &g2);
    QCOMPARE(g2.size(), std::size_t(2));
    QCOMPARE(g2[0], (std::pair<double, double>{0, 1.5}));
    QCOMPARE(g2[1], (std::pair<double, double>{2, 4}));
    QVERIFY(std::isnan(lead[2]));
    CHECK_NEAR(lead[3], 1, 1e-15);
    CHECK_NEAR(lead[4], 2, 1e-15);
    QVERIFY(std::isnan(lead[5]));
    // A gap of exactly maxGap is interpolated; the identity on an exact grid.
    std::vector<std::pair<double, double>> g3;
    const std::vector<double> exact = resample({0, 1, 2}, {4, 8, 2}, 1.0, 3, 1.0, &g3);
    QCOMPARE(exact, (std::vector<double>{4, 8, 2}));
    QVERIFY(g3.empty());
    // Nothing valid: all NaN, the whole log a gap.
    std::vector<std::pair<double, double>> g4;
    const std::vector<double> none = resample({0, 1}, {kNaN, kNaN}, 0.5, 3, 1.0, &g4);
    QVERIFY(std::all_of(none.begin(), none.end(), [](double x) { return std::isnan(x); }));
    QCOMPARE(g4.size(), std::size_t(1));
}

QTEST_GUILESS_MAIN(TestLogCompare)
#include "test_logcompare.moc"
