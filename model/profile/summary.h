#pragma once

// The summary of a computed plan (model.md §8): per actuator, per task (the energy ledger) and
// per plan. Accumulated block by block (in parallel), so it needs no stored profile.

#include "core/messages.h"
#include "plan/plan.h"
#include "profile/profile.h"
#include "schedule/scheduler.h"

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lpg {

//! A peak value and when it occurred.
struct Peak {
    double value = 0;  //!< SI
    double time_s = 0; //!< [s]
};

struct ActuatorSummary {
    std::string id;                     //!< "boom", "arm", "swing", "drive"
    std::string label;                  //!< "Boom"
    Peak peak_demand;                   //!< [W]
    double mean_demand_W = 0;           //!< energy demand / plan duration [W]
    double energy_demand_J = 0;         //!< ∫ demand dt [J]
    double energy_recoverable_J = 0;    //!< ∫ recoverable dt [J]
    double energy_power_J = 0;          //!< ∫ P dt, the net mechanical work [J]
    std::optional<Peak> peak_force;     //!< max |F| [N]
    std::optional<Peak> peak_pressure;  //!< max p [Pa]
    std::optional<Peak> peak_rod_speed; //!< max |v| [m/s]
    std::optional<Peak> peak_torque;    //!< max |τ| [N m]
    std::optional<double> min_length_m; //!< shortest cylinder length [m]
    std::optional<double> max_length_m; //!< longest cylinder length [m]
};

struct TaskSummary {
    int task = 0;                       //!< 0-based index
    std::string name;                   //!< task name
    double start_s = 0;                 //!< scheduled start of the first copy (cycle 1) [s]
    double end_s = 0;                   //!< end of the last copy (cycle 1) [s]
    double set_duration_s = 0;          //!< [s]
    double duration_s = 0;              //!< effective duration of one copy [s]
    std::optional<double> set_velocity; //!< [plan unit/s]
    std::optional<double> velocity;     //!< effective peak speed [plan unit/s]
    std::string velocity_unit;          //!< "deg/s", "m/s"
    std::optional<double> set_ramp;     //!< "ramp %" given
    std::optional<double> ramp;         //!< effective ramp fraction
    std::string adjustment; //!< rule applied ("Eq. 2: duration extended", …), empty if none
    std::vector<double>
        energy_J;              //!< demand per actuator during the task, all copies and cycles [J]
    double energy_total_J = 0; //!< sum of energy_J over the actuators [J]
};

//! Cylinder length range in one cycle.
struct CycleRange {
    int cycle = 0;
    double min = 0; //!< [m]
    double max = 0; //!< [m]
};

struct Summary {
    double cycle_time_s = 0; //!< [s]
    int cycles = 1;
    double duration_s = 0;           //!< whole plan [s]
    double energy_demand_J = 0;      //!< total demand energy [J]
    double energy_recoverable_J = 0; //!< [J]
    double mean_power_W = 0;         //!< energy / duration [W]
    double energy_per_hour_J = 0;    //!< energy per operating hour [J/h]
    double energy_per_cycle_J = 0;   //!< energy demand / cycles [J]
    Peak peak_total_demand;          //!< [W]
    std::vector<ActuatorSummary> actuators;
    std::vector<TaskSummary> tasks;
    //! Per cylinder (actuator id) the length range per cycle.
    std::vector<std::pair<std::string, std::vector<CycleRange>>> cylinder_ranges;

    const ActuatorSummary* findActuator(std::string_view id) const;
};

//! Samples above a channel's upper limit.
struct Exceedance {
    bool any = false;
    double first_time = 0; //!< [s]
    std::size_t count = 0; //!< samples outside the limit
    double beyond = 0;     //!< worst distance outside [SI]
    Peak max{0, 0};        //!< the value at the worst sample
};

//! Per-block partial results (thread-local), merged in grid order.
struct BlockStats {
    std::size_t k0 = 0;
    std::size_t n = 0;
    std::vector<double> first, last, sum;               //!< per tracked channel
    std::vector<Peak> max, maxAbs;                      //!< per tracked channel
    std::vector<Exceedance> exceed;                     //!< per tracked channel
    std::vector<std::pair<std::size_t, double>> ledger; //!< (task·actuators + actuator, J)
    struct Range {
        std::size_t tracked;
        int cycle;
        double min, max;
    };
    std::vector<Range> ranges;

    //! Appends the stats of the blocks that follow (`next.k0 == k0 + n`); an empty stats
    //! (n == 0) becomes a copy of `next`, its memory reused.
    void append(const BlockStats& next);
};

class SummaryAccumulator {
public:
    SummaryAccumulator(const Plan& plan, const Schedule& schedule, const ChannelLayout& layout);
    ~SummaryAccumulator();

    //! Reduces one evaluated block into `stats` (thread-safe; call from any thread). `stats`
    //! is overwritten; its memory is reused, so a caller can keep one per slot.
    void reduce(std::size_t k0, std::size_t n, const std::vector<const double*>& cols,
                BlockStats& stats) const;
    //! Merges the stats of consecutive blocks (call in grid order).
    void merge(const BlockStats& stats);
    //! The summary, and plan-check messages (limits exceeded, cylinder ranges) into `messages`.
    Summary finish(Messages& messages) const;

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace lpg
