#include "fleet/fleet.h"

#include "core/civil.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "powertrain/components.h"
#include "powertrain/powertrain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace lpg::fleet {

std::string_view carrierKey(Carrier c) {
    switch (c) {
    case Carrier::Diesel:
        return "diesel";
    case Carrier::Hvo:
        return "hvo";
    case Carrier::Grid:
        return "grid";
    case Carrier::H2:
        return "h2";
    }
    return {};
}

double Use::energy(Carrier c) const {
    switch (c) {
    case Carrier::Diesel:
        return diesel_kWh;
    case Carrier::Hvo:
        return hvo_kWh;
    case Carrier::Grid:
        return grid_kWh;
    case Carrier::H2:
        return h2_kWh;
    }
    return 0;
}

Use& Use::add(const Use& o, double w) {
    diesel_l += w * o.diesel_l;
    diesel_kWh += w * o.diesel_kWh;
    hvo_l += w * o.hvo_l;
    hvo_kWh += w * o.hvo_kWh;
    battery_chemical_kWh += w * o.battery_chemical_kWh;
    grid_kWh += w * o.grid_kWh;
    h2_kg += w * o.h2_kg;
    h2_kWh += w * o.h2_kWh;
    co2_fossil_kg += w * o.co2_fossil_kg;
    co2_biogenic_kg += w * o.co2_biogenic_kg;
    return *this;
}

Use useOf(const pt::VariantResult& r) {
    const pt::ShiftFigures& f = r.figures;
    Use u;
    if (f.op_fuel_kg > 0) {
        const pt::FuelData fuel = pt::fuelData(pt::burnedFuel(r.config));
        const double litres = fuel.rho_kg_l > 0 ? f.op_fuel_kg / fuel.rho_kg_l : 0.0;
        const double kWh = f.op_fuel_kg * fuel.LHV_J_kg / 3.6e6;
        if (pt::burnedFuel(r.config) == pt::Fuel::Hvo) {
            u.hvo_l = litres;
            u.hvo_kWh = kWh;
        } else {
            u.diesel_l = litres;
            u.diesel_kWh = kWh;
        }
        u.co2_fossil_kg = litres * fuel.co2_fossil_kg_l;
        u.co2_biogenic_kg = litres * fuel.co2_biogenic_kg_l;
    }
    u.h2_kg = f.op_h2_kg;
    u.h2_kWh = f.op_h2_kg * pt::kH2LHV / 3.6e6;
    u.battery_chemical_kWh = f.op_battery_chemical_kWh;
    u.grid_kWh = f.op_grid_kWh;
    return u;
}

// --- calendar --------------------------------------------------------------------------------

namespace {

constexpr std::int64_t kDay = 86400;

using civil::civilFromDays;
using civil::daysFromCivil;
using civil::floorDiv;

//! The UTC instant of a local wall time (the earlier one where a wall time repeats).
std::int64_t utcOfLocal(std::int64_t local, const std::function<int(std::int64_t)>& offsetAt) {
    std::int64_t u = local - offsetAt(local);
    u = local - offsetAt(u);
    return u;
}

} // namespace

Calendar makeCalendar(int year, const std::string& zone,
                      const std::function<int(std::int64_t utc)>& offsetAt) {
    Calendar c;
    c.year = year;
    c.zone = zone;
    const std::int64_t d0 = daysFromCivil(year, 1, 1);
    const std::int64_t d1 = daysFromCivil(year + 1, 1, 1);
    c.days = static_cast<int>(d1 - d0);
    const std::int64_t u0 = utcOfLocal(d0 * kDay, offsetAt);
    const std::int64_t u1 = utcOfLocal(d1 * kDay, offsetAt);
    const std::int64_t n = std::max<std::int64_t>(0, (u1 - u0) / 3600);
    c.hours.resize(static_cast<std::size_t>(n));
    for (std::int64_t k = 0; k < n; ++k) {
        Hour& h = c.hours[static_cast<std::size_t>(k)];
        h.utc = u0 + 3600 * k;
        h.offset_s = offsetAt(h.utc);
        const std::int64_t local = h.utc + h.offset_s;
        const std::int64_t day = floorDiv(local, kDay);
        const civil::Date cv = civilFromDays(day);
        h.month = cv.m;
        h.yday = static_cast<int>(day - d0 + 1);
        h.weekday = static_cast<int>(((day % 7) + 7 + 3) % 7 + 1); // 1970-01-01 was a Thursday
        h.local_h = static_cast<double>(local - day * kDay) / 3600.0;
    }
    return c;
}

std::string isoTime(const Hour& h) {
    const std::int64_t local = h.utc + h.offset_s;
    const std::int64_t day = floorDiv(local, kDay);
    const civil::Date cv = civilFromDays(day);
    const std::int64_t sod = local - day * kDay;
    const int off = std::abs(h.offset_s);
    char buf[48];
    std::snprintf(buf, sizeof buf, "%04lld-%02d-%02dT%02d:%02d:%02d%c%02d:%02d",
                  static_cast<long long>(cv.y), cv.m, cv.d, static_cast<int>(sod / 3600),
                  static_cast<int>(sod / 60 % 60), static_cast<int>(sod % 60),
                  h.offset_s < 0 ? '-' : '+', off / 3600, off / 60 % 60);
    return buf;
}

// --- computation -----------------------------------------------------------------------------

namespace {

void classError(Messages& m, const FleetClass& c, const std::string& key, const std::string& text,
                const char* code) {
    m.add({Severity::Error, classLabel(c.id) + ", " + key + ": " + text, -1, c.id + "." + key,
           std::nullopt, code});
}

//! The schedule's weight of every hour (0 outside it).
std::vector<double> scheduleWeights(const WorkSchedule& s, const Calendar& cal) {
    std::vector<double> w(cal.hours.size(), 0.0);
    for (std::size_t k = 0; k < cal.hours.size(); ++k) {
        const Hour& h = cal.hours[k];
        if (h.local_h < s.start_h || h.local_h >= s.end_h)
            continue;
        if (std::find(s.weekdays.begin(), s.weekdays.end(), h.weekday) == s.weekdays.end())
            continue;
        if (s.season) {
            const auto [first, last] = *s.season;
            const bool in = first <= last ? h.yday >= first && h.yday <= last
                                          : h.yday >= first || h.yday <= last;
            if (!in)
                continue;
        }
        w[k] = s.month_weights[static_cast<std::size_t>(h.month - 1)];
    }
    return w;
}

//! For every local date, the first hour of the date starting at or after `start_h`; a date
//! without one starts at the next date's first hour (the last date wraps to the first).
std::vector<std::size_t> chargingStarts(const Calendar& cal, double start_h) {
    const std::size_t n = cal.hours.size();
    std::vector<std::size_t> first(static_cast<std::size_t>(cal.days) + 1, n);
    for (std::size_t k = n; k-- > 0;)
        first[static_cast<std::size_t>(cal.hours[k].yday - 1)] = k;
    std::vector<std::size_t> start(static_cast<std::size_t>(cal.days), 0);
    for (std::size_t d = 0; d < start.size(); ++d) {
        std::size_t k = first[d];
        while (k < n && static_cast<std::size_t>(cal.hours[k].yday - 1) == d &&
               cal.hours[k].local_h < start_h)
            ++k;
        start[d] = k < n ? k : 0;
    }
    return start;
}

void addHourly(std::array<std::vector<double>, kCarrierCount>& into,
               const std::array<std::vector<double>, kCarrierCount>& from) {
    for (std::size_t c = 0; c < kCarrierCount; ++c) {
        if (into[c].size() < from[c].size())
            into[c].resize(from[c].size(), 0.0);
        for (std::size_t k = 0; k < from[c].size(); ++k)
            into[c][k] += from[c][k];
    }
}

void addAnnual(Annual& into, const Annual& a) {
    into.use.add(a.use, 1.0);
    into.operating_h += a.operating_h;
    into.machines += a.machines;
}

} // namespace

FleetResult computeFleet(const Scenario& s, const std::vector<ClassInput>& inputs,
                         const Calendar& cal, Messages& messages) {
    FleetResult r;
    const std::size_t n = cal.hours.size();
    if (inputs.size() != s.classes.size())
        return r;
    bool failed = false;
    for (std::size_t ci = 0; ci < s.classes.size(); ++ci) {
        const FleetClass& c = s.classes[ci];
        const ClassInput& in = inputs[ci];
        ClassResult cr;
        // Mix (§2.2): per powertrain over the plans, then over the powertrains.
        std::vector<Use> perPt(c.powertrains.size());
        for (std::size_t p = 0; p < c.plans.size() && p < in.use.size(); ++p)
            for (std::size_t j = 0; j < perPt.size() && j < in.use[p].size(); ++j)
                perPt[j].add(in.use[p][j], c.plans[p].share);
        for (std::size_t j = 0; j < perPt.size(); ++j)
            cr.per_hour.add(perPt[j], c.powertrains[j].share);
        // Annual (§2.3).
        const double opH = c.count * c.hours_per_year;
        cr.annual.use.add(cr.per_hour, opH);
        cr.annual.operating_h = opH;
        cr.annual.machines = c.count;
        // Hourly (§2.4): φ(h) = hours_per_year · w(h) / Σ_H w.
        const std::vector<double> w = scheduleWeights(c.schedule, cal);
        double sumW = 0, maxW = 0;
        for (double x : w) {
            sumW += x;
            maxW = std::max(maxW, x);
            cr.allowed_hours += x > 0 ? 1.0 : 0.0;
        }
        if (opH > 0 && sumW <= 0) {
            classError(messages, c, "schedule",
                       translate("Fleet", "allows no hour of the year (weekdays, hours, month "
                                          "weights and season leave nothing)"),
                       "fleet.schedule");
            failed = true;
            continue;
        }
        const double maxHours = maxW > 0 ? sumW / maxW : 0.0;
        if (c.hours_per_year > maxHours * (1 + 1e-12)) {
            classError(messages, c, "hours_per_year",
                       substitute(translate("Fleet", "%1 h is more than the schedule allows: at "
                                                     "most %2 h (Σ month weight over the allowed "
                                                     "hours / the largest weight)"),
                                  {formatNumber(c.hours_per_year), formatRounded(maxHours, 8)}),
                       "fleet.hours");
            failed = true;
            continue;
        }
        for (auto& h : cr.hourly)
            h.assign(n, 0.0);
        if (opH > 0) {
            const double scale = c.count * c.hours_per_year / sumW; // × w(h) × use = kWh in h
            // Working-time use of every carrier; the grid of battery variants goes to charging.
            std::array<double, kCarrierCount> working{};
            for (std::size_t j = 0; j < perPt.size(); ++j) {
                const bool battery = j < in.battery.size() && in.battery[j];
                for (std::size_t k = 0; k < kCarrierCount; ++k) {
                    const Carrier car = static_cast<Carrier>(k);
                    if (battery && car == Carrier::Grid)
                        continue;
                    working[k] += c.powertrains[j].share * perPt[j].energy(car);
                }
            }
            for (std::size_t k = 0; k < kCarrierCount; ++k)
                if (working[k] != 0)
                    for (std::size_t h = 0; h < n; ++h)
                        cr.hourly[k][h] = scale * w[h] * working[k];
            std::vector<double>& grid = cr.hourly[static_cast<std::size_t>(Carrier::Grid)];
            for (std::size_t j = 0; j < perPt.size(); ++j) {
                if (!(j < in.battery.size() && in.battery[j]))
                    continue;
                const double g = c.powertrains[j].share * perPt[j].grid_kWh * scale;
                if (g == 0)
                    continue;
                const Charging ch = c.powertrains[j].charging.value_or(Charging{});
                const std::vector<std::size_t> starts =
                    chargingStarts(cal, ch.start_h.value_or(c.schedule.end_h));
                std::vector<double> perDate(static_cast<std::size_t>(cal.days), 0.0);
                for (std::size_t h = 0; h < n; ++h)
                    perDate[static_cast<std::size_t>(cal.hours[h].yday - 1)] += g * w[h];
                for (std::size_t d = 0; d < perDate.size(); ++d) {
                    if (perDate[d] == 0)
                        continue;
                    const double each = perDate[d] / ch.hours;
                    for (int i = 0; i < ch.hours; ++i)
                        grid[(starts[d] + static_cast<std::size_t>(i)) % n] += each;
                }
            }
        }
        // Closure (§2.5).
        for (std::size_t k = 0; k < kCarrierCount; ++k) {
            double sum = 0;
            for (double x : cr.hourly[k])
                sum += x;
            const double a = cr.annual.use.energy(static_cast<Carrier>(k));
            const double rel = a != 0 ? std::fabs(sum - a) / std::fabs(a) : std::fabs(sum);
            r.closure_residual = std::max(r.closure_residual, rel);
        }
        // Category.
        auto it = std::find(r.categories.begin(), r.categories.end(), c.category);
        std::size_t cat = static_cast<std::size_t>(it - r.categories.begin());
        if (it == r.categories.end()) {
            r.categories.push_back(c.category);
            r.category_annual.emplace_back();
            r.category_hourly.emplace_back();
        }
        addAnnual(r.category_annual[cat], cr.annual);
        addHourly(r.category_hourly[cat], cr.hourly);
        addAnnual(r.total, cr.annual);
        addHourly(r.total_hourly, cr.hourly);
        r.classes.push_back(std::move(cr));
    }
    if (failed)
        return FleetResult{};
    if (r.closure_residual > 1e-9)
        messages.add({Severity::Error,
                      substitute(translate("Fleet", "the hourly load curve does not add up to the "
                                                    "annual figures (relative residual %1)"),
                                 {formatRounded(r.closure_residual, 3)}),
                      -1, "", std::nullopt, "fleet.closure"});
    for (std::size_t k = 0; k < kCarrierCount; ++k) {
        auto& h = r.total_hourly[k];
        h.resize(n, 0.0);
        Peak p;
        for (std::size_t i = 0; i < n; ++i)
            if (h[i] * 1e-3 > p.MW) {
                p.MW = h[i] * 1e-3;
                p.hour = i;
            }
        r.peaks[k] = p;
    }
    for (auto& ch : r.category_hourly)
        for (auto& h : ch)
            h.resize(n, 0.0);
    return r;
}

// --- outputs ---------------------------------------------------------------------------------

namespace {

json::Value perHourJson(const Use& u) {
    json::Value o{json::Object{}};
    o.set("diesel_l", u.diesel_l);
    o.set("diesel_kWh", u.diesel_kWh);
    o.set("hvo_l", u.hvo_l);
    o.set("hvo_kWh", u.hvo_kWh);
    o.set("battery_chemical_kWh", u.battery_chemical_kWh);
    o.set("grid_kWh", u.grid_kWh);
    o.set("h2_kg", u.h2_kg);
    o.set("h2_kWh", u.h2_kWh);
    o.set("co2_fossil_kg", u.co2_fossil_kg);
    o.set("co2_biogenic_kg", u.co2_biogenic_kg);
    return o;
}

//! The annual keys of §3 (and the added ones) with their values.
struct AnnualColumn {
    const char* key;
    const char* unit;
    double (*value)(const Annual&);
};

constexpr double kTWh = 1e-9; // kWh → TWh

const AnnualColumn kAnnualColumns[] = {
    {"diesel_l", "l", [](const Annual& a) { return a.use.diesel_l; }},
    {"diesel_TWh", "TWh", [](const Annual& a) { return a.use.diesel_kWh * kTWh; }},
    {"hvo_l", "l", [](const Annual& a) { return a.use.hvo_l; }},
    {"hvo_TWh", "TWh", [](const Annual& a) { return a.use.hvo_kWh * kTWh; }},
    {"grid_TWh", "TWh", [](const Annual& a) { return a.use.grid_kWh * kTWh; }},
    {"h2_t", "t", [](const Annual& a) { return a.use.h2_kg * 1e-3; }},
    {"h2_TWh", "TWh", [](const Annual& a) { return a.use.h2_kWh * kTWh; }},
    {"co2_fossil_t", "t", [](const Annual& a) { return a.use.co2_fossil_kg * 1e-3; }},
    {"co2_biogenic_t", "t", [](const Annual& a) { return a.use.co2_biogenic_kg * 1e-3; }},
    {"battery_chemical_TWh", "TWh",
     [](const Annual& a) { return a.use.battery_chemical_kWh * kTWh; }},
    {"operating_h", "h", [](const Annual& a) { return a.operating_h; }},
};

json::Value annualJson(const Annual& a) {
    json::Value o{json::Object{}};
    for (const AnnualColumn& c : kAnnualColumns)
        o.set(c.key, c.value(a));
    o.set("machines", a.machines);
    return o;
}

//! Appends every part (GCC 12 warns falsely on chains of std::string operator+).
void append(std::string& out, std::initializer_list<std::string_view> parts) {
    for (std::string_view p : parts)
        out.append(p);
}

std::string number(double v) {
    std::string s;
    appendShortest(s, std::isfinite(v) ? v : 0.0);
    return s;
}

std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos)
        return s;
    std::string q = "\"";
    for (char ch : s) {
        if (ch == '"')
            q += '"';
        q += ch;
    }
    return q + "\"";
}

} // namespace

json::Value resultJson(const Scenario& s, const FleetResult& r, const Calendar& cal) {
    json::Value o{json::Object{}};
    o.set("format", "lpg-fleet-result");
    o.set("version", 1);
    o.set("scenario", s.name);
    o.set("year", s.year);
    o.set("timezone", s.timezone);
    o.set("hours", static_cast<double>(cal.hours.size()));
    json::Array classes;
    for (std::size_t i = 0; i < r.classes.size(); ++i) {
        const FleetClass& c = s.classes[i];
        json::Value v{json::Object{}};
        v.set("id", c.id);
        v.set("category", c.category);
        v.set("count", c.count);
        v.set("hours_per_year", c.hours_per_year);
        v.set("per_hour", perHourJson(r.classes[i].per_hour));
        v.set("annual", annualJson(r.classes[i].annual));
        classes.push_back(std::move(v));
    }
    o.set("classes", json::Value(std::move(classes)));
    json::Value cats{json::Object{}};
    for (std::size_t i = 0; i < r.categories.size(); ++i)
        cats.set(r.categories[i], annualJson(r.category_annual[i]));
    o.set("categories", std::move(cats));
    o.set("total", annualJson(r.total));
    json::Value peaks{json::Object{}};
    for (std::size_t k = 0; k < kCarrierCount; ++k) {
        json::Value p{json::Object{}};
        p.set("value", r.peaks[k].MW);
        p.set("time",
              cal.hours.empty() ? json::Value() : json::Value(isoTime(cal.hours[r.peaks[k].hour])));
        peaks.set(std::string(carrierKey(static_cast<Carrier>(k))) + "_MW", std::move(p));
    }
    o.set("peaks", std::move(peaks));
    o.set("closure_residual", r.closure_residual);
    return o;
}

std::string hourlyCsv(const Scenario& s, const FleetResult& r, const Calendar& cal, GroupBy by) {
    std::vector<const std::array<std::vector<double>, kCarrierCount>*> groups = {&r.total_hourly};
    std::string out = "time";
    for (std::size_t k = 0; k < kCarrierCount; ++k)
        append(out, {",", carrierKey(static_cast<Carrier>(k)), "_MW"});
    const auto addGroups = [&](const std::string& name,
                               const std::array<std::vector<double>, kCarrierCount>& h) {
        groups.push_back(&h);
        for (std::size_t k = 0; k < kCarrierCount; ++k) {
            std::string column = name;
            append(column, {":", carrierKey(static_cast<Carrier>(k)), "_MW"});
            append(out, {",", csvField(column)});
        }
    };
    if (by == GroupBy::Class)
        for (std::size_t i = 0; i < r.classes.size(); ++i)
            addGroups(s.classes[i].id, r.classes[i].hourly);
    else if (by == GroupBy::Category)
        for (std::size_t i = 0; i < r.categories.size(); ++i)
            addGroups(r.categories[i], r.category_hourly[i]);
    out += "\n";
    out.reserve(out.size() + cal.hours.size() * (26 + groups.size() * 4 * 18));
    for (std::size_t h = 0; h < cal.hours.size(); ++h) {
        out += isoTime(cal.hours[h]);
        for (const auto* g : groups)
            for (std::size_t k = 0; k < kCarrierCount; ++k) {
                out += ',';
                appendShortest(out, h < (*g)[k].size() ? (*g)[k][h] * 1e-3 : 0.0);
            }
        out += '\n';
    }
    return out;
}

std::string annualCsv(const Scenario& s, const FleetResult& r, const Calendar& cal) {
    std::string out = "section,id,category,machines,hours_per_year";
    for (const AnnualColumn& c : kAnnualColumns)
        out += std::string(",") + c.key;
    out += ",peak_MW,peak_time\n";
    const auto row = [&](const char* section, const std::string& id, const std::string& cat,
                         const Annual& a, const std::string& hpy) {
        append(out,
               {section, ",", csvField(id), ",", csvField(cat), ",", number(a.machines), ",", hpy});
        for (const AnnualColumn& c : kAnnualColumns)
            append(out, {",", number(c.value(a))});
        out += ",,\n";
    };
    for (std::size_t i = 0; i < r.classes.size(); ++i)
        row("class", s.classes[i].id, s.classes[i].category, r.classes[i].annual,
            number(s.classes[i].hours_per_year));
    for (std::size_t i = 0; i < r.categories.size(); ++i)
        row("category", r.categories[i], r.categories[i], r.category_annual[i], "");
    row("total", "total", "", r.total, "");
    for (std::size_t k = 0; k < kCarrierCount; ++k) {
        append(out, {"peak,", carrierKey(static_cast<Carrier>(k)), "_MW,,,"});
        out.append(std::size(kAnnualColumns) + 1, ',');
        append(out,
               {number(r.peaks[k].MW), ",",
                cal.hours.empty() ? std::string() : isoTime(cal.hours[r.peaks[k].hour]), "\n"});
    }
    return out;
}

std::string annualTable(const Scenario& s, const FleetResult& r, const Calendar& cal) {
    struct Col {
        std::string head;
        double (*value)(const Annual&);
    };
    const std::vector<Col> cols = {
        {translate("Fleet", "machines"), [](const Annual& a) { return a.machines; }},
        {translate("Fleet", "operating h"), [](const Annual& a) { return a.operating_h; }},
        {translate("Fleet", "diesel l"), [](const Annual& a) { return a.use.diesel_l; }},
        {translate("Fleet", "diesel TWh"), [](const Annual& a) { return a.use.diesel_kWh * kTWh; }},
        {translate("Fleet", "HVO l"), [](const Annual& a) { return a.use.hvo_l; }},
        {translate("Fleet", "HVO TWh"), [](const Annual& a) { return a.use.hvo_kWh * kTWh; }},
        {translate("Fleet", "grid TWh"), [](const Annual& a) { return a.use.grid_kWh * kTWh; }},
        {translate("Fleet", "H₂ t"), [](const Annual& a) { return a.use.h2_kg * 1e-3; }},
        {translate("Fleet", "H₂ TWh"), [](const Annual& a) { return a.use.h2_kWh * kTWh; }},
        {translate("Fleet", "CO₂ fossil t"),
         [](const Annual& a) { return a.use.co2_fossil_kg * 1e-3; }},
        {translate("Fleet", "CO₂ biogenic t"),
         [](const Annual& a) { return a.use.co2_biogenic_kg * 1e-3; }},
    };
    std::vector<std::vector<std::string>> rows;
    rows.push_back({translate("Fleet", "class / category")});
    for (const Col& c : cols)
        rows.back().push_back(c.head);
    const auto add = [&](const std::string& name, const Annual& a) {
        std::vector<std::string> row = {name};
        for (const Col& c : cols)
            row.push_back(formatRounded(c.value(a), 4));
        rows.push_back(std::move(row));
    };
    for (std::size_t i = 0; i < r.classes.size(); ++i)
        add(s.classes[i].id + " (" + s.classes[i].category + ")", r.classes[i].annual);
    for (std::size_t i = 0; i < r.categories.size(); ++i)
        add("Σ " + r.categories[i], r.category_annual[i]);
    add(translate("Fleet", "total"), r.total);
    // Column widths in code points (the headings have ², ₂ …).
    const auto width = [](const std::string& t) {
        std::size_t n = 0;
        for (unsigned char ch : t)
            n += (ch & 0xC0) != 0x80;
        return n;
    };
    std::vector<std::size_t> w(rows.front().size(), 0);
    for (const auto& row : rows)
        for (std::size_t i = 0; i < row.size(); ++i)
            w[i] = std::max(w[i], width(row[i]));
    std::string out =
        substitute(translate("Fleet", "fleet: %1, %2 (%3, %4 h)"),
                   {s.name, std::to_string(s.year), s.timezone, std::to_string(cal.hours.size())}) +
        "\n";
    for (std::size_t ri = 0; ri < rows.size(); ++ri) {
        const auto& row = rows[ri];
        for (std::size_t i = 0; i < row.size(); ++i) {
            const std::string pad(w[i] - width(row[i]), ' ');
            if (i > 0)
                out += "  ";
            append(out, i == 0 ? std::initializer_list<std::string_view>{row[i], pad}
                               : std::initializer_list<std::string_view>{pad, row[i]});
        }
        out += "\n";
    }
    out += translate("Fleet", "peak hour of the total:") + "\n";
    const std::string at = translate("Fleet", "at");
    for (std::size_t k = 0; k < kCarrierCount; ++k) {
        append(out, {"  ", carrierKey(static_cast<Carrier>(k)), ": ",
                     formatRounded(r.peaks[k].MW, 6), " MW"});
        if (!cal.hours.empty())
            append(out, {" ", at, " ", isoTime(cal.hours[r.peaks[k].hour])});
        out += '\n';
    }
    return out;
}

} // namespace lpg::fleet
