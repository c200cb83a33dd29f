// Reports (model.md §8) and the plan check: the time-series CSV (columns, units, round trip,
// German locale), the summary (energies, ledger, CSV vs JSON) recomputed from the CSV, and the
// plan-check messages about pressure limits, context angles, vanishing moment arms and
// cylinder length ranges.

#include "machinetest.h"

#include "io/csvwriter.h"
#include "io/summarywriter.h"
#include "profile/summaryfields.h"
#include "json/jsonparser.h"
#include "json/jsonwriter.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>

using namespace lpgtest;

namespace {

//! §8, in order, for a machine with boom, arm, swing and drive.
const std::vector<std::string>& expectedHeader() {
    static const std::vector<std::string> h = {
        "time_s",
        "active_tasks",
        "boom_angle_deg",
        "boom_rate_deg_s",
        "boom_accel_deg_s2",
        "arm_angle_deg",
        "arm_rate_deg_s",
        "arm_accel_deg_s2",
        "swing_angle_deg",
        "swing_rate_deg_s",
        "swing_accel_deg_s2",
        "travel_position_m",
        "travel_speed_m_s",
        "travel_accel_m_s2",
        "payload_kg",
        "boom_torque_kNm",
        "boom_cyl_length_m",
        "boom_cyl_speed_m_s",
        "boom_cyl_force_kN",
        "boom_cyl_pressure_bar",
        "boom_power_kW",
        "boom_demand_kW",
        "boom_recoverable_kW",
        "arm_torque_kNm",
        "arm_cyl_length_m",
        "arm_cyl_speed_m_s",
        "arm_cyl_force_kN",
        "arm_cyl_pressure_bar",
        "arm_power_kW",
        "arm_demand_kW",
        "arm_recoverable_kW",
        "swing_inertia_kgm2",
        "swing_torque_kNm",
        "swing_friction_kNm",
        "swing_power_kW",
        "swing_demand_kW",
        "swing_recoverable_kW",
        "drive_force_kN",
        "drive_power_kW",
        "drive_demand_kW",
        "drive_recoverable_kW",
        "total_demand_kW",
        "total_recoverable_kW",
        "energy_demand_kWh",
    };
    return h;
}

bool endsWith(const std::string& s, const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

//! CSV value = SI value × this, from the unit in the column name (not from LPG's ChannelSpec).
double csvScale(const std::string& name) {
    if (endsWith(name, "_deg") || endsWith(name, "_deg_s") || endsWith(name, "_deg_s2"))
        return 180 / std::numbers::pi;
    if (endsWith(name, "_kN") || endsWith(name, "_kNm") || endsWith(name, "_kW"))
        return 1e-3;
    if (endsWith(name, "_bar"))
        return 1e-5;
    if (endsWith(name, "_kWh"))
        return 1 / 3.6e6;
    return 1; // _s, _m, _m_s, _m_s2, _kg, _kgm2
}

//! RFC 4180 reader: records of fields; an empty line gives an empty record.
std::vector<std::vector<std::string>> parseCsv(const std::string& text, char sep) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    bool quoted = false, any = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = any = true;
        } else if (c == sep) {
            row.push_back(field);
            field.clear();
            any = true;
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            continue;
        } else if (c == '\n') {
            if (any || !field.empty())
                row.push_back(field);
            rows.push_back(row);
            row.clear();
            field.clear();
            any = false;
        } else {
            field += c;
            any = true;
        }
    }
    if (any || !field.empty()) {
        row.push_back(field);
        rows.push_back(row);
    }
    return rows;
}

//! strtod of the whole field (after turning a decimal comma into a point); false if it is not
//! exactly one number.
bool toNumber(std::string s, char decimal, double& out) {
    if (decimal != '.') {
        if (s.find('.') != std::string::npos)
            return false;
        for (char& c : s)
            if (c == decimal)
                c = '.';
    }
    if (s.empty())
        return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
}

std::string readAll(const QString& path) {
    std::string error;
    const auto t = lpg::io::readFile(path.toStdString(), error);
    return t ? *t : std::string();
}

//! Strictly sequential tasks with whole-second durations (grid-aligned boundaries at any Δt
//! that divides 1 s); every actuator works, payload steps included.
std::string sequentialTasks() {
    return "{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 3, "
           "\"value_ini\": "
           "70, \"value_fin\": 45, \"velocity_max\": 15}},"
           "{\"task\": \"arm_lift\", \"params\": {\"duration\": 3, \"value_ini\": 60, "
           "\"value_fin\": "
           "90, \"velocity_max\": 20}},"
           "{\"task\": \"boom_lift\", \"params\": {\"duration\": 3, \"value_ini\": 45, "
           "\"value_fin\": 60, \"velocity_max\": 7.5, \"load\": 2000}},"
           "{\"task\": \"rotate\", \"params\": {\"duration\": 5, \"value_ini\": 0, \"value_fin\": "
           "50, \"velocity_max\": 12.5}},"
           "{\"task\": \"drive\", \"params\": {\"duration\": 5, \"value_ini\": 0, \"value_fin\": "
           "10, "
           "\"velocity_max\": 2.5, \"ramp %\": 0.2, \"surface\": \"gravel\"}},"
           "{\"task\": \"wait\", \"params\": {\"duration\": 1}},"
           "{\"task\": \"arm_lower\", \"params\": {\"duration\": 4, \"value_ini\": 90, "
           "\"value_fin\": 60, \"velocity_max\": 15, \"load\": 0}},"
           "{\"task\": \"rotate\", \"params\": {\"duration\": 5, \"value_ini\": 50, \"value_fin\": "
           "0, \"velocity_max\": 12.5}},"
           "{\"task\": \"boom_lift\", \"params\": {\"duration\": 2, \"value_ini\": 60, "
           "\"value_fin\": 70, \"velocity_max\": 10}}";
}
// Task windows of sequentialTasks() [s].
constexpr double kTaskStart[] = {0, 3, 6, 9, 14, 19, 20, 24, 29};
constexpr double kTaskEnd[] = {3, 6, 9, 14, 19, 20, 24, 29, 31};

//! The sequential plan; Δt = 1 ms gives 31001 samples, several blocks of compute() (8192).
std::string sequentialPlan(double dt = 0.01) {
    return planText(preset(kMH), "{\"boom\": 70, \"arm\": 60, \"swing\": 0, \"travel\": 0}",
                    sequentialTasks(), dt);
}

//! Section rows of a summary CSV: section → rows (its header first). A section's header row
//! starts with "section"; its second field names the section's key column.
std::map<std::string, std::vector<std::vector<std::string>>>
summarySections(const std::string& text, char sep) {
    static const std::map<std::string, std::string> names = {
        {"quantity", "plan"}, {"actuator", "actuator"}, {"task", "task"}, {"severity", "message"}};
    std::map<std::string, std::vector<std::vector<std::string>>> out;
    std::string current;
    for (const auto& row : parseCsv(text, sep)) {
        if (row.empty()) {
            current.clear();
            continue;
        }
        if (row[0] == "section" && row.size() > 1) {
            const auto n = names.find(row[1]);
            current = n == names.end() ? row[1] : n->second;
        }
        out[current].push_back(row);
    }
    return out;
}

int columnOf(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name)
            return static_cast<int>(i);
    return -1;
}

int runCli(const QStringList& args, QByteArray* err = nullptr) {
    QProcess p;
    p.start(QStringLiteral(LPG_BINARY_DIR "/bin/lpg-cli"), args);
    if (!p.waitForFinished(60000))
        return -1;
    if (err)
        *err = p.readAllStandardError();
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

//! Compares two JSON values: equal structure and strings, numbers within `rel` of the larger
//! magnitude plus 1e-9 (report units: kJ, kW, bar …; for sums that cancel to about zero).
//! Returns the path of the first difference, empty if none.
std::string jsonDifference(const lpg::json::Value& a, const lpg::json::Value& b, double rel,
                           const std::string& path = "$") {
    using lpg::json::Type;
    if (a.type() != b.type())
        return path + ": different types";
    switch (a.type()) {
    case Type::Number: {
        const double x = a.toNumber(), y = b.toNumber();
        const double scale = std::max({std::fabs(x), std::fabs(y), 1e-300});
        if (std::fabs(x - y) > rel * scale + 1e-9)
            return path + ": " + std::to_string(x) + " vs " + std::to_string(y);
        return {};
    }
    case Type::String:
        return a.toString() == b.toString()
                   ? std::string()
                   : path + ": \"" + a.toString() + "\" vs \"" + b.toString() + "\"";
    case Type::Array: {
        if (a.toArray().size() != b.toArray().size())
            return path + ": arrays of different length";
        for (std::size_t i = 0; i < a.toArray().size(); ++i)
            if (auto d = jsonDifference(a.toArray()[i], b.toArray()[i], rel,
                                        path + "[" + std::to_string(i) + "]");
                !d.empty())
                return d;
        return {};
    }
    case Type::Object: {
        if (a.toObject().size() != b.toObject().size())
            return path + ": objects of different size";
        for (const auto& [key, value] : a.toObject()) {
            const lpg::json::Value* other = b.find(key);
            if (!other)
                return path + "." + key + ": missing";
            if (auto d = jsonDifference(value, *other, rel, path + "." + key); !d.empty())
                return d;
        }
        return {};
    }
    default:
        return a == b ? std::string() : path + ": differ";
    }
}

} // namespace

class TestReports : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void timeSeries_data();
    void timeSeries();
    void activeTasks();
    void cliLocale();
    void summaryFromCsv();
    void ledger();
    void summaryJsonMatchesCsv();
    void summaryFieldTable();
    void pressureLimitWarning();
    void contextAngleWarnings();
    void vanishingMomentArm_data();
    void vanishingMomentArm();
    void cylinderRangesPerCycle();
    void summaryPathsAgree_data();
    void summaryPathsAgree();
    void csvTextExact_data();
    void csvTextExact();

private:
    QTemporaryDir dir_;
};

void TestReports::initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(presets().find(kMH));
}

void TestReports::timeSeries_data() {
    QTest::addColumn<bool>("german");
    QTest::newRow("default , and .") << false;
    QTest::newRow("German ; and ,") << true;
}

// The full CSV: §8's header in order, one row per grid time, every value the profile's SI value
// times the unit factor of its column name (12 significant digits → 5e-12 relative, tested at
// 1e-11), never nan/inf; the German format only swaps the separator and the decimal mark.
void TestReports::timeSeries() {
    QFETCH(bool, german);
    LPG_RUN(r, sequentialPlan());
    const lpg::io::CsvFormat format = german ? lpg::io::CsvFormat::german() : lpg::io::CsvFormat{};
    const QString path = dir_.filePath(german ? "de.csv" : "en.csv");
    std::string error;
    QVERIFY2(lpg::io::writeProfileCsv(r.c.profile, path.toStdString(), format, error),
             error.c_str());
    const std::string text = readAll(path);
    QVERIFY(!text.empty());
    for (const char* bad : {"nan", "NaN", "NAN", "inf", "Inf", "INF"})
        QVERIFY2(text.find(bad) == std::string::npos, bad);
    // RFC 4180: CRLF after every record.
    QVERIFY(text.size() > 2 && text.compare(text.size() - 2, 2, "\r\n") == 0);
    const auto rows = parseCsv(text, format.separator);
    QCOMPARE(rows.front(), expectedHeader());
    const std::size_t n = r.c.profile.size;
    QCOMPARE(rows.size(), n + 1);
    QCOMPARE(n, std::size_t(3101)); // 31 s at 0.01 s: ⌈31/0.01⌉ + 1
    const auto& header = rows.front();
    for (std::size_t k = 0; k < n; ++k) {
        const auto& row = rows[k + 1];
        QCOMPARE(row.size(), header.size());
        for (std::size_t c = 0; c < header.size(); ++c) {
            if (header[c] == "active_tasks")
                continue;
            double v = 0;
            QVERIFY2(
                toNumber(row[c], format.decimal, v),
                ("row " + std::to_string(k + 1) + ", " + header[c] + ": '" + row[c] + "'").c_str());
            const double expected =
                r.col(header[c])[static_cast<Eigen::Index>(k)] * csvScale(header[c]);
            QVERIFY2(near(v, expected, 1e-11, 1e-300),
                     (header[c] + " at row " + std::to_string(k + 1) + ": " + row[c] + " vs " +
                      QByteArray::number(expected, 'g', 17).toStdString())
                         .c_str());
        }
        double time = 0;
        QVERIFY(toNumber(row[0], format.decimal, time));
        LPG_NEAR("time", time, 0.01 * static_cast<double>(k), 1e-11, 1e-13);
    }
    // active_tasks: 1-based indices; task 5 (drive) runs 14 … 19 s, the wait (task 6) 19 … 20 s.
    const int active = columnOf(header, "active_tasks");
    QCOMPARE(rows[1 + 100][static_cast<std::size_t>(active)], std::string("1"));
    QCOMPARE(rows[1 + 1650][static_cast<std::size_t>(active)], std::string("5"));
    QCOMPARE(rows[1 + 1950][static_cast<std::size_t>(active)], std::string("6"));
}

// active_tasks (§8): 1-based indices joined by '+', empty when idle, copies reuse their task's
// index. Tasks: 1 boom_lift 0 … 3 s, 2 rotate "simultan" 0 … 3 s, 3 wait from t = 5 s (absolute)
// for 1 s with task_repeats 2 (5 … 6, 6 … 7 s).
void TestReports::activeTasks() {
    const std::string tasks =
        "{\"task\": \"boom_lift\", \"params\": {\"time_ini\": 0, \"duration\": 3, \"value_ini\": "
        "45, \"value_fin\": 60, \"velocity_max\": 7.5}},"
        "{\"task\": \"rotate\", \"params\": {\"time_ini\": \"simultan\", \"duration\": 3, "
        "\"value_ini\": 0, \"value_fin\": 20, \"velocity_max\": 10}},"
        "{\"task\": \"wait\", \"task_repeats\": 2, \"params\": {\"time_ini\": 5, \"duration\": 1}}";
    LPG_RUN(r, planText(preset(kMH), "{\"boom\": 45, \"arm\": 90, \"swing\": 0}", tasks));
    const QString path = dir_.filePath("active.csv");
    std::string error;
    QVERIFY(lpg::io::writeProfileCsv(r.c.profile, path.toStdString(), {}, error));
    const auto rows = parseCsv(readAll(path), ',');
    QCOMPARE(rows.size(), std::size_t(702)); // 0 … 7 s
    auto at = [&](double t) {
        return rows[1 + static_cast<std::size_t>(std::llround(t * 100))][1];
    };
    QCOMPARE(at(1.0), std::string("1+2"));
    QCOMPARE(at(4.0), std::string(""));
    QCOMPARE(at(5.5), std::string("3"));
    QCOMPARE(at(6.5), std::string("3"));
}

// lpg-cli run … --csv F [--locale de] [--summary S]: the German file has ';' and decimal commas
// and reads back to exactly the same numbers; both summaries parse. At --dt 0.001 the CLI
// streams several blocks; its CSV equals the in-memory profile's (cumulative energy joined
// across blocks).
void TestReports::cliLocale() {
    const QString plan = dir_.filePath("sequential.lpg.json");
    {
        std::ofstream f(plan.toStdString(), std::ios::binary);
        f << sequentialPlan();
    }
    const QString en = dir_.filePath("cli_en.csv");
    const QString de = dir_.filePath("cli_de.csv");
    const QString sj = dir_.filePath("cli_summary.json");
    const QString sc = dir_.filePath("cli_summary_de.csv");
    QByteArray err;
    QCOMPARE(runCli({"run", plan, "--dt", "0.001", "--csv", en, "--summary", sj, "-q"}, &err), 0);
    QCOMPARE(
        runCli({"run", plan, "--dt", "0.001", "--csv", de, "--locale", "de", "--summary", sc, "-q"},
               &err),
        0);
    const std::string tEn = readAll(en);
    const std::string tDe = readAll(de);
    const auto rEn = parseCsv(tEn, ',');
    const auto rDe = parseCsv(tDe, ';');
    QCOMPARE(rEn.front(), expectedHeader());
    QCOMPARE(rDe.front(), expectedHeader());
    QCOMPARE(rDe.size(), rEn.size());
    QVERIFY(tDe.find(',') != std::string::npos); // decimal commas …
    QVERIFY(tDe.find('.') == std::string::npos); // … and no decimal points at all
    LPG_RUN(mem, sequentialPlan(0.001));
    QCOMPARE(rEn.size(), mem.c.profile.size + 1);
    QCOMPARE(rEn.size(), std::size_t(31002));
    for (std::size_t k = 1; k < rEn.size(); ++k) {
        QCOMPARE(rDe[k].size(), rEn[k].size());
        for (std::size_t c = 0; c < rEn[k].size(); ++c) {
            if (c == 1) { // active_tasks
                QCOMPARE(rDe[k][c], rEn[k][c]);
                continue;
            }
            double a = 0, b = 0;
            QVERIFY(toNumber(rEn[k][c], '.', a));
            QVERIFY(toNumber(rDe[k][c], ',', b));
            QCOMPARE(b, a);
            const std::string& name = rEn[0][c];
            const double expected =
                mem.col(name)[static_cast<Eigen::Index>(k - 1)] * csvScale(name);
            QVERIFY2(near(a, expected, 1e-11, 1e-300),
                     (name + " at row " + std::to_string(k) + ": " + rEn[k][c]).c_str());
        }
    }
    // The summaries: JSON parses; the German CSV has the same total energy.
    const auto j = lpg::json::parse(readAll(sj));
    QVERIFY(j);
    const lpg::json::Value* e = j.value.find("plan")->find("energy_demand_kWh");
    QVERIFY(e && e->isNumber());
    // The streamed summary equals the in-memory one.
    LPG_NEAR("CLI summary energy", e->toNumber(), mem.c.summary.energy_demand_J / 3.6e6, 1e-11, 0);
    for (const lpg::json::Value& x : j.value.find("actuators")->toArray()) {
        const lpg::ActuatorSummary* a = mem.c.summary.findActuator(x.find("id")->toString());
        QVERIFY(a);
        LPG_NEAR("CLI actuator energy", x.find("energy_demand_kJ")->toNumber(),
                 a->energy_demand_J / 1e3, 1e-11, 0);
        LPG_NEAR("CLI actuator peak demand", x.find("peak_demand_kW")->toNumber(),
                 a->peak_demand.value / 1e3, 1e-11, 0);
    }
    const auto sections = summarySections(readAll(sc), ';');
    bool found = false;
    for (const auto& row : sections.at("plan"))
        if (row.size() > 2 && row[1] == "energy_demand") {
            double v = 0;
            QVERIFY(toNumber(row[2], ',', v));
            LPG_NEAR("German summary energy", v, e->toNumber(), 1e-11, 0);
            found = true;
        }
    QVERIFY(found);
}

// The summary's energies from the CSV alone: trapezoid of each demand / recoverable column over
// the time column (the CSV's 12 digits leave ~1e-11 relative; tested at 1e-9). Δt = 1 ms, so
// the summary is merged from several blocks.
void TestReports::summaryFromCsv() {
    LPG_RUN(r, sequentialPlan(0.001));
    const QString path = dir_.filePath("summary_source.csv");
    std::string error;
    QVERIFY(lpg::io::writeProfileCsv(r.c.profile, path.toStdString(), {}, error));
    const auto rows = parseCsv(readAll(path), ',');
    const auto& header = rows.front();
    auto column = [&](const std::string& name) {
        const int c = columnOf(header, name);
        std::vector<double> x;
        for (std::size_t k = 1; k < rows.size(); ++k)
            x.push_back(std::strtod(rows[k][static_cast<std::size_t>(c)].c_str(), nullptr));
        return x;
    };
    const std::vector<double> t = column("time_s");
    auto integral = [&](const std::vector<double>& x) { // [unit·s]
        double s = 0;
        for (std::size_t k = 1; k < x.size(); ++k)
            s += 0.5 * (t[k] - t[k - 1]) * (x[k] + x[k - 1]);
        return s;
    };
    const lpg::Summary& s = r.c.summary;
    const std::string csv = lpg::io::summaryCsv(r.plan, s, r.c.messages);
    const auto sections = summarySections(csv, ',');
    const auto& act = sections.at("actuator");
    double totalFromColumns = 0;
    for (const char* id : {"boom", "arm", "swing", "drive"}) {
        const std::string a = id;
        const double demand_kJ = integral(column(a + "_demand_kW"));
        const double recoverable_kJ = integral(column(a + "_recoverable_kW"));
        const double net_kJ = integral(column(a + "_power_kW"));
        totalFromColumns += demand_kJ;
        QVERIFY2(demand_kJ > 1, id); // every actuator works in this plan
        const lpg::ActuatorSummary* x = s.findActuator(a);
        QVERIFY(x);
        LPG_NEAR("energy demand", x->energy_demand_J / 1e3, demand_kJ, 1e-9, 1e-9);
        LPG_NEAR("recoverable energy", x->energy_recoverable_J / 1e3, recoverable_kJ, 1e-9, 1e-9);
        LPG_NEAR("net work", x->energy_power_J / 1e3, net_kJ, 1e-9, 1e-9);
        LPG_NEAR("mean demand", x->mean_demand_W / 1e3, demand_kJ / 31.0, 1e-9, 1e-12);
        // … and in the report.
        bool found = false;
        for (const auto& row : act) {
            if (row.size() < 2 || row[1] != a)
                continue;
            found = true;
            const double kJ = std::strtod(
                row[static_cast<std::size_t>(columnOf(act[0], "energy_demand_kJ"))].c_str(),
                nullptr);
            const double kWh = std::strtod(
                row[static_cast<std::size_t>(columnOf(act[0], "energy_demand_kWh"))].c_str(),
                nullptr);
            LPG_NEAR("report energy_demand_kJ", kJ, demand_kJ, 1e-9, 1e-9);
            LPG_NEAR("report energy_demand_kWh", kWh, demand_kJ / 3600, 1e-9, 1e-12);
        }
        QVERIFY2(found, id);
    }
    const double total_kJ = integral(column("total_demand_kW"));
    LPG_NEAR("total = Σ actuators", total_kJ, totalFromColumns, 1e-10, 1e-9);
    LPG_NEAR("plan energy", s.energy_demand_J / 1e3, total_kJ, 1e-9, 0);
    LPG_NEAR("cumulative energy column ends at the plan energy", column("energy_demand_kWh").back(),
             total_kJ / 3600, 1e-9, 0);
    LPG_NEAR("mean power = E/T", s.mean_power_W / 1e3, total_kJ / 31, 1e-9, 0);
    // kWh per operating hour = mean power in kW.
    LPG_NEAR("energy per operating hour", s.energy_per_hour_J / 3.6e6, total_kJ / 31, 1e-9, 0);
    const std::vector<double> total = column("total_demand_kW");
    LPG_NEAR("peak total demand", s.peak_total_demand.value / 1e3,
             *std::max_element(total.begin(), total.end()), 1e-11, 0);
    LPG_NEAR("cycle time", s.cycle_time_s, 31, 0, 1e-12);
    // total_demand is the sum of the demands at every row.
    const auto b = column("boom_demand_kW"), a = column("arm_demand_kW"),
               w = column("swing_demand_kW"), d = column("drive_demand_kW");
    for (std::size_t k = 0; k < total.size(); ++k)
        LPG_NEAR("total demand row", total[k], b[k] + a[k] + w[k] + d[k], 1e-10, 1e-9);
}

// The per-task ledger: strictly sequential tasks with grid-aligned boundaries cover every
// interval exactly once, so per actuator the task energies add up to the actuator's energy;
// each task's entry is the trapezoid of the actuator's demand over the task's window.
void TestReports::ledger() {
    LPG_RUN(r, sequentialPlan(0.001));
    const lpg::Summary& s = r.c.summary;
    QCOMPARE(s.tasks.size(), std::size_t(9));
    const double h = r.c.profile.dt;
    for (std::size_t a = 0; a < s.actuators.size(); ++a) {
        const std::string id = s.actuators[a].id;
        const Eigen::ArrayXd& D = r.col(id + "_demand_kW");
        double sum = 0;
        for (std::size_t i = 0; i < s.tasks.size(); ++i) {
            LPG_NEAR("task start", s.tasks[i].start_s, kTaskStart[i], 0, 1e-9);
            LPG_NEAR("task end", s.tasks[i].end_s, kTaskEnd[i], 0, 1e-9);
            const auto ka = static_cast<Eigen::Index>(std::llround(kTaskStart[i] / h));
            const auto kb = static_cast<Eigen::Index>(std::llround(kTaskEnd[i] / h));
            LPG_NEAR("ledger entry = ∫ demand over the task", s.tasks[i].energy_J[a],
                     trapezoid(D, h, ka, kb), 1e-12, 1e-9);
            sum += s.tasks[i].energy_J[a];
        }
        LPG_NEAR("Σ ledger = actuator energy", sum, s.actuators[a].energy_demand_J, 1e-12, 1e-9);
    }
    // The drive's energy all lies in task 5, the swing's in tasks 4 and 8.
    const lpg::ActuatorSummary* drive = s.findActuator("drive");
    QVERIFY(drive && drive->energy_demand_J > 0);
    const auto di = static_cast<std::size_t>(drive - s.actuators.data());
    LPG_NEAR("drive energy in task 5", s.tasks[4].energy_J[di], drive->energy_demand_J, 1e-12, 0);
}

// The JSON summary parses and holds the same numbers as the CSV summary.
void TestReports::summaryJsonMatchesCsv() {
    LPG_RUN(r, sequentialPlan());
    const std::string csv = lpg::io::summaryCsv(r.plan, r.c.summary, r.c.messages);
    const std::string text =
        lpg::json::write(lpg::io::summaryJson(r.plan, r.c.summary, r.c.messages));
    const auto j = lpg::json::parse(text);
    QVERIFY2(j, text.substr(0, 200).c_str());
    QCOMPARE(j.value.find("format")->toString(), std::string("lpg-summary"));
    const auto sections = summarySections(csv, ',');
    auto num = [](const std::string& s) { return std::strtod(s.c_str(), nullptr); };

    // Plan section: quantity + unit ↔ JSON key quantity_unit.
    const lpg::json::Value& plan = *j.value.find("plan");
    const std::map<std::string, std::string> planKeys = {
        {"cycle_time", "cycle_time_s"},
        {"cycles", "cycles"},
        {"duration", "duration_s"},
        {"energy_demand", "energy_demand_kWh"},
        {"energy_demand_per_cycle", "energy_demand_per_cycle_kJ"},
        {"energy_recoverable", "energy_recoverable_kWh"},
        {"mean_power", "mean_power_kW"},
        {"energy_per_operating_hour", "energy_per_operating_hour_kWh_h"},
        {"peak_total_demand", "peak_total_demand_kW"},
        {"peak_total_demand_time", "peak_total_demand_time_s"}};
    int planRows = 0;
    for (const auto& row : sections.at("plan")) {
        const auto k = planKeys.find(row[1]);
        if (row[0] != "plan" || k == planKeys.end())
            continue;
        ++planRows;
        const lpg::json::Value* v = plan.find(k->second);
        QVERIFY2(v && v->isNumber(), k->second.c_str());
        LPG_NEAR(k->second.c_str(), num(row[2]), v->toNumber(), 1e-11, 1e-300);
    }
    QCOMPARE(planRows, static_cast<int>(planKeys.size()));

    // Actuator section: the CSV column names are the JSON keys.
    const auto& act = sections.at("actuator");
    const lpg::json::Array& acts = j.value.find("actuators")->toArray();
    QCOMPARE(acts.size(), act.size() - 1);
    for (std::size_t i = 1; i < act.size(); ++i) {
        const lpg::json::Value& x = acts[i - 1];
        QCOMPARE(x.find("id")->toString(), act[i][1]);
        for (std::size_t c = 2; c < act[0].size(); ++c) {
            const lpg::json::Value* v = x.find(act[0][c]);
            QVERIFY2(v, act[0][c].c_str());
            if (act[i][c].empty()) {
                QVERIFY2(v->isNull(), act[0][c].c_str());
                continue;
            }
            LPG_NEAR(act[0][c].c_str(), num(act[i][c]), v->toNumber(), 1e-11, 1e-300);
        }
    }

    // Task section: times, durations and the ledger.
    const auto& tasks = sections.at("task");
    const lpg::json::Array& jt = j.value.find("tasks")->toArray();
    QCOMPARE(jt.size(), tasks.size() - 1);
    for (std::size_t i = 1; i < tasks.size(); ++i) {
        const lpg::json::Value& x = jt[i - 1];
        QCOMPARE(x.find("task")->toString(), tasks[i][2]);
        for (const char* key : {"start_s", "end_s", "set_duration_s", "duration_s"})
            LPG_NEAR(key, num(tasks[i][static_cast<std::size_t>(columnOf(tasks[0], key))]),
                     x.find(key)->toNumber(), 1e-11, 1e-300);
        for (const lpg::ActuatorSummary& a : r.c.summary.actuators) {
            const int c = columnOf(tasks[0], a.id + "_energy_kJ");
            QVERIFY(c >= 0);
            LPG_NEAR("task energy", num(tasks[i][static_cast<std::size_t>(c)]),
                     x.find("energy_demand_kJ")->find(a.id)->toNumber(), 1e-11, 1e-300);
        }
    }
    // Messages: the same list.
    QCOMPARE(j.value.find("messages")->toArray().size(), sections.at("message").size() - 1);
    QCOMPARE(j.value.find("messages")->toArray().size(), r.c.messages.items().size());
}

// The one table of summary figures: file keys, SI → display units, and the version-1 layout
// (docs/model.md "Summary report") it spells.
void TestReports::summaryFieldTable() {
    using namespace lpg;
    QCOMPARE(kUnitKilowattHourPerHour.fileKey("energy_per_operating_hour"),
             std::string("energy_per_operating_hour_kWh_h"));
    QCOMPARE(kUnitMetrePerSecond.fileKey("peak_rod_speed"), std::string("peak_rod_speed_m_s"));
    QCOMPARE(kUnitCount.fileKey("cycles"), std::string("cycles"));
    QCOMPARE(kUnitKilowatt.fromSI(1500), 1.5);
    QCOMPARE(kUnitKilojoule.fromSI(2.5e5), 250.0);
    QCOMPARE(kUnitKilowattHour.fromSI(7.2e6), 2.0);
    QCOMPARE(kUnitKilonewton.fromSI(2500), 2.5);
    QCOMPARE(kUnitKilonewtonMetre.fromSI(-4000), -4.0);
    QCOMPARE(kUnitBar.fromSI(1.7e7), 170.0);
    QCOMPARE(kUnitSecond.fromSI(3.25), 3.25);
    // Not applicable stays not applicable; a peak is shown in its unit.
    ActuatorSummary a;
    a.energy_demand_J = 9e6;
    a.peak_pressure = Peak{2e7, 1.5};
    QVERIFY(!summaryfield::kPeakForce.display(a));
    QCOMPARE(*summaryfield::kPeakPressure.display(a), 200.0);
    QCOMPARE(*summaryfield::kActuatorEnergyKWh.display(a), 2.5);
    QCOMPARE(*summaryfield::kActuatorEnergyKJ.display(a), 9000.0);
    Summary s;
    s.cycles = 4;
    s.energy_per_cycle_J = 5e4;
    QCOMPARE(summaryfield::kCycles.display(s), 4.0);
    QCOMPARE(summaryfield::kEnergyPerCycle.display(s), 50.0);
    // The layout of the files.
    std::vector<std::string> plan, csv, json;
    for (const PlanSummaryField* f : kPlanSummaryFields)
        plan.push_back(f->unit.fileKey(f->key));
    for (const ActuatorSummaryField* f : kActuatorSummaryCsvFields)
        csv.push_back(f->unit.fileKey(f->key));
    for (const ActuatorSummaryField* f : kActuatorSummaryJsonFields)
        json.push_back(f->unit.fileKey(f->key));
    QCOMPARE(plan,
             (std::vector<std::string>{"cycle_time_s", "cycles", "duration_s", "energy_demand_kWh",
                                       "energy_demand_per_cycle_kJ", "energy_recoverable_kWh",
                                       "mean_power_kW", "energy_per_operating_hour_kWh_h",
                                       "peak_total_demand_kW", "peak_total_demand_time_s"}));
    QCOMPARE(csv, (std::vector<std::string>{
                      "peak_demand_kW", "peak_demand_time_s", "mean_demand_kW", "energy_demand_kWh",
                      "energy_demand_kJ", "energy_recoverable_kWh", "energy_recoverable_kJ",
                      "net_work_kJ", "peak_force_kN", "peak_pressure_bar", "peak_rod_speed_m_s",
                      "peak_torque_kNm", "min_length_m", "max_length_m"}));
    QCOMPARE(json, (std::vector<std::string>{
                       "peak_demand_kW", "peak_demand_time_s", "mean_demand_kW", "energy_demand_kJ",
                       "energy_demand_kWh", "energy_recoverable_kJ", "energy_recoverable_kWh",
                       "net_work_kJ", "peak_force_kN", "peak_pressure_bar", "peak_rod_speed_m_s",
                       "peak_torque_kNm", "min_length_m", "max_length_m"}));
}

// p_max: at (45°, 90°) the boom pressure is 108.7193 bar empty and 168.7167 bar with 2000 kg
// (test_mechanics' table: 10871934.5 | 16871670 Pa); the arm's 53.64 | 100.29 bar. With
// p_max = 150 bar and the payload picked up at t = 1 s, the boom cylinder exceeds it from
// t = 1 s (samples 1.00 … 2.00: 101) at 168.7167 bar, the arm never.
void TestReports::pressureLimitWarning() {
    const std::string tasks =
        "{\"task\": \"wait\", \"params\": {\"time_ini\": 0, \"duration\": 1, \"load\": 0}},"
        "{\"task\": \"wait\", \"params\": {\"duration\": 1, \"load\": 2000}}";
    LPG_RUN(r, planText(preset(kMH, "{\"p_max_bar\": 150}"), "{\"boom\": 45, \"arm\": 90}", tasks));
    std::vector<const lpg::Message*> limits;
    for (const lpg::Message& m : r.c.messages.items())
        if (m.code == "check.limit")
            limits.push_back(&m);
    QCOMPARE(limits.size(), std::size_t(1));
    const lpg::Message& m = *limits.front();
    QCOMPARE(m.severity, lpg::Severity::Warning);
    QCOMPARE(m.field, std::string("machine.p_max_bar"));
    QVERIFY(m.time_s);
    LPG_NEAR("first time above p_max", *m.time_s, 1.0, 0, 1e-12);
    QCOMPARE(m.task, 1);
    // "Boom cylinder pressure reaches <value> bar at t = <time> s, above p_max = 150 bar …"
    const std::size_t at = m.text.find("reaches ");
    QVERIFY2(at != std::string::npos, m.text.c_str());
    const double value = std::strtod(m.text.c_str() + at + 8, nullptr);
    LPG_NEAR("reported pressure [bar]", value, 168.71670047780216, 5e-4, 0); // 4 digits
    QVERIFY2(m.text.find("boom") != std::string::npos || m.text.find("Boom") != std::string::npos,
             m.text.c_str());
    QVERIFY2(m.text.find("101 samples") != std::string::npos, m.text.c_str());
    QVERIFY2(m.text.find("150") != std::string::npos, m.text.c_str());
    // The summary's peak pressure is the same value.
    LPG_NEAR("peak boom pressure", r.c.summary.findActuator("boom")->peak_pressure->value,
             16871670.047780216, 1e-9, 0);
}

// material_handler_listing2: the context angles of tasks 7 (ang_arm 75, arm at 105°) and 8
// (boom_fin_ang 15, boom at 75°) disagree with the tracked pose; tasks 2, 4 and 6 agree.
void TestReports::contextAngleWarnings() {
    std::string error;
    const auto text =
        lpg::io::readFile(lpg::io::examplePlanPath("material_handler_listing2"), error);
    QVERIFY2(text, error.c_str());
    LPG_RUN(r, *text);
    std::vector<const lpg::Message*> ctx;
    for (const lpg::Message& m : r.c.messages.items())
        if (m.code == "check.context")
            ctx.push_back(&m);
    QCOMPARE(ctx.size(), std::size_t(2));
    QCOMPARE(ctx[0]->task, 6);
    QCOMPARE(ctx[0]->field, std::string("ang_arm"));
    QCOMPARE(ctx[1]->task, 7);
    QCOMPARE(ctx[1]->field, std::string("boom_fin_ang"));
    for (const lpg::Message* m : ctx) {
        QCOMPARE(m->severity, lpg::Severity::Warning);
        QVERIFY(m->time_s);
    }
    QVERIFY2(ctx[0]->text.find("105") != std::string::npos, ctx[0]->text.c_str());
    QVERIFY2(ctx[1]->text.find("75") != std::string::npos, ctx[1]->text.c_str());
}

// A vanishing moment arm is an ERROR with its time, and the force stays finite.
// Boom: C moved onto the boom line, C = (1, 0); boom_lower 10° → −10°, D 2 s, v 20°/s: r = 1 −
// 20/40 = 0.5 (triangle), symmetric, so θ1 = 10 − (20 − 20·1²/2) = 0 exactly at t = 1 s. There
// B = (3, 0) and C = (1, 0) are collinear with A: r_b = (B × (B − C))/l = (3·0 − 0·2)/2 = 0.
// Arm (direct layout, no override): B' and C' are collinear with D when θ2 = 180°;
// arm_lift 170° → 190°, D 2 s, v 20°/s passes 180° at t = 1 s.
void TestReports::vanishingMomentArm_data() {
    QTest::addColumn<QString>("overrides");
    QTest::addColumn<QString>("pose");
    QTest::addColumn<QString>("task");
    QTest::addColumn<QString>("actuator");
    QTest::addColumn<bool>("hugeForceNearby"); // the neighbours' tiny moment arm
    QTest::newRow("boom, C on the boom line")
        << QString("{\"boom_cylinder\": {\"x_c\": 1, \"y_c\": 0}}")
        << QString("{\"boom\": 10, \"arm\": 90}")
        << QString("{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 2, "
                   "\"value_ini\": 10, \"value_fin\": -10, \"velocity_max\": 20}}")
        << QString("boom") << true;
    // Degenerate: |C| = l_AB = 3 with C = (3, 0), so at θ1 = 0 the pin B lies on C and the
    // cylinder has length 0 — no line, no moment arm; the neighbours have r ≈ 3 m.
    QTest::newRow("boom, zero cylinder length")
        << QString("{\"boom_cylinder\": {\"x_c\": 3, \"y_c\": 0}}")
        << QString("{\"boom\": 10, \"arm\": 90}")
        << QString("{\"task\": \"boom_lower\", \"params\": {\"time_ini\": 0, \"duration\": 2, "
                   "\"value_ini\": 10, \"value_fin\": -10, \"velocity_max\": 20}}")
        << QString("boom") << false;
    QTest::newRow("arm, straight") << QString() << QString("{\"boom\": 45, \"arm\": 170}")
                                   << QString("{\"task\": \"arm_lift\", \"params\": {\"time_ini\": "
                                              "0, \"duration\": 2, \"value_ini\": 170, "
                                              "\"value_fin\": 190, \"velocity_max\": 20}}")
                                   << QString("arm") << true;
}

void TestReports::vanishingMomentArm() {
    QFETCH(QString, overrides);
    QFETCH(QString, pose);
    QFETCH(QString, task);
    QFETCH(QString, actuator);
    QFETCH(bool, hugeForceNearby);
    const std::string text =
        planText(preset(kMH, overrides.toStdString()), pose.toStdString(), task.toStdString());
    const lpgtest::Run r = lpgtest::runText(text);
    QVERIFY2(r.evaluated(), qPrintable(lpgtest::allTexts(r.messages)));
    QVERIFY(!r.c.ok());
    std::vector<const lpg::Message*> errors;
    for (const lpg::Message& m : r.c.messages.items())
        if (m.severity == lpg::Severity::Error)
            errors.push_back(&m);
    QCOMPARE(errors.size(), std::size_t(1));
    const lpg::Message& m = *errors.front();
    QCOMPARE(m.code, std::string("mechanics.moment_arm"));
    QCOMPARE(m.field, actuator.toStdString());
    QCOMPARE(m.task, 0);
    QVERIFY(m.time_s);
    LPG_NEAR("time of the vanishing moment arm", *m.time_s, 1.0, 0, 1e-12);
    QVERIFY2(m.text.find("t = 1 s") != std::string::npos, m.text.c_str());
    // Never an infinite or NaN force, pressure or power.
    const std::string a = actuator.toStdString();
    for (const char* c : {"_cyl_length_m", "_cyl_speed_m_s", "_cyl_force_kN", "_cyl_pressure_bar",
                          "_power_kW", "_demand_kW", "_recoverable_kW"})
        QVERIFY2(r.col(a + c).isFinite().all(), (a + c).c_str());
    // The message names a finite moment arm ("(0 m)"), never "nan".
    QVERIFY2(m.text.find("nan") == std::string::npos, m.text.c_str());
    // Around t = 1 s the moment arm is tiny and the force large, but finite.
    if (hugeForceNearby)
        QVERIFY(std::fabs(r.col(a + "_cyl_force_kN")[99]) > 1e7);
    // The profile can still be written (the CSV writer refuses non-finite values).
    std::string error;
    QVERIFY2(
        lpg::io::writeProfileCsv(r.c.profile, dir_.filePath("vanish.csv").toStdString(), {}, error),
        error.c_str());
}

// Cylinder length range per cycle (model.md §8 plan check): material_handler_cycle moves the
// boom between 45° and 75° and the arm between 60° and 105°. Lengths by the law of cosines:
// boom l(45°) = 3.1622746 m, l(75°) = 3.6055446 m (test_mechanics); arm
// l² = 3.5² + 1² − 7·cos θ2: l(60°) = √9.75 = 3.1224990 m, l(105°) = √15.0617 = 3.8809449 m.
void TestReports::cylinderRangesPerCycle() {
    std::string error;
    const auto text = lpg::io::readFile(lpg::io::examplePlanPath("material_handler_cycle"), error);
    QVERIFY2(text, error.c_str());
    lpg::ComputeOptions options;
    options.schedule.cycle_repeats = 2;
    const lpgtest::Run r = lpgtest::runText(*text, options);
    QVERIFY2(r.ok(), qPrintable(lpgtest::allTexts(r.messages)));
    const lpg::Summary& s = r.c.summary;
    QCOMPARE(s.cycles, 2);
    struct Expect {
        const char* id;
        double lo, hi;
    };
    for (const Expect& e : {Expect{"boom", 3.162274627542649, 3.605544625970125},
                            Expect{"arm", 3.122498999199199, 3.880944899855916}}) {
        const lpg::ActuatorSummary* a = s.findActuator(e.id);
        QVERIFY(a && a->min_length_m && a->max_length_m);
        LPG_NEAR("shortest", *a->min_length_m, e.lo, 1e-12, 0);
        LPG_NEAR("longest", *a->max_length_m, e.hi, 1e-12, 0);
        bool found = false;
        for (const auto& [id, ranges] : s.cylinder_ranges) {
            if (id != e.id)
                continue;
            found = true;
            QCOMPARE(ranges.size(), std::size_t(2));
            for (const lpg::CycleRange& c : ranges) {
                LPG_NEAR("cycle shortest", c.min, e.lo, 1e-12, 0);
                LPG_NEAR("cycle longest", c.max, e.hi, 1e-12, 0);
            }
        }
        QVERIFY2(found, e.id);
    }
    int infos = 0;
    for (const lpg::Message& m : r.c.messages.items())
        if (m.code == "check.cylinder_range") {
            ++infos;
            QVERIFY2(m.text.find("2 cycles") != std::string::npos, m.text.c_str());
        }
    QCOMPARE(infos, 2);
}

// The summary-only computation (small cache-resident blocks folded into chunks on two
// threads) gives the same report as the summary of a full in-memory profile: every energy,
// peak and its time, the per-task ledger, the cylinder ranges per cycle and the messages, for
// every bundled example. Sums are added in another order, hence the 1e-9.
void TestReports::summaryPathsAgree_data() {
    addExampleRows();
}

void TestReports::summaryPathsAgree() {
    QFETCH(QString, example);
    std::string error;
    const auto text = lpg::io::readFile(lpg::io::examplePlanPath(example.toStdString()), error);
    QVERIFY2(text, error.c_str());
    lpg::ComputeOptions full;
    full.threads = 1;
    full.schedule.cycle_repeats = 60; // several chunks of 32768 samples
    const lpgtest::Run ref = lpgtest::runText(*text, full);
    QVERIFY2(ref.evaluated(), qPrintable(lpgtest::allTexts(ref.messages)));
    QVERIFY(ref.c.schedule.samples > 2 * lpg::kSummaryChunkSamples);
    const lpg::json::Value expected = lpg::io::summaryJson(ref.plan, ref.c.summary, ref.c.messages);
    for (const std::size_t block : {std::size_t(0), std::size_t(64), std::size_t(1000)}) {
        lpg::ComputeOptions o = full;
        o.keep_profile = false;
        o.threads = 2;
        o.block_size = block;
        const lpgtest::Run r = lpgtest::runText(*text, o);
        QVERIFY2(r.evaluated(), qPrintable(lpgtest::allTexts(r.messages)));
        QVERIFY(r.c.profile.columns.empty());
        const std::string d =
            jsonDifference(expected, lpg::io::summaryJson(r.plan, r.c.summary, r.c.messages), 1e-9);
        QVERIFY2(d.empty(), qPrintable(QString("block %1: %2").arg(block).arg(d.c_str())));
    }
}

void TestReports::csvTextExact_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<bool>("german");
    QTest::newRow("material handler") << QString("material_handler_cycle") << false;
    QTest::newRow("material handler, German") << QString("material_handler_cycle") << true;
    QTest::newRow("tractor (few channels)") << QString("tractor_ploughing_pass") << false;
}

// The CSV text, byte for byte: row by row, every value formatted on its own by
// formatCsvNumber (so the writer's copy of a value repeated from the row above cannot change
// a digit), from the streaming path (blocks formatted in parallel, written by the writer
// thread) and from a profile in memory (the GUI's export).
void TestReports::csvTextExact() {
    QFETCH(QString, example);
    QFETCH(bool, german);
    const lpg::io::CsvFormat format = german ? lpg::io::CsvFormat::german() : lpg::io::CsvFormat{};
    std::string error;
    const auto text = lpg::io::readFile(lpg::io::examplePlanPath(example.toStdString()), error);
    QVERIFY2(text, error.c_str());
    lpg::ComputeOptions o;
    o.schedule.cycle_repeats = 3;
    o.block_size = 1000; // several blocks and writer-queue turns
    const lpgtest::Run r = lpgtest::runText(*text, o);
    QVERIFY2(r.ok(), qPrintable(lpgtest::allTexts(r.messages)));
    const lpg::Profile& p = r.c.profile;
    std::string expected = lpg::io::csvHeader(p.layout, format.separator) + "\r\n";
    char buf[64];
    for (std::size_t k = 0; k < p.size; ++k) {
        for (std::size_t c = 0; c < p.columns.size(); ++c) {
            if (c > 0)
                expected += format.separator;
            const double v = p.columns[c][static_cast<Eigen::Index>(k)] * p.layout.specs[c].scale;
            expected.append(buf, lpg::io::formatCsvNumber(buf, v, format.decimal));
            if (c == p.layout.time)
                (expected += format.separator) += p.active.sets[p.active.setAt(k)];
        }
        expected += "\r\n";
    }
    // Streaming.
    std::string streamed;
    int calls = 0;
    lpg::io::CsvWriter csv(
        [&](const char* d, std::size_t n) {
            streamed.append(d, n);
            ++calls;
            return true;
        },
        format);
    lpg::ComputeOptions so = o;
    so.keep_profile = false;
    so.threads = 2;
    const lpg::Computation c = lpg::compute(r.plan, so, &csv);
    QVERIFY(c.ok());
    QVERIFY2(csv.finish(), csv.error().c_str());
    QVERIFY(calls > 2);
    QCOMPARE(streamed.size(), expected.size());
    QVERIFY(streamed == expected);
    // A write that fails (disk full) stops the writer: no call after it, finish() says why.
    int failingCalls = 0;
    lpg::io::CsvWriter failing(
        [&](const char*, std::size_t) {
            ++failingCalls;
            return failingCalls < 2;
        },
        format);
    QVERIFY(lpg::compute(r.plan, so, &failing).ok());
    QVERIFY(!failing.finish());
    QCOMPARE(failingCalls, 2);
    QCOMPARE(failing.error(), std::string("write failed"));
    // From memory.
    const QString path = dir_.filePath("exact.csv");
    std::vector<std::size_t> reported;
    QVERIFY2(lpg::io::writeProfileCsv(p, path.toStdString(), format, error,
                                      [&](std::size_t rows, std::size_t total) {
                                          reported.push_back(rows);
                                          return total == p.size;
                                      }),
             error.c_str());
    QVERIFY(readAll(path) == expected);
    // Progress: rising, ending at every row.
    QVERIFY(!reported.empty());
    QVERIFY(std::is_sorted(reported.begin(), reported.end()));
    QCOMPARE(reported.back(), p.size);
    // Cancelled at the first report: the previous file stays as it was, no partial file.
    QVERIFY(!lpg::io::writeProfileCsv(p, path.toStdString(), format, error,
                                      [](std::size_t, std::size_t) { return false; }));
    QVERIFY2(error.find("cancelled") != std::string::npos, error.c_str());
    QVERIFY(readAll(path) == expected);
    const QString fresh = dir_.filePath("cancelled.csv");
    QVERIFY(!lpg::io::writeProfileCsv(p, fresh.toStdString(), format, error,
                                      [](std::size_t, std::size_t) { return false; }));
    QVERIFY(!QFileInfo::exists(fresh));
    QCOMPARE(QDir(dir_.path()).entryList({QStringLiteral("cancelled.csv*")}, QDir::Files).size(),
             0);
}

QTEST_GUILESS_MAIN(TestReports)
#include "test_reports.moc"
