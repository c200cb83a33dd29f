// lpg-cli fleet (fleet.md §3), end to end: the bundled example region and a small scenario of
// the test's own; the summary JSON's keys, the hourly CSV (header, 8760 rows, precision, sums
// against the JSON's TWh, local-time stamps), pandas reading it, the annual CSV, and the exit
// codes with nothing written on errors.

#include "clitest.h"

#include <QtTest>

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <vector>

using lpgtest::readAll;
using lpgtest::runCli;
using lpgtest::writeFile;

namespace {

const QString kExample =
    QStringLiteral(LPG_SOURCE_DIR "/resources/fleets/example_region.lpg-fleet.json");
const QStringList kCarriers = {"diesel", "hvo", "grid", "h2"};

//! The annual keys of §3.
const QStringList kAnnualKeys = {"diesel_l", "diesel_TWh",   "hvo_l",
                                 "hvo_TWh",  "grid_TWh",     "h2_t",
                                 "h2_TWh",   "co2_fossil_t", "co2_biogenic_t"};

//! Significant digits of a decimal number as written ("0.00123" → 3, "1.5e-7" → 2).
int significantDigits(const QByteArray& s) {
    QByteArray m = s;
    const int e = m.indexOf('e') >= 0 ? m.indexOf('e') : m.indexOf('E');
    if (e >= 0)
        m.truncate(e);
    m.replace("-", "");
    const bool hasPoint = m.contains('.');
    m.replace(".", "");
    int i = 0;
    while (i < m.size() && m[i] == '0')
        ++i;
    m = m.mid(i);
    if (!hasPoint)
        while (m.endsWith('0'))
            m.chop(1);
    return static_cast<int>(m.size());
}

bool near(double a, double b, double tol) {
    return std::fabs(a - b) <= tol * std::max(std::fabs(b), 1e-300);
}

QString text(double a, double b) {
    return QStringLiteral("got %1, expected %2").arg(a, 0, 'g', 17).arg(b, 0, 'g', 17);
}

//! The hourly CSV split into a header and numeric rows (the time column kept as text).
struct Hourly {
    QStringList header;
    QStringList time;
    std::vector<std::vector<double>> rows;
    QString error;
    int minDigits = 99, maxDigits = 0, nonZero = 0, shortValues = 0;
};

Hourly readHourly(const QString& path) {
    Hourly h;
    const QList<QByteArray> lines = readAll(path).split('\n');
    if (lines.size() < 2 || !lines.back().isEmpty()) {
        h.error = QStringLiteral("no final newline");
        return h;
    }
    h.header = QString::fromUtf8(lines[0]).split(QLatin1Char(','));
    for (qsizetype i = 1; i + 1 < lines.size(); ++i) {
        const QList<QByteArray> f = lines[i].split(',');
        if (f.size() != h.header.size()) {
            h.error = QStringLiteral("row %1 has %2 fields").arg(i).arg(f.size());
            return h;
        }
        h.time << QString::fromUtf8(f[0]);
        std::vector<double> row;
        for (qsizetype k = 1; k < f.size(); ++k) {
            bool ok = false;
            const double v = f[k].toDouble(&ok);
            if (!ok || !std::isfinite(v)) {
                h.error =
                    QStringLiteral("row %1: not a number: %2").arg(i).arg(QString::fromUtf8(f[k]));
                return h;
            }
            if (v != 0) {
                const int d = significantDigits(f[k]);
                ++h.nonZero;
                h.minDigits = std::min(h.minDigits, d);
                h.maxDigits = std::max(h.maxDigits, d);
                h.shortValues += d < 12;
            }
            row.push_back(v);
        }
        h.rows.push_back(std::move(row));
    }
    return h;
}

//! Σ of a column over the hours [MWh].
double columnSum(const Hourly& h, const QString& column) {
    const qsizetype c = h.header.indexOf(column);
    if (c < 1)
        qFatal("no column %s", qPrintable(column));
    double sum = 0;
    for (const auto& row : h.rows)
        sum += row[static_cast<std::size_t>(c - 1)];
    return sum;
}

//! A small scenario: one class on material_handler_cycle, diesel and battery (charged 20–04 h).
const char* kOwnScenario = R"({"format": "lpg-fleet", "version": 1, "name": "own test",
  "year": 2030, "timezone": "UTC",
  "classes": [
   {"id": "mh", "category": "industry", "count": 40, "hours_per_year": 1500,
    "plans": [{"plan": "material_handler_cycle"}],
    "powertrains": [{"share": 0.75, "powertrain": {"supply": "load_sensing", "drive": "diesel"}},
                    {"share": 0.25, "powertrain": {"supply": "load_sensing", "drive": "battery"},
                     "charging": {"start_h": 20, "hours": 8}}],
    "schedule": {"weekdays": [1, 2, 3, 4, 5, 6], "start_h": 6, "end_h": 18}},
   {"id": "fl", "category": "logistics", "count": 100, "hours_per_year": 800,
    "plans": [{"plan": "forklift_vdi60_cycle"}],
    "powertrains": [{"share": 1, "powertrain": {"supply": "load_sensing", "drive": "diesel"}}]}]})";

} // namespace

class TestCliFleet : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void exampleRegion();
    void hourlyCsvOfTheExample();
    void pandasReadsTheHourlyCsv();
    void ownScenario();
    void errorsWriteNothing_data();
    void errorsWriteNothing();

private:
    QString path(const QString& name) const { return tmp_.filePath(name); }
    QJsonObject json(const QString& file) const {
        return QJsonDocument::fromJson(readAll(path(file))).object();
    }
    QTemporaryDir tmp_;
    QJsonObject example_; //!< the example's summary JSON
};

void TestCliFleet::initTestCase() {
    QVERIFY2(QFileInfo::exists(lpgtest::kCliBinary), qPrintable(lpgtest::kCliBinary));
    QVERIFY(tmp_.isValid());
    const auto r = runCli({"fleet", kExample, "--summary", path("example.json"), "--hourly",
                           path("example.csv"), "--by", "category"},
                          {}, 600000);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    example_ = json("example.json");
    // The annual table is printed: the classes, the categories and the peaks.
    QVERIFY2(r.out.contains(QStringLiteral("excavator_20t")), qPrintable(r.out));
    QVERIFY2(r.out.contains(QStringLiteral("peak")), qPrintable(r.out));
}

// §3: the summary JSON's keys, exactly as named, for the bundled example.
void TestCliFleet::exampleRegion() {
    const QJsonObject& e = example_;
    QCOMPARE(e["format"].toString(), QStringLiteral("lpg-fleet-result"));
    QCOMPARE(e["version"].toInt(), 1);
    QCOMPARE(e["year"].toInt(), 2030);
    QVERIFY(e["scenario"].isString());
    // The classes in the scenario's order, with their ids, categories and counts.
    const QJsonObject scenario = QJsonDocument::fromJson(readAll(kExample)).object();
    const QJsonArray given = scenario["classes"].toArray();
    const QJsonArray classes = e["classes"].toArray();
    QCOMPARE(classes.size(), given.size());
    QStringList categories;
    for (qsizetype i = 0; i < classes.size(); ++i) {
        const QJsonObject c = classes[i].toObject();
        const QJsonObject g = given[i].toObject();
        for (const char* key : {"id", "category", "count", "hours_per_year", "per_hour", "annual"})
            QVERIFY2(c.contains(QLatin1String(key)), key);
        QCOMPARE(c["id"].toString(), g["id"].toString());
        QCOMPARE(c["category"].toString(), g["category"].toString());
        QCOMPARE(c["count"].toDouble(), g["count"].toDouble());
        QCOMPARE(c["hours_per_year"].toDouble(), g["hours_per_year"].toDouble());
        const QJsonObject a = c["annual"].toObject();
        for (const QString& key : kAnnualKeys)
            QVERIFY2(a[key].isDouble(), qPrintable(key));
        // annual = count · hours · per_hour (§2.3), in l, TWh and t.
        const QJsonObject ph = c["per_hour"].toObject();
        const double opH = g["count"].toDouble() * g["hours_per_year"].toDouble();
        QVERIFY(near(a["diesel_l"].toDouble(), opH * ph["diesel_l"].toDouble(), 1e-12));
        QVERIFY(near(a["grid_TWh"].toDouble(), opH * ph["grid_kWh"].toDouble() * 1e-9, 1e-12));
        QVERIFY(near(a["h2_t"].toDouble(), opH * ph["h2_kg"].toDouble() * 1e-3, 1e-12));
        if (!categories.contains(g["category"].toString()))
            categories << g["category"].toString();
    }
    // Categories and the total carry the same annual keys; the total is Σ of the classes.
    const QJsonObject cats = e["categories"].toObject();
    QCOMPARE(QStringList(cats.keys()).size(), categories.size());
    for (const QString& cat : categories) {
        QVERIFY2(cats.contains(cat), qPrintable(cat));
        for (const QString& key : kAnnualKeys)
            QVERIFY2(cats[cat].toObject()[key].isDouble(), qPrintable(cat + "." + key));
    }
    const QJsonObject total = e["total"].toObject();
    for (const QString& key : kAnnualKeys) {
        double sum = 0;
        for (const QJsonValue& c : classes)
            sum += c.toObject()["annual"].toObject()[key].toDouble();
        QVERIFY2(near(total[key].toDouble(), sum, 1e-12),
                 qPrintable(key + ": " + text(total[key].toDouble(), sum)));
    }
    // The example mixes diesel, battery and fuel cell (§4).
    QVERIFY(total["diesel_TWh"].toDouble() > 0);
    QVERIFY(total["grid_TWh"].toDouble() > 0);
    QVERIFY(total["h2_TWh"].toDouble() > 0);
    // Peaks: value and ISO 8601 time with the zone's offset.
    const QJsonObject peaks = e["peaks"].toObject();
    for (const QString& c : kCarriers) {
        const QJsonObject p = peaks[c + "_MW"].toObject();
        QVERIFY2(p["value"].isDouble(), qPrintable(c));
        const QString t = p["time"].toString();
        QVERIFY2(QRegularExpression(QStringLiteral(R"(^2030-\d\d-\d\dT\d\d:00:00\+0[12]:00$)"))
                     .match(t)
                     .hasMatch(),
                 qPrintable(c + ": " + t));
    }
}

// §3: the hourly CSV of the example by category: header, 8760 rows, offsets, precision, and the
// sums against the JSON's annual TWh; the peaks are the first hour of each column's maximum.
void TestCliFleet::hourlyCsvOfTheExample() {
    const Hourly h = readHourly(path("example.csv"));
    QVERIFY2(h.error.isEmpty(), qPrintable(h.error));
    QStringList expected = {"time", "diesel_MW", "hvo_MW", "grid_MW", "h2_MW"};
    const QJsonObject scenario = QJsonDocument::fromJson(readAll(kExample)).object();
    QStringList categories;
    for (const QJsonValue& c : scenario["classes"].toArray())
        if (!categories.contains(c.toObject()["category"].toString()))
            categories << c.toObject()["category"].toString();
    QVERIFY(categories.contains(QStringLiteral("construction")));
    for (const QString& cat : categories)
        for (const QString& c : kCarriers)
            expected << cat + ":" + c + "_MW";
    QCOMPARE(h.header, expected);
    QCOMPARE(h.rows.size(), std::size_t{8760});
    QCOMPARE(h.time.front(), QStringLiteral("2030-01-01T00:00:00+01:00"));
    QCOMPARE(h.time.back(), QStringLiteral("2030-12-31T23:00:00+01:00"));
    const qsizetype spring = h.time.indexOf(QStringLiteral("2030-03-31T01:00:00+01:00"));
    QVERIFY(spring > 0);
    QCOMPARE(h.time[spring + 1], QStringLiteral("2030-03-31T03:00:00+02:00"));
    const qsizetype autumn = h.time.indexOf(QStringLiteral("2030-10-27T02:00:00+02:00"));
    QVERIFY(autumn > 0);
    QCOMPARE(h.time[autumn + 1], QStringLiteral("2030-10-27T02:00:00+01:00"));
    // Every stamp is the hour after the previous one.
    for (qsizetype i = 1; i < h.time.size(); ++i) {
        const QDateTime a = QDateTime::fromString(h.time[i - 1], Qt::ISODate);
        const QDateTime b = QDateTime::fromString(h.time[i], Qt::ISODate);
        QVERIFY2(a.isValid() && a.secsTo(b) == 3600, qPrintable(h.time[i]));
    }
    // At least 12 significant digits: values that are not round carry them all.
    QVERIFY(h.nonZero > 1000);
    QVERIFY2(
        h.shortValues * 100 < h.nonZero,
        qPrintable(
            QStringLiteral("%1 of %2 values have < 12 digits").arg(h.shortValues).arg(h.nonZero)));
    QVERIFY(h.maxDigits <= 17);
    // Σ MW · 1 h = MWh = 1e-6 TWh: the totals and every category against the summary JSON.
    const QJsonObject total = example_["total"].toObject();
    const QJsonObject cats = example_["categories"].toObject();
    for (const QString& c : kCarriers) {
        const double twh = total[c + "_TWh"].toDouble();
        const double sum = columnSum(h, c + "_MW") * 1e-6;
        QVERIFY2(near(sum, twh, 1e-9), qPrintable(c + ": " + text(sum, twh)));
        double catSum = 0;
        for (const QString& cat : categories) {
            const double s = columnSum(h, cat + ":" + c + "_MW") * 1e-6;
            const double a = cats[cat].toObject()[c + "_TWh"].toDouble();
            QVERIFY2(a == 0 ? s == 0 : near(s, a, 1e-9),
                     qPrintable(cat + ":" + c + ": " + text(s, a)));
            catSum += s;
        }
        QVERIFY(near(catSum, twh, 1e-9));
        // The peak: the first hour of the column's maximum.
        const qsizetype col = h.header.indexOf(c + "_MW") - 1;
        std::size_t at = 0;
        for (std::size_t i = 0; i < h.rows.size(); ++i)
            if (h.rows[i][static_cast<std::size_t>(col)] >
                h.rows[at][static_cast<std::size_t>(col)])
                at = i;
        const QJsonObject p = example_["peaks"].toObject()[c + "_MW"].toObject();
        QCOMPARE(p["time"].toString(), h.time[static_cast<qsizetype>(at)]);
        QVERIFY(near(p["value"].toDouble(), h.rows[at][static_cast<std::size_t>(col)], 1e-12));
    }
}

// §3: pandas read_csv(parse_dates=["time"]) gives datetimes with the local offsets, one hour
// apart, and the column sums of the JSON (Debian's python3-pandas, not a pyenv python).
void TestCliFleet::pandasReadsTheHourlyCsv() {
    const QString python = QStringLiteral("/usr/bin/python3");
    QProcess probe;
    probe.start(python, {"-I", "-c", "import pandas"});
    if (!probe.waitForFinished(60000) || probe.exitStatus() != QProcess::NormalExit ||
        probe.exitCode() != 0)
        QSKIP("/usr/bin/python3 cannot import pandas (Debian package python3-pandas)");
    const QJsonObject total = example_["total"].toObject();
    const QString script = QStringLiteral(R"(import datetime, sys
import pandas as pd
df = pd.read_csv(sys.argv[1], parse_dates=["time"])
assert len(df) == 8760, len(df)
assert list(df.columns[:5]) == ["time", "diesel_MW", "hvo_MW", "grid_MW", "h2_MW"], list(df.columns)
t = df["time"]
assert all(isinstance(x, datetime.datetime) for x in t), type(t[0])
offsets = sorted({x.utcoffset() for x in t})
assert offsets == [datetime.timedelta(hours=1), datetime.timedelta(hours=2)], offsets
assert t[0].isoformat() == "2030-01-01T00:00:00+01:00", t[0].isoformat()
u = pd.to_datetime(t, utc=True)
assert (u.diff()[1:] == pd.Timedelta(hours=1)).all()
assert str(u[0]) == "2029-12-31 23:00:00+00:00", str(u[0])
summer = [x for x in t if x.utcoffset() == datetime.timedelta(hours=2)]
assert summer[0].isoformat() == "2030-03-31T03:00:00+02:00", summer[0].isoformat()
assert summer[-1].isoformat() == "2030-10-27T02:00:00+02:00", summer[-1].isoformat()
assert len(summer) == 24 * 210, len(summer)
for carrier, twh in zip(["diesel", "hvo", "grid", "h2"], map(float, sys.argv[2:6])):
    s = df[carrier + "_MW"].sum() * 1e-6
    assert abs(s - twh) <= 1e-9 * abs(twh), (carrier, s, twh)
for col in df.columns[1:]:  # numbers (a column of zeros only reads as integers)
    assert df[col].dtype.kind in "fi", (col, df[col].dtype)
assert df["diesel_MW"].dtype == "float64"
print("pandas ok")
)");
    writeFile(path("check.py"), script.toUtf8());
    QProcess p;
    p.start(python, {"-I", path("check.py"), path("example.csv"),
                     QString::number(total["diesel_TWh"].toDouble(), 'g', 17),
                     QString::number(total["hvo_TWh"].toDouble(), 'g', 17),
                     QString::number(total["grid_TWh"].toDouble(), 'g', 17),
                     QString::number(total["h2_TWh"].toDouble(), 'g', 17)});
    QVERIFY(p.waitForFinished(120000));
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    const QString err = QString::fromUtf8(p.readAllStandardError());
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, qPrintable(err));
    QVERIFY2(out.contains(QStringLiteral("pandas ok")), qPrintable(out + err));
}

// A scenario of the test's own, next to its plans' example ids: --by class, the annual CSV, and
// the per-hour use equal to `lpg-cli run PLAN --powertrain VARIANT`.
void TestCliFleet::ownScenario() {
    writeFile(path("own.lpg-fleet.json"), kOwnScenario);
    const auto r = runCli({"fleet", path("own.lpg-fleet.json"), "--summary", path("own.json"),
                           "--hourly", path("own.csv"), "--by", "class", "--threads", "2"});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject e = json("own.json");
    const QJsonArray classes = e["classes"].toArray();
    QCOMPARE(classes.size(), 2);
    // lpg-cli run of the same plan and variant: its per-hour litres and grid energy.
    QVERIFY(runCli({"run", "material_handler_cycle", "--powertrain", "load_sensing:diesel",
                    "--powertrain", "load_sensing:battery", "--summary", path("run.json"), "-q"})
                .code == 0);
    const QJsonArray variants = json("run.json")["powertrain"].toObject()["variants"].toArray();
    QCOMPARE(variants.size(), 2);
    const double fuel = variants[0].toObject()["per_hour"].toObject()["fuel_l"].toDouble();
    const double grid = variants[1].toObject()["per_hour"].toObject()["grid_kWh"].toDouble();
    QVERIFY(fuel > 0 && grid > 0);
    const QJsonObject mh = classes[0].toObject();
    QVERIFY2(near(mh["per_hour"].toObject()["diesel_l"].toDouble(), 0.75 * fuel, 1e-12),
             qPrintable(text(mh["per_hour"].toObject()["diesel_l"].toDouble(), 0.75 * fuel)));
    QVERIFY(near(mh["per_hour"].toObject()["grid_kWh"].toDouble(), 0.25 * grid, 1e-12));
    QVERIFY(near(mh["annual"].toObject()["diesel_l"].toDouble(), 40 * 1500 * 0.75 * fuel, 1e-12));
    QVERIFY(near(mh["annual"].toObject()["grid_TWh"].toDouble(), 40 * 1500 * 0.25 * grid * 1e-9,
                 1e-12));
    // The hourly CSV by class: the four totals, then mh's and fl's columns.
    const Hourly h = readHourly(path("own.csv"));
    QVERIFY2(h.error.isEmpty(), qPrintable(h.error));
    QCOMPARE(h.header, (QStringList{"time", "diesel_MW", "hvo_MW", "grid_MW", "h2_MW",
                                    "mh:diesel_MW", "mh:hvo_MW", "mh:grid_MW", "mh:h2_MW",
                                    "fl:diesel_MW", "fl:hvo_MW", "fl:grid_MW", "fl:h2_MW"}));
    QCOMPARE(h.rows.size(), std::size_t{8760});
    QCOMPARE(h.time.front(), QStringLiteral("2030-01-01T00:00:00+00:00"));
    QCOMPARE(h.time[25], QStringLiteral("2030-01-02T01:00:00+00:00"));
    for (const QString& cls : {QStringLiteral("mh"), QStringLiteral("fl")})
        for (const QString& c : kCarriers) {
            const double s = columnSum(h, cls + ":" + c + "_MW") * 1e-6;
            const double a =
                classes[cls == "mh" ? 0 : 1].toObject()["annual"].toObject()[c + "_TWh"].toDouble();
            QVERIFY2(a == 0 ? s == 0 : near(s, a, 1e-9), qPrintable(cls + ":" + c + text(s, a)));
        }
    // The battery's grid only in its window 20 … 04 h; the diesel only in 6 … 18 h.
    for (std::size_t i = 0; i < h.rows.size(); ++i) {
        const int hour = static_cast<int>(i % 24);
        const double d = h.rows[i][4], g = h.rows[i][6];
        if (hour < 6 || hour >= 18)
            QVERIFY2(d == 0, qPrintable(h.time[static_cast<qsizetype>(i)]));
        if (hour >= 4 && hour < 20)
            QVERIFY2(g == 0, qPrintable(h.time[static_cast<qsizetype>(i)]));
    }
    // The annual table as CSV.
    QCOMPARE(
        runCli({"fleet", path("own.lpg-fleet.json"), "--summary", path("own_annual.csv"), "-q"})
            .code,
        0);
    const QList<QByteArray> rows = readAll(path("own_annual.csv")).split('\n');
    QVERIFY(rows[0].startsWith("section,id,category,machines,hours_per_year,diesel_l,diesel_TWh"));
    QVERIFY(rows[1].startsWith("class,mh,industry,40,1500,"));
    QVERIFY(rows[2].startsWith("class,fl,logistics,100,800,"));
    // Every row has the header's fields; the peak rows carry the JSON's peaks.
    const qsizetype fields = rows[0].count(',');
    QCOMPARE(rows.back(), QByteArray());
    for (qsizetype i = 1; i + 1 < rows.size(); ++i)
        QVERIFY2(rows[i].count(',') == fields, rows[i].constData());
    for (const QString& c : kCarriers) {
        const QByteArray prefix = "peak," + c.toUtf8() + "_MW,";
        const auto row = std::find_if(rows.begin(), rows.end(),
                                      [&](const QByteArray& x) { return x.startsWith(prefix); });
        QVERIFY2(row != rows.end(), prefix.constData());
        const QList<QByteArray> f = row->split(',');
        const QJsonObject p = e["peaks"].toObject()[c + "_MW"].toObject();
        QVERIFY(near(f[f.size() - 2].toDouble(), p["value"].toDouble(), 1e-12) ||
                p["value"].toDouble() == 0);
        QCOMPARE(QString::fromUtf8(f.back()), p["time"].toString());
    }
}

// Exit codes: 1 scenario errors, 2 bad options, 3 unreadable files; nothing is written.
void TestCliFleet::errorsWriteNothing_data() {
    QTest::addColumn<QString>("scenario"); // written to bad.lpg-fleet.json unless empty
    QTest::addColumn<QStringList>("args"); // "@" = bad.lpg-fleet.json
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const QString own = QString::fromUtf8(kOwnScenario);
    QString negative = own;
    negative.replace(QStringLiteral("\"count\": 40"), QStringLiteral("\"count\": -40"));
    QString shares = own;
    shares.replace(QStringLiteral("\"share\": 0.25"), QStringLiteral("\"share\": 0.2"));
    QString zone = own;
    zone.replace(QStringLiteral("\"UTC\""), QStringLiteral("\"Europe/Atlantis\""));
    QString plan = own;
    plan.replace(QStringLiteral("forklift_vdi60_cycle"), QStringLiteral("no_such_plan.lpg.json"));
    QString charging = own;
    charging.replace(QStringLiteral("\"drive\": \"diesel\"}}]}]}"),
                     QStringLiteral("\"drive\": \"diesel\"}, \"charging\": {}}]}]}"));
    QTest::newRow("count < 0") << negative << QStringList{"@"} << 1
                               << "class \"mh\", count: must be in";
    QTest::newRow("shares") << shares << QStringList{"@"} << 1
                            << "class \"mh\", powertrains: the shares sum to 0.95";
    QTest::newRow("time zone") << zone << QStringList{"@"} << 1 << "timezone: \"Europe/Atlantis\"";
    QTest::newRow("charging on diesel")
        << charging << QStringList{"@"} << 1 << "class \"fl\", powertrains[1], charging:";
    QTest::newRow("missing plan") << plan << QStringList{"@"} << 3
                                  << "class \"fl\", plan \"no_such_plan.lpg.json\"";
    QTest::newRow("syntax") << QStringLiteral("{\"format\": ") << QStringList{"@"} << 1
                            << "bad.lpg-fleet.json";
    QTest::newRow("no scenario") << QString() << QStringList{} << 2 << "fleet needs exactly one";
    QTest::newRow("two scenarios")
        << own << QStringList{"@", "@"} << 2 << "fleet needs exactly one";
    QTest::newRow("--by") << own << QStringList{"@", "--by", "plan"} << 2
                          << "--by must be 'class', 'category' or 'carrier'";
    QTest::newRow("--threads 0") << own << QStringList{"@", "--threads", "0"} << 2 << "--threads";
    QTest::newRow("--threads 1.5")
        << own << QStringList{"@", "--threads", "1.5"} << 2 << "--threads";
    QTest::newRow("unreadable") << QString() << QStringList{"no_such.lpg-fleet.json"} << 3
                                << "no_such.lpg-fleet.json";
    QTest::newRow("directory") << QString() << QStringList{"."} << 3 << "";
}

void TestCliFleet::errorsWriteNothing() {
    QFETCH(QString, scenario);
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, message);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    if (!scenario.isEmpty())
        writeFile(dir.filePath("bad.lpg-fleet.json"), scenario.toUtf8());
    QStringList all = {"fleet"};
    for (const QString& a : args)
        all << (a == "@" ? dir.filePath("bad.lpg-fleet.json") : a);
    all << "--summary" << dir.filePath("s.json") << "--hourly" << dir.filePath("h.csv");
    const auto r = runCli(all, dir.path());
    QVERIFY2(r.code == code, qPrintable(QStringLiteral("exit %1: %2").arg(r.code).arg(r.err)));
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(dir.filePath("s.json")));
    QVERIFY(!QFileInfo::exists(dir.filePath("h.csv")));
    if (code == 1)
        QVERIFY2(r.err.contains(QStringLiteral("no file was written")), qPrintable(r.err));
}

QTEST_GUILESS_MAIN(TestCliFleet)
#include "test_cli_fleet.moc"
