#include "machines/parts/channels.h"

namespace lpg::parts {

ChannelSpec channel(std::string name, std::string label, std::string unit, double scale,
                    ChannelRole role, std::string actuator) {
    ChannelSpec c;
    c.name = std::move(name);
    c.label = std::move(label);
    c.unit = std::move(unit);
    c.scale = scale;
    c.role = role;
    c.actuator = std::move(actuator);
    return c;
}

void appendPowerChannels(std::vector<ChannelSpec>& out, const std::string& id,
                         const std::string& label) {
    out.push_back(channel(id + "_power_kW", label + " power", "kW", 1e-3, ChannelRole::Power, id));
    out.push_back(
        channel(id + "_demand_kW", label + " demand", "kW", 1e-3, ChannelRole::Demand, id));
    out.push_back(channel(id + "_recoverable_kW", label + " recoverable", "kW", 1e-3,
                          ChannelRole::Recoverable, id));
}

ActuatorPort actuatorPort(const std::string& id, std::string label, ActuatorKind kind,
                          std::string_view dof, std::string speed, std::string effort) {
    ActuatorPort a;
    a.id = id;
    a.label = std::move(label);
    a.kind = kind;
    a.dof = std::string(dof);
    a.speed = std::move(speed);
    a.effort = std::move(effort);
    a.power = id + "_power_kW";
    a.demand = id + "_demand_kW";
    a.recoverable = id + "_recoverable_kW";
    return a;
}

} // namespace lpg::parts
