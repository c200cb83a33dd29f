// Fleets and regions (fleet.md): the mix, annual figures and their units against numbers worked
// out by hand, the closure of the hourly load curve, the local-time calendar against the real
// DST dates of Europe/Berlin, the schedule's φ(h) and the charging windows hour by hour, the
// peaks, every scenario error of §1 with its class and key, the plan errors and plan lookup of
// io/fleetio, and the per-operating-hour use of a computed variant (the shift's idle share)
// against the shift figures.

#include "modeltest.h"

#include "fleet/fleet.h"
#include "fleet/scenario.h"
#include "io/fleetio.h"
#include "io/library.h"
#include "powertrain/powertrain.h"
#include "powertrain/powertrainjson.h"
#include "profile/compute.h"
#include "json/jsonparser.h"

#include <QtTest>

#include <QDate>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTimeZone>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace lpg;
using namespace lpg::fleet;

namespace {

json::Value parseJson(const std::string& text) {
    const json::ParseResult r = json::parse(text);
    if (!r)
        qFatal("test JSON does not parse: %s", r.error->toString().c_str());
    return r.value;
}

Scenario scenario(const std::string& text) {
    Messages m;
    Scenario s = scenarioFromJson(parseJson(text), m);
    if (!m.empty())
        qFatal("test scenario has messages: %s", qPrintable(lpgtest::allTexts(m)));
    return s;
}

Calendar utcCalendar(int year) {
    return makeCalendar(year, "UTC", [](std::int64_t) { return 0; });
}

//! |a − b| ≤ tol·|b| (tol absolute where b is 0).
bool near(double a, double b, double tol = 1e-12) {
    return std::fabs(a - b) <= tol * (b != 0 ? std::fabs(b) : 1.0);
}

QString text(double a, double b) {
    return QStringLiteral("got %1, expected %2").arg(a, 0, 'g', 17).arg(b, 0, 'g', 17);
}

#define CHECK_NEAR(a, b)                                                                           \
    do {                                                                                           \
        const double a_ = (a), b_ = (b);                                                           \
        QVERIFY2(near(a_, b_), qPrintable(text(a_, b_)));                                          \
    } while (false)

double number(const json::Value& v, std::initializer_list<std::string_view> path) {
    const json::Value* x = &v;
    for (std::string_view key : path) {
        x = x->find(key);
        if (!x)
            qFatal("no key %s", std::string(key).c_str());
    }
    return x->toNumber();
}

std::size_t idx(Carrier c) {
    return static_cast<std::size_t>(c);
}

//! The hour of the year (UTC calendar, 0-based) of a date and hour.
std::size_t utcHour(int month, int day, int hour) {
    return static_cast<std::size_t>(QDate(2030, 1, 1).daysTo(QDate(2030, month, day)) * 24 + hour);
}

//! Two classes: an excavator (two plans, diesel and battery with a charging window, weekdays
//! 7–17 with month weights) and a tractor (one plan, HVO and fuel cell, a season).
const char* kTwoClasses = R"({"format": "lpg-fleet", "version": 1, "name": "two classes",
  "year": 2030, "timezone": "UTC",
  "classes": [
   {"id": "exc", "category": "construction", "count": 100, "hours_per_year": 1000,
    "plans": [{"plan": "A", "share": 0.6}, {"plan": "B", "share": 0.4}],
    "powertrains": [{"share": 0.75, "powertrain": {"supply": "load_sensing", "drive": "diesel"}},
                    {"share": 0.25, "powertrain": {"supply": "load_sensing", "drive": "battery"},
                     "charging": {"start_h": 18, "hours": 8}}],
    "schedule": {"weekdays": [1, 2, 3, 4, 5], "start_h": 7, "end_h": 17,
                 "month_weights": [0.5, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2]}},
   {"id": "trac", "category": "agriculture", "count": 50, "hours_per_year": 400,
    "plans": [{"plan": "C"}],
    "powertrains": [{"share": 0.5, "powertrain": {"supply": "load_sensing", "drive": "hvo"}},
                    {"share": 0.5, "powertrain": {"supply": "electro_hydraulic", "drive": "fuel_cell"}}],
    "schedule": {"start_h": 6, "end_h": 20, "season": [60, 300]}}]})";

Use dieselUse(double l, double kWh, double co2) {
    Use u;
    u.diesel_l = l;
    u.diesel_kWh = kWh;
    u.co2_fossil_kg = co2;
    return u;
}

Use batteryUse(double chemical, double grid) {
    Use u;
    u.battery_chemical_kWh = chemical;
    u.grid_kWh = grid;
    return u;
}

//! The inputs chosen for kTwoClasses: [plan][powertrain].
std::vector<ClassInput> twoClassInputs() {
    ClassInput exc;
    exc.use = {{dieselUse(10, 100, 26.5), batteryUse(30, 32)},
               {dieselUse(20, 200, 53), batteryUse(40, 48)}};
    exc.battery = {false, true};
    ClassInput trac;
    Use hvo;
    hvo.hvo_l = 8;
    hvo.hvo_kWh = 76.27;
    hvo.co2_biogenic_kg = 19.44;
    Use fc;
    fc.h2_kg = 2;
    fc.h2_kWh = 2 * 120 / 3.6;
    trac.use = {{hvo, fc}};
    trac.battery = {false, false};
    return {exc, trac};
}

//! Σ w over the hours of 2030 (UTC) that the excavator's schedule allows, by calendar.
double excavatorWeightSum() {
    const double w[12] = {0.5, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2};
    double sum = 0;
    for (QDate d(2030, 1, 1); d.year() == 2030; d = d.addDays(1))
        if (d.dayOfWeek() <= 5)
            sum += 10 * w[d.month() - 1];
    return sum;
}

//! A one-class scenario with one powertrain (`drive`), `charging` (JSON or empty) and `schedule`.
std::string oneClass(double count, double hours, const std::string& drive,
                     const std::string& charging, const std::string& schedule) {
    std::string pt =
        R"({"share": 1, "powertrain": {"supply": "load_sensing", "drive": ")" + drive + "\"}";
    if (!charging.empty())
        pt += ", \"charging\": " + charging;
    pt += "}";
    std::string s = R"({"format": "lpg-fleet", "version": 1, "name": "one", "year": 2030,
      "classes": [{"id": "c1", "category": "k", "count": )" +
                    std::to_string(count) + ", \"hours_per_year\": " + std::to_string(hours) +
                    R"(, "plans": [{"plan": "A"}], "powertrains": [)" + pt + "]";
    if (!schedule.empty())
        s += ", \"schedule\": " + schedule;
    return s + "}]}";
}

ClassInput singleInput(const Use& u, bool battery) {
    ClassInput in;
    in.use = {{u}};
    in.battery = {battery};
    return in;
}

//! A message with `field` whose text names the class (if any) and the key, or a failure text.
QString findError(const Messages& m, const std::string& field, const std::string& cls,
                  const std::string& key) {
    for (const Message& msg : m.items()) {
        if (msg.severity != Severity::Error || msg.field != field)
            continue;
        const std::string where = cls.empty() ? key + ": " : classLabel(cls) + ", " + key + ": ";
        if (msg.text.find(where) == std::string::npos)
            return QStringLiteral("the message of %1 does not name \"%2\": %3")
                .arg(QString::fromStdString(field), QString::fromStdString(where),
                     QString::fromStdString(msg.text));
        if (!cls.empty() && msg.text.find("\"" + cls + "\"") == std::string::npos)
            return QStringLiteral("no class in: ") + QString::fromStdString(msg.text);
        return {};
    }
    return QStringLiteral("no error with field %1 in:\n%2")
        .arg(QString::fromStdString(field), lpgtest::allTexts(m));
}

Scenario withZone(const std::string& zone, int year) {
    Scenario s;
    s.timezone = zone;
    s.year = year;
    return s;
}

//! The hours of each local date (yday 1 …) of a calendar.
std::vector<int> hoursPerDate(const Calendar& c) {
    std::vector<int> n(static_cast<std::size_t>(c.days) + 1, 0);
    for (const Hour& h : c.hours)
        ++n[static_cast<std::size_t>(h.yday)];
    return n;
}

std::size_t findIso(const Calendar& c, const std::string& iso) {
    for (std::size_t k = 0; k < c.hours.size(); ++k)
        if (isoTime(c.hours[k]) == iso)
            return k;
    return c.hours.size();
}

//! A computed variant of a bundled example.
pt::VariantResult computeVariant(const std::string& example, const std::string& variantJson) {
    io::LoadedPlan lp = io::loadPlanFile(io::examplePlanPath(example), lpgtest::presets());
    if (!lp.ok())
        qFatal("cannot load %s", example.c_str());
    Messages m;
    const json::Value v = parseJson(variantJson);
    std::vector<pt::PowertrainConfig> variants = pt::planVariants(
        &v, nullptr, lp.plan.machine.machine->type().id, lpgtest::powertrainDefaults(), m);
    if (m.hasErrors() || variants.empty())
        qFatal("variant %s: %s", variantJson.c_str(), qPrintable(lpgtest::allTexts(m)));
    ComputeOptions opt;
    opt.keep_profile = false;
    opt.powertrains = variants;
    Computation c = compute(lp.plan, opt);
    if (!c.ok() || c.powertrain.size() != 1)
        qFatal("%s does not compute: %s", example.c_str(),
               qPrintable(lpgtest::allTexts(c.messages)));
    return c.powertrain.front();
}

void writeText(const QString& path, const std::string& content) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        qFatal("cannot write %s", qPrintable(path));
    f.write(content.data(), static_cast<qint64>(content.size()));
}

} // namespace

class TestFleet : public QObject {
    Q_OBJECT
private slots:
    void annualFiguresByHand();
    void closure();
    void berlinCalendar();
    void otherCalendars();
    void scheduleWeights();
    void scheduleErrors();
    void chargingWindows();
    void peaks();
    void scenarioErrors_data();
    void scenarioErrors();
    void planErrorsAndLookup();
    void useOfComputedVariants();
};

// §2.2–2.3 and §3: the mix Σ plan share · powertrain share · use, the annual count · hours ·
// use, the categories and the total, and the units of the summary JSON.
void TestFleet::annualFiguresByHand() {
    const Scenario s = scenario(kTwoClasses);
    const Calendar cal = utcCalendar(2030);
    Messages m;
    const FleetResult r = computeFleet(s, twoClassInputs(), cal, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(r.classes.size(), std::size_t{2});

    // exc: diesel 0.75·(0.6·10 + 0.4·20) = 10.5 l/h, 0.75·(0.6·100 + 0.4·200) = 105 kWh/h,
    // CO₂ 0.75·(0.6·26.5 + 0.4·53) = 27.825 kg/h; battery 0.25·(0.6·30 + 0.4·40) = 8.5 kWh/h
    // chemical, grid 0.25·(0.6·32 + 0.4·48) = 9.6 kWh/h.
    const Use& e = r.classes[0].per_hour;
    CHECK_NEAR(e.diesel_l, 10.5);
    CHECK_NEAR(e.diesel_kWh, 105);
    CHECK_NEAR(e.co2_fossil_kg, 27.825);
    CHECK_NEAR(e.battery_chemical_kWh, 8.5);
    CHECK_NEAR(e.grid_kWh, 9.6);
    QCOMPARE(e.hvo_l, 0.0);
    QCOMPARE(e.h2_kg, 0.0);
    // trac: HVO 0.5·8 = 4 l/h, 0.5·76.27 = 38.135 kWh/h, biogenic CO₂ 9.72 kg/h; H₂ 1 kg/h,
    // 0.5·2·120/3.6 = 33.333… kWh/h.
    const Use& t = r.classes[1].per_hour;
    CHECK_NEAR(t.hvo_l, 4);
    CHECK_NEAR(t.hvo_kWh, 38.135);
    CHECK_NEAR(t.co2_biogenic_kg, 9.72);
    CHECK_NEAR(t.h2_kg, 1);
    CHECK_NEAR(t.h2_kWh, 100.0 / 3);
    QCOMPARE(t.diesel_l, 0.0);
    QCOMPARE(t.grid_kWh, 0.0);

    // Annual: exc 100 · 1000 = 1e5 h, trac 50 · 400 = 2e4 h.
    CHECK_NEAR(r.classes[0].annual.operating_h, 1e5);
    CHECK_NEAR(r.classes[0].annual.use.diesel_l, 1.05e6);
    CHECK_NEAR(r.classes[0].annual.use.grid_kWh, 9.6e5);
    CHECK_NEAR(r.classes[1].annual.operating_h, 2e4);
    CHECK_NEAR(r.classes[1].annual.use.hvo_l, 8e4);
    CHECK_NEAR(r.classes[1].annual.use.h2_kg, 2e4);
    QCOMPARE(r.categories, (std::vector<std::string>{"construction", "agriculture"}));
    CHECK_NEAR(r.total.machines, 150);
    CHECK_NEAR(r.total.operating_h, 1.2e5);

    // The summary JSON in its units: l, TWh (1 TWh = 1e9 kWh), t.
    const json::Value j = resultJson(s, r, cal);
    QCOMPARE(j.find("format")->toString(), std::string("lpg-fleet-result"));
    QCOMPARE(number(j, {"version"}), 1.0);
    QCOMPARE(number(j, {"year"}), 2030.0);
    QCOMPARE(j.find("scenario")->toString(), std::string("two classes"));
    const json::Array& classes = j.find("classes")->toArray();
    QCOMPARE(classes.size(), std::size_t{2});
    QCOMPARE(classes[0].find("id")->toString(), std::string("exc"));
    QCOMPARE(classes[0].find("category")->toString(), std::string("construction"));
    QCOMPARE(number(classes[0], {"count"}), 100.0);
    QCOMPARE(number(classes[0], {"hours_per_year"}), 1000.0);
    CHECK_NEAR(number(classes[0], {"per_hour", "diesel_l"}), 10.5);
    CHECK_NEAR(number(classes[0], {"per_hour", "grid_kWh"}), 9.6);
    CHECK_NEAR(number(classes[1], {"per_hour", "h2_kWh"}), 100.0 / 3);
    const auto annual = [&](std::size_t c, std::string_view key) {
        return number(classes[c], {"annual", key});
    };
    CHECK_NEAR(annual(0, "diesel_l"), 1.05e6);
    CHECK_NEAR(annual(0, "diesel_TWh"), 105 * 1e5 * 1e-9);
    CHECK_NEAR(annual(0, "grid_TWh"), 9.6e5 * 1e-9);
    CHECK_NEAR(annual(0, "co2_fossil_t"), 27.825 * 1e5 / 1e3);
    QCOMPARE(annual(0, "hvo_l"), 0.0);
    QCOMPARE(annual(0, "h2_t"), 0.0);
    QCOMPARE(annual(0, "co2_biogenic_t"), 0.0);
    CHECK_NEAR(annual(1, "hvo_l"), 8e4);
    CHECK_NEAR(annual(1, "hvo_TWh"), 38.135 * 2e4 * 1e-9);
    CHECK_NEAR(annual(1, "h2_t"), 20);
    CHECK_NEAR(annual(1, "h2_TWh"), 100.0 / 3 * 2e4 * 1e-9);
    CHECK_NEAR(annual(1, "co2_biogenic_t"), 194.4);
    QCOMPARE(annual(1, "diesel_TWh"), 0.0);
    QCOMPARE(annual(1, "grid_TWh"), 0.0);
    // Categories equal their one class each; the total is the sum.
    const json::Value& cats = *j.find("categories");
    CHECK_NEAR(number(cats, {"construction", "diesel_l"}), 1.05e6);
    CHECK_NEAR(number(cats, {"construction", "grid_TWh"}), 9.6e-4);
    CHECK_NEAR(number(cats, {"agriculture", "h2_TWh"}), 100.0 / 3 * 2e-5);
    QCOMPARE(number(cats, {"agriculture", "diesel_l"}), 0.0);
    const json::Value& total = *j.find("total");
    CHECK_NEAR(number(total, {"diesel_l"}), 1.05e6);
    CHECK_NEAR(number(total, {"diesel_TWh"}), 0.0105);
    CHECK_NEAR(number(total, {"hvo_l"}), 8e4);
    CHECK_NEAR(number(total, {"hvo_TWh"}), 38.135 * 2e-5);
    CHECK_NEAR(number(total, {"grid_TWh"}), 9.6e-4);
    CHECK_NEAR(number(total, {"h2_t"}), 20);
    CHECK_NEAR(number(total, {"co2_fossil_t"}), 2782.5);
    CHECK_NEAR(number(total, {"co2_biogenic_t"}), 194.4);
    for (const char* carrier : {"diesel_MW", "hvo_MW", "grid_MW", "h2_MW"}) {
        const json::Value* p = j.find("peaks")->find(carrier);
        QVERIFY2(p && p->find("value") && p->find("time"), carrier);
    }
}

// §2.5: Σ hourly == annual to 1e-9 relative, for every carrier and class (summed here), in UTC
// and in Europe/Berlin, and for a battery-only class whose charging window wraps the year.
void TestFleet::closure() {
    Messages zm;
    const Calendar berlin = io::scenarioCalendar(withZone("Europe/Berlin", 2030), zm);
    QVERIFY2(!zm.hasErrors(), qPrintable(lpgtest::allTexts(zm)));
    const auto check = [](const FleetResult& r) {
        for (const ClassResult& c : r.classes)
            for (std::size_t k = 0; k < kCarrierCount; ++k) {
                double sum = 0;
                for (double x : c.hourly[k])
                    sum += x;
                const double a = c.annual.use.energy(static_cast<Carrier>(k));
                if (a == 0 ? sum != 0 : std::fabs(sum - a) > 1e-9 * a)
                    return QStringLiteral("carrier %1: Σ hourly %2, annual %3")
                        .arg(k)
                        .arg(sum, 0, 'g', 17)
                        .arg(a, 0, 'g', 17);
            }
        return QString();
    };
    for (const Calendar& cal : {utcCalendar(2030), berlin}) {
        Messages m;
        const FleetResult r = computeFleet(scenario(kTwoClasses), twoClassInputs(), cal, m);
        QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
        const QString bad = check(r);
        QVERIFY2(bad.isEmpty(), qPrintable(bad));
        QVERIFY(r.closure_residual <= 1e-9);
        // The grid reaches the hourly curve (the battery's charging), not 0 everywhere.
        double grid = 0;
        for (double x : r.total_hourly[idx(Carrier::Grid)])
            grid += x;
        QVERIFY(near(grid, 9.6e5, 1e-9));
    }
    // A battery class working every day 20–24 h with a 6-hour window from 23 h: every window
    // crosses midnight, the last one into the first hours of the year.
    const Scenario s = scenario(oneClass(7, 1000, "battery", R"({"start_h": 23, "hours": 6})",
                                         R"({"start_h": 20, "end_h": 24})"));
    Messages m;
    const FleetResult r = computeFleet(s, {singleInput(batteryUse(40, 44.4), true)}, berlin, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    const QString bad = check(r);
    QVERIFY2(bad.isEmpty(), qPrintable(bad));
    CHECK_NEAR(r.classes[0].annual.use.grid_kWh, 7 * 1000 * 44.4);
}

// §2.4: the real hours of 2030 in Europe/Berlin (CET/CEST, switching on the last Sundays of March
// and October at 01:00 UTC), labelled in local time.
void TestFleet::berlinCalendar() {
    Messages m;
    const Calendar c = io::scenarioCalendar(withZone("Europe/Berlin", 2030), m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(c.hours.size(), std::size_t{8760});
    QCOMPARE(c.days, 365);
    const std::vector<int> n = hoursPerDate(c);
    const int mar31 = QDate(2030, 3, 31).dayOfYear();
    const int oct27 = QDate(2030, 10, 27).dayOfYear();
    for (int d = 1; d <= 365; ++d) {
        const int expected = d == mar31 ? 23 : d == oct27 ? 25 : 24;
        QVERIFY2(n[static_cast<std::size_t>(d)] == expected,
                 qPrintable(QStringLiteral("day %1: %2 hours").arg(d).arg(n[std::size_t(d)])));
    }
    QCOMPARE(isoTime(c.hours.front()), std::string("2030-01-01T00:00:00+01:00"));
    QCOMPARE(isoTime(c.hours.back()), std::string("2030-12-31T23:00:00+01:00"));
    // The year starts at local midnight: 2029-12-31T23:00Z.
    QCOMPARE(c.hours.front().utc,
             QDateTime(QDate(2029, 12, 31), QTime(23, 0), QTimeZone::utc()).toSecsSinceEpoch());
    // Spring: 01:00+01:00 is followed by 03:00+02:00 (02:00 does not exist).
    const std::size_t spring = findIso(c, "2030-03-31T01:00:00+01:00");
    QVERIFY(spring < c.hours.size());
    QCOMPARE(isoTime(c.hours[spring + 1]), std::string("2030-03-31T03:00:00+02:00"));
    QCOMPARE(c.hours[spring + 1].offset_s, 7200);
    QCOMPARE(c.hours[spring + 1].local_h, 3.0);
    QCOMPARE(c.hours[spring + 1].utc - c.hours[spring].utc, std::int64_t{3600});
    QCOMPARE(findIso(c, "2030-03-31T02:00:00+01:00"), c.hours.size());
    QCOMPARE(findIso(c, "2030-03-31T02:00:00+02:00"), c.hours.size());
    // Autumn: 02:00+02:00 then 02:00+01:00 (02:00 twice), then 03:00+01:00.
    const std::size_t autumn = findIso(c, "2030-10-27T02:00:00+02:00");
    QVERIFY(autumn < c.hours.size());
    QCOMPARE(isoTime(c.hours[autumn - 1]), std::string("2030-10-27T01:00:00+02:00"));
    QCOMPARE(isoTime(c.hours[autumn + 1]), std::string("2030-10-27T02:00:00+01:00"));
    QCOMPARE(isoTime(c.hours[autumn + 2]), std::string("2030-10-27T03:00:00+01:00"));
    QCOMPARE(c.hours[autumn].local_h, 2.0);
    QCOMPARE(c.hours[autumn + 1].local_h, 2.0);
    // The switch instants in UTC: 2030-03-31T01:00Z and 2030-10-27T01:00Z.
    QCOMPARE(c.hours[spring + 1].utc,
             QDateTime(QDate(2030, 3, 31), QTime(1, 0), QTimeZone::utc()).toSecsSinceEpoch());
    QCOMPARE(c.hours[autumn + 1].utc,
             QDateTime(QDate(2030, 10, 27), QTime(1, 0), QTimeZone::utc()).toSecsSinceEpoch());
    // Every hour: consecutive, and its labels agree with Qt's own conversion to local time.
    const QTimeZone tz("Europe/Berlin");
    for (std::size_t k = 0; k < c.hours.size(); k += 7) {
        const Hour& h = c.hours[k];
        if (k > 0)
            QCOMPARE(h.utc - c.hours[k - 1].utc, std::int64_t{3600} * 1);
        const QDateTime local = QDateTime::fromSecsSinceEpoch(h.utc, tz);
        QCOMPARE(h.offset_s, local.offsetFromUtc());
        QCOMPARE(h.month, local.date().month());
        QCOMPARE(h.weekday, local.date().dayOfWeek());
        QCOMPARE(h.yday, local.date().dayOfYear());
        QCOMPARE(h.local_h, local.time().hour() + local.time().minute() / 60.0);
        QCOMPARE(QString::fromStdString(isoTime(h)), local.toString(Qt::ISODate));
    }
    // The schedule follows local time: [2, 3) h every day allows 365 hours (none on 31 March,
    // two on 27 October).
    const Scenario s = scenario(oneClass(1, 100, "diesel", "", R"({"start_h": 2, "end_h": 3})"));
    Messages fm;
    const FleetResult r = computeFleet(s, {singleInput(dieselUse(1, 10, 0), false)}, c, fm);
    QVERIFY2(!fm.hasErrors(), qPrintable(lpgtest::allTexts(fm)));
    QCOMPARE(r.classes[0].allowed_hours, 365.0);
    QVERIFY(r.classes[0].hourly[idx(Carrier::Diesel)][autumn] > 0);
    QCOMPARE(r.classes[0].hourly[idx(Carrier::Diesel)][autumn + 1],
             r.classes[0].hourly[idx(Carrier::Diesel)][autumn]);
    for (std::size_t k = spring - 1; k <= spring + 2; ++k)
        QCOMPARE(r.classes[0].hourly[idx(Carrier::Diesel)][k], 0.0);
}

// A leap year, UTC, an unknown zone and synthetic offset functions.
void TestFleet::otherCalendars() {
    Messages m;
    const Calendar leap = io::scenarioCalendar(withZone("Europe/Berlin", 2028), m);
    QCOMPARE(leap.hours.size(), std::size_t{8784});
    QCOMPARE(leap.days, 366);
    QVERIFY(findIso(leap, "2028-02-29T12:00:00+01:00") < leap.hours.size());
    const Calendar utc = io::scenarioCalendar(withZone("UTC", 2030), m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    QCOMPARE(utc.hours.size(), std::size_t{8760});
    for (const Hour& h : utc.hours)
        QCOMPARE(h.offset_s, 0);
    QCOMPARE(isoTime(utc.hours.front()), std::string("2030-01-01T00:00:00+00:00"));
    QCOMPARE(isoTime(utc.hours[utcHour(7, 4, 13)]), std::string("2030-07-04T13:00:00+00:00"));
    QCOMPARE(utc.hours.front().utc,
             QDateTime(QDate(2030, 1, 1), QTime(0, 0), QTimeZone::utc()).toSecsSinceEpoch());
    QCOMPARE(utc.hours[0].weekday, 2); // 2030-01-01 is a Tuesday
    QCOMPARE(utc.hours[utcHour(12, 31, 23)].yday, 365);

    Messages bad;
    const Calendar none = io::scenarioCalendar(withZone("Mars/Olympus_Mons", 2030), bad);
    QVERIFY(none.hours.empty());
    QVERIFY(bad.hasErrors());
    QCOMPARE(bad.items().front().field, std::string("timezone"));
    QVERIFY(bad.items().front().text.find("timezone") != std::string::npos);
    QVERIFY(bad.items().front().text.find("Mars/Olympus_Mons") != std::string::npos);

    // A fixed offset of −05:30.
    const Calendar west = makeCalendar(2030, "X", [](std::int64_t) { return -19800; });
    QCOMPARE(west.hours.size(), std::size_t{8760});
    QCOMPARE(isoTime(west.hours.front()), std::string("2030-01-01T00:00:00-05:30"));
    QCOMPARE(west.hours.front().utc,
             QDateTime(QDate(2030, 1, 1), QTime(5, 30), QTimeZone::utc()).toSecsSinceEpoch());
    QCOMPARE(isoTime(west.hours.back()), std::string("2030-12-31T23:00:00-05:30"));
    // Summer time from 2030-06-01T00:00Z to the end: 1 June has 23 hours, and the year ends at
    // local midnight +01:00, one hour early (8759 hours).
    const std::int64_t jun1 =
        QDateTime(QDate(2030, 6, 1), QTime(0, 0), QTimeZone::utc()).toSecsSinceEpoch();
    const Calendar dst =
        makeCalendar(2030, "Y", [jun1](std::int64_t u) { return u >= jun1 ? 3600 : 0; });
    QCOMPARE(dst.hours.size(), std::size_t{8759});
    const std::size_t k = findIso(dst, "2030-05-31T23:00:00+00:00");
    QVERIFY(k < dst.hours.size());
    QCOMPARE(isoTime(dst.hours[k + 1]), std::string("2030-06-01T01:00:00+01:00"));
    QCOMPARE(hoursPerDate(dst)[static_cast<std::size_t>(QDate(2030, 6, 1).dayOfYear())], 23);
    QCOMPARE(isoTime(dst.hours.back()), std::string("2030-12-31T23:00:00+01:00"));
}

// §2.4: φ(h) = hours_per_year · w(h) / Σ_H w, checked hour by hour; a season over the year end.
void TestFleet::scheduleWeights() {
    const Scenario s = scenario(kTwoClasses);
    const Calendar cal = utcCalendar(2030);
    Messages m;
    const FleetResult r = computeFleet(s, twoClassInputs(), cal, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    const double sumW = excavatorWeightSum();
    QCOMPARE(r.classes[0].allowed_hours, 2610.0); // 261 weekdays in 2030 (52 weeks and a Tuesday)
    // exc's diesel in hour h: count · φ(h) · 105 kWh.
    const auto diesel = [&](std::size_t h) { return r.classes[0].hourly[idx(Carrier::Diesel)][h]; };
    const double phiJan = 1000 * 0.5 / sumW, phiMay = 1000 * 1.0 / sumW, phiDec = 1000 * 2.0 / sumW;
    CHECK_NEAR(diesel(utcHour(1, 1, 7)), 100 * phiJan * 105);  // Tuesday 07:00, first hour
    CHECK_NEAR(diesel(utcHour(1, 1, 16)), 100 * phiJan * 105); // the last one
    QCOMPARE(diesel(utcHour(1, 1, 6)), 0.0);
    QCOMPARE(diesel(utcHour(1, 1, 17)), 0.0);                   // end_h is exclusive
    QCOMPARE(diesel(utcHour(1, 5, 10)), 0.0);                   // Saturday
    QCOMPARE(diesel(utcHour(1, 6, 10)), 0.0);                   // Sunday
    CHECK_NEAR(diesel(utcHour(5, 15, 12)), 100 * phiMay * 105); // Wednesday
    CHECK_NEAR(diesel(utcHour(12, 31, 8)), 100 * phiDec * 105); // Tuesday
    // The exc's battery grid never appears in working hours (it is charged from 18 h).
    QCOMPARE(r.classes[0].hourly[idx(Carrier::Grid)][utcHour(5, 15, 12)], 0.0);
    // trac: days 60 … 300 (1 March … 27 October), 6–20 h: 241 · 14 = 3374 hours at φ = 400/3374.
    QCOMPARE(r.classes[1].allowed_hours, 3374.0);
    const auto hvo = [&](std::size_t h) { return r.classes[1].hourly[idx(Carrier::Hvo)][h]; };
    CHECK_NEAR(hvo(utcHour(3, 1, 6)), 50 * 400.0 / 3374 * 38.135);
    CHECK_NEAR(hvo(utcHour(10, 27, 19)), 50 * 400.0 / 3374 * 38.135);
    QCOMPARE(hvo(utcHour(2, 28, 12)), 0.0);
    QCOMPARE(hvo(utcHour(10, 28, 12)), 0.0);
    QCOMPARE(hvo(utcHour(3, 1, 20)), 0.0);

    // A season over the year end, [335, 31] = 1 December … 31 January: 62 days · 24 h.
    const Scenario w = scenario(oneClass(3, 1488, "diesel", "", R"({"season": [335, 31]})"));
    Messages wm;
    const FleetResult wr = computeFleet(w, {singleInput(dieselUse(1, 10, 0), false)}, cal, wm);
    QVERIFY2(!wm.hasErrors(), qPrintable(lpgtest::allTexts(wm)));
    QCOMPARE(wr.classes[0].allowed_hours, 1488.0);
    const auto& d = wr.classes[0].hourly[idx(Carrier::Diesel)];
    CHECK_NEAR(d[utcHour(1, 31, 23)], 3 * 1.0 * 10); // φ = 1488/1488 = 1
    CHECK_NEAR(d[utcHour(12, 1, 0)], 30);
    QCOMPARE(d[utcHour(2, 1, 0)], 0.0);
    QCOMPARE(d[utcHour(11, 30, 23)], 0.0);
}

// hours_per_year above Σ w / max w, and a schedule that allows no hour, are errors naming the
// class and the key; the result is empty.
void TestFleet::scheduleErrors() {
    const Calendar cal = utcCalendar(2030);
    const double maxHours = excavatorWeightSum() / 2; // the largest weight is December's 2
    for (const double hours : {maxHours, maxHours + 0.5}) {
        std::string doc = kTwoClasses;
        const std::string from = R"("hours_per_year": 1000)";
        doc.replace(doc.find(from), from.size(),
                    "\"hours_per_year\": " + QString::number(hours, 'g', 17).toStdString());
        Messages m;
        const FleetResult r = computeFleet(scenario(doc), twoClassInputs(), cal, m);
        if (hours == maxHours) { // φ(h) = 1 in December: allowed
            QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
            CHECK_NEAR(r.classes[0].hourly[idx(Carrier::Diesel)][utcHour(12, 2, 7)], 100 * 105);
        } else {
            const QString e = findError(m, "exc.hours_per_year", "exc", "hours_per_year");
            QVERIFY2(e.isEmpty(), qPrintable(e));
            QVERIFY(r.classes.empty());
        }
    }
    // Saturdays and Sundays in a season of one Friday (1 March 2030, day 60); all weights 0.
    for (const char* schedule : {R"({"weekdays": [6, 7], "season": [60, 60]})",
                                 R"({"month_weights": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]})"}) {
        Messages m;
        const FleetResult r = computeFleet(scenario(oneClass(1, 10, "diesel", "", schedule)),
                                           {singleInput(dieselUse(1, 10, 0), false)}, cal, m);
        const QString e = findError(m, "c1.schedule", "c1", "schedule");
        QVERIFY2(e.isEmpty(), qPrintable(e));
        QVERIFY(r.classes.empty());
    }
}

// §2.4: a battery variant's grid energy of the working hours of a date, spread evenly over
// `hours` real hours from the date's first hour at or after start_h.
void TestFleet::chargingWindows() {
    const Calendar cal = utcCalendar(2030);
    const Use battery = batteryUse(90, 100);
    // Every day 8–10 h, 365 h a year: φ = 365/730 = 0.5, so each date's grid energy is
    // 2 · 0.5 · 100 = 100 kWh, charged in 22, 23, 0, 1 h (25 kWh each).
    {
        const Scenario s = scenario(oneClass(1, 365, "battery", R"({"start_h": 21.5, "hours": 4})",
                                             R"({"start_h": 8, "end_h": 10})"));
        Messages m;
        const FleetResult r = computeFleet(s, {singleInput(battery, true)}, cal, m);
        QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
        const auto& g = r.classes[0].hourly[idx(Carrier::Grid)];
        for (std::size_t h = 0; h < g.size(); ++h) {
            const int hod = static_cast<int>(h % 24);
            const double expected = hod == 22 || hod == 23 || hod == 0 || hod == 1 ? 25.0 : 0.0;
            QVERIFY2(near(g[h], expected),
                     qPrintable(QStringLiteral("hour %1: ").arg(h) + text(g[h], expected)));
        }
    }
    // Only 31 December (day 365): its window 22 h … 02 h wraps to the year's first hours.
    {
        const Scenario s =
            scenario(oneClass(1, 2, "battery", R"({"start_h": 22, "hours": 4})",
                              R"({"start_h": 8, "end_h": 10, "season": [365, 365]})"));
        Messages m;
        const FleetResult r = computeFleet(s, {singleInput(battery, true)}, cal, m);
        QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
        const auto& g = r.classes[0].hourly[idx(Carrier::Grid)];
        const std::vector<std::size_t> window = {utcHour(12, 31, 22), utcHour(12, 31, 23), 0, 1};
        for (std::size_t h = 0; h < g.size(); ++h) {
            const bool in = std::find(window.begin(), window.end(), h) != window.end();
            QVERIFY2(near(g[h], in ? 50.0 : 0.0),
                     qPrintable(QStringLiteral("hour %1: ").arg(h) + text(g[h], in ? 50 : 0)));
        }
    }
    // The default window: from end_h (10 h), 8 hours: 10 … 17 h at 100/8 kWh.
    {
        const Scenario s =
            scenario(oneClass(1, 365, "battery", "", R"({"start_h": 8, "end_h": 10})"));
        Messages m;
        const FleetResult r = computeFleet(s, {singleInput(battery, true)}, cal, m);
        QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
        const auto& g = r.classes[0].hourly[idx(Carrier::Grid)];
        for (std::size_t h = 0; h < 48; ++h) {
            const std::size_t hod = h % 24;
            const double expected = hod >= 10 && hod < 18 ? 12.5 : 0.0;
            QVERIFY2(near(g[h], expected),
                     qPrintable(QStringLiteral("hour %1: ").arg(h) + text(g[h], expected)));
        }
    }
    // A cable (not a battery variant): the grid stays in the working hours, 0.5 · 100 kWh.
    {
        const Scenario s = scenario(oneClass(1, 365, "grid", "", R"({"start_h": 8, "end_h": 10})"));
        Messages m;
        const FleetResult r = computeFleet(s, {singleInput(batteryUse(0, 100), false)}, cal, m);
        QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
        const auto& g = r.classes[0].hourly[idx(Carrier::Grid)];
        for (std::size_t h = 0; h < 48; ++h) {
            const std::size_t hod = h % 24;
            const double expected = hod == 8 || hod == 9 ? 50.0 : 0.0;
            QVERIFY2(near(g[h], expected),
                     qPrintable(QStringLiteral("hour %1: ").arg(h) + text(g[h], expected)));
        }
    }
}

// §3: the peak is the first hour of the maximum of the total, in MW.
void TestFleet::peaks() {
    const Scenario s = scenario(kTwoClasses);
    const Calendar cal = utcCalendar(2030);
    Messages m;
    const FleetResult r = computeFleet(s, twoClassInputs(), cal, m);
    QVERIFY2(!m.hasErrors(), qPrintable(lpgtest::allTexts(m)));
    const double sumW = excavatorWeightSum();
    // Diesel: the December weekdays carry weight 2; the first is Monday 2 December, 07:00.
    const fleet::Peak& d = r.peaks[idx(Carrier::Diesel)];
    QCOMPARE(d.hour, utcHour(12, 2, 7));
    CHECK_NEAR(d.MW, 100 * 1000 * 2 / sumW * 105 / 1000);
    // HVO and H₂: the tractor's uniform season; its first hour is 1 March, 06:00.
    QCOMPARE(r.peaks[idx(Carrier::Hvo)].hour, utcHour(3, 1, 6));
    CHECK_NEAR(r.peaks[idx(Carrier::Hvo)].MW, 50 * 400 / 3374.0 * 38.135 / 1000);
    QCOMPARE(r.peaks[idx(Carrier::H2)].hour, utcHour(3, 1, 6));
    CHECK_NEAR(r.peaks[idx(Carrier::H2)].MW, 50 * 400 / 3374.0 * (100.0 / 3) / 1000);
    // Grid: a December weekday's charge, 100 · (1000 · 2 / Σw) · 10 h · 9.6 kWh over 8 hours;
    // the first such hour is 1 January 00:00, where Tuesday 31 December's window wraps to.
    const fleet::Peak& g = r.peaks[idx(Carrier::Grid)];
    QCOMPARE(g.hour, std::size_t{0});
    CHECK_NEAR(g.MW, 100 * (1000 * 2 / sumW) * 10 * 9.6 / 8 / 1000);
    const json::Value j = resultJson(s, r, cal);
    CHECK_NEAR(number(j, {"peaks", "diesel_MW", "value"}), d.MW);
    QCOMPARE(j.find("peaks")->find("diesel_MW")->find("time")->toString(),
             std::string("2030-12-02T07:00:00+00:00"));
    QCOMPARE(j.find("peaks")->find("grid_MW")->find("time")->toString(),
             std::string("2030-01-01T00:00:00+00:00"));
    QCOMPARE(j.find("peaks")->find("h2_MW")->find("time")->toString(),
             std::string("2030-03-01T06:00:00+00:00"));
    // Without any H₂ the peak is 0 at the first hour.
    Messages m2;
    const FleetResult r2 = computeFleet(scenario(oneClass(1, 10, "diesel", "", "")),
                                        {singleInput(dieselUse(1, 10, 0), false)}, cal, m2);
    QCOMPARE(r2.peaks[idx(Carrier::H2)].MW, 0.0);
    QCOMPARE(r2.peaks[idx(Carrier::H2)].hour, std::size_t{0});
}

// §1: every error names the class and the key (field "<class>.<key>").
void TestFleet::scenarioErrors_data() {
    QTest::addColumn<QString>("from");
    QTest::addColumn<QString>("to");
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("cls");
    QTest::addColumn<QString>("key");
    const auto row = [](const char* name, const char* from, const char* to, const char* field,
                        const char* cls, const char* key) {
        QTest::newRow(name) << from << to << field << cls << key;
    };
    row("unknown top key", R"("year": 2030,)", R"("year": 2030, "colour": 1,)", "colour", "",
        "colour");
    row("unknown class key", R"("count": 100,)", R"("count": 100, "colour": 1,)", "exc.colour",
        "exc", "colour");
    row("unknown plan key", R"({"plan": "C"})", R"({"plan": "C", "weight": 1})",
        "trac.plans[1].weight", "trac", "plans[1].weight");
    row("unknown powertrain key", R"("drive": "diesel"}})", R"("drive": "diesel"}, "colour": 1})",
        "exc.powertrains[1].colour", "exc", "powertrains[1].colour");
    row("unknown charging key", R"("hours": 8})", R"("hours": 8, "power_kW": 50})",
        "exc.powertrains[2].charging.power_kW", "exc", "powertrains[2].charging.power_kW");
    row("unknown schedule key", R"("end_h": 17,)", R"("end_h": 17, "hours": 3,)",
        "exc.schedule.hours", "exc", "schedule.hours");
    row("count < 0", R"("count": 100)", R"("count": -1)", "exc.count", "exc", "count");
    row("hours < 0", R"("hours_per_year": 400)", R"("hours_per_year": -5)", "trac.hours_per_year",
        "trac", "hours_per_year");
    row("plan shares 0.9", R"("share": 0.4})", R"("share": 0.3})", "exc.plans", "exc", "plans");
    row("plan shares 1.1", R"("share": 0.4})", R"("share": 0.5})", "exc.plans", "exc", "plans");
    row("powertrain shares 0.95", R"("share": 0.25)", R"("share": 0.2)", "exc.powertrains", "exc",
        "powertrains");
    row("powertrain shares 1.5", R"({"share": 0.5, "powertrain": {"supply": "load_sensing")",
        R"({"share": 1.0, "powertrain": {"supply": "load_sensing")", "trac.powertrains", "trac",
        "powertrains");
    row("plan share missing", R"({"plan": "B", "share": 0.4})", R"({"plan": "B"})",
        "exc.plans[2].share", "exc", "plans[2].share");
    row("end_h < start_h", R"("end_h": 17,)", R"("end_h": 6,)", "exc.schedule.end_h", "exc",
        "schedule.end_h");
    row("end_h == start_h", R"("end_h": 17,)", R"("end_h": 7,)", "exc.schedule.end_h", "exc",
        "schedule.end_h");
    row("end_h > 24", R"("end_h": 17,)", R"("end_h": 25,)", "exc.schedule.end_h", "exc",
        "schedule.end_h");
    row("11 month weights", "[0.5, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2]",
        "[0.5, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]", "exc.schedule.month_weights", "exc",
        "schedule.month_weights");
    row("13 month weights", "[0.5, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2]",
        "[0.5, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2, 1]", "exc.schedule.month_weights", "exc",
        "schedule.month_weights");
    row("negative month weight", "[0.5, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2]",
        "[0.5, 1, -1, 1, 1, 1, 1, 1, 1, 1, 1, 2]", "exc.schedule.month_weights[3]", "exc",
        "schedule.month_weights[3]");
    row("season day 0", "[60, 300]", "[0, 300]", "trac.schedule.season[1]", "trac",
        "schedule.season[1]");
    row("season day 367", "[60, 300]", "[60, 367]", "trac.schedule.season[2]", "trac",
        "schedule.season[2]");
    row("season not a pair", "[60, 300]", "[60]", "trac.schedule.season", "trac",
        "schedule.season");
    row("weekday 8", "[1, 2, 3, 4, 5]", "[1, 2, 8]", "exc.schedule.weekdays[3]", "exc",
        "schedule.weekdays[3]");
    row("weekday twice", "[1, 2, 3, 4, 5]", "[1, 2, 2]", "exc.schedule.weekdays[3]", "exc",
        "schedule.weekdays[3]");
    row("charging hours 0", R"("hours": 8})", R"("hours": 0})", "exc.powertrains[2].charging.hours",
        "exc", "powertrains[2].charging.hours");
    row("charging start 24", R"("start_h": 18)", R"("start_h": 24)",
        "exc.powertrains[2].charging.start_h", "exc", "powertrains[2].charging.start_h");
    row("duplicate class id", R"("id": "trac")", R"("id": "exc")", "classes[2].id", "",
        "classes[2].id");
    row("wrong format", R"("format": "lpg-fleet")", R"("format": "lpg-plan")", "format", "",
        "format");
    row("version 2", R"("version": 1)", R"("version": 2)", "version", "", "version");
    row("missing format", R"("format": "lpg-fleet", )", "", "format", "", "format");
    row("missing version", R"("version": 1, )", "", "version", "", "version");
    row("missing name", R"("name": "two classes",)", "", "name", "", "name");
    row("missing year", R"("year": 2030,)", "", "year", "", "year");
    row("missing classes", R"("classes": [)", R"("groups": [)", "classes", "", "classes");
    row("missing class id", R"("id": "trac", )", "", "classes[2].id", "", "classes[2].id");
    row("missing category", R"("category": "agriculture", )", "", "trac.category", "trac",
        "category");
    row("missing count", R"("count": 50, )", "", "trac.count", "trac", "count");
    row("missing hours_per_year", R"("hours_per_year": 400,)", "", "trac.hours_per_year", "trac",
        "hours_per_year");
    row("missing plans", R"("plans": [{"plan": "C"}],)", "", "trac.plans", "trac", "plans");
    row("missing plan", R"({"plan": "C"})", R"({"share": 1})", "trac.plans[1].plan", "trac",
        "plans[1].plan");
    row("missing powertrains", R"("powertrains": [{"share": 0.5,)", R"("drives": [{"share": 0.5,)",
        "trac.powertrains", "trac", "powertrains");
    row("missing powertrain",
        R"({"share": 0.75, "powertrain": {"supply": "load_sensing", "drive": "diesel"}})",
        R"({"share": 0.75})", "exc.powertrains[1].powertrain", "exc", "powertrains[1].powertrain");
}

void TestFleet::scenarioErrors() {
    QFETCH(QString, from);
    QFETCH(QString, to);
    QFETCH(QString, field);
    QFETCH(QString, cls);
    QFETCH(QString, key);
    std::string doc = kTwoClasses;
    const std::string f = from.toStdString();
    const std::size_t at = doc.find(f);
    QVERIFY2(at != std::string::npos && doc.find(f, at + 1) == std::string::npos,
             qPrintable("not exactly once in the scenario: " + from));
    doc.replace(at, f.size(), to.toStdString());
    const json::ParseResult p = json::parse(doc);
    QVERIFY2(p, qPrintable("the row's document does not parse: " +
                           QString::fromStdString(p ? std::string() : p.error->toString())));
    Messages m;
    scenarioFromJson(p.value, m);
    const QString e = findError(m, field.toStdString(), cls.toStdString(), key.toStdString());
    QVERIFY2(e.isEmpty(), qPrintable(e));
}

// io/fleetio: a broken plan gives its own message prefixed by the class; charging on a
// non-battery variant; a plan found by example id and by relative path gives the same figures.
void TestFleet::planErrorsAndLookup() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(QDir(dir.path()).mkpath("plans"));
    // A copy of a bundled example, and a broken plan (an unknown key in its machine).
    const std::string example = io::examplePlanPath("material_handler_cycle");
    QVERIFY(QFile::copy(QString::fromStdString(example), dir.filePath("plans/mh.lpg.json")));
    QFile src(QString::fromStdString(example));
    QVERIFY(src.open(QIODevice::ReadOnly));
    std::string broken = src.readAll().toStdString();
    const std::string fmt = "\"format\"";
    broken.insert(broken.find(fmt), "\"bogus_key\": 1, ");
    writeText(dir.filePath("broken.lpg.json"), broken);
    const io::LoadedPlan direct =
        io::loadPlanFile(dir.filePath("broken.lpg.json").toStdString(), lpgtest::presets());
    QVERIFY(!direct.ok());
    std::string ownText;
    for (const Message& msg : direct.messages.items())
        if (msg.severity == Severity::Error)
            ownText = msg.text;
    QVERIFY(!ownText.empty());

    const auto scenarioWith = [](const std::string& plan, const std::string& extra) {
        return R"({"format": "lpg-fleet", "version": 1, "name": "io", "year": 2030,
          "classes": [{"id": "mh", "category": "industry", "count": 10, "hours_per_year": 1000,
            "plans": [{"plan": ")" +
               plan + R"("}],
            "powertrains": [{"share": 1, "powertrain": {"supply": "load_sensing", "drive": "diesel"})" +
               extra + "}]}]}";
    };
    // The broken plan, by a relative path.
    {
        writeText(dir.filePath("a.lpg-fleet.json"), scenarioWith("broken.lpg.json", ""));
        const io::FleetRun run =
            io::runFleetFile(dir.filePath("a.lpg-fleet.json").toStdString(), 1);
        QVERIFY(!run.ok());
        bool found = false;
        for (const Message& msg : run.messages.items())
            if (msg.severity == Severity::Error &&
                msg.text == classLabel("mh") + ", plan \"broken.lpg.json\": " + ownText) {
                found = true;
                QVERIFY2(msg.field.rfind("mh.plans[1]", 0) == 0, msg.field.c_str());
            }
        QVERIFY2(found, qPrintable(QString::fromStdString(ownText) + "\nnot in\n" +
                                   lpgtest::allTexts(run.messages)));
        QVERIFY(run.result.classes.empty());
    }
    // A charging window on a diesel variant.
    {
        writeText(dir.filePath("b.lpg-fleet.json"),
                  scenarioWith("material_handler_cycle", R"(, "charging": {"hours": 4})"));
        const io::FleetRun run =
            io::runFleetFile(dir.filePath("b.lpg-fleet.json").toStdString(), 1);
        QVERIFY(!run.ok());
        const QString e =
            findError(run.messages, "mh.powertrains[1].charging", "mh", "powertrains[1], charging");
        QVERIFY2(e.isEmpty(), qPrintable(e));
    }
    // An unknown time zone.
    {
        std::string text = scenarioWith("material_handler_cycle", "");
        text.replace(text.find("\"year\""), 0, R"("timezone": "Europe/Atlantis", )");
        writeText(dir.filePath("c.lpg-fleet.json"), text);
        const io::FleetRun run =
            io::runFleetFile(dir.filePath("c.lpg-fleet.json").toStdString(), 1);
        QVERIFY(!run.ok());
        QCOMPARE(run.messages.items().front().field, std::string("timezone"));
        QVERIFY(run.messages.items().front().text.find("timezone") != std::string::npos);
    }
    // By example id, by a relative path with a directory, by an absolute path: the same figures.
    std::vector<double> litres;
    for (const std::string& plan :
         {std::string("material_handler_cycle"), std::string("plans/mh.lpg.json"),
          dir.filePath("plans/mh.lpg.json").toStdString()}) {
        writeText(dir.filePath("d.lpg-fleet.json"), scenarioWith(plan, ""));
        const io::FleetRun run =
            io::runFleetFile(dir.filePath("d.lpg-fleet.json").toStdString(), 1);
        QVERIFY2(run.ok(), qPrintable(lpgtest::allTexts(run.messages)));
        litres.push_back(run.result.classes.at(0).annual.use.diesel_l);
    }
    QVERIFY(litres[0] > 0);
    QCOMPARE(litres[1], litres[0]);
    QCOMPARE(litres[2], litres[0]);

    // The class's "machine" acts as the plan's own: an example id with {"scale_to_mass": 22000}
    // gives the figures of a copy of the plan whose machine says so.
    QFile exc(QString::fromStdString(io::examplePlanPath("excavator_truck_loading")));
    QVERIFY(exc.open(QIODevice::ReadOnly));
    std::string scaled = exc.readAll().toStdString();
    const std::string machine = R"("machine": {"preset": "excavator_20t"})";
    QVERIFY(scaled.find(machine) != std::string::npos);
    scaled.replace(scaled.find(machine), machine.size(),
                   R"("machine": {"preset": "excavator_20t", "scale_to_mass": 22000})");
    writeText(dir.filePath("plans/exc22.lpg.json"), scaled);
    const auto excavator = [&](const std::string& plan, const std::string& override) {
        std::string text = scenarioWith(plan, "");
        if (!override.empty())
            text.replace(text.find("\"plans\""), 0, "\"machine\": " + override + ", ");
        writeText(dir.filePath("e.lpg-fleet.json"), text);
        const io::FleetRun run =
            io::runFleetFile(dir.filePath("e.lpg-fleet.json").toStdString(), 1);
        if (!run.ok())
            qWarning("%s", qPrintable(lpgtest::allTexts(run.messages)));
        return run.ok() ? run.result.classes.at(0).per_hour.diesel_l : -1.0;
    };
    const double plain = excavator("excavator_truck_loading", "");
    const double overridden = excavator("excavator_truck_loading", R"({"scale_to_mass": 22000})");
    const double copy = excavator("plans/exc22.lpg.json", "");
    QVERIFY(plain > 0 && overridden > 0);
    QVERIFY2(overridden != plain, qPrintable(text(overridden, plain)));
    QCOMPARE(overridden, copy);
}

// §2.1: the use of one operating hour of a computed variant, against its shift figures.
void TestFleet::useOfComputedVariants() {
    // work_share 1: the per-hour figures of a working hour.
    const pt::VariantResult full = computeVariant(
        "material_handler_cycle", R"({"supply": "load_sensing", "drive": "diesel"})");
    const Use u = useOf(full);
    QVERIFY(full.figures.fuel_l > 0);
    CHECK_NEAR(u.diesel_l, full.figures.fuel_l);
    // Diesel EN 590: 0.832 kg/l, 43.0 MJ/kg, 2.65 kg CO₂/l (powertrain.md §2.3).
    QVERIFY(near(u.diesel_kWh, u.diesel_l * 0.832 * 43.0 / 3.6, 1e-12));
    QVERIFY(near(u.co2_fossil_kg, u.diesel_l * 2.65, 1e-12));
    QCOMPARE(u.hvo_l, 0.0);
    QCOMPARE(u.grid_kWh, 0.0);

    // work_share 0.5 of an 8-hour shift: shift_fuel_l = fuel_l · 4 + idle · 4, so the idle
    // litres per hour are shift_fuel_l / 4 − fuel_l and the operating hour burns
    // 0.5 · fuel_l + 0.5 · idle.
    const pt::VariantResult half = computeVariant(
        "material_handler_cycle",
        R"({"supply": "load_sensing", "drive": "diesel", "shift": {"hours": 8, "work_share": 0.5}})");
    CHECK_NEAR(half.figures.fuel_l, full.figures.fuel_l); // a working hour is the same
    const double idle = half.figures.shift_fuel_l / 4 - half.figures.fuel_l;
    QVERIFY2(idle > 0 && idle < half.figures.fuel_l, qPrintable(QString::number(idle)));
    const Use h = useOf(half);
    QVERIFY(near(h.diesel_l, 0.5 * half.figures.fuel_l + 0.5 * idle, 1e-12));
    QVERIFY(near(h.diesel_kWh, h.diesel_l * 0.832 * 43.0 / 3.6, 1e-12));

    // HVO: litres in hvo_l, biogenic CO₂ 2.43 kg/l, no fossil.
    const pt::VariantResult hvo =
        computeVariant("material_handler_cycle", R"({"supply": "load_sensing", "drive": "hvo"})");
    const Use hu = useOf(hvo);
    CHECK_NEAR(hu.hvo_l, hvo.figures.fuel_l);
    QVERIFY(near(hu.hvo_kWh, hu.hvo_l * 0.78 * 44.0 / 3.6, 1e-12));
    QVERIFY(near(hu.co2_biogenic_kg, hu.hvo_l * 2.43, 1e-12));
    QCOMPARE(hu.diesel_l, 0.0);
    QCOMPARE(hu.co2_fossil_kg, 0.0);

    // Battery, work_share 1: the grid figure of a working hour.
    const pt::VariantResult bat = computeVariant(
        "material_handler_cycle", R"({"supply": "load_sensing", "drive": "battery"})");
    const Use bu = useOf(bat);
    QVERIFY(bat.figures.grid_kWh > 0);
    CHECK_NEAR(bu.grid_kWh, bat.figures.grid_kWh);
    CHECK_NEAR(bu.battery_chemical_kWh, bat.figures.battery_chemical_kWh);
    QCOMPARE(bu.diesel_l, 0.0);
}

QTEST_GUILESS_MAIN(TestFleet)
#include "test_fleet.moc"
