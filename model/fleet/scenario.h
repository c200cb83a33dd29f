#pragma once

// A fleet scenario (fleet.md §1, "*.lpg-fleet.json"): machine classes with their counts, annual
// operating hours, plans, powertrain mix and working schedule. Qt-free; the plans themselves are
// read and computed by io/fleetio.

#include "core/messages.h"
#include "json/jsonvalue.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::fleet {

inline constexpr std::string_view kScenarioFormat = "lpg-fleet";
inline constexpr int kScenarioVersion = 1;

//! When the machines of a class may work (local time).
struct WorkSchedule {
    std::vector<int> weekdays = {1, 2, 3, 4, 5, 6, 7}; //!< ISO weekdays, 1 = Monday
    double start_h = 0;                                //!< local start of the working day [h]
    double end_h = 24;                                 //!< local end, exclusive [h]
    std::array<double, 12> month_weights{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    //! [first_day, last_day], days of the year (1 …); wraps the year end when first > last.
    std::optional<std::array<int, 2>> season;
};

//! The charging window of a battery variant: `hours` consecutive hours from the first hour of a
//! working date that starts at or after `start_h` (default: the schedule's end_h).
struct Charging {
    std::optional<double> start_h; //!< local hour [h]; unset = the schedule's end_h
    int hours = 8;                 //!< [h]
};

struct PlanShare {
    std::string plan; //!< a bundled example id or a path relative to the scenario file
    double share = 1; //!< [-]
};

struct PowertrainShare {
    double share = 1;                 //!< [-]
    json::Value powertrain;           //!< a powertrain.md variant object
    std::optional<Charging> charging; //!< battery variants only
};

struct FleetClass {
    std::string id;
    std::string category;
    std::string note;
    double count = 0;          //!< machines in the region [-]
    double hours_per_year = 0; //!< operating hours of one machine [h/a]
    std::vector<PlanShare> plans;
    json::Value machine; //!< overrides every plan's "machine" (deep-merged); null = none
    std::vector<PowertrainShare> powertrains;
    WorkSchedule schedule;
};

struct Scenario {
    std::string name;
    int year = 2030;
    std::string timezone = "UTC"; //!< IANA zone id ("Europe/Berlin")
    std::string note;
    std::vector<FleetClass> classes;
    json::Value source; //!< the document as read (saving keeps its notes and key order)
};

//! Reads a scenario document. Every error names the class and the key (field "<class>.<key>",
//! e.g. "excavator_20t.plans"); unknown keys are errors. The checks that need the calendar
//! (hours_per_year against the allowed hours) are in computeFleet().
Scenario scenarioFromJson(const json::Value& doc, Messages& messages);

//! The scenario as JSON: the source document with the editable numbers (count, hours_per_year,
//! the plan and powertrain shares) written back; key order and notes kept.
json::Value scenarioToJson(const Scenario& s);

//! Message prefix naming a class: `class "excavator_20t"` (translated).
std::string classLabel(const std::string& id);

} // namespace lpg::fleet
