#include "summarywriter.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "io/files.h"
#include "profile/summaryfields.h"
#include "json/jsonwriter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace lpg::io {

namespace {

class CsvBuilder {
public:
    explicit CsvBuilder(CsvFormat f)
        : f_(f) {}
    CsvBuilder& text(const std::string& s) {
        sep();
        appendCsvText(out_, s, f_.separator);
        return *this;
    }
    CsvBuilder& num(double v) {
        sep();
        appendCsvNumber(out_, std::isfinite(v) ? v : 0.0, f_.decimal);
        return *this;
    }
    CsvBuilder& opt(const std::optional<double>& v) {
        if (v)
            return num(*v);
        sep();
        return *this;
    }
    void endRow() {
        out_ += "\r\n";
        first_ = true;
    }
    void blank() { out_ += "\r\n"; }
    std::string str() const { return out_; }

private:
    void sep() {
        if (!first_)
            out_ += f_.separator;
        first_ = false;
    }
    CsvFormat f_;
    std::string out_;
    bool first_ = true;
};

json::Value num(double v) {
    return json::Value(std::isfinite(v) ? v : 0.0);
}
json::Value opt(const std::optional<double>& v) {
    return v ? num(*v) : json::Value();
}

//! One figure of a variant: its group in §6.2 ("per_hour", "per_cycle_kJ", "shift", …), key,
//! unit and value (NaN: does not apply).
struct Quantity {
    const char* group;
    std::string key;
    const char* unit;
    double value;
};

std::vector<Quantity> quantities(const pt::VariantResult& r) {
    const pt::ShiftFigures& f = r.figures;
    const pt::Ledger& L = r.ledger;
    const double perCycle = r.cycles > 0 ? 1e-3 / r.cycles : 1e-3; // J → kJ per cycle
    std::vector<Quantity> q = {
        {"per_hour", "fuel_l", "l", f.fuel_l},
        {"per_hour", "fuel_kg", "kg", f.fuel_kg},
        {"per_hour", "co2_fossil_kg", "kg", f.co2_fossil_kg},
        {"per_hour", "co2_biogenic_kg", "kg", f.co2_biogenic_kg},
        {"per_hour", "battery_terminal_kWh", "kWh", f.battery_terminal_kWh},
        {"per_hour", "battery_chemical_kWh", "kWh", f.battery_chemical_kWh},
        {"per_hour", "grid_kWh", "kWh", f.grid_kWh},
        {"per_hour", "h2_kg", "kg", f.h2_kg},
        {"per_hour", "h2_kg_soc_corrected", "kg", f.h2_kg_soc_corrected},
        {"per_hour", "prime_mover_mean_kW", "kW", f.prime_mover_mean_kW},
        {"per_hour", "prime_mover_peak_kW", "kW", f.prime_mover_peak_kW},
        {"per_hour", "engine_load_factor", "", f.engine_load_factor},
        {"per_cycle_kJ", "carrier", "kJ", L.carrier * perCycle},
        {"per_cycle_kJ", "work", "kJ", L.work * perCycle},
        {"per_cycle_kJ", "recoverable", "kJ", L.recoverable * perCycle},
        {"per_cycle_kJ", "recovered", "kJ", L.recovered * perCycle},
        {"per_cycle_kJ", "curtailed", "kJ",
         L.loss[static_cast<std::size_t>(pt::Loss::Curtailed)] * perCycle},
        {"per_cycle_kJ", "aux", "kJ", L.aux * perCycle},
        {"per_cycle_kJ", "standby", "kJ", L.standby * perCycle},
    };
    for (std::size_t l = 0; l < pt::kLossCount; ++l)
        if (static_cast<pt::Loss>(l) != pt::Loss::Curtailed)
            q.push_back({"per_cycle_kJ", std::string(pt::lossKey(static_cast<pt::Loss>(l))), "kJ",
                         L.loss[l] * perCycle});
    const std::vector<Quantity> shift = {
        {"shift", "fuel_l", "l", f.shift_fuel_l},
        {"shift", "battery_kWh_bol", "kWh", f.battery_kWh_bol},
        {"shift", "battery_kWh_eol", "kWh", f.battery_kWh_eol},
        {"shift", "battery_mass_kg", "kg", f.battery_mass_kg},
        {"shift", "battery_volume_l", "l", f.battery_volume_l},
        {"shift", "peak_c_rate", "1/h", f.peak_c_rate},
        {"shift", "c_rate_60s", "1/h", f.c_rate_60s},
        {"shift", "soc_min", "", f.soc_min},
        {"shift", "fc_rating_kW", "kW", f.fc_rating_kW},
        {"shift", "h2_kg", "kg", f.shift_h2_kg},
        {"shift", "h2_tank_mass_kg", "kg", f.h2_tank_mass_kg},
        {"shift", "h2_tank_volume_l", "l", f.h2_tank_volume_l},
    };
    q.insert(q.end(), shift.begin(), shift.end());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    q.push_back(
        {"saving_vs_first", "carrier_energy", "", r.saving_carrier ? *r.saving_carrier : nan});
    q.push_back({"saving_vs_first", "fuel", "", r.saving_fuel ? *r.saving_fuel : nan});
    q.push_back({"", "closure_residual", "", r.ledger.residual});
    return q;
}

json::Value finiteOrNull(double v) {
    return std::isfinite(v) ? json::Value(v) : json::Value();
}

} // namespace

json::Value powertrainJson(std::span<const pt::VariantResult> variants) {
    json::Value o{json::Object{}};
    const pt::ShiftParams shift =
        variants.empty() ? pt::ShiftParams{} : variants.front().config.shift;
    o.set("shift_hours", json::Value(shift.hours));
    o.set("work_share", json::Value(shift.work_share));
    json::Array list;
    for (const pt::VariantResult& r : variants) {
        json::Value v{json::Object{}};
        v.set("id", json::Value(r.config.id));
        v.set("supply", json::Value(std::string(pt::supplyName(r.config.supply))));
        v.set("drive", json::Value(std::string(pt::driveName(r.config.drive))));
        for (const Quantity& q : quantities(r)) {
            if (*q.group == 0) {
                v.set(q.key, finiteOrNull(q.value));
                continue;
            }
            if (!v.find(q.group))
                v.set(q.group, json::Value(json::Object{}));
            v.find(q.group)->set(q.key, finiteOrNull(q.value));
        }
        list.push_back(std::move(v));
    }
    o.set("variants", json::Value(std::move(list)));
    return o;
}

json::Value sankeyJson(std::span<const pt::VariantResult> variants) {
    json::Value o{json::Object{}};
    o.set("format", json::Value("lpg-sankey"));
    o.set("version", json::Value(1));
    json::Array list;
    for (const pt::VariantResult& r : variants) {
        json::Value v{json::Object{}};
        v.set("id", json::Value(r.config.id));
        v.set("unit", json::Value("kWh"));
        v.set("basis", json::Value("cycle"));
        json::Array flows;
        for (const pt::Flow& f : pt::sankeyFlows(r)) {
            json::Value x{json::Object{}};
            x.set("from", json::Value(f.from));
            x.set("to", json::Value(f.to));
            x.set("value", json::Value(f.value / 3.6e6));
            flows.push_back(std::move(x));
        }
        v.set("flows", json::Value(std::move(flows)));
        list.push_back(std::move(v));
    }
    o.set("variants", json::Value(std::move(list)));
    return o;
}

namespace {

//! Characters (UTF-8 code points) of `s`: what a terminal column holds.
std::size_t columns(const std::string& s) {
    std::size_t n = 0;
    for (const char c : s)
        n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
    return n;
}

//! `s` padded with blanks to `width` columns, left- or right-aligned.
std::string padded(const std::string& s, std::size_t width, bool left) {
    const std::string fill(width > columns(s) ? width - columns(s) : 0, ' ');
    return left ? s + fill : fill + s;
}

} // namespace

std::string powertrainText(std::span<const pt::VariantResult> variants) {
    auto cell = [](double v, int decimals) {
        if (!std::isfinite(v))
            return std::string("–");
        char b[32];
        std::snprintf(b, sizeof b, "%.*f", decimals, v);
        return std::string(b);
    };
    // One row per variant; the columns as wide as their longest entry.
    std::vector<std::vector<std::string>> rows = {{"variant", "supply:drive", "fuel l/h",
                                                   "CO₂ kg/h", "batt kWh/h", "grid kWh/h",
                                                   "H₂ kg/h", "per shift", "saving"}};
    for (const pt::VariantResult& r : variants) {
        const pt::ShiftFigures& f = r.figures;
        std::string shift = "–";
        if (std::isfinite(f.shift_fuel_l))
            shift = cell(f.shift_fuel_l, 1) + " l";
        else if (std::isfinite(f.shift_h2_kg))
            shift = cell(f.shift_h2_kg, 2) + " kg H₂";
        else if (std::isfinite(f.battery_kWh_bol))
            shift = cell(f.battery_kWh_bol, 0) + " kWh";
        const double saving =
            r.saving_fuel ? *r.saving_fuel : (r.saving_carrier ? *r.saving_carrier : 0.0);
        rows.push_back({r.config.id,
                        std::string(pt::supplyName(r.config.supply)) + ":" +
                            std::string(pt::driveName(r.config.drive)),
                        cell(f.fuel_l, 2), cell(f.co2_fossil_kg, 1),
                        cell(f.battery_chemical_kWh, 1), cell(f.grid_kWh, 1), cell(f.h2_kg, 3),
                        shift, cell(100 * saving, 1) + " %"});
    }
    std::vector<std::size_t> width(rows.front().size(), 0);
    for (const auto& row : rows)
        for (std::size_t c = 0; c < row.size(); ++c)
            width[c] = std::max(width[c], columns(row[c]));
    std::string out;
    for (const auto& row : rows) {
        for (std::size_t c = 0; c < row.size(); ++c)
            out += (c > 0 ? "  " : "") + padded(row[c], width[c], c < 2);
        out += '\n';
    }
    return out;
}

std::string summaryCsv(const Plan& plan, const Summary& s, const Messages& messages,
                       CsvFormat format, std::span<const pt::VariantResult> powertrain) {
    CsvBuilder c(format);
    c.text("section").text("quantity").text("value").text("unit");
    c.endRow();
    c.text("plan").text("name").text(plan.name).text("");
    c.endRow();
    c.text("plan")
        .text("machine")
        .text(plan.machine.machine ? plan.machine.machine->id : std::string())
        .text("");
    c.endRow();
    for (const PlanSummaryField* f : kPlanSummaryFields) {
        c.text("plan")
            .text(std::string(f->key))
            .num(f->display(s))
            .text(std::string(f->unit.symbol));
        c.endRow();
    }
    c.blank();

    c.text("section").text("actuator");
    for (const ActuatorSummaryField* f : kActuatorSummaryCsvFields)
        c.text(f->unit.fileKey(f->key));
    c.endRow();
    for (const ActuatorSummary& a : s.actuators) {
        c.text("actuator").text(a.id);
        for (const ActuatorSummaryField* f : kActuatorSummaryCsvFields)
            c.opt(f->display(a));
        c.endRow();
    }
    c.blank();

    c.text("section")
        .text("task")
        .text("name")
        .text("start_s")
        .text("end_s")
        .text("set_duration_s")
        .text("duration_s")
        .text("set_velocity")
        .text("velocity")
        .text("velocity_unit")
        .text("set_ramp")
        .text("ramp")
        .text("adjustment");
    for (const ActuatorSummary& a : s.actuators)
        c.text(a.id + "_energy_kJ");
    c.endRow();
    for (const TaskSummary& t : s.tasks) {
        c.text("task")
            .num(t.task + 1)
            .text(t.name)
            .num(t.start_s)
            .num(t.end_s)
            .num(t.set_duration_s)
            .num(t.duration_s)
            .opt(t.set_velocity)
            .opt(t.velocity)
            .text(t.velocity_unit)
            .opt(t.set_ramp)
            .opt(t.ramp)
            .text(t.adjustment);
        for (double e : t.energy_J)
            c.num(kTaskEnergyUnit.fromSI(e));
        c.endRow();
    }
    c.blank();

    c.text("section")
        .text("severity")
        .text("task")
        .text("field")
        .text("time_s")
        .text("code")
        .text("message");
    c.endRow();
    for (const Message& m : messages.items()) {
        c.text("message").text(severityName(m.severity));
        if (m.task >= 0)
            c.num(m.task + 1);
        else
            c.text("");
        c.text(m.field).opt(m.time_s).text(m.code).text(m.text);
        c.endRow();
    }
    if (!powertrain.empty()) {
        // powertrain: one row per variant and quantity (§6.2 groups and keys); empty = null.
        c.blank();
        c.text("powertrain")
            .text("variant")
            .text("supply")
            .text("drive")
            .text("group")
            .text("quantity")
            .text("unit")
            .text("value");
        c.endRow();
        for (const pt::VariantResult& r : powertrain)
            for (const Quantity& q : quantities(r)) {
                c.text("powertrain")
                    .text(r.config.id)
                    .text(std::string(pt::supplyName(r.config.supply)))
                    .text(std::string(pt::driveName(r.config.drive)))
                    .text(q.group)
                    .text(q.key)
                    .text(q.unit);
                if (std::isfinite(q.value))
                    c.num(q.value);
                else
                    c.opt(std::nullopt);
                c.endRow();
            }
    }
    return c.str();
}

json::Value summaryJson(const Plan& plan, const Summary& s, const Messages& messages,
                        std::span<const pt::VariantResult> powertrain) {
    json::Value o{json::Object{}};
    o.set("format", json::Value("lpg-summary"));
    o.set("version", json::Value(1));
    json::Value p{json::Object{}};
    p.set("name", json::Value(plan.name));
    p.set("machine", json::Value(plan.machine.machine ? plan.machine.machine->id : std::string()));
    for (const PlanSummaryField* f : kPlanSummaryFields)
        p.set(f->unit.fileKey(f->key), num(f->display(s)));
    o.set("plan", std::move(p));
    json::Array acts;
    for (const ActuatorSummary& a : s.actuators) {
        json::Value x{json::Object{}};
        x.set("id", json::Value(a.id));
        for (const ActuatorSummaryField* f : kActuatorSummaryJsonFields)
            x.set(f->unit.fileKey(f->key), opt(f->display(a)));
        acts.push_back(std::move(x));
    }
    o.set("actuators", json::Value(std::move(acts)));
    json::Array tasks;
    for (const TaskSummary& t : s.tasks) {
        json::Value x{json::Object{}};
        x.set("index", num(t.task + 1));
        x.set("task", json::Value(t.name));
        x.set("start_s", num(t.start_s));
        x.set("end_s", num(t.end_s));
        x.set("set_duration_s", num(t.set_duration_s));
        x.set("duration_s", num(t.duration_s));
        x.set("set_velocity", opt(t.set_velocity));
        x.set("velocity", opt(t.velocity));
        x.set("velocity_unit", json::Value(t.velocity_unit));
        x.set("set_ramp", opt(t.set_ramp));
        x.set("ramp", opt(t.ramp));
        x.set("adjustment", json::Value(t.adjustment));
        json::Value e{json::Object{}};
        for (std::size_t a = 0; a < t.energy_J.size() && a < s.actuators.size(); ++a)
            e.set(s.actuators[a].id, num(kTaskEnergyUnit.fromSI(t.energy_J[a])));
        x.set("energy_demand_kJ", std::move(e));
        tasks.push_back(std::move(x));
    }
    o.set("tasks", json::Value(std::move(tasks)));
    json::Array ranges;
    for (const auto& [id, list] : s.cylinder_ranges) {
        json::Array perCycle;
        for (const CycleRange& r : list) {
            json::Value x{json::Object{}};
            x.set("cycle", num(r.cycle + 1));
            x.set("min_length_m", num(r.min));
            x.set("max_length_m", num(r.max));
            perCycle.push_back(std::move(x));
        }
        json::Value c{json::Object{}};
        c.set("actuator", json::Value(id));
        c.set("cycles", json::Value(std::move(perCycle)));
        ranges.push_back(std::move(c));
    }
    o.set("cylinder_ranges", json::Value(std::move(ranges)));
    json::Array msgs;
    for (const Message& m : messages.items()) {
        json::Value x{json::Object{}};
        x.set("severity", json::Value(severityName(m.severity)));
        x.set("task", m.task >= 0 ? num(m.task + 1) : json::Value());
        x.set("field", json::Value(m.field));
        x.set("time_s", opt(m.time_s));
        x.set("code", json::Value(m.code));
        x.set("message", json::Value(m.text));
        msgs.push_back(std::move(x));
    }
    o.set("messages", json::Value(std::move(msgs)));
    if (!powertrain.empty())
        o.set("powertrain", powertrainJson(powertrain));
    return o;
}

bool writeSummary(const std::string& path, const Plan& plan, const Summary& summary,
                  const Messages& messages, CsvFormat format, std::string& error,
                  std::span<const pt::VariantResult> powertrain) {
    const bool isJson = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
    const std::string text = isJson ? json::write(summaryJson(plan, summary, messages, powertrain))
                                    : summaryCsv(plan, summary, messages, format, powertrain);
    return writeFileAtomically(path, text, error);
}

std::string summaryText(const Plan& plan, const Summary& s) {
    (void)plan;
    namespace f = summaryfield;
    std::string out;
    auto r = [](double v, int d = 4) { return formatRounded(v, d); };
    out += substitute(translate("Summary", "cycle time %1 s × %2 cycle(s) = %3 s\n"),
                      {r(s.cycle_time_s, 6), std::to_string(s.cycles), r(s.duration_s, 6)});
    out += substitute(
        translate("Summary", "energy demand %1 kWh (%2 kJ per cycle), recoverable %3 kWh\n"),
        {r(f::kEnergyDemand.display(s)), r(f::kEnergyPerCycle.display(s)),
         r(f::kEnergyRecoverable.display(s))});
    out += substitute(
        translate("Summary",
                  "mean power %1 kW = %2 kWh per operating hour; peak total demand %3 kW "
                  "at t = %4 s\n"),
        {r(f::kMeanPower.display(s)), r(f::kEnergyPerHour.display(s)),
         r(f::kPeakTotalDemand.display(s)), r(f::kPeakTotalDemandTime.display(s))});
    for (const ActuatorSummary& a : s.actuators) {
        auto value = [&](const ActuatorSummaryField& field) { return r(*field.display(a)); };
        out += substitute(translate("Summary", "  %1: peak %2 kW, energy %3 kJ, recoverable %4 kJ"),
                          {a.id, value(f::kPeakDemand), value(f::kActuatorEnergyKJ),
                           value(f::kActuatorRecoverableKJ)});
        if (a.peak_force)
            out += substitute(translate("Summary", ", peak |F| %1 kN"), {value(f::kPeakForce)});
        if (a.peak_pressure)
            out += substitute(translate("Summary", ", peak p %1 bar"), {value(f::kPeakPressure)});
        if (a.peak_torque && !a.peak_force)
            out += substitute(translate("Summary", ", peak |M| %1 kNm"), {value(f::kPeakTorque)});
        out += "\n";
    }
    return out;
}

} // namespace lpg::io
