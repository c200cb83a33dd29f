#pragma once

// The one constructor of channel descriptions the parts and machines use.

#include "profile/channel.h"

#include <string>
#include <string_view>
#include <vector>

namespace lpg::parts {

//! A channel description (values SI, display = value × scale).
ChannelSpec channel(std::string name, std::string label, std::string unit, double scale,
                    ChannelRole role = ChannelRole::Other, std::string actuator = {});

//! The power channels of actuator `id`: <id>_power_kW, <id>_demand_kW, <id>_recoverable_kW
//! ("<label> power", "<label> demand", "<label> recoverable").
void appendPowerChannels(std::vector<ChannelSpec>& out, const std::string& id,
                         const std::string& label);

//! The port of actuator `id` moving DOF `dof`, with its speed and effort (force or torque)
//! channels and the power channels <id>_power_kW, <id>_demand_kW, <id>_recoverable_kW.
ActuatorPort actuatorPort(const std::string& id, std::string label, ActuatorKind kind,
                          std::string_view dof, std::string speed, std::string effort);

} // namespace lpg::parts
