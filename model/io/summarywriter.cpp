#include "summarywriter.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "io/files.h"
#include "profile/summaryfields.h"
#include "json/jsonwriter.h"

#include <cmath>

namespace lpg::io {

namespace {

class CsvBuilder {
public:
    explicit CsvBuilder(CsvFormat f)
        : f_(f) {}
    CsvBuilder& text(const std::string& s) {
        sep();
        const bool quote =
            s.find_first_of(std::string("\"\r\n") + f_.separator) != std::string::npos;
        if (quote) {
            out_ += '"';
            for (char c : s) {
                if (c == '"')
                    out_ += '"';
                out_ += c;
            }
            out_ += '"';
        } else {
            out_ += s;
        }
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

} // namespace

std::string summaryCsv(const Plan& plan, const Summary& s, const Messages& messages,
                       CsvFormat format) {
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
    return c.str();
}

json::Value summaryJson(const Plan& plan, const Summary& s, const Messages& messages) {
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
    return o;
}

bool writeSummary(const std::string& path, const Plan& plan, const Summary& summary,
                  const Messages& messages, CsvFormat format, std::string& error) {
    const bool isJson = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
    const std::string text = isJson ? json::write(summaryJson(plan, summary, messages))
                                    : summaryCsv(plan, summary, messages, format);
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
