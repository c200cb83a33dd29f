// lpg-cli compare (measurements.md §2, §4), end to end on the bundled synthetic example
// (resources/measurements, installed in the build tree under share/lpg/measurements): exit 0,
// the lag of 2.5 s, the summary JSON's keys exactly as §4 names them, its metrics against the
// test's own computation from the raw log and lpg-cli run's CSV, the aligned CSV's header and
// rows, --lag, --align, and the exit codes 1 (bad mapping or log), 2 (bad options) and 3 (a
// file that cannot be read) with nothing written.

#include "checknear.h"
#include "clitest.h"

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

using lpgtest::readAll;
using lpgtest::runCli;
using lpgtest::writeFile;

namespace {

const QString kDir = QStringLiteral(LPG_BINARY_DIR "/share/lpg/measurements");
const QString kLog = kDir + QStringLiteral("/material_handler_synthetic_log.csv");
const QString kMap = kDir + QStringLiteral("/material_handler_synthetic.lpg-map.json");
const QString kPlan = QStringLiteral("material_handler_cycle");

//! The mapping's channels in its order, with the log column and the factor log → channel unit.
struct Mapped {
    QString channel, column;
    double factor;
};
const std::vector<Mapped> kChannels = {
    {"boom_angle_deg", "Winkel Ausleger", 1},
    {"arm_angle_deg", "Winkel Stiel", 1},
    {"swing_angle_deg", "Drehwinkel Oberwagen", 1},
    {"boom_cyl_pressure_bar", "Druck Auslegerzylinder", 10}, // MPa → bar
    {"total_demand_kW", "Hydraulikleistung gesamt", 1e-3},   // W → kW
};

const QStringList kTopKeys = {"format", "version",  "plan", "log",
                              "lag_s",  "window_s", "gaps", "channels"};
const QStringList kChannelKeys = {"channel",
                                  "column",
                                  "n",
                                  "rmse",
                                  "mae",
                                  "max_abs_error",
                                  "bias",
                                  "nrmse",
                                  "r",
                                  "r2",
                                  "energy_sim_kWh",
                                  "energy_meas_kWh",
                                  "energy_error",
                                  "peak_sim",
                                  "peak_meas"};

QJsonObject readJson(const QString& path) {
    return QJsonDocument::fromJson(readAll(path)).object();
}

//! A delimited file as a header and columns of text.
struct Table {
    QStringList header;
    std::vector<QStringList> rows;
};

Table readTable(const QByteArray& bytes, QChar delimiter, int skipAfterHeader = 0) {
    Table t;
    QString s = QString::fromUtf8(bytes);
    if (s.startsWith(QChar(0xFEFF)))
        s.remove(0, 1);
    QStringList lines = s.split(QLatin1Char('\n'));
    for (QString& l : lines)
        if (l.endsWith(QLatin1Char('\r')))
            l.chop(1);
    while (!lines.isEmpty() && lines.back().isEmpty())
        lines.pop_back();
    t.header = lines.value(0).split(delimiter);
    for (int i = 1 + skipAfterHeader; i < lines.size(); ++i)
        t.rows.push_back(lines[i].split(delimiter));
    return t;
}

double decimalComma(const QString& s) {
    if (s.isEmpty())
        return std::nan("");
    return QString(s).replace(QLatin1Char(','), QLatin1Char('.')).toDouble();
}

//! The plan's channels as lpg-cli run writes them.
struct Sim {
    double dt = 0.01;
    std::map<QString, std::vector<double>> channels;
    std::size_t size = 0;
};

Sim simulate(const QString& dir) {
    Sim s;
    const QString csv = dir + QStringLiteral("/sim.csv");
    const lpgtest::CliResult r = runCli({"run", kPlan, "-q", "--csv", csv});
    if (r.code != 0)
        qFatal("lpg-cli run failed: %s", qPrintable(r.err));
    const Table t = readTable(readAll(csv), QLatin1Char(','));
    for (const Mapped& m : kChannels) {
        const int c = static_cast<int>(t.header.indexOf(m.channel));
        if (c < 0)
            qFatal("no %s in lpg-cli run's CSV", qPrintable(m.channel));
        std::vector<double>& v = s.channels[m.channel];
        for (const QStringList& row : t.rows)
            v.push_back(row[c].toDouble());
    }
    s.size = t.rows.size();
    s.dt = t.rows[1][0].toDouble() - t.rows[0][0].toDouble();
    return s;
}

//! The example log in channel units on its own 0.01 s grid, with the dropout interpolated
//! linearly between the rows around it (it is shorter than 1 s).
struct Measured {
    std::vector<double> time;
    std::map<QString, std::vector<double>> channels;
};

Measured readExampleLog() {
    Measured m;
    const Table t = readTable(readAll(kLog), QLatin1Char(';'), 1); // a units row
    for (const QStringList& row : t.rows)
        m.time.push_back(decimalComma(row[0]));
    for (const Mapped& c : kChannels) {
        const int col = static_cast<int>(t.header.indexOf(c.column));
        if (col < 0)
            qFatal("no %s in the example log", qPrintable(c.column));
        std::vector<double>& v = m.channels[c.channel];
        for (const QStringList& row : t.rows)
            v.push_back(decimalComma(row[col]) * c.factor);
        for (std::size_t j = 0; j < v.size(); ++j) {
            if (!std::isnan(v[j]))
                continue;
            std::size_t b = j;
            while (std::isnan(v[b]))
                ++b;
            const std::size_t a = j - 1;
            for (std::size_t k = j; k < b; ++k)
                v[k] = v[a] + (m.time[k] - m.time[a]) / (m.time[b] - m.time[a]) * (v[b] - v[a]);
            j = b;
        }
    }
    return m;
}

//! Exit code, and none of `outputs` exists.
void expectFailure(const QStringList& args, int code, const QStringList& outputs,
                   const QString& says) {
    const lpgtest::CliResult r = runCli(args);
    QVERIFY2(
        r.code == code,
        qPrintable(QStringLiteral("exit %1, expected %2: %3").arg(r.code).arg(code).arg(r.err)));
    for (const QString& o : outputs)
        QVERIFY2(!QFileInfo::exists(o), qPrintable(o + " was written"));
    QVERIFY2(r.err.contains(says), qPrintable(r.err));
}

} // namespace

class TestCliCompare : public QObject {
    Q_OBJECT

private slots:
    void bundledExample();
    void fixedLag();
    void alignChoosesTheReference();
    void exitCodes();
};

void TestCliCompare::bundledExample() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString summary = dir.filePath(QStringLiteral("s.json"));
    const QString csv = dir.filePath(QStringLiteral("c.csv"));
    const lpgtest::CliResult r =
        runCli({"compare", kPlan, kLog, "--map", kMap, "--summary", summary, "--csv", csv});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY2(r.out.startsWith(QStringLiteral("lag: 2.5 s")), qPrintable(r.out));
    const QJsonObject j = readJson(summary);
    QCOMPARE(j.keys().size(), kTopKeys.size());
    for (const QString& k : kTopKeys)
        QVERIFY2(j.contains(k), qPrintable(k));
    QCOMPARE(j["format"].toString(), QStringLiteral("lpg-comparison"));
    QCOMPARE(j["version"].toInt(), 1);
    QCOMPARE(j["plan"].toString(), kPlan);
    QCOMPARE(j["log"].toString(), kLog);
    QCOMPARE(j["lag_s"].toDouble(), 2.5);
    // The window: every plan time whose t + τ is inside the log.
    const Sim sim = simulate(dir.path());
    const Measured meas = readExampleLog();
    const double dt = sim.dt;
    const double planEnd = static_cast<double>(sim.size - 1) * dt;
    const double t1 = std::min(planEnd, meas.time.back() - 2.5);
    const QJsonArray window = j["window_s"].toArray();
    QCOMPARE(window.size(), 2);
    CHECK_NEAR(window[0].toDouble(), 0, 1e-12);
    CHECK_NEAR(window[1].toDouble(), t1, 1e-9);
    // The 0.3 s dropout is interpolated: no gap.
    QVERIFY(j["gaps"].isArray());
    QCOMPARE(j["gaps"].toArray().size(), 0);
    const QJsonArray channels = j["channels"].toArray();
    QCOMPARE(channels.size(), static_cast<int>(kChannels.size()));
    const std::size_t L = 250;
    const std::size_t n = static_cast<std::size_t>(std::lround(t1 / dt)) + 1;
    for (int i = 0; i < channels.size(); ++i) {
        const QJsonObject c = channels[i].toObject();
        const Mapped& m = kChannels[static_cast<std::size_t>(i)];
        QCOMPARE(c.keys().size(), kChannelKeys.size());
        for (const QString& k : kChannelKeys)
            QVERIFY2(c.contains(k), qPrintable(m.channel + ": " + k));
        QCOMPARE(c["channel"].toString(), m.channel);
        QCOMPARE(c["column"].toString(), m.column);
        QCOMPARE(c["n"].toInteger(), static_cast<qint64>(n));
        // The test's own metrics: the plan's CSV against the raw log at t + 2.5 s.
        const std::vector<double>& s = sim.channels.at(m.channel);
        const std::vector<double>& y = meas.channels.at(m.channel);
        double se = 0, sb = 0, peakS = 0, peakM = 0, es = 0, em = 0;
        for (std::size_t k = 0; k < n; ++k) {
            const double e = s[k] - y[k + L];
            se += e * e;
            sb += e;
            peakS = std::max(peakS, std::fabs(s[k]));
            peakM = std::max(peakM, std::fabs(y[k + L]));
            if (k + 1 < n) {
                es += (s[k] + s[k + 1]) / 2 * dt;
                em += (y[k + L] + y[k + L + 1]) / 2 * dt;
            }
        }
        // lpg-cli run's CSV has 15 significant digits, the log 4 or 5: tolerances to match.
        CHECK_NEAR(c["rmse"].toDouble(), std::sqrt(se / n), 1e-6);
        CHECK_NEAR(c["bias"].toDouble(), sb / n, 1e-6);
        CHECK_NEAR(c["peak_sim"].toDouble(), peakS, 1e-9);
        CHECK_NEAR(c["peak_meas"].toDouble(), peakM, 1e-9);
        QVERIFY(c["r"].toDouble() > 0.999 && c["r"].toDouble() <= 1);
        QVERIFY(c["r2"].toDouble() > 0.999 && c["r2"].toDouble() <= 1);
        const bool power = m.channel.endsWith(QStringLiteral("_kW"));
        for (const char* k : {"energy_sim_kWh", "energy_meas_kWh", "energy_error"})
            QVERIFY2(c[k].isNull() != power, qPrintable(m.channel + ": " + k));
        if (power) {
            CHECK_NEAR(c["energy_sim_kWh"].toDouble(), es / 3600, 1e-6);
            CHECK_NEAR(c["energy_meas_kWh"].toDouble(), em / 3600, 1e-6);
            CHECK_NEAR(c["energy_error"].toDouble(), (es - em) / em, 1e-5);
        }
    }
    // The CSV: time_s, then <channel>, <channel>_measured, <channel>_error; one row per sample
    // of the window; error = simulated − measured.
    const Table t = readTable(readAll(csv), QLatin1Char(','));
    QStringList header = {"time_s"};
    for (const Mapped& m : kChannels)
        header << m.channel << m.channel + "_measured" << m.channel + "_error";
    QCOMPARE(t.header, header);
    QCOMPARE(t.rows.size(), n);
    for (std::size_t k = 0; k < n; k += 211) {
        const QStringList& row = t.rows[k];
        CHECK_NEAR(row[0].toDouble(), static_cast<double>(k) * dt, 1e-12);
        for (std::size_t i = 0; i < kChannels.size(); ++i) {
            const double s = row[static_cast<int>(1 + 3 * i)].toDouble();
            const double y = row[static_cast<int>(2 + 3 * i)].toDouble();
            const double e = row[static_cast<int>(3 + 3 * i)].toDouble();
            CHECK_NEAR(s, sim.channels.at(kChannels[i].channel)[k], 1e-9); // 12 digits
            CHECK_NEAR(y, meas.channels.at(kChannels[i].channel)[k + L], 1e-9);
            CHECK_NEAR(e, s - y, 1e-12);
        }
    }
}

void TestCliCompare::fixedLag() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString summary = dir.filePath(QStringLiteral("s.json"));
    const lpgtest::CliResult r =
        runCli({"compare", kPlan, kLog, "--map", kMap, "--lag", "1", "--summary", summary});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject j = readJson(summary);
    QCOMPARE(j["lag_s"].toDouble(), 1.0);
    // At 1 s instead of 2.5 s the log runs 1.5 s ahead: the boom angle's error is no longer the
    // noise (0.05°) but the motion's.
    const QJsonObject boom = j["channels"].toArray()[0].toObject();
    QVERIFY2(boom["rmse"].toDouble() > 1, qPrintable(QString::number(boom["rmse"].toDouble())));
    // A negative lag: the plan's first second is before the log.
    const lpgtest::CliResult neg =
        runCli({"compare", kPlan, kLog, "--map", kMap, "--lag", "-1", "--summary", summary});
    QVERIFY2(neg.code == 0, qPrintable(neg.err));
    const QJsonObject jn = readJson(summary);
    QCOMPARE(jn["lag_s"].toDouble(), -1.0);
    CHECK_NEAR(jn["window_s"].toArray()[0].toDouble(), 1.0, 1e-12);
    // --max-lag narrower than the true lag: the best inside the range.
    const lpgtest::CliResult narrow =
        runCli({"compare", kPlan, kLog, "--map", kMap, "--max-lag", "1.5", "--summary", summary});
    QVERIFY2(narrow.code == 0, qPrintable(narrow.err));
    QCOMPARE(readJson(summary)["lag_s"].toDouble(), 1.5);
}

void TestCliCompare::alignChoosesTheReference() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // The example log with the pressure column delayed by another second (100 rows): the angles
    // align at 2.5 s, the pressure at 3.5 s.
    QString s = QString::fromUtf8(readAll(kLog));
    QStringList lines = s.split(QStringLiteral("\r\n"));
    const int col = static_cast<int>(
        lines[0].split(QLatin1Char(';')).indexOf(QStringLiteral("Druck Auslegerzylinder")));
    QVERIFY(col > 0);
    std::vector<QString> pressure;
    for (int i = 2; i < lines.size(); ++i)
        if (!lines[i].isEmpty())
            pressure.push_back(lines[i].split(QLatin1Char(';'))[col]);
    for (int i = 2; i < lines.size(); ++i) {
        if (lines[i].isEmpty())
            continue;
        QStringList f = lines[i].split(QLatin1Char(';'));
        const std::size_t j = static_cast<std::size_t>(std::max(0, i - 2 - 100));
        f[col] = pressure[j].isEmpty() ? pressure[j + 30] : pressure[j];
        lines[i] = f.join(QLatin1Char(';'));
    }
    const QString log = dir.filePath(QStringLiteral("delayed.csv"));
    writeFile(log, lines.join(QStringLiteral("\r\n")).toUtf8());
    const QString summary = dir.filePath(QStringLiteral("s.json"));
    const lpgtest::CliResult byDefault =
        runCli({"compare", kPlan, log, "--map", kMap, "--summary", summary});
    QVERIFY2(byDefault.code == 0, qPrintable(byDefault.err));
    QCOMPARE(readJson(summary)["lag_s"].toDouble(), 2.5);
    const lpgtest::CliResult byPressure = runCli({"compare", kPlan, log, "--map", kMap, "--align",
                                                  "boom_cyl_pressure_bar", "--summary", summary});
    QVERIFY2(byPressure.code == 0, qPrintable(byPressure.err));
    QCOMPARE(readJson(summary)["lag_s"].toDouble(), 3.5);
    const lpgtest::CliResult bySwing = runCli(
        {"compare", kPlan, log, "--map", kMap, "--align", "swing_angle_deg", "--summary", summary});
    QVERIFY2(bySwing.code == 0, qPrintable(bySwing.err));
    QCOMPARE(readJson(summary)["lag_s"].toDouble(), 2.5);
}

void TestCliCompare::exitCodes() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString summary = dir.filePath(QStringLiteral("s.json"));
    const QString csv = dir.filePath(QStringLiteral("c.csv"));
    const QStringList outputs = {summary, csv};
    const QStringList out = {"--summary", summary, "--csv", csv};
    const QByteArray map = readAll(kMap);
    QVERIFY(!map.isEmpty());
    const auto mapWith = [&](const QByteArray& from, const QByteArray& to) {
        QByteArray m = map;
        m.replace(from, to);
        const QString p = dir.filePath(QStringLiteral("m.lpg-map.json"));
        writeFile(p, m);
        return p;
    };
    // 1: a bad mapping (unknown key, a unit that does not fit, an unknown channel, a column the
    // log does not have), each naming the file; a bad log, naming file, line and column.
    {
        const QString m = mapWith("\"decimal\"", "\"decimals\"");
        expectFailure(QStringList{"compare", kPlan, kLog, "--map", m} + out, 1, outputs,
                      m + ": decimals: unknown key (did you mean \"decimal\"?)");
    }
    {
        const QString m = mapWith("\"unit\": \"MPa\"", "\"unit\": \"deg\"");
        expectFailure(QStringList{"compare", kPlan, kLog, "--map", m} + out, 1, outputs,
                      m + ": channels.boom_cyl_pressure_bar.unit: deg does not fit the channel, "
                          "whose unit is bar");
    }
    {
        const QString m = mapWith("\"boom_angle_deg\"", "\"boom_angel_deg\"");
        expectFailure(QStringList{"compare", kPlan, kLog, "--map", m} + out, 1, outputs,
                      m + ": channels.boom_angel_deg: is not a channel of this machine");
    }
    {
        const QString m = mapWith("\"Winkel Stiel\"", "\"Winkel Stil\"");
        expectFailure(QStringList{"compare", kPlan, kLog, "--map", m} + out, 1, outputs,
                      kLog + ", line 1, column \"Winkel Stil\": channels.arm_angle_deg.column "
                             "names a column the log does not have (did you mean \"Winkel "
                             "Stiel\"?)");
    }
    {
        const QString m = dir.filePath(QStringLiteral("broken.lpg-map.json"));
        writeFile(m, "{\"format\": ");
        expectFailure(QStringList{"compare", kPlan, kLog, "--map", m} + out, 1, outputs, m);
    }
    {
        // Line 6 of the log (header, units row, then data) repeats line 5's time.
        QList<QByteArray> lines = readAll(kLog).split('\n');
        lines[5] = lines[4];
        const QString log = dir.filePath(QStringLiteral("repeat.csv"));
        writeFile(log, lines.join('\n'));
        expectFailure(QStringList{"compare", kPlan, log, "--map", kMap} + out, 1, outputs,
                      log + ", line 6, column \"Zeit\": the time does not increase");
        lines = readAll(kLog).split('\n');
        QList<QByteArray> f = lines[9].split(';');
        f[1] = "6x9";
        lines[9] = f.join(';');
        writeFile(log, lines.join('\n'));
        expectFailure(QStringList{"compare", kPlan, log, "--map", kMap} + out, 1, outputs,
                      log + ", line 10, column \"Winkel Ausleger\": \"6x9\" is not a number");
    }
    expectFailure(QStringList{"compare", kPlan, kLog, "--map", kMap, "--align", "boom"} + out, 1,
                  outputs, "--align: boom is not a mapped channel");
    // 2: bad options.
    expectFailure(
        QStringList{"compare", kPlan, kLog, "--map", kMap, "--lag", "1", "--max-lag", "2"} + out, 2,
        outputs, "--max-lag and --lag exclude each other");
    expectFailure(QStringList{"compare", kPlan, kLog, "--map", kMap, "--max-lag", "abc"} + out, 2,
                  outputs, "--max-lag");
    expectFailure(QStringList{"compare", kPlan, kLog, "--map", kMap, "--max-lag", "-1"} + out, 2,
                  outputs, "--max-lag");
    expectFailure(QStringList{"compare", kPlan, kLog} + out, 2, outputs, "--map");
    expectFailure(QStringList{"compare", kPlan, "--map", kMap} + out, 2, outputs, "PLAN and a LOG");
    // 3: a file that cannot be read (the log, the mapping) or written.
    const QString none = dir.filePath(QStringLiteral("none.csv"));
    expectFailure(QStringList{"compare", kPlan, none, "--map", kMap} + out, 3, outputs,
                  none + ": cannot be read");
    const QString noMap = dir.filePath(QStringLiteral("none.lpg-map.json"));
    expectFailure(QStringList{"compare", kPlan, kLog, "--map", noMap} + out, 3, outputs, noMap);
    const QString unwritable = dir.filePath(QStringLiteral("no/such/dir/s.json"));
    expectFailure({"compare", kPlan, kLog, "--map", kMap, "--summary", unwritable}, 3, {unwritable},
                  "");
}

QTEST_GUILESS_MAIN(TestCliCompare)
#include "test_cli_compare.moc"
