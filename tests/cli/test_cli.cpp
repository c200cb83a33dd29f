// lpg-cli end to end: the examples run, the CSV has the model.md §8 columns and values derived
// by hand from model.md §2, bad input fails with a one-line reason and writes nothing, and the
// exit codes are 0 ok, 1 plan errors, 2 usage, 3 I/O.

#include "bundledexamples.h"
#include "clitest.h"

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <cmath>

namespace {

const QString kBad = QStringLiteral(LPG_TEST_DATA_DIR "/bad/");
const QString kListings = QStringLiteral(LPG_SOURCE_DIR "/resources/listings/");
const QString kExamples = lpgtest::exampleDirectory() + QLatin1Char('/');

using Result = lpgtest::CliResult;
using lpgtest::readAll;
using lpgtest::writeFile;

Result lpg(const QStringList& args) {
    return lpgtest::runCli(args, {}, 60000);
}

//! A CSV file as header + rows of fields (RFC 4180 records end in CRLF; no field is quoted).
struct Csv {
    QStringList header;
    QList<QStringList> rows;
    bool crlf = true;
    int column(const QString& name) const { return header.indexOf(name); }
};

Csv readCsv(const QString& path, QChar separator = QLatin1Char(',')) {
    Csv csv;
    const QString text = QString::fromUtf8(readAll(path));
    QStringList lines = text.split(QStringLiteral("\r\n"));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.pop_back();
    for (const QString& l : lines)
        csv.crlf = csv.crlf && !l.contains(QLatin1Char('\n'));
    if (lines.isEmpty())
        return csv;
    csv.header = lines.takeFirst().split(separator);
    for (const QString& l : lines)
        csv.rows << l.split(separator);
    return csv;
}

bool near(double a, double b) {
    return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b));
}

// --- material_handler_cycle by hand (model.md §2 table, §7 plan) ------------------------------
// Ta = r·D, a = v/Ta. Task: DOF from→to, D, v [, r]: derived ramp / adjustment → interval.
//  1 boom 70→45, 3 s, 15°/s: r = 1 − 25/45 = 0.4444, Ta = 4/3, a = 11.25          [0, 3]
//  2 arm 60→90, 3 s, 20°/s: r = 1 − 30/60 = 0.5, Ta = 1.5, a = 20/1.5 = 40/3       [3, 6]
//  3 boom 45→60, 3 s, 7.5°/s: r = 1 − 15/22.5 = 1/3, Ta = 1, a = 7.5                [6, 9]
//  4 swing 0→50, 5 s, 18°/s, r 0.45: 18·5·0.55 = 49.5 < 50 → Eq. 2:
//    D' = 50/(18·0.55) = 5.0505, Ta = 0.45·D' = 2.2727, a = 18/Ta = 7.92 (< a_max 15) [9, 14.0505]
//  5 boom 60→75, 2 s, 10°/s: r = 1 − 15/20 = 0.25, Ta = 0.5, a = 20 (< a_max 25) [14.0505, 16.0505]
//  6 arm 90→105, 3 s, 10°/s: r = 1 − 15/30 = 0.5, Ta = 1.5, a = 20/3 [16.0505, 19.0505] 7 swing
//  50→0 like 4                                                               [19.0505, 24.1010] 8
//  arm 105→60, 4 s, 15°/s: r = 1 − 45/60 = 0.25, Ta = 1, a = 15 [24.1010, 28.1010] 9 boom 75→70, 3
//  s, 3°/s: r = 1 − 5/9 = 0.4444, Ta = 4/3, a = 2.25                 [28.1010, 31.1010]
// Cycle time 3 + 3 + 3 + 5.0505 + 2 + 3 + 5.0505 + 4 + 3 = 31.101 s.
const double kRotD = 50 / (18 * 0.55);
const double kRotTa = 0.45 * kRotD;
const double kRotA = 18 / kRotTa;
const double kS5 = 9 + kRotD;
const double kS6 = kS5 + 2;
const double kS7 = kS6 + 3;
const double kS8 = kS7 + kRotD;
const double kS9 = kS8 + 4;
const double kCycle = kS9 + 3;

struct Expected {
    double t;
    const char* column;
    double value;
};

// Phases: accel q0 + σ·a·τ²/2; cruise q0 + σ·v·(τ − Ta/2); decel q_fin − σ·a·(D − τ)²/2.
const Expected kMaterialHandlerCycle[] = {
    {0.0, "boom_angle_deg", 70},
    {1.0, "boom_angle_deg", 70 - 11.25 * 1 * 1 / 2}, // 64.375
    {1.0, "boom_rate_deg_s", -11.25},
    {1.0, "boom_accel_deg_s2", -11.25},
    {1.5, "boom_angle_deg", 70 - 15 * (1.5 - 2.0 / 3)}, // cruise: 57.5
    {1.5, "boom_rate_deg_s", -15},
    {1.5, "boom_accel_deg_s2", 0},
    {2.0, "boom_angle_deg", 45 + 11.25 * 1 * 1 / 2}, // decel, D − τ = 1: 50.625
    {2.0, "boom_rate_deg_s", -11.25},
    {2.0, "boom_accel_deg_s2", 11.25},
    {3.0, "boom_angle_deg", 45},
    {6.5, "boom_angle_deg", 45 + 7.5 * 0.5 * 0.5 / 2}, // 45.9375
    {7.5, "boom_angle_deg", 45 + 7.5 * (1.5 - 0.5)},   // 52.5
    {7.5, "boom_rate_deg_s", 7.5},
    {12.0, "boom_angle_deg", 60}, // holds during the rotate
    {12.0, "boom_rate_deg_s", 0},
    {15.0, "boom_angle_deg", 60 + 10 * ((15.0 - kS5) - 0.25)}, // τ = 0.9495, cruise: 66.995
    {30.0, "boom_angle_deg",
     70 + 2.25 * (kCycle - 30) * (kCycle - 30) / 2}, // τ = 1.899 > D − Ta: 71.364
    {0.0, "arm_angle_deg", 60},
    {4.0, "arm_angle_deg", 60 + 40.0 / 3 / 2}, // 66.667
    {4.0, "arm_rate_deg_s", 40.0 / 3},
    {4.0, "arm_accel_deg_s2", 40.0 / 3},
    {5.0, "arm_angle_deg", 90 - 40.0 / 3 / 2}, // 83.333
    {5.0, "arm_rate_deg_s", 40.0 / 3},
    {5.0, "arm_accel_deg_s2", -40.0 / 3},
    {17.0, "arm_angle_deg",
     90 + 20.0 / 3 * (17 - kS6) * (17 - kS6) / 2},          // τ = 0.9495 < 1.5: 93.005
    {26.0, "arm_angle_deg", 105 - 15 * ((26 - kS8) - 0.5)}, // cruise: 84.015
    {26.0, "arm_rate_deg_s", -15},
    {29.0, "arm_angle_deg", 60},
    // The swing during the extended rotates (D' = 5.0505 s, Ta = 2.2727 s, a = 7.92°/s²).
    {9.0, "swing_angle_deg", 0},
    {10.0, "swing_angle_deg", kRotA * 1 * 1 / 2}, // 3.96
    {10.0, "swing_rate_deg_s", kRotA},
    {10.0, "swing_accel_deg_s2", kRotA},
    {11.5, "swing_angle_deg", 18 * (2.5 - kRotTa / 2)}, // cruise: 24.545
    {11.5, "swing_rate_deg_s", 18},
    {11.5, "swing_accel_deg_s2", 0},
    {13.5, "swing_angle_deg", 50 - kRotA*(kRotD - 4.5) * (kRotD - 4.5) / 2}, // 48.800
    {13.5, "swing_rate_deg_s", kRotA*(kRotD - 4.5)},
    {13.5, "swing_accel_deg_s2", -kRotA},
    {14.05, "swing_angle_deg", 50 - kRotA*(kRotD - 5.05) * (kRotD - 5.05) / 2}, // still moving
    {14.1, "swing_angle_deg", 50},
    {20.0, "swing_angle_deg", 50 - kRotA*(20 - kS7) * (20 - kS7) / 2}, // 46.430
    {20.0, "swing_rate_deg_s", -kRotA*(20 - kS7)},
    {23.0, "swing_angle_deg", kRotA*(kS7 + kRotD - 23) * (kRotD + kS7 - 23) / 2}, // decel: 4.800
    {25.0, "swing_angle_deg", 0},
    {20.0, "travel_position_m", 0},
    // Payload: task 3 sets 2000 kg from its start (6 s), task 7 sets 0 from 19.0505 s.
    {5.99, "payload_kg", 0},
    {6.0, "payload_kg", 2000},
    {18.0, "payload_kg", 2000},
    {19.05, "payload_kg", 2000},
    {19.06, "payload_kg", 0},
    {30.0, "payload_kg", 0},
};

//! Row index of time t on a grid of dt.
int rowOf(double t, double dt) {
    return int(std::lround(t / dt));
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void runExamples_data();
    void runExamples();
    void csvMatchesHandValues();
    void csvActiveTasksAndTime();
    void germanLocale();
    void dtAndRepeat_data();
    void dtAndRepeat();
    void badInput_data();
    void badInput();
    void everyProblemAtOnce();
    void exitCodes_data();
    void exitCodes();
    void importThenRun();
    void formatIsCanonical_data();
    void formatIsCanonical();

private:
    QTemporaryDir tmp_;
};

void TestCli::initTestCase() {
    QVERIFY2(QFileInfo::exists(lpgtest::kCliBinary), qPrintable(lpgtest::kCliBinary));
    QVERIFY(tmp_.isValid());
}

// Every bundled example (resources/examples/*.lpg.json) runs; each needs its cycle line below
// (a new example without one fails, as does a line for an example that is gone).
void TestCli::runExamples_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<QString>("cycleLine");
    // Cycle times by hand (model.md §2: D' = |S|/(v·(1 − r)) where v·D·(1 − r) < |S|, else D;
    // "append" starts at the latest end so far, "simultan" with the previous task):
    // material_handler_cycle: 3 + 3 + 3 + 5.0505 (Eq. 2) + 2 + 3 + 5.0505 + 4 + 3 = 31.101 s
    // material_handler_listing2: 4.1667 (unreachable, r 0.25) + 5.7143 (unreachable) + 3
    //   + 15.1515 (Eq. 2) + 2.195 (a_max: 15/8 + 8/25) + 3 + 15.1515 + 8.5714 (unreachable)
    //   + 5 (unreachable) = 61.9504 s
    // forest_forwarder_cycle: 5.8333 (35/(8·0.75)) + 8 (triangle) + 3 + 8 + 6 (90/(20·0.75)) + 5
    //   = 35.8333 s
    // forest_forwarder_listing3: 5.8333 + 3 + 5.7143 (30/(7·0.75)) + 6.6667 (35/(7·0.75))
    //   + 8.3333 (90/(18·0.6)) + 3 + 8.3333 = 40.881 s
    // excavator_truck_loading: dig 70/(15.9·0.8) = 5.50314; from there boom_lift 5 (as set),
    //   rotate 90/(32.7·0.55) = 5.00417 (to 10.50731), arm_out 30/(10.7·0.7) = 4.00534; the
    //   dump at 10.5 s ends at 12.5; the return rotate 5.00417 from 12.5 (boom_lower 4.01003,
    //   arm_out 3.50570, bucket_curl 1.50060 end earlier) ends at 17.50417; the wait 0.5 →
    //   18.0042 s
    // wheel_loader_v_cycle: dig 5.5 (slowed down); curl 45/(25.7·0.7) = 2.50139 and
    //   lift_raise 10/(5.7·0.7) = 2.50627 → 8.00627; drive 5.5 (slowed) | lift 32/(9.1·0.7)
    //   = 5.02355 → 13.50627; drive 5.5 | lift 34/(8.8·0.7) = 5.51948 → 19.02575; dump 2
    //   (slowed) → 21.02575; drive 8.2/(2.29·0.65) = 5.50890 | lift_lower 4.50504, curl
    //   2.00267 → 26.53465; wait 2.5 → 29.0346 s
    // tractor_ploughing_pass: 200/(1.949·0.95) = 108.01761 + 0.45/(0.257·0.7) = 2.50139
    //   + 28/(1.944·0.8) = 18.00412 + 0.45/(0.321·0.7) = 2.00267 = 130.526 s
    // forklift_vdi60_cycle: lift_raise 1.7/(0.444·0.85) = 4.50450 + 2 + 4 (as set) + 6.5; the
    //   drive 13 (slowed down) to 30.00450 (the tilts end at 18.5051 and 30.0006); again
    //   4.50450 + 2 + 4 + 6.5 + 13 = 60.009 s (the last tilt ends at 60.0006 s)
    // samples: ⌈T/0.01⌉ + 1
    const QMap<QString, QString> cycleLines = {
        {"material_handler_cycle",
         "cycle time: 31.101 s, 1 cycle(s), end 31.101 s, 3112 samples at 0.01 s"},
        {"material_handler_listing2",
         "cycle time: 61.9504 s, 1 cycle(s), end 61.9504 s, 6197 samples at 0.01 s"},
        {"forest_forwarder_cycle",
         "cycle time: 35.8333 s, 1 cycle(s), end 35.8333 s, 3585 samples at 0.01 s"},
        {"forest_forwarder_listing3",
         "cycle time: 40.881 s, 1 cycle(s), end 40.881 s, 4090 samples at 0.01 s"},
        {"excavator_truck_loading",
         "cycle time: 18.0042 s, 1 cycle(s), end 18.0042 s, 1802 samples at 0.01 s"},
        {"wheel_loader_v_cycle",
         "cycle time: 29.0346 s, 1 cycle(s), end 29.0346 s, 2905 samples at 0.01 s"},
        {"tractor_ploughing_pass",
         "cycle time: 130.526 s, 1 cycle(s), end 130.526 s, 13054 samples at 0.01 s"},
        {"forklift_vdi60_cycle",
         "cycle time: 60.009 s, 1 cycle(s), end 60.009 s, 6002 samples at 0.01 s"},
    };
    for (const QString& example : lpgtest::exampleRows(cycleLines.keys()))
        QTest::newRow(qPrintable(example)) << example << cycleLines.value(example);
}

void TestCli::runExamples() {
    QFETCH(QString, example);
    QFETCH(QString, cycleLine);
    QVERIFY2(lpgtest::exampleIds().contains(example), "the table names no bundled example");
    QVERIFY2(!cycleLine.isEmpty(), "no cycle line for this example: derive it by hand, add it");
    const Result byId = lpg({QStringLiteral("run"), example});
    QCOMPARE(byId.code, 0);
    QVERIFY2(byId.out.split(QLatin1Char('\n')).contains(cycleLine), qPrintable(byId.out));
    QVERIFY2(byId.err.isEmpty(), qPrintable(byId.err));
    // The same by path.
    const Result byPath = lpg({QStringLiteral("run"), kExamples + example + ".lpg.json"});
    QCOMPARE(byPath.code, 0);
    QCOMPARE(byPath.out, byId.out);
}

void TestCli::csvMatchesHandValues() {
    const QString path = tmp_.filePath(QStringLiteral("mh.csv"));
    const Result r = lpg({QStringLiteral("run"), QStringLiteral("material_handler_cycle"),
                          QStringLiteral("--csv"), path});
    QCOMPARE(r.code, 0);
    QVERIFY(r.out.contains(QStringLiteral("wrote ") + path + QStringLiteral(" (3112 rows)")));
    const Csv csv = readCsv(path);
    QVERIFY(csv.crlf);
    // model.md §8 order.
    QVERIFY2(csv.header.join(QLatin1Char(','))
                 .startsWith(QStringLiteral("time_s,active_tasks,boom_angle_deg,boom_rate_deg_s,"
                                            "boom_accel_deg_s2,arm_angle_deg,"
                                            "arm_rate_deg_s,arm_accel_deg_s2,swing_angle_deg,swing_"
                                            "rate_deg_s,swing_accel_deg_s2,")),
             qPrintable(csv.header.join(QLatin1Char(','))));
    for (const char* c :
         {"travel_position_m", "travel_speed_m_s", "travel_accel_m_s2", "payload_kg"})
        QVERIFY2(csv.column(QLatin1String(c)) > 0, c);
    QCOMPARE(csv.rows.size(), 3112); // ⌈31.101/0.01⌉ + 1
    for (const QStringList& row : csv.rows)
        QCOMPARE(row.size(), csv.header.size());
    for (const Expected& e : kMaterialHandlerCycle) {
        const int col = csv.column(QLatin1String(e.column));
        QVERIFY2(col >= 0, e.column);
        const int k = rowOf(e.t, 0.01);
        bool ok = false;
        const double v = csv.rows[k][col].toDouble(&ok);
        QVERIFY(ok);
        QVERIFY2(near(v, e.value), qPrintable(QStringLiteral("%1 at t = %2: %3, expected %4")
                                                  .arg(QLatin1String(e.column))
                                                  .arg(e.t)
                                                  .arg(v, 0, 'g', 12)
                                                  .arg(e.value, 0, 'g', 12)));
    }
    // Never nan or inf.
    for (const QStringList& row : csv.rows)
        for (int c = 0; c < row.size(); ++c)
            if (c != 1)
                QVERIFY2(std::isfinite(row[c].toDouble()) && !row[c].isEmpty(),
                         qPrintable(row.join(QLatin1Char(','))));
}

void TestCli::csvActiveTasksAndTime() {
    const QString path = tmp_.filePath(QStringLiteral("mh2.csv"));
    QCOMPARE(lpg({QStringLiteral("run"), QStringLiteral("material_handler_cycle"),
                  QStringLiteral("--csv"), path})
                 .code,
             0);
    const Csv csv = readCsv(path);
    QCOMPARE(csv.rows.size(), 3112);
    // t_k = k·Δt; the last sample 3111·0.01 = 31.11 s lies just after the end 31.101 s.
    for (int k : {0, 1, 7, 100, 1405, 3111}) {
        const double t = csv.rows[k][0].toDouble();
        QVERIFY2(near(t, k * 0.01), qPrintable(csv.rows[k][0]));
    }
    // Closed intervals: where two tasks meet both count; idle after the end.
    const std::pair<double, const char*> active[] = {
        {0.0, "1"},  {1.0, "1"},   {3.0, "1+2"}, {4.5, "2"},  {9.0, "3+4"},
        {12.0, "4"}, {14.05, "4"}, {14.06, "5"}, {31.1, "9"}, {31.11, ""}};
    for (const auto& [t, set] : active)
        QCOMPARE(csv.rows[rowOf(t, 0.01)][1], QString::fromLatin1(set));
}

void TestCli::germanLocale() {
    const QString en = tmp_.filePath(QStringLiteral("en.csv"));
    const QString de = tmp_.filePath(QStringLiteral("de.csv"));
    QCOMPARE(lpg({QStringLiteral("run"), QStringLiteral("material_handler_cycle"),
                  QStringLiteral("--csv"), en})
                 .code,
             0);
    QCOMPARE(lpg({QStringLiteral("run"), QStringLiteral("material_handler_cycle"),
                  QStringLiteral("--csv"), de, QStringLiteral("--locale"), QStringLiteral("de")})
                 .code,
             0);
    const Csv e = readCsv(en);
    const Csv d = readCsv(de, QLatin1Char(';'));
    QCOMPARE(d.header, e.header);
    QCOMPARE(d.rows.size(), e.rows.size());
    QCOMPARE(d.rows[100][0], QStringLiteral("1"));
    QCOMPARE(d.rows[1][0], QStringLiteral("0,01"));
    QCOMPARE(d.rows[100][d.column(QStringLiteral("boom_angle_deg"))], QStringLiteral("64,375"));
    for (int k = 0; k < e.rows.size(); ++k) {
        QStringList converted = d.rows[k];
        for (QString& f : converted) {
            QVERIFY(!f.contains(QLatin1Char('.')));
            f.replace(QLatin1Char(','), QLatin1Char('.'));
        }
        QCOMPARE(converted, e.rows[k]);
    }
}

void TestCli::dtAndRepeat_data() {
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<int>("rows");
    QTest::addColumn<double>("lastTime");
    // T = 31.10101 s (one cycle).
    QTest::newRow("default") << QStringList() << 3112 << 31.11;
    QTest::newRow("--dt 0.05") << QStringList{"--dt", "0.05"} << 624 << 31.15; // ⌈622.02⌉ + 1
    QTest::newRow("--repeat 3") << QStringList{"--repeat", "3"} << 9332 << 93.31; // ⌈9330.30⌉ + 1
    QTest::newRow("both") << QStringList{"--dt", "0.05", "--repeat", "3"} << 1868
                          << 93.35;                                 // ⌈1866.06⌉ + 1
    QTest::newRow("--dt=1") << QStringList{"--dt=1"} << 33 << 32.0; // ⌈31.1⌉ + 1
}

void TestCli::dtAndRepeat() {
    QFETCH(QStringList, options);
    QFETCH(int, rows);
    QFETCH(double, lastTime);
    const QString path = tmp_.filePath(QStringLiteral("dt.csv"));
    const Result r =
        lpg(QStringList{QStringLiteral("run"), QStringLiteral("material_handler_cycle"),
                        QStringLiteral("--csv"), path} +
            options);
    QCOMPARE(r.code, 0);
    const Csv csv = readCsv(path);
    QCOMPARE(csv.rows.size(), rows);
    QVERIFY(near(csv.rows.back()[0].toDouble(), lastTime));
    // The cycle closes (boom 70, arm 60, swing 0 again), so every cycle ends at the start pose.
    QVERIFY(near(csv.rows.back()[csv.column(QStringLiteral("boom_angle_deg"))].toDouble(), 70));
    QVERIFY(near(csv.rows.back()[csv.column(QStringLiteral("arm_angle_deg"))].toDouble(), 60));
    if (options.contains(QStringLiteral("3"))) {
        // Cycle 2 repeats cycle 1 shifted by T: the boom at T + 1 s equals the boom at 1 s.
        // (T + 1 is not on the grid; compare the analytic value 70 − 11.25·τ²/2 at the nearest
        // row.)
        const double dt = options.contains(QStringLiteral("0.05")) ? 0.05 : 0.01;
        const int k = int(std::ceil((kCycle + 1) / dt));
        const double tau = k * dt - kCycle;
        QVERIFY(tau > 1 - 1e-9 && tau < 4.0 / 3);
        QVERIFY(near(csv.rows[k][csv.column(QStringLiteral("boom_angle_deg"))].toDouble(),
                     70 - 11.25 * tau * tau / 2));
        QVERIFY(r.out.contains(QStringLiteral("cycle time: 31.101 s, 3 cycle(s), end 93.303 s")));
    }
}

void TestCli::badInput_data() {
    QTest::addColumn<QStringList>("args"); // %in = input file, %out = output file
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("reason"); // the first stderr line; %in / %dir replaced
    const QStringList run{"run", "%in", "--csv", "%out"};
    const QStringList import{"import", "%in", "--machine", "material_handler_35t", "-o", "%out"};
    auto row = [](const char* name, const QStringList& args, const QString& file, int code,
                  const QString& reason) {
        QStringList a = args;
        a.replaceInStrings(QStringLiteral("%in"),
                           file.startsWith(QLatin1Char('/')) ? file : kBad + file);
        QTest::newRow(name) << a << code << reason;
    };
    row("malformed JSON", run, "malformed.lpg.json", 1,
        R"(error: %in: line 6, column 3: expected ',' or '}' after the value of "machine", found '"task_list": [')");
    row("truncated JSON", run, "truncated.lpg.json", 1,
        "error: %in: line 7, column 38: unexpected end of file: the object opened here is not "
        "closed with '}'");
    row("wrong type", run, "wrong_type.lpg.json", 1,
        R"(error: task 1 (boom_lower): "duration" must be a number, got "3")");
    row("NaN", run, "nan.lpg.json", 1,
        "error: %in: line 7, column 66: 'NaN' is not a valid JSON number; values must be finite");
    row("inf", run, "inf.lpg.json", 1,
        "error: %in: line 7, column 66: number 1e400 is out of range (values must be finite)");
    row("duration 0", run, "duration_zero.lpg.json", 1,
        R"(error: task 1 (boom_lower): "duration" must be > 0 s, got 0)");
    row("velocity_max 0", run, "velocity_zero.lpg.json", 1,
        R"(error: task 1 (boom_lower): "velocity_max" must be > 0 deg/s, got 0)");
    row("ramp % out of range", run, "ramp_out_of_range.lpg.json", 1,
        R"(error: task 4 (rotate): "ramp %" must be in (0, 0.5], got 0.7)");
    row("unknown task", run, "unknown_task.lpg.json", 1,
        R"(error: task 2 (arm_lfit_mh): unknown task "arm_lfit_mh" for the Material handler (did you mean "arm_lift_mh"?))");
    row("unknown key", run, "unknown_key.lpg.json", 1,
        R"(error: task 1 (boom_lower): unknown parameter "duraton" (did you mean "duration"?))");
    row("unknown preset", run, "unknown_preset.lpg.json", 1,
        R"(error: machine: unknown machine preset "material_handler_53t" (did you mean "material_handler_35t"?); available: %presets)");
    row("overlapping tasks", run, "overlap.lpg.json", 1,
        "error: task 1 (boom_lower) and task 2 (boom_lift) both move the boom between 2 s and 3 s");
    row("empty task list", run, "empty_task_list.lpg.json", 1,
        R"(error: "task_list" is empty: add at least one task)");
    row("dt out of range (plan)", run, "dt_out_of_range.lpg.json", 1,
        R"(error: "sample_interval_s" must be in [0.0001, 1] s, got 2)");
    row("dt out of range (--dt)", run + QStringList{"--dt", "2"},
        kExamples + "material_handler_cycle.lpg.json", 1,
        "error: the sample interval must be in [0.0001, 1] s, got 2");
    row("--repeat 0", run + QStringList{"--repeat", "0"},
        kExamples + "material_handler_cycle.lpg.json", 1,
        "error: the number of cycles must be in [1, 1000000], got 0");
    row("listing not a list", import, "listing_not_a_list.txt", 1,
        "error: listing: expected a list of task dicts (task_list = [ {'task': …, 'params': {…}}, "
        "… ]), got an object");
    row("listing entry not a dict", import, "listing_entry_not_a_dict.txt", 1,
        "error: listing: entry 2 must be a task dict {'task': …, 'params': {…}}, got a string");
    row("control: a good listing imports", import, kListings + "paper_listing2.txt", 0, QString());
    row("import onto an unknown preset",
        QStringList{"import", "%in", "--machine", "material_handler_53t", "-o", "%out"},
        kListings + "paper_listing2.txt", 1,
        R"(error: machine: unknown machine preset "material_handler_53t" (did you mean "material_handler_35t"?); available: %presets)");
    row("output directory missing (run)",
        QStringList{"run", "%in", "--csv", "%dir/missing/out.csv"},
        kExamples + "material_handler_cycle.lpg.json", 3,
        "error: cannot write %dir/missing/out.csv: the directory %dir/missing does not exist");
    row("output directory missing (import)",
        QStringList{"import", "%in", "--machine", "material_handler_35t", "-o",
                    "%dir/missing/out.lpg.json"},
        kListings + "paper_listing2.txt", 3,
        "error: cannot write %dir/missing/out.lpg.json: the directory %dir/missing does not exist");
    row("output directory missing (format)",
        QStringList{"format", "%in", "-o", "%dir/missing/out.lpg.json"},
        kExamples + "material_handler_cycle.lpg.json", 3,
        "error: cannot write %dir/missing/out.lpg.json: the directory %dir/missing does not exist");
}

// Exits non-zero with a one-line reason naming task and field; writes no output file, and an
// existing output file keeps its content byte for byte.
void TestCli::badInput() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, reason);
    const QString tag =
        QString::fromLatin1(QTest::currentDataTag()).replace(QLatin1Char(' '), QLatin1Char('_'));
    const QString dir = tmp_.filePath(QStringLiteral("bad_") + tag);
    QVERIFY(QDir().mkpath(dir));
    const QString out = dir + QStringLiteral("/out.file");
    QStringList a = args;
    a.replaceInStrings(QStringLiteral("%out"), out);
    a.replaceInStrings(QStringLiteral("%dir"), dir);
    const QString input = a.at(1);
    reason.replace(QStringLiteral("%in"), input);
    reason.replace(QStringLiteral("%dir"), dir);
    // "%presets": the bundled preset ids (file names), sorted, as the catalog lists them.
    QStringList ids = QDir(QStringLiteral(LPG_BINARY_DIR "/share/lpg/machines"))
                          .entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    ids.replaceInStrings(QRegularExpression(QStringLiteral("\\.json$")), QString());
    reason.replace(QStringLiteral("%presets"), ids.join(QStringLiteral(", ")));

    // 1. No output file before: none after.
    Result r = lpg(a);
    QCOMPARE(r.code, code);
    if (code == 0) {
        QVERIFY(QFileInfo::exists(out));
        return;
    }
    QVERIFY2(!r.errLines().isEmpty(), qPrintable(r.out));
    QCOMPARE(r.errLines().first(), reason);
    // Exactly one reason (the rest of stderr is at most the error count).
    QCOMPARE(r.errLines().filter(QRegularExpression(QStringLiteral("^error: "))).size(), 1);
    QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot), QStringList());

    // 2. An existing output file keeps its previous content.
    const QByteArray previous("previous content\r\nsecond line, not a plan\n");
    writeFile(out, previous);
    r = lpg(a);
    QCOMPARE(r.code, code);
    QCOMPARE(readAll(out), previous);
    QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList{"out.file"});
}

// A plan with a structural error in task 2 and a range error in task 4: one run names both.
void TestCli::everyProblemAtOnce() {
    const Result r =
        lpg({QStringLiteral("check"), kBad + QStringLiteral("mixed_problems.lpg.json")});
    QCOMPARE(r.code, 1);
    QCOMPARE(r.errLines(),
             (QStringList{R"(error: task 2 (arm_lift_mh): "duration" must be a number, got "3")",
                          R"(error: task 4 (rotate): "ramp %" must be in (0, 0.5], got 0.7)"}));
}

void TestCli::exitCodes_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("firstLine"); // first line of stderr (or of stdout when code is 0)
    const QString mh = QStringLiteral("material_handler_cycle");
    QTest::newRow("--help") << QStringList{"--help"} << 0
                            << "Usage: lpg-cli COMMAND [ARGUMENTS] [OPTIONS]";
    QTest::newRow("-h") << QStringList{"run", "-h"} << 0
                        << "Usage: lpg-cli COMMAND [ARGUMENTS] [OPTIONS]";
    QTest::newRow("--version") << QStringList{"--version"} << 0 << "lpg-cli " LPG_VERSION_STRING;
    QTest::newRow("check")
        << QStringList{"check", mh} << 0
        << R"(info: task 1 (boom_lower): "ramp %" not given: derived 0.444444 from duration, distance and velocity_max)";
    QTest::newRow("presets") << QStringList{"presets"} << 0
                             << "excavator_20t\texcavator\tExcavator 20 t (CAT 320 class), crawler";
    QTest::newRow("no command") << QStringList() << 2 << "lpg-cli: no command given";
    QTest::newRow("unknown command")
        << QStringList{"frobnicate"} << 2 << "lpg-cli: unknown command 'frobnicate'";
    QTest::newRow("unknown option")
        << QStringList{"run", mh, "--frob"} << 2 << "lpg-cli: unknown option '--frob'";
    QTest::newRow("missing PLAN") << QStringList{"run"} << 2
                                  << "lpg-cli: run needs exactly one PLAN";
    QTest::newRow("two PLANs") << QStringList{"run", mh, mh} << 2
                               << "lpg-cli: run needs exactly one PLAN";
    QTest::newRow("missing option value")
        << QStringList{"run", mh, "--csv"} << 2 << "lpg-cli: option '--csv' needs a value";
    QTest::newRow("--dt not a number") << QStringList{"run", mh, "--dt", "fast"} << 2
                                       << "lpg-cli: --dt needs a number of seconds, got 'fast'";
    QTest::newRow("--repeat 1.5") << QStringList{"run", mh, "--repeat", "1.5"} << 2
                                  << "lpg-cli: --repeat needs a whole number, got '1.5'";
    QTest::newRow("--repeat 1e10") << QStringList{"run", mh, "--repeat", "1e10"} << 2
                                   << "lpg-cli: --repeat needs a whole number, got '1e10'";
    QTest::newRow("--locale fr") << QStringList{"run", mh, "--locale", "fr"} << 2
                                 << "lpg-cli: --locale must be 'de' or 'en', got 'fr'";
    QTest::newRow("import without --machine")
        << QStringList{"import", kListings + "paper_listing2.txt", "-o", "x.json"} << 2
        << "lpg-cli: import needs --machine PRESET (see 'lpg-cli presets')";
    QTest::newRow("check with --csv") << QStringList{"check", mh, "--csv", "x.csv"} << 2
                                      << "lpg-cli: check does not write files; use run --csv";
    QTest::newRow("no such plan") << QStringList{"run", "/nonexistent/plan.lpg.json"} << 3
                                  << "error: /nonexistent/plan.lpg.json: no such file";
    QTest::newRow("no such listing")
        << QStringList{"import", "/nonexistent/l.txt", "--machine", "material_handler_35t",
                       "-o",     "%tmp/x.lpg.json"}
        << 3 << "error: /nonexistent/l.txt: no such file";
    QTest::newRow("plan is a directory")
        << QStringList{"run", "%tmp"} << 3 << "error: %tmp: is a directory, not a file";
    QTest::newRow("output is a directory") << QStringList{"run", mh, "--csv", "%tmp"} << 3
                                           << "error: cannot write %tmp: it is a directory";
}

void TestCli::exitCodes() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, firstLine);
    args.replaceInStrings(QStringLiteral("%tmp"), tmp_.path());
    firstLine.replace(QStringLiteral("%tmp"), tmp_.path());
    const Result r = lpg(args);
    QCOMPARE(r.code, code);
    const QString text = code == 0 ? r.out : r.err;
    QCOMPARE(text.section(QLatin1Char('\n'), 0, 0), firstLine);
    if (code == 2)
        QVERIFY(r.err.contains(QStringLiteral("(try 'lpg-cli --help')")));
}

// import writes a plan that runs, with the cycle time of the example it equals.
void TestCli::importThenRun() {
    const QString plan = tmp_.filePath(QStringLiteral("listing2.lpg.json"));
    const Result imported =
        lpg({QStringLiteral("import"), kListings + QStringLiteral("paper_listing2.txt"),
             QStringLiteral("--machine"), QStringLiteral("material_handler_35t"),
             QStringLiteral("-o"), plan});
    QCOMPARE(imported.code, 0);
    QCOMPARE(imported.out, QStringLiteral("wrote ") + plan + QStringLiteral(" (9 tasks)\n"));
    const Result r = lpg({QStringLiteral("run"), plan});
    QCOMPARE(r.code, 0);
    QVERIFY2(r.out.contains(QStringLiteral(
                 "cycle time: 61.9504 s, 1 cycle(s), end 61.9504 s, 6197 samples at 0.01 s")),
             qPrintable(r.out));
    QVERIFY(r.out.startsWith(QStringLiteral(
        "adjusted: task 1 (boom_lower): 25 deg at 8 deg/s cannot be covered in 3 s")));
    // The task list is the example's (only the name differs: the file name).
    const Result a = lpg({QStringLiteral("format"), plan});
    const Result b = lpg({QStringLiteral("format"), QStringLiteral("material_handler_listing2")});
    QCOMPARE(a.code, 0);
    QString renamed = a.out;
    renamed.replace(QStringLiteral("\"name\": \"paper_listing2\""),
                    QStringLiteral("\"name\": \"Material handler, paper Listing 2 as printed\""));
    QVERIFY(renamed != a.out);
    QCOMPARE(renamed, b.out);
}

void TestCli::formatIsCanonical_data() {
    QTest::addColumn<QString>("example");
    for (const QString& e : lpgtest::exampleIds())
        QTest::newRow(qPrintable(e)) << e;
}

// `format` writes every bundled example as it is (stdout and -o).
void TestCli::formatIsCanonical() {
    QFETCH(QString, example);
    const QString file = kExamples + example + QStringLiteral(".lpg.json");
    const Result r = lpg({QStringLiteral("format"), file});
    QCOMPARE(r.code, 0);
    QCOMPARE(r.out.toUtf8(), readAll(file));
    const QString out = tmp_.filePath(example + QStringLiteral(".lpg.json"));
    QCOMPARE(lpg({QStringLiteral("format"), file, QStringLiteral("-o"), out}).code, 0);
    QCOMPARE(readAll(out), readAll(file));
}

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
