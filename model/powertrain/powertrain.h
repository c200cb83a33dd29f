#pragma once

// The powertrain stage (powertrain.md): from the actuator ports of a computed profile to the
// hydraulic supply, the prime mover and the energy carrier — per sample (the §3.1 channels),
// per plan run (the energy ledger that closes exactly, §3.3, §4 T1), per hour and per shift
// (§3.2). One mechanics run feeds every variant. Qt-free, SI inside.

#include "core/messages.h"
#include "powertrain/powertrainconfig.h"
#include "profile/channel.h"
#include "profile/profile.h"

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::pt {

//! The loss sinks of the ledger and the Sankey diagram ("loss:<key>").
enum class Loss {
    Engine,
    FuelCell,
    Battery,
    EMachine,
    Inverter,
    Pump,
    Throttling,
    BypassBleed,
    Fill,
    MeterOut,
    ActuatorFriction,
    Transmission,
    Brakes,
    Curtailed,
    Count
};
constexpr std::size_t kLossCount = static_cast<std::size_t>(Loss::Count);
//! "engine", "fuel_cell", "battery", "e_machine", "inverter", "pump", "throttling",
//! "bypass_bleed", "fill", "meter_out", "actuator_friction", "transmission", "brakes", "curtailed".
std::string_view lossKey(Loss l);

//! The samples of one actuator port, SI; `n` values each (null = all zero).
struct PortSamples {
    const double* speed = nullptr;       //!< rod [m/s] | joint or shaft [rad/s] | travel [m/s]
    const double* effort = nullptr;      //!< force [N] | torque [N m]
    const double* power = nullptr;       //!< P [W]
    const double* demand = nullptr;      //!< LPG's demand D [W]
    const double* recoverable = nullptr; //!< LPG's recoverable R [W]
};

//! Sums over the samples of a run [J, kg]; every term closes (§3.3):
//! carrier + recoverable = work + aux + Σ loss.
struct Ledger {
    double carrier = 0;     //!< net chemical energy drawn (storing is negative)
    double work = 0;        //!< Σ∫max(P, 0) over the actuators
    double recoverable = 0; //!< Σ∫R (LPG's recoverable)
    double recovered = 0;   //!< recoverable energy reaching the shaft or bus, used or stored
    double aux = 0;         //!< auxiliaries and air conditioning
    double standby = 0;     //!< every loss in samples where no hydraulic actuator moves
    std::array<double, kLossCount> loss{};
    double fuel_kg = 0;           //!< combustion fuel
    double h2_kg = 0;             //!< hydrogen (fuel cell or H₂ engine)
    double fc_out = 0;            //!< fuel-cell net output [J]
    double grid = 0;              //!< energy drawn from the grid cable [J]
    double battery_terminal = 0;  //!< ∫P_t, discharge positive [J]
    double battery_chemical = 0;  //!< ∫P_chem [J]
    double prime_mover = 0;       //!< ∫ prime-mover power (engine shaft or bus) [J]
    double pump_shaft = 0;        //!< ∫ pump (or EH unit) shaft power [J]
    double pump_hydraulic = 0;    //!< ∫ p_p·Q_p delivered by the pump (valve supply) [J]
    double traction = 0, pto = 0; //!< shaft or bus energy into traction and PTO [J]
    double seconds = 0;           //!< run time [s]
    double residual = 0;          //!< max over samples of the closure residual, relative (T1)
};

//! Sizes fixed before the samples are evaluated: from the config, or "auto" from a pre-pass.
struct Sizing {
    std::vector<double> unit_Q_r;  //!< EH: rated flow per port [m³/s] (0 for non-hydraulic)
    std::vector<double> unit_P_em; //!< EH: e-machine rating per port [W]
    double fc_P_r = 0;             //!< fuel cell rated power [W]
    double battery_E_nom = 0;      //!< battery (or FC buffer) nominal energy [J]
    double mean_bus = 0;           //!< mean bus power of a run (the FC filter's start) [W]
};

//! Per-hour and per-shift figures (§3.2, §6.2); NaN where they do not apply (null in JSON).
struct ShiftFigures {
    // per hour of work
    double fuel_l = 0, fuel_kg = 0, co2_fossil_kg = 0, co2_biogenic_kg = 0;
    double battery_terminal_kWh = 0, battery_chemical_kWh = 0, grid_kWh = 0;
    double h2_kg = 0, h2_kg_soc_corrected = 0;
    double prime_mover_mean_kW = 0, prime_mover_peak_kW = 0, engine_load_factor = 0;
    // per shift
    double shift_fuel_l = 0, battery_kWh_bol = 0, battery_kWh_eol = 0, battery_mass_kg = 0;
    double battery_volume_l = 0, peak_c_rate = 0, c_rate_60s = 0, soc_min = 0;
    double fc_rating_kW = 0, shift_h2_kg = 0, h2_tank_mass_kg = 0, h2_tank_volume_l = 0;
    // per operating hour, the shift's idle share included (fleet.md §2.1): work_share · (per
    // hour of work) + (1 − work_share) · (per hour at idle); 0 where a carrier is not used
    double op_fuel_kg = 0;              //!< liquid fuel (diesel, gas oil, HVO) [kg/h]
    double op_h2_kg = 0;                //!< hydrogen, SoC-corrected for the fuel cell [kg/h]
    double op_battery_chemical_kWh = 0; //!< battery, chemical [kWh/h]
    double op_grid_kWh = 0;             //!< from the grid: charging or the cable [kWh/h]
};

//! One Sankey flow [J per cycle].
struct Flow {
    std::string from, to;
    double value = 0;
};

//! 1-s means of the engine for the NRTC export (§3.4).
struct EngineSeconds {
    std::vector<double> P_e; //!< [W]
    std::vector<double> n;   //!< [rpm]
};

//! The result of one variant.
struct VariantResult {
    PowertrainConfig config; //!< as given (ideal applied); `sizing` holds the auto sizes
    Sizing sizing;
    Ledger ledger;     //!< over the computed run (all cycles of the plan)
    double cycles = 1; //!< cycles in the run
    ShiftFigures figures;
    std::optional<double> saving_carrier; //!< 1 − E_carrier/E_carrier,first
    std::optional<double> saving_fuel;    //!< 1 − fuel/fuel_first
    std::vector<Flow> flows;              //!< Sankey, over the run (sankeyFlows(): per cycle)
    Messages messages;                    //!< warnings with their time (flow, overload, SoC …)
    EngineSeconds engine;                 //!< engine drives: the 1-s means for the NRTC export
};

//! The §3.1 channels a variant adds to the profile (ids, units, scales; SI values).
std::vector<ChannelSpec> powertrainChannels(const PowertrainConfig& c,
                                            std::span<const ActuatorPort> ports);

//! The port samples of a block: the channels the ports name, in `columns` (layout order).
std::vector<PortSamples> portSamplesOf(std::span<const ActuatorPort> ports,
                                       const ChannelLayout& layout,
                                       std::span<const double* const> columns);

//! The layout columns of a port's channels (−1 = none), looked up once per run.
struct PortColumns {
    int speed = -1, effort = -1, power = -1, demand = -1, recoverable = -1;
};
std::vector<PortColumns> portColumnsOf(std::span<const ActuatorPort> ports,
                                       const ChannelLayout& layout);
//! The port samples of a block from its column pointers.
void portSamplesAt(std::span<const PortColumns> ports, std::span<const double* const> columns,
                   std::vector<PortSamples>& out);

//! 1-s means of an engine's power [W] and speed [rpm] (second [j, j + 1)).
EngineSeconds engineSeconds(const double* P_e, const double* n_rpm, const double* time,
                            std::size_t n, double dt);

//! One variant evaluated block by block, so that one mechanics run feeds every variant and a
//! long plan never needs its whole profile in memory. evaluate() is const: blocks may run on
//! several threads into their own Sums, merged in grid order. Battery and fuel-cell drives
//! carry a state: evaluate() leaves them the bus power (2 values per sample) and storage()
//! finishes the samples, in grid order.
class VariantStage {
public:
    struct Sums;
    struct SumsDeleter {
        void operator()(Sums* s) const;
    };
    using SumsPtr = std::unique_ptr<Sums, SumsDeleter>;
    VariantStage(const PowertrainConfig& c, const Sizing& sizing, std::vector<ActuatorPort> ports,
                 std::size_t N, double dt, double cycles);
    ~VariantStage();
    VariantStage(const VariantStage&) = delete;
    VariantStage& operator=(const VariantStage&) = delete;

    //! The §3.1 channels of the variant (what evaluate() and storage() write).
    const std::vector<ChannelSpec>& channels() const;
    bool hasStorage() const;
    SumsPtr newSums() const;
    //! Samples k0 … k0 + n − 1: `ports` the block's port samples, `time` its times, `channels`
    //! (optional) the variant's channels for the block, `bus` (storage drives) 2·n values.
    void evaluate(Sums& sums, std::size_t k0, std::size_t n, std::span<const PortSamples> ports,
                  const double* time, std::span<double* const> channels, double* bus) const;
    //! Folds a later block's sums into `into`.
    void merge(Sums& into, const Sums& next) const;
    //! Battery and fuel cell: the samples k0 … k0 + n − 1 from evaluate()'s `bus`, in grid order.
    void storage(Sums& sums, std::size_t k0, std::size_t n, const double* bus, const double* time,
                 std::span<double* const> channels);
    //! The result from the sums of the whole run.
    VariantResult finish(const Sums& total) const;

private:
    struct Impl;
    std::vector<ActuatorPort> ports_;
    PowertrainConfig config_;
    Sizing sizing_;
    std::unique_ptr<Impl> d_;
};

//! Evaluates variants on one computed profile. `columns` are the profile's channels (layout
//! order, SI), `n` samples at `dt`.
class PowertrainRun {
public:
    PowertrainRun(const ChannelLayout& layout, std::span<const double* const> columns,
                  std::size_t n, double dt, double cycles = 1);
    //! A run on given port samples (synthetic fixtures such as SYN-1 of §4 T4).
    PowertrainRun(std::vector<ActuatorPort> ports, std::vector<PortSamples> samples, std::size_t n,
                  double dt, double cycles = 1);

    //! Sizes the "auto" parts of `c` from this run (EH units, FC rating, battery energy).
    Sizing size(const PowertrainConfig& c) const;
    //! Runs a variant; `channels` (optional) receives the powertrainChannels() per sample,
    //! `seconds` (optional) the engine's 1-s means.
    VariantResult run(const PowertrainConfig& c, const Sizing& sizing,
                      std::span<double* const> channels = {},
                      EngineSeconds* seconds = nullptr) const;
    //! Sizes and runs every variant, fills the savings against the first.
    std::vector<VariantResult> runAll(std::span<const PowertrainConfig> variants) const;

    std::span<const ActuatorPort> ports() const { return ports_; }

private:
    std::vector<ActuatorPort> ports_;
    std::vector<PortSamples> samples_;
    std::size_t n_ = 0;
    double dt_ = 0;
    double cycles_ = 1;
    const double* time_ = nullptr;
};

//! Fills every result's savings against the first (carrier energy, fuel).
void fillSavings(std::vector<VariantResult>& results);

//! The Sankey flows of a ledger, per cycle [J]; every inner node balances.
std::vector<Flow> sankeyFlows(const VariantResult& r);

} // namespace lpg::pt
