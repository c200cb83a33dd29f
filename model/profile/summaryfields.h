#pragma once

// The figures of the summary (model.md §8) with their display units, in one table: the summary
// files (CSV and JSON, io/summarywriter), the terminal summary and the GUI's summary panels
// (key figures, actuators, energy ledger) all convert SI values through it.

#include "profile/summary.h"

#include <optional>
#include <string>
#include <string_view>

namespace lpg {

//! A display unit of the summary and its conversion from the SI unit: display = SI × factor /
//! divisor. Units that are a multiple of the SI unit divide (kW = W / 1e3); kN, kNm and bar
//! multiply (N × 1e-3, Pa × 1e-5), as the summary files have always been written. x·f/1 and
//! x·1/d are exactly x·f and x/d, so the conversion is bit for bit the files' own.
struct SummaryUnit {
    std::string_view symbol; //!< "kW"; empty for a count
    double divisor = 1;
    double factor = 1;

    constexpr double fromSI(double si) const { return si * factor / divisor; }
    //! The key of a figure in the files: `key` + "_" + symbol with '/' as '_'
    //! ("energy_per_operating_hour_kWh_h"); `key` alone without a symbol.
    std::string fileKey(std::string_view key) const;
};

inline constexpr SummaryUnit kUnitCount{};
inline constexpr SummaryUnit kUnitSecond{"s"};
inline constexpr SummaryUnit kUnitMetre{"m"};
inline constexpr SummaryUnit kUnitMetrePerSecond{"m/s"};
inline constexpr SummaryUnit kUnitKilowatt{"kW", 1e3};
inline constexpr SummaryUnit kUnitKilojoule{"kJ", 1e3};
inline constexpr SummaryUnit kUnitKilowattHour{"kWh", 3.6e6};
inline constexpr SummaryUnit kUnitKilowattHourPerHour{"kWh/h", 3.6e6}; //!< from J/h
inline constexpr SummaryUnit kUnitKilonewton{"kN", 1, 1e-3};
inline constexpr SummaryUnit kUnitKilonewtonMetre{"kNm", 1, 1e-3};
inline constexpr SummaryUnit kUnitBar{"bar", 1, 1e-5};

//! A figure of the plan as a whole.
struct PlanSummaryField {
    std::string_view key; //!< CSV "quantity"; the JSON key is unit.fileKey(key)
    SummaryUnit unit;
    double (*si)(const Summary&); //!< the SI value

    double display(const Summary& s) const { return unit.fromSI(si(s)); }
};

//! A figure per actuator.
struct ActuatorSummaryField {
    std::string_view key; //!< the CSV column and JSON key are unit.fileKey(key)
    SummaryUnit unit;
    std::optional<double> (*si)(const ActuatorSummary&); //!< SI value; nullopt = not applicable

    std::optional<double> display(const ActuatorSummary& a) const {
        const std::optional<double> v = si(a);
        return v ? std::optional<double>(unit.fromSI(*v)) : std::nullopt;
    }
};

namespace summaryfield {

//! The SI values the fields read: a member of the summary or of an actuator's summary, or the
//! value or time of one of their peaks (an actuator's optional peaks: nullopt where it has none).
namespace si {

template <auto member>
double plan(const Summary& s) {
    return static_cast<double>(s.*member);
}
template <auto peak, double Peak::*part>
double planPeak(const Summary& s) {
    return (s.*peak).*part;
}
template <auto member>
std::optional<double> actuator(const ActuatorSummary& a) {
    return a.*member;
}
template <auto peak, double Peak::*part>
std::optional<double> actuatorPeak(const ActuatorSummary& a) {
    return (a.*peak).*part;
}
template <auto peak>
std::optional<double> optionalPeak(const ActuatorSummary& a) {
    return a.*peak ? std::optional<double>((a.*peak)->value) : std::nullopt;
}

} // namespace si

// --- the plan ---------------------------------------------------------------------------------

inline constexpr PlanSummaryField kCycleTime{"cycle_time", kUnitSecond,
                                             si::plan<&Summary::cycle_time_s>};
inline constexpr PlanSummaryField kCycles{"cycles", kUnitCount, si::plan<&Summary::cycles>};
inline constexpr PlanSummaryField kDuration{"duration", kUnitSecond,
                                            si::plan<&Summary::duration_s>};
inline constexpr PlanSummaryField kEnergyDemand{"energy_demand", kUnitKilowattHour,
                                                si::plan<&Summary::energy_demand_J>};
inline constexpr PlanSummaryField kEnergyPerCycle{"energy_demand_per_cycle", kUnitKilojoule,
                                                  si::plan<&Summary::energy_per_cycle_J>};
inline constexpr PlanSummaryField kEnergyRecoverable{"energy_recoverable", kUnitKilowattHour,
                                                     si::plan<&Summary::energy_recoverable_J>};
inline constexpr PlanSummaryField kMeanPower{"mean_power", kUnitKilowatt,
                                             si::plan<&Summary::mean_power_W>};
inline constexpr PlanSummaryField kEnergyPerHour{
    "energy_per_operating_hour", kUnitKilowattHourPerHour, si::plan<&Summary::energy_per_hour_J>};
inline constexpr PlanSummaryField kPeakTotalDemand{
    "peak_total_demand", kUnitKilowatt, si::planPeak<&Summary::peak_total_demand, &Peak::value>};
inline constexpr PlanSummaryField kPeakTotalDemandTime{
    "peak_total_demand_time", kUnitSecond,
    si::planPeak<&Summary::peak_total_demand, &Peak::time_s>};

// --- per actuator -----------------------------------------------------------------------------

inline constexpr ActuatorSummaryField kPeakDemand{
    "peak_demand", kUnitKilowatt, si::actuatorPeak<&ActuatorSummary::peak_demand, &Peak::value>};
inline constexpr ActuatorSummaryField kPeakDemandTime{
    "peak_demand_time", kUnitSecond,
    si::actuatorPeak<&ActuatorSummary::peak_demand, &Peak::time_s>};
inline constexpr ActuatorSummaryField kMeanDemand{"mean_demand", kUnitKilowatt,
                                                  si::actuator<&ActuatorSummary::mean_demand_W>};
inline constexpr ActuatorSummaryField kActuatorEnergyKJ{
    "energy_demand", kUnitKilojoule, si::actuator<&ActuatorSummary::energy_demand_J>};
inline constexpr ActuatorSummaryField kActuatorEnergyKWh{
    "energy_demand", kUnitKilowattHour, si::actuator<&ActuatorSummary::energy_demand_J>};
inline constexpr ActuatorSummaryField kActuatorRecoverableKJ{
    "energy_recoverable", kUnitKilojoule, si::actuator<&ActuatorSummary::energy_recoverable_J>};
inline constexpr ActuatorSummaryField kActuatorRecoverableKWh{
    "energy_recoverable", kUnitKilowattHour, si::actuator<&ActuatorSummary::energy_recoverable_J>};
inline constexpr ActuatorSummaryField kNetWork{"net_work", kUnitKilojoule,
                                               si::actuator<&ActuatorSummary::energy_power_J>};
inline constexpr ActuatorSummaryField kPeakForce{"peak_force", kUnitKilonewton,
                                                 si::optionalPeak<&ActuatorSummary::peak_force>};
inline constexpr ActuatorSummaryField kPeakPressure{
    "peak_pressure", kUnitBar, si::optionalPeak<&ActuatorSummary::peak_pressure>};
inline constexpr ActuatorSummaryField kPeakRodSpeed{
    "peak_rod_speed", kUnitMetrePerSecond, si::optionalPeak<&ActuatorSummary::peak_rod_speed>};
inline constexpr ActuatorSummaryField kPeakTorque{"peak_torque", kUnitKilonewtonMetre,
                                                  si::optionalPeak<&ActuatorSummary::peak_torque>};
inline constexpr ActuatorSummaryField kMinLength{"min_length", kUnitMetre,
                                                 si::actuator<&ActuatorSummary::min_length_m>};
inline constexpr ActuatorSummaryField kMaxLength{"max_length", kUnitMetre,
                                                 si::actuator<&ActuatorSummary::max_length_m>};

} // namespace summaryfield

//! The numeric plan figures of the summary files, in their order (after "name" and "machine").
inline constexpr const PlanSummaryField* kPlanSummaryFields[] = {
    &summaryfield::kCycleTime,       &summaryfield::kCycles,
    &summaryfield::kDuration,        &summaryfield::kEnergyDemand,
    &summaryfield::kEnergyPerCycle,  &summaryfield::kEnergyRecoverable,
    &summaryfield::kMeanPower,       &summaryfield::kEnergyPerHour,
    &summaryfield::kPeakTotalDemand, &summaryfield::kPeakTotalDemandTime};

//! The actuator figures of the JSON summary, in the order of its objects (after "id").
inline constexpr const ActuatorSummaryField* kActuatorSummaryJsonFields[] = {
    &summaryfield::kPeakDemand,
    &summaryfield::kPeakDemandTime,
    &summaryfield::kMeanDemand,
    &summaryfield::kActuatorEnergyKJ,
    &summaryfield::kActuatorEnergyKWh,
    &summaryfield::kActuatorRecoverableKJ,
    &summaryfield::kActuatorRecoverableKWh,
    &summaryfield::kNetWork,
    &summaryfield::kPeakForce,
    &summaryfield::kPeakPressure,
    &summaryfield::kPeakRodSpeed,
    &summaryfield::kPeakTorque,
    &summaryfield::kMinLength,
    &summaryfield::kMaxLength};

//! The actuator columns of the CSV summary (after "actuator"): the same figures, the energies
//! in kWh before kJ.
inline constexpr const ActuatorSummaryField* kActuatorSummaryCsvFields[] = {
    &summaryfield::kPeakDemand,
    &summaryfield::kPeakDemandTime,
    &summaryfield::kMeanDemand,
    &summaryfield::kActuatorEnergyKWh,
    &summaryfield::kActuatorEnergyKJ,
    &summaryfield::kActuatorRecoverableKWh,
    &summaryfield::kActuatorRecoverableKJ,
    &summaryfield::kNetWork,
    &summaryfield::kPeakForce,
    &summaryfield::kPeakPressure,
    &summaryfield::kPeakRodSpeed,
    &summaryfield::kPeakTorque,
    &summaryfield::kMinLength,
    &summaryfield::kMaxLength};

//! The per-task energy (the ledger: task × actuator) is in kJ.
inline constexpr SummaryUnit kTaskEnergyUnit = kUnitKilojoule;

} // namespace lpg
