#pragma once

// Fleets and regions (fleet.md §2–§3): from the per-hour carrier use of each (class, plan,
// powertrain) to the annual energy per class, category and total, and the hourly load curve of
// the year per energy carrier, in local time. Qt-free: the time zone comes in as a function
// (io/fleetio uses QTimeZone), so that the computation is exact and testable on its own.

#include "core/messages.h"
#include "fleet/scenario.h"
#include "json/jsonvalue.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::pt {
struct VariantResult;
}

namespace lpg::fleet {

//! The energy carriers of the hourly load curve (LHV basis for the fuels).
enum class Carrier { Diesel, Hvo, Grid, H2 };
inline constexpr std::size_t kCarrierCount = 4;
//! "diesel", "hvo", "grid", "h2".
std::string_view carrierKey(Carrier c);

//! Carrier use of one operating hour (or of a year, scaled) [units in the names].
struct Use {
    double diesel_l = 0, diesel_kWh = 0; //!< diesel and gas oil, LHV
    double hvo_l = 0, hvo_kWh = 0;
    double battery_chemical_kWh = 0; //!< drawn from the battery (charged from the grid)
    double grid_kWh = 0;             //!< from the grid: battery charging or the cable
    double h2_kg = 0, h2_kWh = 0;    //!< hydrogen, LHV 120 MJ/kg
    double co2_fossil_kg = 0, co2_biogenic_kg = 0;

    //! The carrier's energy [kWh].
    double energy(Carrier c) const;
    Use& add(const Use& o, double weight);
};

//! The use of one operating hour of a computed variant (its per-hour figures with the shift's
//! idle share, fleet.md §2.1).
Use useOf(const pt::VariantResult& r);

//! One real hour of the year.
struct Hour {
    std::int64_t utc = 0; //!< start, seconds since 1970-01-01 UTC
    int offset_s = 0;     //!< local − UTC at the start [s]
    int month = 1;        //!< local month 1 … 12
    int weekday = 1;      //!< local ISO weekday, 1 = Monday
    int yday = 1;         //!< local day of the year, 1 …
    double local_h = 0;   //!< local time of day at the start [h]
};

//! The 8760 (8784) real hours from local 1 January 00:00 to the next, labelled in local time.
struct Calendar {
    int year = 0;
    std::string zone;
    std::vector<Hour> hours;
    int days = 365; //!< days of the year
};

//! The calendar of `year` for a zone given by its UTC offset at each instant [s].
Calendar makeCalendar(int year, const std::string& zone,
                      const std::function<int(std::int64_t utc)>& offsetAt);
//! "2030-03-31T03:00:00+02:00" (the hour's start in local time with its UTC offset).
std::string isoTime(const Hour& h);

//! The computed use of a class: [plan][powertrain], in the scenario's order.
struct ClassInput {
    std::vector<std::vector<Use>> use;
    std::vector<bool> battery; //!< [powertrain]: draws grid energy in its charging window
};

//! Annual figures of a class, a category or the total.
struct Annual {
    Use use;                //!< the year's carrier use (kWh, l, kg)
    double operating_h = 0; //!< machine operating hours [h]
    double machines = 0;    //!< machine count
};

struct ClassResult {
    Use per_hour; //!< the mix of one operating hour
    Annual annual;
    //! [carrier] → energy in every hour of the calendar [kWh]; grid of battery variants in
    //! their charging windows.
    std::array<std::vector<double>, kCarrierCount> hourly;
    double allowed_hours = 0; //!< hours of the year the schedule allows [h]
};

struct Peak {
    double MW = 0;
    std::size_t hour = 0; //!< the first hour of the maximum
};

struct FleetResult {
    std::vector<ClassResult> classes;    //!< scenario order
    std::vector<std::string> categories; //!< in order of first appearance
    std::vector<Annual> category_annual; //!< per category
    std::vector<std::array<std::vector<double>, kCarrierCount>> category_hourly; //!< [kWh]
    Annual total;
    std::array<std::vector<double>, kCarrierCount> total_hourly; //!< [kWh]
    std::array<Peak, kCarrierCount> peaks;                       //!< of the total
    double closure_residual = 0; //!< max relative |Σ hourly − annual| over classes, carriers
};

//! The fleet of `s` with the computed `inputs` (one per class) on `calendar`. Errors (a class's
//! hours_per_year above what its schedule allows, a schedule that allows no hour) name the
//! class and the key; the result is empty then.
FleetResult computeFleet(const Scenario& s, const std::vector<ClassInput>& inputs,
                         const Calendar& calendar, Messages& messages);

//! The summary JSON of §3 ("lpg-fleet-result").
json::Value resultJson(const Scenario& s, const FleetResult& r, const Calendar& calendar);

//! Column groups of the hourly CSV besides the four totals.
enum class GroupBy { Carrier, Class, Category };

//! The hourly CSV of §3: `time`, the four carrier totals in MW, then (by class or category) one
//! column per group and carrier ("construction:grid_MW").
std::string hourlyCsv(const Scenario& s, const FleetResult& r, const Calendar& calendar,
                      GroupBy by);

//! The annual table as CSV: one row per class, category and the total, then the peaks.
std::string annualCsv(const Scenario& s, const FleetResult& r, const Calendar& calendar);

//! The annual table for a terminal (per class, per category, total; the peaks).
std::string annualTable(const Scenario& s, const FleetResult& r, const Calendar& calendar);

} // namespace lpg::fleet
