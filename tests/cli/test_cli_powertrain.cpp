// lpg-cli's powertrain interface (powertrain.md §6): the summary JSON "powertrain" block with
// every §6.2 key, null where a key does not apply; the Sankey JSON of §6.3 with every inner node
// balancing; the NRTC export of §3.4 and its round trip (T8) against the CSV's engine channels;
// the §3.1 channels of the first variant in the CSV, checked sample by sample against the Willans
// line and the fuel data of §2.1; the summary CSV's powertrain section; --powertrain none; the T5
// reference figures; and bad powertrain input that exits non-zero and writes no file at all.
// Expected values come from the spec's formulas and tables, never from the program's output.

#include "bundledexamples.h"
#include "clitest.h"

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QTemporaryDir>

#include <cmath>
#include <numbers>

namespace {

const QString kExamples = lpgtest::exampleDirectory() + QLatin1Char('/');
const QString kMhCycle = kExamples + QStringLiteral("material_handler_cycle.lpg.json");

using Result = lpgtest::CliResult;
using lpgtest::readAll;
using lpgtest::writeFile;

Result lpg(const QStringList& args, const QString& workDir) {
    return lpgtest::runCli(args, workDir);
}

QJsonObject readJson(const QString& path) {
    QJsonParseError e{};
    const QJsonDocument d = QJsonDocument::fromJson(readAll(path), &e);
    if (e.error != QJsonParseError::NoError)
        qWarning("%s: %s", qPrintable(path), qPrintable(e.errorString()));
    return d.object();
}

//! The material handler's example plan with extra top-level keys (a JSON object's members).
QByteArray planWith(const QJsonObject& extra) {
    QJsonObject plan = QJsonDocument::fromJson(readAll(kMhCycle)).object();
    for (auto it = extra.begin(); it != extra.end(); ++it)
        plan.insert(it.key(), it.value());
    return QJsonDocument(plan).toJson();
}

QJsonObject object(const char* json) {
    return QJsonDocument::fromJson(QByteArray(json)).object();
}

//! A CSV file as header + columns of numbers (RFC 4180, CRLF; no quoting in LPG's CSV).
struct Csv {
    QStringList header;
    QList<QStringList> rows;
    int column(const QString& name) const { return header.indexOf(name); }
    std::vector<double> numbers(const QString& name) const {
        std::vector<double> v;
        const int c = column(name);
        for (const QStringList& r : rows)
            v.push_back(c >= 0 && c < r.size() ? r[c].toDouble() : std::nan(""));
        return v;
    }
};

Csv readCsv(const QString& path) {
    Csv csv;
    QStringList lines = QString::fromUtf8(readAll(path)).split(QStringLiteral("\r\n"));
    if (!lines.isEmpty() && lines.back().isEmpty())
        lines.pop_back();
    if (lines.isEmpty())
        return csv;
    csv.header = lines.takeFirst().split(QLatin1Char(','));
    for (const QString& l : lines)
        csv.rows << l.split(QLatin1Char(','));
    return csv;
}

//! ∫x dt by the trapezoid on the uniform grid of `t`.
double trapezoid(const std::vector<double>& x, const std::vector<double>& t) {
    double s = 0;
    for (std::size_t k = 1; k < x.size(); ++k)
        s += 0.5 * (x[k] + x[k - 1]) * (t[k] - t[k - 1]);
    return s;
}

bool near(double a, double b, double rel) {
    return std::fabs(a - b) <= rel * std::max(std::fabs(b), 1e-12);
}

QString got(double a, double b) {
    return QStringLiteral("got %1, expected %2").arg(a, 0, 'g', 12).arg(b, 0, 'g', 12);
}

// §6.2: the keys of each group of a variant.
const QStringList kPerHour = {"fuel_l",
                              "fuel_kg",
                              "co2_fossil_kg",
                              "co2_biogenic_kg",
                              "battery_terminal_kWh",
                              "battery_chemical_kWh",
                              "grid_kWh",
                              "h2_kg",
                              "h2_kg_soc_corrected",
                              "prime_mover_mean_kW",
                              "engine_load_factor"};
const QStringList kPerCycle = {"carrier",      "work",         "recoverable", "recovered",
                               "curtailed",    "aux",          "standby",     "throttling",
                               "bypass_bleed", "fill",         "meter_out",   "actuator_friction",
                               "pump",         "e_machine",    "battery",     "engine",
                               "fuel_cell",    "transmission", "brakes"};
const QStringList kShift = {"fuel_l",          "battery_kWh_bol",  "battery_kWh_eol",
                            "battery_mass_kg", "battery_volume_l", "peak_c_rate",
                            "c_rate_60s",      "soc_min",          "fc_rating_kW",
                            "h2_kg",           "h2_tank_mass_kg",  "h2_tank_volume_l"};
const QStringList kSaving = {"carrier_energy", "fuel"};

// §3.1 channels of a load-sensing diesel (valve supply, engine, fuel, recovery).
const QStringList kLsDieselChannels = {"pump_pressure_bar",
                                       "pump_flow_l_min",
                                       "pump_shaft_kW",
                                       "throttling_loss_kW",
                                       "bypass_bleed_loss_kW",
                                       "pump_loss_kW",
                                       "meterout_loss_kW",
                                       "aux_kW",
                                       "prime_mover_kW",
                                       "engine_speed_rpm",
                                       "engine_torque_Nm",
                                       "fuel_g_s",
                                       "fuel_l_h",
                                       "co2_g_s",
                                       "recovered_kW",
                                       "curtailed_kW"};

//! Σ into and out of every Sankey node [kWh].
struct NodeSums {
    QMap<QString, double> in, out;
};
NodeSums nodeSums(const QJsonArray& flows) {
    NodeSums s;
    for (const QJsonValue& f : flows) {
        const QJsonObject o = f.toObject();
        s.out[o.value(QStringLiteral("from")).toString()] +=
            o.value(QStringLiteral("value")).toDouble();
        s.in[o.value(QStringLiteral("to")).toString()] +=
            o.value(QStringLiteral("value")).toDouble();
        s.in[o.value(QStringLiteral("from")).toString()] += 0;
        s.out[o.value(QStringLiteral("to")).toString()] += 0;
    }
    return s;
}

const QSet<QString> kCarriers = {"diesel", "hvo", "h2", "battery", "grid"};

bool isSink(const QString& node) {
    return node == QLatin1String("work") || node == QLatin1String("aux") ||
           node.startsWith(QLatin1String("loss:"));
}

} // namespace

class TestCliPowertrain : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void summaryJsonBlock();
    void sankeyJson();
    void nrtcExport();
    void csvChannels();
    void summaryCsvSection();
    void noneGivesNoBlock();
    void planVariantsAndOverride();
    void t5BatteryReferenceFromFiles();
    void badInputWritesNothing_data();
    void badInputWritesNothing();
    void warningsStillWrite();

private:
    QTemporaryDir tmp_;
    QString run_; //!< the directory of the reference run
    QJsonObject summary_;
};

// The reference run of the brief: two variants and every output.
void TestCliPowertrain::initTestCase() {
    QVERIFY(tmp_.isValid());
    run_ = tmp_.filePath(QStringLiteral("reference"));
    QVERIFY(QDir().mkpath(run_));
    const Result r = lpg({"run", kMhCycle, "--powertrain", "load_sensing:diesel", "--powertrain",
                          "electro_hydraulic:battery", "--summary", "x.json", "--sankey", "s.json",
                          "--nrtc", "n.csv", "--csv", "c.csv"},
                         run_);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    for (const char* f : {"x.json", "s.json", "n.csv", "c.csv"})
        QVERIFY2(QFileInfo::exists(QDir(run_).filePath(QString::fromUtf8(f))), f);
    summary_ = readJson(QDir(run_).filePath(QStringLiteral("x.json")));
    QVERIFY(summary_.contains(QStringLiteral("powertrain")));
    // The variant table is printed.
    QVERIFY2(r.out.contains(QStringLiteral("load_sensing:diesel")) &&
                 r.out.contains(QStringLiteral("electro_hydraulic:battery")),
             qPrintable(r.out));
}

// §6.2: every named key with the right type, null where it does not apply; T5's LS diesel.
void TestCliPowertrain::summaryJsonBlock() {
    const QJsonObject pt = summary_.value(QStringLiteral("powertrain")).toObject();
    QVERIFY(pt.value(QStringLiteral("shift_hours")).isDouble());
    QCOMPARE(pt.value(QStringLiteral("shift_hours")).toDouble(), 8.0);
    QVERIFY(pt.value(QStringLiteral("work_share")).isDouble());
    QCOMPARE(pt.value(QStringLiteral("work_share")).toDouble(), 1.0);
    const QJsonArray variants = pt.value(QStringLiteral("variants")).toArray();
    QCOMPARE(variants.size(), 2);
    const QStringList ids = {"load_sensing:diesel", "electro_hydraulic:battery"};
    const QStringList supplies = {"load_sensing", "electro_hydraulic"};
    const QStringList drives = {"diesel", "battery"};
    for (int i = 0; i < 2; ++i) {
        const QJsonObject v = variants[i].toObject();
        QCOMPARE(v.value(QStringLiteral("id")).toString(), ids[i]);
        QCOMPARE(v.value(QStringLiteral("supply")).toString(), supplies[i]);
        QCOMPARE(v.value(QStringLiteral("drive")).toString(), drives[i]);
        QVERIFY(v.value(QStringLiteral("closure_residual")).isDouble());
        QVERIFY2(
            v.value(QStringLiteral("closure_residual")).toDouble() <= 1e-9,
            qPrintable(QString::number(v.value(QStringLiteral("closure_residual")).toDouble())));
        const std::pair<const char*, const QStringList*> groups[] = {{"per_hour", &kPerHour},
                                                                     {"per_cycle_kJ", &kPerCycle},
                                                                     {"shift", &kShift},
                                                                     {"saving_vs_first", &kSaving}};
        for (const auto& [group, keys] : groups) {
            QVERIFY2(v.value(QString::fromUtf8(group)).isObject(), group);
            const QJsonObject g = v.value(QString::fromUtf8(group)).toObject();
            for (const QString& k : *keys) {
                QVERIFY2(
                    g.contains(k),
                    qPrintable(
                        QStringLiteral("%1: no %2.%3").arg(ids[i], QString::fromUtf8(group), k)));
                QVERIFY2(g.value(k).isDouble() || g.value(k).isNull(),
                         qPrintable(QStringLiteral("%1.%2").arg(QString::fromUtf8(group), k)));
            }
        }
        // Energies per cycle always apply.
        for (const QString& k : kPerCycle)
            QVERIFY2(v.value(QStringLiteral("per_cycle_kJ")).toObject().value(k).isDouble(),
                     qPrintable(k));
    }
    const QJsonObject ls = variants[0].toObject(), eh = variants[1].toObject();
    auto value = [](const QJsonObject& v, const char* group, const char* key) {
        return v.value(QString::fromUtf8(group)).toObject().value(QString::fromUtf8(key));
    };
    // What applies to each carrier, and what is null.
    for (const char* k :
         {"fuel_l", "fuel_kg", "co2_fossil_kg", "prime_mover_mean_kW", "engine_load_factor"})
        QVERIFY2(value(ls, "per_hour", k).isDouble(), k);
    for (const char* k : {"battery_terminal_kWh", "battery_chemical_kWh", "grid_kWh", "h2_kg",
                          "h2_kg_soc_corrected"})
        QVERIFY2(value(ls, "per_hour", k).isNull(), k);
    for (const char* k : {"battery_kWh_bol", "battery_kWh_eol", "battery_mass_kg",
                          "battery_volume_l", "peak_c_rate", "c_rate_60s", "soc_min",
                          "fc_rating_kW", "h2_kg", "h2_tank_mass_kg", "h2_tank_volume_l"})
        QVERIFY2(value(ls, "shift", k).isNull(), k);
    QVERIFY(value(ls, "shift", "fuel_l").isDouble());
    for (const char* k :
         {"fuel_l", "fuel_kg", "h2_kg", "h2_kg_soc_corrected", "engine_load_factor"})
        QVERIFY2(value(eh, "per_hour", k).isNull(), k);
    for (const char* k :
         {"battery_terminal_kWh", "battery_chemical_kWh", "grid_kWh", "prime_mover_mean_kW"})
        QVERIFY2(value(eh, "per_hour", k).isDouble(), k);
    for (const char* k : {"fuel_l", "fc_rating_kW", "h2_kg", "h2_tank_mass_kg", "h2_tank_volume_l"})
        QVERIFY2(value(eh, "shift", k).isNull(), k);
    for (const char* k : {"battery_kWh_bol", "battery_kWh_eol", "battery_mass_kg",
                          "battery_volume_l", "peak_c_rate", "c_rate_60s", "soc_min"})
        QVERIFY2(value(eh, "shift", k).isDouble(), k);

    // The first variant is the reference: no saving against itself.
    QCOMPARE(value(ls, "saving_vs_first", "carrier_energy").toDouble(-1), 0.0);
    QCOMPARE(value(ls, "saving_vs_first", "fuel").toDouble(-1), 0.0);
    // The second: 1 − E_carrier/E_carrier,first.
    const double c0 = value(ls, "per_cycle_kJ", "carrier").toDouble();
    const double c1 = value(eh, "per_cycle_kJ", "carrier").toDouble();
    QVERIFY(near(value(eh, "saving_vs_first", "carrier_energy").toDouble(), 1 - c1 / c0, 1e-9));

    // T5 (±3 %): LS diesel 8.25 l/h, 21.9 kg CO₂/h, 66 l per 8 h.
    const double fuel = value(ls, "per_hour", "fuel_l").toDouble();
    QVERIFY2(near(fuel, 8.25, 0.03), qPrintable(got(fuel, 8.25)));
    const double co2 = value(ls, "per_hour", "co2_fossil_kg").toDouble();
    QVERIFY2(near(co2, 21.9, 0.03), qPrintable(got(co2, 21.9)));
    const double shiftFuel = value(ls, "shift", "fuel_l").toDouble();
    QVERIFY2(near(shiftFuel, 66, 0.03), qPrintable(got(shiftFuel, 66)));
    // §2.1 fuel data: kg = 0.832·l, CO₂ = 2.65 kg/l; a whole shift of work is 8 h of it.
    QVERIFY(near(value(ls, "per_hour", "fuel_kg").toDouble(), 0.832 * fuel, 1e-9));
    QVERIFY(near(co2, 2.65 * fuel, 1e-9));
    QVERIFY(near(shiftFuel, 8 * fuel, 1e-9));
    // §2.3 sizing (LFP: DoD 0.9, 120 Wh/kg, 200 Wh/l; SoH at end of life 0.8).
    const double chem = value(eh, "per_hour", "battery_chemical_kWh").toDouble();
    const double bol = value(eh, "shift", "battery_kWh_bol").toDouble();
    const double eol = value(eh, "shift", "battery_kWh_eol").toDouble();
    QVERIFY2(near(bol, 8 * chem / 0.9, 1e-9), qPrintable(got(bol, 8 * chem / 0.9)));
    QVERIFY2(near(eol, bol / 0.8, 1e-9), qPrintable(got(eol, bol / 0.8)));
    // T5 BEV-EH with its own pack (the 300 kWh reference is in t5BatteryReferenceFromFiles).
    QVERIFY2(near(chem, 12.6, 0.03), qPrintable(got(chem, 12.6)));
}

// §6.3: layout and node balance; the flows add up to §6.2's energies per cycle.
void TestCliPowertrain::sankeyJson() {
    const QJsonObject s = readJson(QDir(run_).filePath(QStringLiteral("s.json")));
    QCOMPARE(s.value(QStringLiteral("format")).toString(), QStringLiteral("lpg-sankey"));
    QVERIFY(s.value(QStringLiteral("version")).isDouble());
    QCOMPARE(s.value(QStringLiteral("version")).toDouble(), 1.0);
    const QJsonArray variants = s.value(QStringLiteral("variants")).toArray();
    QCOMPARE(variants.size(), 2);
    const QJsonArray summaryVariants = summary_.value(QStringLiteral("powertrain"))
                                           .toObject()
                                           .value(QStringLiteral("variants"))
                                           .toArray();
    const QSet<QString> named = {"diesel",    "hvo",      "h2",    "battery", "grid", "engine",
                                 "fuel_cell", "inverter", "shaft", "bus",     "pump", "units",
                                 "traction",  "pto",      "aux",   "valves",  "work", "load",
                                 "boom",      "arm",      "swing", "drive"};
    for (int i = 0; i < variants.size(); ++i) {
        const QJsonObject v = variants[i].toObject();
        const QJsonObject sv = summaryVariants[i].toObject();
        QCOMPARE(v.value(QStringLiteral("id")).toString(),
                 sv.value(QStringLiteral("id")).toString());
        QCOMPARE(v.value(QStringLiteral("unit")).toString(), QStringLiteral("kWh"));
        QCOMPARE(v.value(QStringLiteral("basis")).toString(), QStringLiteral("cycle"));
        const QJsonArray flows = v.value(QStringLiteral("flows")).toArray();
        QVERIFY(flows.size() >= 5);
        for (const QJsonValue& f : flows) {
            const QJsonObject o = f.toObject();
            QVERIFY(o.value(QStringLiteral("from")).isString());
            QVERIFY(o.value(QStringLiteral("to")).isString());
            QVERIFY(o.value(QStringLiteral("value")).isDouble());
            QVERIFY2(o.value(QStringLiteral("value")).toDouble() >= 0,
                     qPrintable(QJsonDocument(o).toJson(QJsonDocument::Compact)));
            for (const char* end : {"from", "to"}) {
                const QString node = o.value(QString::fromUtf8(end)).toString();
                QVERIFY2(named.contains(node) || node.startsWith(QLatin1String("loss:")),
                         qPrintable(node));
            }
        }
        const NodeSums n = nodeSums(flows);
        int inner = 0;
        double sources = 0, sinks = 0;
        for (auto it = n.in.begin(); it != n.in.end(); ++it) {
            const QString& node = it.key();
            const double in = it.value(), out = n.out.value(node);
            if (kCarriers.contains(node) || node == QLatin1String("load")) {
                sources += out - in; // net draw: storing is a negative input
                continue;
            }
            if (isSink(node)) {
                QCOMPARE(out, 0.0);
                sinks += in;
                continue;
            }
            ++inner;
            QVERIFY2(std::fabs(in - out) <= 1e-9 * std::max(in, out),
                     qPrintable(QStringLiteral("%1: in %2, out %3 kWh")
                                    .arg(node)
                                    .arg(in, 0, 'g', 15)
                                    .arg(out, 0, 'g', 15)));
        }
        QVERIFY(inner >= 4);
        QVERIFY2(std::fabs(sources - sinks) <= 1e-9 * sinks, qPrintable(got(sources, sinks)));
        // Against the summary (kWh → kJ): carrier, recoverable (node "load"), work, aux, losses.
        const QJsonObject e = sv.value(QStringLiteral("per_cycle_kJ")).toObject();
        double carrier = 0;
        for (const QString& c : kCarriers)
            carrier += n.out.value(c) - n.in.value(c);
        QVERIFY2(near(3600 * carrier, e.value(QStringLiteral("carrier")).toDouble(), 1e-9),
                 qPrintable(got(3600 * carrier, e.value(QStringLiteral("carrier")).toDouble())));
        QVERIFY(near(3600 * n.out.value(QStringLiteral("load")),
                     e.value(QStringLiteral("recoverable")).toDouble(), 1e-9));
        QVERIFY(near(3600 * n.in.value(QStringLiteral("work")),
                     e.value(QStringLiteral("work")).toDouble(), 1e-9));
        QVERIFY(near(3600 * n.in.value(QStringLiteral("aux")),
                     e.value(QStringLiteral("aux")).toDouble(), 1e-9));
        for (const char* name : {"throttling", "bypass_bleed", "fill", "meter_out",
                                 "actuator_friction", "pump", "e_machine", "battery", "engine",
                                 "fuel_cell", "transmission", "brakes", "curtailed"}) {
            const QString loss = QString::fromUtf8(name);
            const double flow = 3600 * n.in.value(QStringLiteral("loss:") + loss);
            const double kJ = e.value(loss).toDouble();
            QVERIFY2(std::fabs(flow - kJ) <= 1e-9 * std::max(kJ, 1.0),
                     qPrintable(loss + QStringLiteral(": ") + got(flow, kJ)));
        }
    }
}

// §3.4 header lines, one row per second, and T8 against the CSV's engine channels.
void TestCliPowertrain::nrtcExport() {
    const QStringList l =
        QString::fromUtf8(readAll(QDir(run_).filePath(QStringLiteral("n.csv"))))
            .split(QRegularExpression(QStringLiteral("\r?\n")), Qt::SkipEmptyParts);
    QVERIFY(l.size() > 10);
    // The material handler (§2.5): 140 kW, 1800/1700/800 rpm; MTS = n_r on the generic curve.
    QCOMPARE(l[0], QStringLiteral("# n_idle_rpm: 800"));
    QCOMPARE(l[1], QStringLiteral("# mts_rpm: 1800"));
    QCOMPARE(l[2], QStringLiteral("# n_r_rpm: 1800"));
    QCOMPARE(l[3], QStringLiteral("# P_r_kW: 140"));
    QCOMPARE(l[4], QStringLiteral("# lug_curve_n_rpm: 810, 990, 1260, 1530, 1800, 1926"));
    QVERIFY(l[5].startsWith(QStringLiteral("# lug_curve_T_Nm: ")));
    const QStringList Tt = l[5].mid(18).split(QStringLiteral(", "));
    const double ratios[] = {0.75, 0.95, 1.20, 1.18, 1.00, 0.0};
    const double T_r = 140e3 / (1800 * std::numbers::pi / 30);
    QCOMPARE(Tt.size(), 6);
    std::vector<double> lugN = {810, 990, 1260, 1530, 1800, 1926}, lugT;
    for (int i = 0; i < 6; ++i) {
        QVERIFY2(std::fabs(Tt[i].toDouble() - ratios[i] * T_r) < 1e-6, qPrintable(Tt[i]));
        lugT.push_back(Tt[i].toDouble());
    }
    int first = 6;
    while (first < l.size() && l[first].startsWith(QLatin1Char('#')))
        ++first;
    QCOMPARE(l[first], QStringLiteral("time_s,speed_pct,torque_pct"));

    // The CSV's 1-s means (second [j, j + 1)).
    const Csv csv = readCsv(QDir(run_).filePath(QStringLiteral("c.csv")));
    const std::vector<double> t = csv.numbers(QStringLiteral("time_s"));
    const std::vector<double> P = csv.numbers(QStringLiteral("prime_mover_kW"));
    const std::vector<double> n = csv.numbers(QStringLiteral("engine_speed_rpm"));
    std::vector<double> sumP, sumN, count;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const auto j = static_cast<std::size_t>(std::floor(t[k] + 1e-9));
        if (j >= count.size()) {
            sumP.resize(j + 1);
            sumN.resize(j + 1);
            count.resize(j + 1);
        }
        sumP[j] += P[k];
        sumN[j] += n[k];
        count[j] += 1;
    }
    // 31.101 s: seconds 0 … 31.
    QCOMPARE(count.size(), std::size_t{32});
    QCOMPARE(static_cast<std::size_t>(l.size() - first - 1), count.size());
    for (std::size_t j = 0; j < count.size(); ++j) {
        const QStringList f = l[first + 1 + static_cast<int>(j)].split(QLatin1Char(','));
        QCOMPARE(f.size(), 3);
        QCOMPARE(f[0].toDouble(), static_cast<double>(j));
        const double Pm = sumP[j] / count[j] * 1e3, nm = sumN[j] / count[j];
        const double nBack = f[1].toDouble() * (1800 - 800) / 100 + 800;
        QVERIFY2(std::fabs(nBack - nm) < 1e-6 * nm, qPrintable(got(nBack, nm)));
        if (f[2] == QLatin1String("M")) {
            QVERIFY(Pm <= 0);
            continue;
        }
        double Tmax = lugT.back();
        for (std::size_t i = 1; i < lugN.size(); ++i)
            if (nBack <= lugN[i]) {
                Tmax = lugT[i - 1] +
                       (lugT[i] - lugT[i - 1]) * (nBack - lugN[i - 1]) / (lugN[i] - lugN[i - 1]);
                break;
            }
        const double Pback = f[2].toDouble() / 100 * Tmax * nBack * std::numbers::pi / 30;
        QVERIFY2(std::fabs(Pback - Pm) <= 1e-3 * Pm,
                 qPrintable(QStringLiteral("second %1: ").arg(j) + got(Pback, Pm)));
    }
}

// §3.1 channels of the first variant (LS diesel), appended after the model.md §8 columns, and
// per sample: the Willans line and fuel data of §2.1; against the summary: work, recoverable,
// auxiliaries, mean power and fuel per hour.
void TestCliPowertrain::csvChannels() {
    const Csv csv = readCsv(QDir(run_).filePath(QStringLiteral("c.csv")));
    QVERIFY(csv.rows.size() > 3000);
    const int last = csv.column(QStringLiteral("energy_demand_kWh"));
    QVERIFY(last > 0);
    for (const QString& ch : kLsDieselChannels) {
        QVERIFY2(csv.column(ch) > last, qPrintable(ch));
    }
    // The second variant's channels are not in it.
    for (const char* ch :
         {"bus_kW", "battery_kW", "battery_soc_pct", "battery_c_rate", "eh_boom_shaft_kW"})
        QVERIFY2(csv.column(QString::fromUtf8(ch)) < 0, ch);

    const std::vector<double> t = csv.numbers(QStringLiteral("time_s"));
    const std::vector<double> P = csv.numbers(QStringLiteral("prime_mover_kW"));
    const std::vector<double> n = csv.numbers(QStringLiteral("engine_speed_rpm"));
    const std::vector<double> T = csv.numbers(QStringLiteral("engine_torque_Nm"));
    const std::vector<double> fuel = csv.numbers(QStringLiteral("fuel_g_s"));
    const std::vector<double> fuelLh = csv.numbers(QStringLiteral("fuel_l_h"));
    const std::vector<double> co2 = csv.numbers(QStringLiteral("co2_g_s"));
    const std::vector<double> aux = csv.numbers(QStringLiteral("aux_kW"));
    // P_0 = P_r·(a_0 + a_1·n̂) = 140·(0.05 + 0.07·1700/1800) kW; P_f = P_0 + P_e/0.42.
    const double P0 = 140e3 * (0.05 + 0.07 * 1700.0 / 1800);
    for (std::size_t k = 0; k < t.size(); ++k) {
        QCOMPARE(n[k], 1700.0); // constant speed
        QVERIFY(std::fabs(aux[k] - 3) < 1e-9);
        const double Pe = P[k] * 1e3;
        QVERIFY2(std::fabs(T[k] - Pe / (1700 * std::numbers::pi / 30)) < 1e-6 * std::max(T[k], 1.0),
                 qPrintable(QStringLiteral("t = %1: ").arg(t[k]) +
                            got(T[k], Pe / (1700 * std::numbers::pi / 30))));
        const double gs = std::max(0.0, P0 + Pe / 0.42) / 43e6 * 1e3;
        QVERIFY2(std::fabs(fuel[k] - gs) <= 1e-8 * gs,
                 qPrintable(QStringLiteral("t = %1: ").arg(t[k]) + got(fuel[k], gs)));
        QVERIFY(std::fabs(fuelLh[k] - gs * 3.6 / 0.832) <= 1e-8 * fuelLh[k]);
        QVERIFY(std::fabs(co2[k] - fuelLh[k] * 2.65 / 3.6) <= 1e-8 * co2[k]);
    }
    // Against the summary (one cycle; the trapezoid on the grid).
    const QJsonObject ls = summary_.value(QStringLiteral("powertrain"))
                               .toObject()
                               .value(QStringLiteral("variants"))
                               .toArray()[0]
                               .toObject();
    const QJsonObject e = ls.value(QStringLiteral("per_cycle_kJ")).toObject();
    const QJsonObject h = ls.value(QStringLiteral("per_hour")).toObject();
    const double span = t.back() - t.front();
    double work = 0, recoverable = 0;
    for (const char* a : {"boom", "arm", "swing", "drive"}) {
        std::vector<double> p = csv.numbers(QString::fromUtf8(a) + QStringLiteral("_power_kW"));
        QVERIFY(!std::isnan(p.front()));
        for (double& x : p)
            x = std::max(0.0, x);
        work += trapezoid(p, t);
        recoverable +=
            trapezoid(csv.numbers(QString::fromUtf8(a) + QStringLiteral("_recoverable_kW")), t);
    }
    QVERIFY2(near(work, e.value(QStringLiteral("work")).toDouble(), 1e-6),
             qPrintable(got(work, e.value(QStringLiteral("work")).toDouble())));
    QVERIFY2(near(recoverable, e.value(QStringLiteral("recoverable")).toDouble(), 1e-6),
             qPrintable(got(recoverable, e.value(QStringLiteral("recoverable")).toDouble())));
    QVERIFY2(near(3 * span, e.value(QStringLiteral("aux")).toDouble(), 1e-6),
             qPrintable(got(3 * span, e.value(QStringLiteral("aux")).toDouble())));
    // The means per hour of work. The ledger divides the trapezoid over the N samples (a span
    // of (N − 1)·Δt = 31.11 s) by N·Δt = 31.12 s, LPG's own mean_power_kW divides by the cycle
    // time 31.101 s: the three differ by up to 0.06 %, hence 1e-3 here.
    const double meanP = trapezoid(P, t) / span;
    QVERIFY2(near(meanP, h.value(QStringLiteral("prime_mover_mean_kW")).toDouble(), 1e-3),
             qPrintable(got(meanP, h.value(QStringLiteral("prime_mover_mean_kW")).toDouble())));
    QVERIFY(near(h.value(QStringLiteral("engine_load_factor")).toDouble(),
                 h.value(QStringLiteral("prime_mover_mean_kW")).toDouble() / 140, 1e-9));
    const double litres = trapezoid(fuelLh, t) / span;
    QVERIFY2(near(litres, h.value(QStringLiteral("fuel_l")).toDouble(), 1e-3),
             qPrintable(got(litres, h.value(QStringLiteral("fuel_l")).toDouble())));
}

// §6.2: "a matching section powertrain (one row per variant and quantity)".
void TestCliPowertrain::summaryCsvSection() {
    const Result r = lpg({"run", kMhCycle, "-q", "--powertrain", "load_sensing:diesel",
                          "--powertrain", "electro_hydraulic:battery", "--summary", "x.csv"},
                         run_);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QStringList lines =
        QString::fromUtf8(readAll(QDir(run_).filePath(QStringLiteral("x.csv"))))
            .split(QStringLiteral("\r\n"), Qt::SkipEmptyParts);
    QStringList rows;
    for (const QString& l : lines)
        if (l.startsWith(QLatin1String("powertrain,")))
            rows << l;
    QVERIFY(!rows.isEmpty());
    QCOMPARE(rows.takeFirst(),
             QStringLiteral("powertrain,variant,supply,drive,group,quantity,unit,value"));
    // variant|group|quantity → value ("" = null).
    QMap<QString, QString> values;
    for (const QString& row : rows) {
        const QStringList f = row.split(QLatin1Char(','));
        QCOMPARE(f.size(), 8);
        const QString key = f[1] + QLatin1Char('|') + f[4] + QLatin1Char('|') + f[5];
        QVERIFY2(!values.contains(key), qPrintable(QStringLiteral("twice: ") + key));
        values[key] = f[7];
    }
    const QJsonArray variants = summary_.value(QStringLiteral("powertrain"))
                                    .toObject()
                                    .value(QStringLiteral("variants"))
                                    .toArray();
    int compared = 0;
    for (const QJsonValue& vv : variants) {
        const QJsonObject v = vv.toObject();
        const QString id = v.value(QStringLiteral("id")).toString();
        const std::pair<const char*, const QStringList*> groups[] = {{"per_hour", &kPerHour},
                                                                     {"per_cycle_kJ", &kPerCycle},
                                                                     {"shift", &kShift},
                                                                     {"saving_vs_first", &kSaving}};
        for (const auto& [group, keys] : groups)
            for (const QString& k : *keys) {
                const QString key =
                    id + QLatin1Char('|') + QString::fromUtf8(group) + QLatin1Char('|') + k;
                QVERIFY2(values.contains(key), qPrintable(key));
                const QJsonValue j = v.value(QString::fromUtf8(group)).toObject().value(k);
                if (j.isNull()) {
                    QVERIFY2(values[key].isEmpty(), qPrintable(key + ": " + values[key]));
                } else {
                    bool ok = false;
                    const double x = values[key].toDouble(&ok);
                    QVERIFY2(ok, qPrintable(key + ": " + values[key]));
                    QVERIFY2(std::fabs(x - j.toDouble()) <= 1e-9 * std::max(std::fabs(x), 1.0),
                             qPrintable(key + ": " + got(x, j.toDouble())));
                }
                ++compared;
            }
        QVERIFY(values.contains(id + QStringLiteral("||closure_residual")));
    }
    QCOMPARE(compared, 2 * static_cast<int>(kPerHour.size() + kPerCycle.size() + kShift.size() +
                                            kSaving.size()));
}

// §6.1: --powertrain none = actuator level only: no block, no channels, the plan unchanged.
void TestCliPowertrain::noneGivesNoBlock() {
    const QString dir = tmp_.filePath(QStringLiteral("none"));
    QVERIFY(QDir().mkpath(dir));
    Result r = lpg(
        {"run", kMhCycle, "-q", "--powertrain", "none", "--summary", "x.json", "--csv", "c.csv"},
        dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(!readJson(QDir(dir).filePath(QStringLiteral("x.json")))
                 .contains(QStringLiteral("powertrain")));
    QVERIFY(readCsv(QDir(dir).filePath(QStringLiteral("c.csv"))).column("prime_mover_kW") < 0);
    // An example plan without a "powertrain" key and no option: the same.
    r = lpg({"run", kMhCycle, "-q", "--summary", "y.json"}, dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(!readJson(QDir(dir).filePath(QStringLiteral("y.json")))
                 .contains(QStringLiteral("powertrain")));
    // A plan with "powertrain" and --powertrain none: none either.
    writeFile(QDir(dir).filePath(QStringLiteral("pt.lpg.json")),
              planWith(object(R"({"powertrain": {"supply": "load_sensing", "drive": "diesel"}})")));
    r = lpg({"run", "pt.lpg.json", "-q", "--powertrain", "none", "--summary", "z.json"}, dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(!readJson(QDir(dir).filePath(QStringLiteral("z.json")))
                 .contains(QStringLiteral("powertrain")));
}

// §6.1: the plan's "powertrain" (id "default") and "compare" (their ids, in order); the command
// line replaces them.
void TestCliPowertrain::planVariantsAndOverride() {
    const QString dir = tmp_.filePath(QStringLiteral("plan"));
    QVERIFY(QDir().mkpath(dir));
    auto ids = [&](const QString& summary) {
        QStringList out;
        for (const QJsonValue& v : readJson(QDir(dir).filePath(summary))
                                       .value(QStringLiteral("powertrain"))
                                       .toObject()
                                       .value(QStringLiteral("variants"))
                                       .toArray())
            out << v.toObject().value(QStringLiteral("id")).toString();
        return out;
    };
    writeFile(QDir(dir).filePath(QStringLiteral("one.lpg.json")),
              planWith(object(R"({"powertrain": {"supply": "open_centre"}})")));
    Result r = lpg({"run", "one.lpg.json", "-q", "--summary", "a.json"}, dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(ids(QStringLiteral("a.json")), QStringList{QStringLiteral("default")});
    writeFile(QDir(dir).filePath(QStringLiteral("cmp.lpg.json")),
              planWith(object(R"({"powertrain": {"aux_kW": 4},
                                 "compare": [{"id": "ls"}, {"id": "oc", "supply": "open_centre"},
                                             {"id": "fc", "supply": "electro_hydraulic",
                                              "drive": "fuel_cell"}]})")));
    r = lpg({"run", "cmp.lpg.json", "-q", "--summary", "b.json", "--sankey", "s.json"}, dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(ids(QStringLiteral("b.json")),
             (QStringList{QStringLiteral("ls"), QStringLiteral("oc"), QStringLiteral("fc")}));
    // Open centre with negative flow control burns more than load sensing (T5: 11.5 vs 8.25 l/h).
    const QJsonArray v = readJson(QDir(dir).filePath(QStringLiteral("b.json")))
                             .value(QStringLiteral("powertrain"))
                             .toObject()
                             .value(QStringLiteral("variants"))
                             .toArray();
    const double saving = v[1].toObject()
                              .value(QStringLiteral("saving_vs_first"))
                              .toObject()
                              .value(QStringLiteral("fuel"))
                              .toDouble();
    QVERIFY2(saving < 0, qPrintable(QString::number(saving)));
    QCOMPARE(readJson(QDir(dir).filePath(QStringLiteral("s.json")))
                 .value(QStringLiteral("variants"))
                 .toArray()
                 .size(),
             3);
    r = lpg(
        {"run", "cmp.lpg.json", "-q", "--powertrain", "load_sensing:hvo", "--summary", "c.json"},
        dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(ids(QStringLiteral("c.json")), QStringList{QStringLiteral("load_sensing:hvo")});
}

// T5 with the reference pack (300 kWh LFP, ±3 %): BEV-LS 30.9 kWh/h and 275 kWh at beginning of
// life, BEV-EH 12.6 kWh/h and 112 kWh; variant files name their variants by their file stem.
void TestCliPowertrain::t5BatteryReferenceFromFiles() {
    const QString dir = tmp_.filePath(QStringLiteral("t5"));
    QVERIFY(QDir().mkpath(dir));
    writeFile(QDir(dir).filePath(QStringLiteral("bev_ls.json")),
              R"({"drive": "battery", "battery": {"E_nom_kWh": 300}})");
    writeFile(QDir(dir).filePath(QStringLiteral("bev_eh.json")),
              R"({"supply": "electro_hydraulic", "drive": "battery",
                  "battery": {"E_nom_kWh": 300}})");
    const Result r = lpg({"run", kMhCycle, "-q", "--powertrain", "bev_ls.json", "--powertrain",
                          "bev_eh.json", "--summary", "x.json"},
                         dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonArray v = readJson(QDir(dir).filePath(QStringLiteral("x.json")))
                             .value(QStringLiteral("powertrain"))
                             .toObject()
                             .value(QStringLiteral("variants"))
                             .toArray();
    QCOMPARE(v.size(), 2);
    const struct {
        const char* id;
        double kWhPerHour, bol;
    } expected[] = {{"bev_ls", 30.9, 275}, {"bev_eh", 12.6, 112}};
    for (int i = 0; i < 2; ++i) {
        const QJsonObject o = v[i].toObject();
        QCOMPARE(o.value(QStringLiteral("id")).toString(), QString::fromUtf8(expected[i].id));
        const double chem = o.value(QStringLiteral("per_hour"))
                                .toObject()
                                .value(QStringLiteral("battery_chemical_kWh"))
                                .toDouble();
        const double bol = o.value(QStringLiteral("shift"))
                               .toObject()
                               .value(QStringLiteral("battery_kWh_bol"))
                               .toDouble();
        QVERIFY2(near(chem, expected[i].kWhPerHour, 0.03),
                 qPrintable(got(chem, expected[i].kWhPerHour)));
        QVERIFY2(near(bol, expected[i].bol, 0.03), qPrintable(got(bol, expected[i].bol)));
    }
}

void TestCliPowertrain::badInputWritesNothing_data() {
    QTest::addColumn<QByteArray>("plan");     // written as plan.lpg.json; empty = the example
    QTest::addColumn<QStringList>("options"); // after run PLAN
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message"); // in stderr
    const QStringList all = {"--powertrain", "load_sensing:diesel"};
    auto row = [](const char* name, QByteArray plan, QStringList options, int code,
                  const char* message) {
        QTest::newRow(name) << plan << options << code << QString::fromUtf8(message);
    };
    row("efficiency zero in the plan",
        planWith(object(R"({"powertrain": {"engine": {"eta_i": 0}}})")), {}, 1,
        "powertrain \"engine.eta_i\": must be in (0, 1], got 0");
    row("unknown drive in the plan", planWith(object(R"({"powertrain": {"drive": "steam"}})")), {},
        1, "powertrain \"drive\": must be one of diesel, hvo, h2_engine");
    row("duplicate variant id",
        planWith(object(R"({"compare": [{"id": "a"}, {"id": "a", "drive": "battery"}]})")), {}, 1,
        "compare[2] \"id\": the variant id \"a\" is used twice");
    row("variant without id", planWith(object(R"({"compare": [{"id": "a"}, {"aux_kW": 2}]})")), {},
        1, "compare[2] \"id\": every variant needs an \"id\"");
    row("unknown preset",
        planWith(object(R"({"powertrain": {"preset": "material_handler_defualt"}})")), {}, 1,
        "did you mean \"material_handler_default\"?");
    row("negative battery in a variant",
        planWith(object(R"({"compare": [{"id": "bev", "drive": "battery",
                                         "battery": {"E_nom_kWh": -300}}]})")),
        {}, 1, "compare[1] \"battery.E_nom_kWh\": must be in [0, 1e+05] kWh, got -300");
    row("EH on a diesel engine in the plan",
        planWith(object(R"({"powertrain": {"supply": "electro_hydraulic"}})")), {}, 1,
        "electro_hydraulic needs a DC bus");
    row("swing motor without displacement",
        planWith(object(R"({"machine": {"preset": "material_handler_35t",
                                       "overrides": {"swing_motor": {"D_eff_m3_per_rad": 0}}},
                           "powertrain": {}})")),
        {}, 1, "the swing motor has no displacement");
    QByteArray nan = planWith(object(R"({"powertrain": {"engine": {"P_r_kW": 123456789}}})"));
    nan.replace("123456789", "NaN");
    row("NaN in the plan", nan, {}, 1, "'NaN' is not a valid JSON number");
    row("bad words", {}, {"--powertrain", "load_sensing-diesel"}, 1,
        "--powertrain \"load_sensing-diesel\": give SUPPLY:DRIVE");
    row("EH on a diesel engine", {}, {"--powertrain", "electro_hydraulic:diesel"}, 1,
        "electro_hydraulic needs a DC bus");
    row("same variant twice", {}, all + all, 1,
        "the variant id \"load_sensing:diesel\" is used twice");
    row("none and a variant", {}, QStringList{"--powertrain", "none"} + all, 1,
        "--powertrain none cannot be combined");
    row("missing variant file", {}, {"--powertrain", "missing.json"}, 1, "missing.json");
    row("variant file with an unknown key", {}, {"--powertrain", "unknown_key.json"}, 1,
        "\"engine.P_rated_kW\": unknown key");
    row("variant file not JSON", {}, {"--powertrain", "broken.json"}, 1, "broken.json");
    row("NRTC without an engine", {}, {"--powertrain", "electro_hydraulic:battery"}, 1,
        "--nrtc needs a variant with a combustion engine");
    row("Sankey without a powertrain", {}, {"--powertrain", "none"}, 2,
        "--sankey and --nrtc need a powertrain");
}

// Exit non-zero with the reason, and not one output file: no CSV, summary, Sankey or NRTC.
void TestCliPowertrain::badInputWritesNothing() {
    QFETCH(QByteArray, plan);
    QFETCH(QStringList, options);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QString planPath = kMhCycle;
    if (!plan.isEmpty()) {
        planPath = dir.filePath(QStringLiteral("plan.lpg.json"));
        writeFile(planPath, plan);
    }
    writeFile(dir.filePath(QStringLiteral("unknown_key.json")),
              R"({"supply": "load_sensing", "engine": {"P_rated_kW": 140}})");
    writeFile(dir.filePath(QStringLiteral("broken.json")), R"({"supply": "load_sensing",)");
    const QStringList before = QDir(dir.path()).entryList(QDir::Files);
    const Result r = lpg(QStringList{"run", planPath} + options +
                             QStringList{"--csv", "c.csv", "--summary", "x.json", "--sankey",
                                         "s.json", "--nrtc", "n.csv"},
                         dir.path());
    QVERIFY2(r.code == exitCode, qPrintable(QStringLiteral("exit %1\n%2").arg(r.code).arg(r.err)));
    QVERIFY2(r.err.contains(message),
             qPrintable(QStringLiteral("«%1» not in:\n%2").arg(message, r.err)));
    // A problem of the input is an "error: …" line; a usage problem names the program.
    QVERIFY2(
        r.err.startsWith(exitCode == 2 ? QLatin1String("lpg-cli: ") : QLatin1String("error: ")),
        qPrintable(r.err));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), before);
}

// Warnings (a battery too small for the shift, C-rate overload) do not stop the run.
void TestCliPowertrain::warningsStillWrite() {
    const QString dir = tmp_.filePath(QStringLiteral("warnings"));
    QVERIFY(QDir().mkpath(dir));
    writeFile(QDir(dir).filePath(QStringLiteral("small.json")),
              R"({"id": "bev_small", "drive": "battery", "battery": {"E_nom_kWh": 10}})");
    const Result r = lpg({"run", kMhCycle, "--powertrain", "small.json", "--summary", "x.json",
                          "--sankey", "s.json", "--csv", "c.csv"},
                         dir);
    QVERIFY2(r.code == 0, qPrintable(r.err));
    for (const char* text : {"warning: variant bev_small: the battery runs empty after",
                             "exceeds its peak limit 2", "exceeds its continuous limit 1"})
        QVERIFY2(r.out.contains(QString::fromUtf8(text)), qPrintable(r.out));
    for (const char* f : {"x.json", "s.json", "c.csv"})
        QVERIFY(QFileInfo::exists(QDir(dir).filePath(QString::fromUtf8(f))));
    // The summary lists them with their codes.
    QStringList codes;
    for (const QJsonValue& m : readJson(QDir(dir).filePath(QStringLiteral("x.json")))
                                   .value(QStringLiteral("messages"))
                                   .toArray())
        codes << m.toObject().value(QStringLiteral("code")).toString();
    for (const char* c : {"powertrain.soc", "powertrain.c_rate", "powertrain.c_rate_60s"})
        QVERIFY2(codes.contains(QString::fromUtf8(c)), qPrintable(codes.join(QLatin1Char(' '))));
    const Csv csv = readCsv(QDir(dir).filePath(QStringLiteral("c.csv")));
    QVERIFY(csv.column(QStringLiteral("battery_soc_pct")) > 0);
    QVERIFY(csv.column(QStringLiteral("battery_c_rate")) > 0);
}

QTEST_GUILESS_MAIN(TestCliPowertrain)
#include "test_cli_powertrain.moc"
