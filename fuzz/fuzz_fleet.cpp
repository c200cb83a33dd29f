// Fuzz target: fleet scenario reader (fleet.md §1) and the fleet arithmetic (§2) on a UTC
// calendar. A scenario that reads without errors is computed with a unit use of every carrier
// per operating hour (so that the schedule, the mix, the charging windows and the closure all
// run; the plans themselves are fuzz_plan's), then written out. Invariants: every message has a
// text, the hourly curve adds up to the annual figures (no "fleet.closure" error), every hourly
// value is finite and ≥ 0, and the scenario written back reads again without errors.

#include "fleet/fleet.h"
#include "fleet/scenario.h"
#include "json/jsonparser.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

const lpg::fleet::Calendar& utc2030() {
    static const lpg::fleet::Calendar c =
        lpg::fleet::makeCalendar(2030, "UTC", [](std::int64_t) { return 0; });
    return c;
}

void checkMessages(const lpg::Messages& m) {
    for (const lpg::Message& msg : m.items())
        if (msg.text.empty())
            std::abort();
}

bool isBattery(const lpg::json::Value& powertrain) {
    const lpg::json::Value* d = powertrain.isObject() ? powertrain.find("drive") : nullptr;
    return d && d->isString() && d->toString() == "battery";
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace lpg;
    const std::string text(reinterpret_cast<const char*>(data), size);
    const json::ParseResult p = json::parse(text);
    if (!p)
        return 0;
    Messages m;
    const fleet::Scenario s = fleet::scenarioFromJson(p.value, m);
    checkMessages(m);
    if (m.hasErrors())
        return 0;
    // The scenario written back reads again, without errors.
    Messages again;
    fleet::scenarioFromJson(fleet::scenarioToJson(s), again);
    if (again.hasErrors())
        __builtin_trap();
    // One operating hour uses 1 of every carrier; battery variants charge from the grid.
    fleet::Use unit;
    unit.diesel_l = unit.hvo_l = unit.h2_kg = 1;
    unit.diesel_kWh = unit.hvo_kWh = unit.h2_kWh = unit.grid_kWh = unit.battery_chemical_kWh = 1;
    unit.co2_fossil_kg = unit.co2_biogenic_kg = 1;
    std::vector<fleet::ClassInput> inputs(s.classes.size());
    for (std::size_t i = 0; i < s.classes.size(); ++i) {
        const fleet::FleetClass& c = s.classes[i];
        for (const fleet::PowertrainShare& pt : c.powertrains)
            inputs[i].battery.push_back(isBattery(pt.powertrain));
        inputs[i].use.assign(c.plans.size(), std::vector<fleet::Use>(c.powertrains.size(), unit));
    }
    const fleet::Calendar& cal = utc2030();
    Messages fm;
    const fleet::FleetResult r = fleet::computeFleet(s, inputs, cal, fm);
    checkMessages(fm);
    for (const Message& msg : fm.items())
        if (msg.code == "fleet.closure")
            __builtin_trap();
    if (fm.hasErrors())
        return 0;
    if (r.classes.size() != s.classes.size())
        __builtin_trap();
    for (const auto& h : r.total_hourly) {
        if (h.size() != cal.hours.size())
            __builtin_trap();
        for (double x : h)
            if (!std::isfinite(x) || x < 0)
                __builtin_trap();
    }
    for (const fleet::Peak& peak : r.peaks)
        if (peak.hour >= cal.hours.size() || !std::isfinite(peak.MW))
            __builtin_trap();
    // The outputs that do not grow with the classes × hours (the hourly CSV by carrier only).
    const std::string json = fleet::resultJson(s, r, cal).isObject() ? "ok" : "";
    const std::string csv = fleet::hourlyCsv(s, r, cal, fleet::GroupBy::Carrier);
    const std::string annual = fleet::annualCsv(s, r, cal);
    const std::string table = fleet::annualTable(s, r, cal);
    if (json.empty() || csv.empty() || annual.empty() || table.empty())
        __builtin_trap();
    return 0;
}
