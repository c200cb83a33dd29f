// lpg-cli ensemble and merge (variability.md §4), end to end: the summary JSON's keys, the
// table CSV, shards merged equal to the unsharded run byte for byte, --emit-variant then run
// equal to the record, and bad input (nothing written).

#include "bundledexamples.h"
#include "clitest.h"

#include <QtTest>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

using lpgtest::readAll;
using lpgtest::runCli;
using lpgtest::writeFile;

class TestCliEnsemble : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void summaryAndTable();
    void shardsMergeToTheUnshardedRun();
    void emittedVariantRunsAsItsRecord();
    void planVariabilityAndOverrides();
    void badCommandLines_data();
    void badCommandLines();
    void mergeRefusals();

private:
    QString path(const QString& name) const { return tmp_.filePath(name); }
    QJsonObject json(const QString& file) const {
        return QJsonDocument::fromJson(readAll(path(file))).object();
    }
    QTemporaryDir tmp_;
};

void TestCliEnsemble::initTestCase() {
    QVERIFY2(QFileInfo::exists(lpgtest::kCliBinary), qPrintable(lpgtest::kCliBinary));
    QVERIFY(tmp_.isValid());
}

void TestCliEnsemble::summaryAndTable() {
    const auto r = runCli({"ensemble", "material_handler_cycle", "--variants", "8", "--seed", "7",
                           "--summary", path("e.json"), "--table", path("e.csv"), "--ldc",
                           path("ldc.csv"), "--bands", path("bands.csv")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("energy_demand_kWh"));
    const QJsonObject e = json("e.json");
    // variability.md §4: exactly these keys (plus LPG's plan_hash and record_keys).
    for (const char* key : {"format", "version", "plan", "seed", "variants_total", "shard",
                            "variability", "failed", "variants", "stats", "ldc", "bands"})
        QVERIFY2(e.contains(QLatin1String(key)), key);
    QCOMPARE(e["format"].toString(), QStringLiteral("lpg-ensemble"));
    QCOMPARE(e["version"].toInt(), 1);
    QCOMPARE(e["seed"].toInt(), 7);
    QCOMPARE(e["variants_total"].toInt(), 8);
    QVERIFY(e["shard"].isNull());
    QCOMPARE(e["failed"].toInt(), 0);
    QCOMPARE(e["variability"].toObject()["operator"].toString(), QStringLiteral("average"));
    const QJsonArray variants = e["variants"].toArray();
    QCOMPARE(variants.size(), 8);
    const QJsonObject v0 = variants[0].toObject();
    for (const char* key :
         {"variant", "duration_s", "cycle_time_mean_s", "energy_demand_kWh",
          "energy_per_hour_kWh_h", "energy_recoverable_kWh", "peak_total_demand_kW",
          "mean_total_demand_kW", "boom_energy_demand_kWh", "arm_energy_demand_kWh",
          "swing_energy_demand_kWh", "adjustments", "warnings", "error"})
        QVERIFY2(v0.contains(QLatin1String(key)), key);
    QVERIFY(!v0.contains("ldc_points")); // only in partial summaries
    // Variant 0 is the nominal plan: its energy is `run`'s.
    QVERIFY(runCli({"run", "material_handler_cycle", "--summary", path("run.json"), "-q"}).code ==
            0);
    const QJsonObject run = json("run.json")["plan"].toObject();
    QVERIFY(qAbs(v0["energy_demand_kWh"].toDouble() / run["energy_demand_kWh"].toDouble() - 1) <
            1e-9);
    QVERIFY(qAbs(v0["duration_s"].toDouble() - run["duration_s"].toDouble()) < 1e-9);
    // Statistics: p50 of the energy is the type-7 median of the eight records.
    QList<double> energy;
    for (const QJsonValue& v : variants)
        energy << v.toObject()["energy_demand_kWh"].toDouble();
    std::sort(energy.begin(), energy.end());
    const QJsonObject st = e["stats"].toObject()["energy_demand_kWh"].toObject();
    QCOMPARE(st["p50"].toDouble(), (energy[3] + energy[4]) / 2);
    QCOMPARE(st["min"].toDouble(), energy.first());
    QCOMPARE(st["max"].toDouble(), energy.last());
    // p95: h = 7·0.95 = 6.65.
    QVERIFY(qAbs(st["p95"].toDouble() - (energy[6] + 0.65 * (energy[7] - energy[6]))) < 1e-15);
    // LDC: 101 points from the peak down; the bands of a 31-s plan have 1-s windows.
    const QJsonObject ldc = e["ldc"].toObject();
    QCOMPARE(ldc["fraction"].toArray().size(), 101);
    QCOMPARE(ldc["p50"].toArray().size(), 101);
    QVERIFY(ldc["p95"].toArray()[0].toDouble() >= ldc["p5"].toArray()[0].toDouble());
    QCOMPARE(e["bands"].toObject()["window_s"].toDouble(), 1.0);
    // The table: a header and one row per variant; the LDC and band CSVs.
    const QList<QByteArray> rows = readAll(path("e.csv")).split('\n');
    QVERIFY(rows[0].startsWith("variant,duration_s,cycle_time_mean_s,energy_demand_kWh"));
    QVERIFY(rows[0].trimmed().endsWith(",warnings,error"));
    QCOMPARE(rows.size(), 10); // header, 8 rows, the empty string after the last CRLF
    QVERIFY(readAll(path("ldc.csv")).startsWith("fraction,p5_kW,p50_kW,p95_kW\r\n0,"));
    QVERIFY(readAll(path("bands.csv")).startsWith("t_start_s,p5_kW,p50_kW,p95_kW\r\n0,"));
}

void TestCliEnsemble::shardsMergeToTheUnshardedRun() {
    const QStringList common = {"ensemble",   "forest_forwarder_cycle",
                                "--variants", "11",
                                "--seed",     "3",
                                "--operator", "novice",
                                "-q"};
    QVERIFY(
        runCli(common + QStringList{"--summary", path("whole.json"), "--table", path("whole.csv")})
            .code == 0);
    QStringList parts;
    for (int k = 1; k <= 3; ++k) {
        const QString part = path(QStringLiteral("part%1.json").arg(k));
        const auto r = runCli(common + QStringList{"--shard", QStringLiteral("%1/3").arg(k),
                                                   "--summary", part, "--threads", "1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject p = QJsonDocument::fromJson(readAll(part)).object();
        QCOMPARE(p["shard"].toArray()[0].toInt(), k);
        QVERIFY(p["variants"].toArray()[0].toObject().contains("ldc_points"));
        parts << part;
    }
    const auto r = runCli(QStringList{"merge"} + parts +
                          QStringList{"-o", path("merged.json"), "--table", path("merged.csv")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    QCOMPARE(readAll(path("merged.json")), readAll(path("whole.json")));
    QCOMPARE(readAll(path("merged.csv")), readAll(path("whole.csv")));
}

void TestCliEnsemble::emittedVariantRunsAsItsRecord() {
    QVERIFY(runCli({"ensemble", "excavator_truck_loading", "--variants", "5", "--seed", "21",
                    "--summary", path("ex.json"), "-q"})
                .code == 0);
    const auto r = runCli({"ensemble", "excavator_truck_loading", "--seed", "21", "--emit-variant",
                           "4", "-o", path("v4.lpg.json")});
    QVERIFY2(r.code == 0, qPrintable(r.err));
    const QJsonObject plan = json("v4.lpg.json");
    QCOMPARE(plan["cycle_repeats"].toInt(), 1);
    QVERIFY(!plan.contains("variability"));
    QVERIFY(runCli({"run", path("v4.lpg.json"), "--summary", path("v4.json"), "-q"}).code == 0);
    const QJsonObject record = json("ex.json")["variants"].toArray()[4].toObject();
    const QJsonObject run = json("v4.json");
    const QJsonObject p = run["plan"].toObject();
    // Value for value (the same doubles, shortest round-trip text on both sides).
    QCOMPARE(p["duration_s"].toDouble(), record["duration_s"].toDouble());
    QCOMPARE(p["energy_demand_kWh"].toDouble(), record["energy_demand_kWh"].toDouble());
    QCOMPARE(p["energy_recoverable_kWh"].toDouble(), record["energy_recoverable_kWh"].toDouble());
    QCOMPARE(p["peak_total_demand_kW"].toDouble(), record["peak_total_demand_kW"].toDouble());
    QCOMPARE(p["energy_per_operating_hour_kWh_h"].toDouble(),
             record["energy_per_hour_kWh_h"].toDouble());
    QCOMPARE(p["mean_power_kW"].toDouble(), record["mean_total_demand_kW"].toDouble());
    for (const QJsonValue& a : run["actuators"].toArray()) {
        const QJsonObject o = a.toObject();
        QCOMPARE(o["energy_demand_kWh"].toDouble(),
                 record[o["id"].toString() + "_energy_demand_kWh"].toDouble());
    }
}

void TestCliEnsemble::planVariabilityAndOverrides() {
    // The plan's key picks the preset and the seed; --operator and --seed override them.
    QByteArray text =
        readAll(QString::fromStdString(lpgtest::examplePath("material_handler_cycle")));
    text.replace("\"task_list\"", "\"variability\": {\"operator\": \"expert\", \"seed\": 99, "
                                  "\"speed\": {\"sigma\": 0.2}},\n  \"task_list\"");
    writeFile(path("var.lpg.json"), text);
    QVERIFY(runCli({"run", path("var.lpg.json"), "-q"}).code == 0); // still runs nominally
    QVERIFY(runCli({"ensemble", path("var.lpg.json"), "--variants", "2", "--summary",
                    path("var.json"), "-q"})
                .code == 0);
    QJsonObject v = json("var.json")["variability"].toObject();
    QCOMPARE(v["operator"].toString(), QStringLiteral("expert"));
    QCOMPARE(v["seed"].toInt(), 99);
    QCOMPARE(v["speed"].toObject()["median"].toDouble(), 1.0);
    QCOMPARE(v["speed"].toObject()["sigma"].toDouble(), 0.2);
    QVERIFY(runCli({"ensemble", path("var.lpg.json"), "--variants", "2", "--operator", "novice",
                    "--seed", "5", "--summary", path("var2.json"), "-q"})
                .code == 0);
    v = json("var2.json")["variability"].toObject();
    QCOMPARE(v["operator"].toString(), QStringLiteral("novice"));
    QCOMPARE(v["seed"].toInt(), 5);
    QCOMPARE(v["speed"].toObject()["median"].toDouble(), 0.75);
    QCOMPARE(v["speed"].toObject()["sigma"].toDouble(), 0.2);
    // A bad value in the plan: exit 1, the key named, nothing written.
    text.replace("\"sigma\": 0.2", "\"sigma\": 1.2");
    writeFile(path("bad.lpg.json"), text);
    const auto r = runCli(
        {"ensemble", path("bad.lpg.json"), "--variants", "2", "--summary", path("bad.json")});
    QCOMPARE(r.code, 1);
    QVERIFY2(r.err.contains("variability.speed.sigma"), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(path("bad.json")));
}

void TestCliEnsemble::badCommandLines_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("message");
    const QStringList base = {"ensemble", "material_handler_cycle"};
    QTest::newRow("no N") << base << 2 << "--variants N";
    QTest::newRow("N 0") << base + QStringList{"--variants", "0"} << 2 << "--variants";
    QTest::newRow("N fraction") << base + QStringList{"--variants", "2.5"} << 2 << "--variants";
    QTest::newRow("shard syntax") << base + QStringList{"--variants", "4", "--shard", "2"} << 2
                                  << "K/M";
    QTest::newRow("shard K > M") << base + QStringList{"--variants", "4", "--shard", "4/3"} << 2
                                 << "1 ≤ K ≤ M";
    QTest::newRow("shard K 0") << base + QStringList{"--variants", "4", "--shard", "0/3"} << 2
                               << "K/M";
    QTest::newRow("seed") << base + QStringList{"--variants", "4", "--seed", "-3"} << 2 << "--seed";
    QTest::newRow("operator") << base + QStringList{"--variants", "4", "--operator", "pro"} << 2
                              << "--operator";
    QTest::newRow("window") << base + QStringList{"--variants", "4", "--window", "0"} << 2
                            << "--window";
    QTest::newRow("emit without -o") << base + QStringList{"--emit-variant", "1"} << 2 << "-o";
    QTest::newRow("merge without -o") << QStringList{"merge", "a.json"} << 2 << "-o";
}

void TestCliEnsemble::badCommandLines() {
    QFETCH(QStringList, args);
    QFETCH(int, code);
    QFETCH(QString, message);
    const QString out = path("never.json");
    const auto r = runCli(args + QStringList{"--summary", out});
    QCOMPARE(r.code, code);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(out));
}

void TestCliEnsemble::mergeRefusals() {
    const QStringList common = {"ensemble", "material_handler_cycle", "--variants", "6", "-q"};
    for (const auto& [name, extra] :
         {std::pair{"a1.json", QStringList{"--shard", "1/2"}},
          std::pair{"a2.json", QStringList{"--shard", "2/2"}},
          std::pair{"b2.json", QStringList{"--shard", "2/2", "--seed", "8"}},
          std::pair{"whole6.json", QStringList{}}})
        QVERIFY(runCli(common + extra + QStringList{"--summary", path(QLatin1String(name))}).code ==
                0);
    struct Case {
        QStringList parts;
        QString message;
    };
    const Case cases[] = {
        {{path("a1.json")}, "missing: 1, 3, 5"},
        {{path("a1.json"), path("a2.json"), path("a2.json")}, "doubled variants"},
        {{path("a1.json"), path("b2.json")}, "different ensembles (seed"},
        {{path("a1.json"), path("whole6.json")}, "not a partial ensemble summary"},
        {{path("a1.json"), path("nothing.json")}, "nothing.json"},
    };
    for (const Case& c : cases) {
        const auto r = runCli(QStringList{"merge"} + c.parts + QStringList{"-o", path("m.json")});
        QVERIFY2(r.code == 1 || r.code == 3, qPrintable(r.err));
        QVERIFY2(r.err.contains(c.message), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(path("m.json")));
    }
}

QTEST_GUILESS_MAIN(TestCliEnsemble)
#include "test_cli_ensemble.moc"
