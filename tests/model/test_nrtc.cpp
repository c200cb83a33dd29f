// The NRTC-like export against powertrain.md §3.4 and §4 T8: the header lines, the maximum test
// speed as the argmax of n̂² + P̂² on the generic lug curve of §2.1 (searched here on a fine grid,
// with the lug table typed in from the spec), the ISO 8178 C1 mode shares on a hand-made engine
// trace, and the round trip: denormalising the exported cycle with the header's lug curve
// (40 CFR 1065.515) gives the 1-s means of the engine power back within 0.1 %, for a
// constant-speed engine, a drooping one and a diesel-electric generator set. The 1-s means are
// taken here from the profile's prime_mover_kW and engine_speed_rpm channels.

#include "modeltest.h"

#include "io/library.h"
#include "powertrain/components.h"
#include "powertrain/nrtc.h"
#include "powertrain/powertrainjson.h"
#include "profile/compute.h"
#include "json/jsonparser.h"

#include <QtTest>

#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace lpg;
using namespace lpg::pt;

namespace {

// §2.1 generic lug curve: T_max/T_r at n̂ = n/n_r, linear between, T_r = P_r/ω_r.
constexpr std::array<double, 6> kLugN = {0.45, 0.55, 0.70, 0.85, 1.00, 1.07};
constexpr std::array<double, 6> kLugT = {0.75, 0.95, 1.20, 1.18, 1.00, 0.0};

double rpmToRad(double n) {
    return n * std::numbers::pi / 30;
}

//! T_max/T_r of the spec's table at n̂ (only inside the table).
double lugRatio(double nHat) {
    for (std::size_t i = 1; i < kLugN.size(); ++i)
        if (nHat <= kLugN[i])
            return kLugT[i - 1] +
                   (kLugT[i] - kLugT[i - 1]) * (nHat - kLugN[i - 1]) / (kLugN[i] - kLugN[i - 1]);
    return 0;
}

//! Linear interpolation in the points of a header line (clamped at the ends).
double interpolateLug(const std::vector<double>& n, const std::vector<double>& T, double x) {
    if (x <= n.front())
        return T.front();
    for (std::size_t i = 1; i < n.size(); ++i)
        if (x <= n[i])
            return T[i - 1] + (T[i] - T[i - 1]) * (x - n[i - 1]) / (n[i] - n[i - 1]);
    return T.back();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        out.push_back(l);
    return out;
}

//! "a, b, c" → numbers.
std::vector<double> numberList(const std::string& s) {
    std::vector<double> v;
    std::istringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        v.push_back(std::stod(item));
    return v;
}

//! The value of a "# key: value" header line, or empty.
std::string headerValue(const std::vector<std::string>& l, const std::string& key) {
    const std::string prefix = "# " + key + ": ";
    for (const std::string& s : l)
        if (s.rfind(prefix, 0) == 0)
            return s.substr(prefix.size());
    return {};
}

EngineParams engine(double P_r, double n_r, double n_idle) {
    EngineParams e;
    e.P_r_kW = P_r;
    e.n_r_rpm = n_r;
    e.n_work_rpm = n_r;
    e.n_idle_rpm = n_idle;
    return e;
}

//! The argmax of n̂² + P̂² over the lug curve, on a 0.001 rpm grid, normalised either by the
//! rated point (n_r, P_r) or, as 40 CFR 1065.610 does, by the speed and power of the maximum
//! power point.
double mtsByHand(double n_r, bool byMaxPower) {
    const double lo = kLugN.front() * n_r, hi = kLugN.back() * n_r;
    const double step = 0.001;
    const auto count = static_cast<long>((hi - lo) / step);
    auto power = [&](double n) { return lugRatio(n / n_r) * n / n_r; }; // P/P_r
    double nNorm = n_r, pNorm = 1;
    if (byMaxPower) {
        pNorm = 0;
        for (long i = 0; i <= count; ++i) {
            const double n = lo + static_cast<double>(i) * step;
            if (power(n) > pNorm) {
                pNorm = power(n);
                nNorm = n;
            }
        }
    }
    double best = -1, mts = 0;
    for (long i = 0; i <= count; ++i) {
        const double n = lo + static_cast<double>(i) * step;
        const double v = std::pow(n / nNorm, 2) + std::pow(power(n) / pNorm, 2);
        if (v > best) {
            best = v;
            mts = n;
        }
    }
    return mts;
}

const PowertrainDefaults& defaults() {
    return lpgtest::powertrainDefaults();
}

} // namespace

class TestNrtc : public QObject {
    Q_OBJECT
private slots:
    void maximumTestSpeedIsTheArgmax_data();
    void maximumTestSpeedIsTheArgmax();
    void headerLines();
    void c1ModeShares();
    void roundTrip_data();
    void roundTrip();
};

void TestNrtc::maximumTestSpeedIsTheArgmax_data() {
    QTest::addColumn<double>("P_r");
    QTest::addColumn<double>("n_r");
    QTest::newRow("material handler 140 kW 1800 rpm") << 140.0 << 1800.0;
    QTest::newRow("wheel loader 180 kW 2000 rpm") << 180.0 << 2000.0;
    QTest::newRow("forklift IC 36 kW 2400 rpm") << 36.0 << 2400.0;
}

// §3.4 step 3: MTS maximises n̂² + P̂² on the lug curve. On the generic curve P/P_r peaks at
// 1.0083 (n̂ = 0.9167), but n̂² + P̂² peaks at the rated corner n̂ = 1 (value 2; 2.17 with the
// 1065.610 normalisation by the maximum-power point): either way MTS = n_r.
void TestNrtc::maximumTestSpeedIsTheArgmax() {
    QFETCH(double, P_r);
    QFETCH(double, n_r);
    const EngineParams e = engine(P_r, n_r, 800);
    const double byRated = mtsByHand(n_r, false);
    const double byMaxPower = mtsByHand(n_r, true);
    QVERIFY2(std::fabs(byRated - n_r) < 0.01, qPrintable(QString::number(byRated)));
    QVERIFY2(std::fabs(byMaxPower - n_r) < 0.01, qPrintable(QString::number(byMaxPower)));
    const double mts = maximumTestSpeed(e);
    QVERIFY2(std::fabs(mts - byRated) <= 0.1, qPrintable(QString::number(mts, 'g', 12)));
    // The lug curve the export uses is the spec's table.
    const double T_r = P_r * 1e3 / rpmToRad(n_r);
    const auto lug = lugCurve(e);
    for (std::size_t i = 0; i < kLugN.size(); ++i) {
        QVERIFY(std::fabs(lug[i][0] - kLugN[i] * n_r) < 1e-9);
        QVERIFY(std::fabs(lug[i][1] - kLugT[i] * T_r) < 1e-9 * T_r);
        QVERIFY(std::fabs(maxTorque(e, kLugN[i] * n_r) - kLugT[i] * T_r) < 1e-9 * T_r);
    }
}

// §3.4: the header of `#` lines, in the spec's order, then the column line.
void TestNrtc::headerLines() {
    const EngineParams e = engine(140, 1800, 800);
    EngineSeconds s;
    s.P_e = {70e3, -1e3};
    s.n = {1700, 1700};
    const std::vector<std::string> l = lines(nrtcCsv(nrtcExport(e, s)));
    QVERIFY(l.size() >= 9);
    QCOMPARE(QString::fromStdString(l[0]), QStringLiteral("# n_idle_rpm: 800"));
    QCOMPARE(QString::fromStdString(l[1]), QStringLiteral("# mts_rpm: 1800"));
    QCOMPARE(QString::fromStdString(l[2]), QStringLiteral("# n_r_rpm: 1800"));
    QCOMPARE(QString::fromStdString(l[3]), QStringLiteral("# P_r_kW: 140"));
    // 0.45 … 1.07 × 1800 rpm.
    QCOMPARE(QString::fromStdString(l[4]),
             QStringLiteral("# lug_curve_n_rpm: 810, 990, 1260, 1530, 1800, 1926"));
    const std::string tPrefix = "# lug_curve_T_Nm: ";
    QVERIFY2(l[5].rfind(tPrefix, 0) == 0, l[5].c_str());
    const std::vector<double> T = numberList(l[5].substr(tPrefix.size()));
    QCOMPARE(T.size(), kLugT.size());
    const double T_r = 140e3 / rpmToRad(1800); // 742.72 N m
    for (std::size_t i = 0; i < T.size(); ++i)
        QVERIFY2(std::fabs(T[i] - kLugT[i] * T_r) <= 1e-8 * T_r,
                 qPrintable(QStringLiteral("%1: %2").arg(i).arg(T[i])));
    // Further `#` lines may follow (the C1 shares); then the columns and one row per second.
    std::size_t k = 6;
    while (k < l.size() && l[k].rfind("#", 0) == 0)
        ++k;
    QVERIFY(k + 2 < l.size());
    QCOMPARE(QString::fromStdString(l[k]), QStringLiteral("time_s,speed_pct,torque_pct"));
    // 1700 rpm: 100·(1700 − 800)/(1800 − 800) = 90 %; 70 kW at 1700 rpm = 393.2 N m of
    // T_max(1700) = T_r·(1.18 + (1.00 − 1.18)·(0.9444 − 0.85)/0.15) = 1.0667·T_r.
    const QStringList r0 = QString::fromStdString(l[k + 1]).split(QLatin1Char(','));
    QCOMPARE(r0.size(), 3);
    QCOMPARE(r0[0], QStringLiteral("0"));
    QVERIFY(std::fabs(r0[1].toDouble() - 90) < 1e-9);
    const double Tmax = T_r * lugRatio(1700.0 / 1800);
    QVERIFY(std::fabs(r0[2].toDouble() - 100 * 70e3 / rpmToRad(1700) / Tmax) < 1e-5);
    QCOMPARE(QString::fromStdString(l[k + 2]), QStringLiteral("1,90,M"));
}

// §3.4: the time share of each C1 mode (nearest mode in (%n, %T)); weights 0.15/0.15/0.15/0.10
// at rated speed 100/75/50/10 %, 0.10/0.10/0.10 at the intermediate speed (the lug curve's
// torque peak, 0.70·n_r) 100/75/50 %, 0.15 at idle. The trace: 20 s placed on the modes.
void TestNrtc::c1ModeShares() {
    const EngineParams e = engine(140, 1800, 800);
    const double T_r = 140e3 / rpmToRad(1800);
    EngineSeconds s;
    auto seconds = [&](int count, double n, double torqueOfMax) {
        for (int i = 0; i < count; ++i) {
            s.n.push_back(n);
            s.P_e.push_back(torqueOfMax * T_r * lugRatio(n / 1800) * rpmToRad(n));
        }
    };
    seconds(3, 1800, 1.00); // rated 100 %
    seconds(2, 1800, 0.74); // rated 75 %
    seconds(1, 1800, 0.52); // rated 50 %
    seconds(4, 1800, 0.12); // rated 10 %
    seconds(2, 1260, 0.98); // intermediate 100 %
    seconds(1, 1260, 0.77); // intermediate 75 %
    seconds(2, 1260, 0.49); // intermediate 50 %
    seconds(3, 810, 0.03);  // idle (0.45·n_r, 1 % above low idle)
    s.n.push_back(1700);    // motoring: fuel cut, counted at idle (the spec names no mode
    s.P_e.push_back(-5e3);  // for "M"; the closed-throttle point is C1's idle)
    s.n.push_back(1700);
    s.P_e.push_back(0); // P_e ≤ 0 is "M"
    const NrtcExport x = nrtcExport(e, s);
    QCOMPARE(x.rows.size(), std::size_t{20});
    const double inter = 100 * (0.70 * 1800 - 800) / (1800 - 800); // 46 %
    const std::array<std::array<double, 4>, 8> expected = {{{100, 100, 0.15, 3.0 / 20},
                                                            {100, 75, 0.15, 2.0 / 20},
                                                            {100, 50, 0.15, 1.0 / 20},
                                                            {100, 10, 0.10, 4.0 / 20},
                                                            {inter, 100, 0.10, 2.0 / 20},
                                                            {inter, 75, 0.10, 1.0 / 20},
                                                            {inter, 50, 0.10, 2.0 / 20},
                                                            {0, 0, 0.15, 5.0 / 20}}};
    double shares = 0, weights = 0;
    for (std::size_t m = 0; m < expected.size(); ++m) {
        const C1Mode& got = x.modes[m];
        QVERIFY2(std::fabs(got.speed_pct - expected[m][0]) < 1e-9,
                 qPrintable(QStringLiteral("mode %1 speed %2").arg(m).arg(got.speed_pct)));
        QCOMPARE(got.torque_pct, expected[m][1]);
        QCOMPARE(got.weight, expected[m][2]);
        QVERIFY2(std::fabs(got.share - expected[m][3]) < 1e-12,
                 qPrintable(QStringLiteral("mode %1 share %2").arg(m).arg(got.share)));
        shares += got.share;
        weights += got.weight;
    }
    QVERIFY(std::fabs(shares - 1) < 1e-12);
    QVERIFY(std::fabs(weights - 1) < 1e-12);
    // The rows: %n and %T of their seconds, "M" when motoring.
    QVERIFY(std::fabs(x.rows[0].speed_pct - 100) < 1e-9);
    QVERIFY(std::fabs(x.rows[0].torque_pct - 100) < 1e-9);
    QVERIFY(std::fabs(x.rows[10].speed_pct - inter) < 1e-9);
    QVERIFY(std::fabs(x.rows[10].torque_pct - 98) < 1e-9);
    QVERIFY(std::fabs(x.rows[15].speed_pct - 1) < 1e-9);
    QVERIFY(x.rows[18].motoring && x.rows[19].motoring && !x.rows[17].motoring);
    for (std::size_t k = 0; k < x.rows.size(); ++k)
        QCOMPARE(x.rows[k].time_s, static_cast<double>(k));
}

void TestNrtc::roundTrip_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<QString>("machineType");
    QTest::addColumn<QString>("variant"); // "" = the machine type's default
    QTest::addColumn<int>("repeats");
    // The material handler's engine holds 1700 rpm; the wheel loader's droops (§2.5).
    auto row = [](const char* name, const char* example, const char* type, const char* variant,
                  int repeats) {
        QTest::newRow(name) << QString::fromUtf8(example) << QString::fromUtf8(type)
                            << QString::fromUtf8(variant) << repeats;
    };
    row("material handler LS diesel, constant speed, 3 cycles", "material_handler_cycle",
        "material_handler", "", 3);
    row("material handler EH diesel-electric", "material_handler_cycle", "material_handler",
        R"({"supply": "electro_hydraulic", "drive": "diesel_electric"})", 1);
    row("wheel loader LS diesel, droop, 2 cycles", "wheel_loader_v_cycle", "wheel_loader", "", 2);
    row("forwarder open centre HVO", "forest_forwarder_cycle", "forest_forwarder",
        R"({"supply": "open_centre", "drive": "hvo", "fuel": "hvo"})", 1);
}

// §4 T8: n = %n·(MTS − n_idle)/100 + n_idle, T = %T·T_max(n)/100 with the header's lug curve;
// P = T·ω gives the 1-s mean engine power back within 0.1 %, and "M" marks P_e ≤ 0.
void TestNrtc::roundTrip() {
    QFETCH(QString, example);
    QFETCH(QString, machineType);
    QFETCH(QString, variant);
    QFETCH(int, repeats);
    io::LoadedPlan lp =
        io::loadPlanFile(io::examplePlanPath(example.toStdString()), lpgtest::presets());
    QVERIFY2(lp.ok(), qPrintable(lpgtest::allTexts(lp.messages)));
    QCOMPARE(QString::fromStdString(std::string(lp.plan.machine.machine->type().id)), machineType);
    Messages m;
    json::Value v{json::Object{}};
    if (!variant.isEmpty()) {
        const json::ParseResult r = json::parse(variant.toStdString());
        QVERIFY(r);
        v = r.value;
    }
    const std::vector<PowertrainConfig> configs =
        planVariants(&v, nullptr, machineType.toStdString(), defaults(), m);
    QVERIFY2(!m.hasErrors() && configs.size() == 1, qPrintable(lpgtest::allTexts(m)));
    ComputeOptions opt;
    opt.powertrains = configs;
    opt.schedule.cycle_repeats = repeats;
    opt.block_size = 256; // seconds straddle blocks: the 1-s sums are merged across them
    opt.threads = 2;
    const Computation c = compute(lp.plan, opt);
    QVERIFY2(c.ok(), qPrintable(lpgtest::allTexts(c.messages)));
    QCOMPARE(c.powertrain.size(), std::size_t{1});
    const VariantResult& r = c.powertrain.front();

    // The 1-s means of the profile's engine channels (second [j, j + 1)).
    const Eigen::ArrayXd& t = c.profile.column("time_s");
    const Eigen::ArrayXd& P = c.profile.column("prime_mover_kW"); // SI: W
    const Eigen::ArrayXd& n = c.profile.column("engine_speed_rpm");
    QVERIFY(t.size() > 0 && P.size() == t.size() && n.size() == t.size());
    std::vector<double> sumP, sumN, count;
    for (Eigen::Index k = 0; k < t.size(); ++k) {
        const auto j = static_cast<std::size_t>(std::floor(t[k] + 1e-9));
        if (j >= count.size()) {
            sumP.resize(j + 1, 0.0);
            sumN.resize(j + 1, 0.0);
            count.resize(j + 1, 0.0);
        }
        sumP[j] += P[k];
        sumN[j] += n[k];
        count[j] += 1;
    }
    const std::size_t seconds = count.size();
    QCOMPARE(r.engine.P_e.size(), seconds);
    QCOMPARE(r.engine.n.size(), seconds);
    for (std::size_t j = 0; j < seconds; ++j) {
        QVERIFY(count[j] > 0);
        const double Pm = sumP[j] / count[j], nm = sumN[j] / count[j];
        QVERIFY2(std::fabs(r.engine.P_e[j] - Pm) <= 1e-9 * std::max(std::fabs(Pm), 1.0),
                 qPrintable(QStringLiteral("second %1: %2 W, by hand %3 W")
                                .arg(j)
                                .arg(r.engine.P_e[j], 0, 'g', 12)
                                .arg(Pm, 0, 'g', 12)));
        QVERIFY(std::fabs(r.engine.n[j] - nm) <= 1e-9 * nm);
    }

    // The export, read back as a test bed would.
    const std::string csv = nrtcCsv(nrtcExport(r.config.engine, r.engine));
    const std::vector<std::string> l = lines(csv);
    const double n_idle = std::stod(headerValue(l, "n_idle_rpm"));
    const double mts = std::stod(headerValue(l, "mts_rpm"));
    const std::vector<double> lugN = numberList(headerValue(l, "lug_curve_n_rpm"));
    const std::vector<double> lugT = numberList(headerValue(l, "lug_curve_T_Nm"));
    QCOMPARE(lugN.size(), std::size_t{6});
    QCOMPARE(lugT.size(), std::size_t{6});
    QCOMPARE(n_idle, r.config.engine.n_idle_rpm);
    std::size_t first = 0;
    while (first < l.size() && l[first] != "time_s,speed_pct,torque_pct")
        ++first;
    QVERIFY(first < l.size());
    QCOMPARE(l.size() - first - 1, seconds);
    double worst = 0;
    for (std::size_t j = 0; j < seconds; ++j) {
        const QStringList f = QString::fromStdString(l[first + 1 + j]).split(QLatin1Char(','));
        QCOMPARE(f.size(), 3);
        QCOMPARE(f[0].toDouble(), static_cast<double>(j));
        const double Pm = sumP[j] / count[j], nm = sumN[j] / count[j];
        const double nBack = f[1].toDouble() * (mts - n_idle) / 100 + n_idle;
        QVERIFY2(
            std::fabs(nBack - nm) <= 1e-6 * nm,
            qPrintable(QStringLiteral("second %1: %2 rpm, mean %3").arg(j).arg(nBack).arg(nm)));
        if (f[2] == QLatin1String("M")) {
            QVERIFY2(Pm <= 0, qPrintable(QStringLiteral("second %1: M at %2 W").arg(j).arg(Pm)));
            continue;
        }
        QVERIFY2(Pm > 0, qPrintable(QStringLiteral("second %1: %2 W not M").arg(j).arg(Pm)));
        const double T = f[2].toDouble() * interpolateLug(lugN, lugT, nBack) / 100;
        const double Pback = T * rpmToRad(nBack);
        worst = std::max(worst, std::fabs(Pback - Pm) / Pm);
        QVERIFY2(std::fabs(Pback - Pm) <= 1e-3 * Pm,
                 qPrintable(QStringLiteral("second %1: %2 W back, mean %3 W")
                                .arg(j)
                                .arg(Pback, 0, 'g', 10)
                                .arg(Pm, 0, 'g', 10)));
    }
    qInfo("%zu seconds, worst relative error %.3g", seconds, worst);
}

QTEST_GUILESS_MAIN(TestNrtc)
#include "test_nrtc.moc"
