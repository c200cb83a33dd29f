#include "profile.h"

#include "machines/machine.h"

namespace lpg {

int ChannelLayout::find(std::string_view name) const {
    for (std::size_t i = 0; i < specs.size(); ++i)
        if (specs[i].name == name)
            return static_cast<int>(i);
    return -1;
}

ChannelLayout channelLayout(const Machine& machine) {
    ChannelLayout l;
    l.specs.push_back({"time_s", "Time", "s", 1.0, ChannelRole::Time, "", "", ChannelLimit{}});
    l.time = 0;
    l.first_dof = 1;
    for (const DofInfo& d : machine.dofs()) {
        const double s = 1.0 / dofToSI(d.kind);
        const std::string label(d.label);
        l.specs.push_back({std::string(d.value_name), label, std::string(dofUnit(d.kind, 0)), s,
                           ChannelRole::Position, "", std::string(d.id), ChannelLimit{}});
        l.specs.push_back({std::string(d.rate_name), label + " rate",
                           std::string(dofUnit(d.kind, 1)), s, ChannelRole::Velocity, "",
                           std::string(d.id), ChannelLimit{}});
        l.specs.push_back({std::string(d.accel_name), label + " acceleration",
                           std::string(dofUnit(d.kind, 2)), s, ChannelRole::Acceleration, "",
                           std::string(d.id), ChannelLimit{}});
    }
    l.payload = l.specs.size();
    l.specs.push_back(
        {"payload_kg", "Payload", "kg", 1.0, ChannelRole::Payload, "", "", ChannelLimit{}});
    l.first_machine = l.specs.size();
    for (ChannelSpec& c : machine.channels())
        l.specs.push_back(std::move(c));
    l.machine_count = l.specs.size() - l.first_machine;
    l.actuators = machine.actuators();
    for (std::size_t i = l.first_machine; i < l.specs.size(); ++i) {
        if (l.specs[i].role == ChannelRole::Demand)
            l.demands.push_back(i);
        else if (l.specs[i].role == ChannelRole::Recoverable)
            l.recoverables.push_back(i);
    }
    if (!l.demands.empty()) {
        l.total_demand = l.specs.size();
        l.specs.push_back({"total_demand_kW", "Total demand", "kW", 1e-3, ChannelRole::TotalDemand,
                           "", "", ChannelLimit{}});
        l.total_recoverable = l.specs.size();
        l.specs.push_back({"total_recoverable_kW", "Total recoverable", "kW", 1e-3,
                           ChannelRole::TotalRecoverable, "", "", ChannelLimit{}});
        l.energy = l.specs.size();
        l.specs.push_back({"energy_demand_kWh", "Cumulative energy demand", "kWh", 1.0 / 3.6e6,
                           ChannelRole::Energy, "", "", ChannelLimit{}});
    }
    return l;
}

const Eigen::ArrayXd& Profile::column(std::string_view name) const {
    static const Eigen::ArrayXd empty;
    const int i = find(name);
    return i < 0 ? empty : columns[static_cast<std::size_t>(i)];
}

Eigen::ArrayXd Profile::display(std::string_view name) const {
    const int i = find(name);
    if (i < 0)
        return {};
    return columns[static_cast<std::size_t>(i)] * layout.specs[static_cast<std::size_t>(i)].scale;
}

} // namespace lpg
