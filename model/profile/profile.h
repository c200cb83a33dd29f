#pragma once

// The load profile: one contiguous array per channel over the sampling grid (SI units), plus
// the run-length encoded active-task column.

#include "profile/channel.h"
#include "schedule/scheduler.h"

#include <Eigen/Core>

#include <string_view>
#include <vector>

namespace lpg {

//! Channel specs of a profile in output order (model.md §8) with the positions generic code needs.
struct ChannelLayout {
    std::vector<ChannelSpec> specs;
    std::size_t time = 0;                     //!< time_s
    std::size_t first_dof = 1;                //!< value, rate, accel of DOF 0, then DOF 1 …
    std::size_t payload = 0;                  //!< payload_kg
    std::size_t first_machine = 0;            //!< first machine channel
    std::size_t machine_count = 0;            //!< number of machine channels
    std::size_t total_demand = SIZE_MAX;      //!< total_demand_kW (absent without demand channels)
    std::size_t total_recoverable = SIZE_MAX; //!< total_recoverable_kW
    std::size_t energy = SIZE_MAX;            //!< energy_demand_kWh
    std::vector<std::size_t> demands;         //!< channels with role Demand
    std::vector<std::size_t> recoverables;    //!< channels with role Recoverable
    std::vector<ActuatorPort> actuators;      //!< the machine's actuators (Machine::actuators())

    int find(std::string_view name) const;
    bool hasTotals() const { return total_demand != SIZE_MAX; }
};

class Machine;
//! The layout for a machine: time, kinematics, payload, the machine's channels, totals.
ChannelLayout channelLayout(const Machine& machine);

class Profile {
public:
    double dt = 0.01;     //!< grid spacing [s]
    std::size_t size = 0; //!< samples
    ChannelLayout layout;
    std::vector<Eigen::ArrayXd> columns; //!< SI values, one per layout.specs entry
    ActiveTasks active;

    int find(std::string_view name) const { return layout.find(name); }
    //! Column by CSV name; an empty array if there is none.
    const Eigen::ArrayXd& column(std::string_view name) const;
    //! Column in display units (× scale).
    Eigen::ArrayXd display(std::string_view name) const;
};

} // namespace lpg
