#include "machines/parts/pto.h"

namespace lpg::parts {

ParamSpec ptoRatedSpeedSpec() {
    return spec::number("pto.n_rated_rpm", "PTO", "Rated PTO speed", "n_n", "rpm", 0, 1e4, true,
                        ScaleLaw::None, "ω_n = π·n_n/30; P_ss applies at it.");
}

ParamSpec ptoInertiaSpec() {
    return spec::number("pto.J", "PTO", "PTO driveline inertia", "J", "kg m²", 0, 1e5, false,
                        ScaleLaw::None, "Inertia at the PTO shaft when a pto task gives no J.");
}

namespace {

ChannelSpec ptoChannel(const char* name, const char* label, const char* unit, ChannelRole role) {
    ChannelSpec c;
    c.name = name;
    c.label = label;
    c.unit = unit;
    c.scale = 1e-3;
    c.role = role;
    c.actuator = "pto";
    return c;
}

} // namespace

void appendPtoChannels(std::vector<ChannelSpec>& out) {
    out.push_back(ptoChannel("pto_torque_kNm", "PTO torque", "kNm", ChannelRole::Torque));
    out.push_back(ptoChannel("pto_power_kW", "PTO power", "kW", ChannelRole::Power));
    out.push_back(ptoChannel("pto_demand_kW", "PTO demand", "kW", ChannelRole::Demand));
    out.push_back(
        ptoChannel("pto_recoverable_kW", "PTO recoverable", "kW", ChannelRole::Recoverable));
}

ActuatorPort ptoPort(const DofInfo& shaft) {
    ActuatorPort a;
    a.id = "pto";
    a.label = "PTO";
    a.kind = ActuatorKind::Pto;
    a.dof = std::string(shaft.id);
    a.speed = std::string(shaft.value_name); // the PTO's DOF is its speed
    a.effort = "pto_torque_kNm";
    a.power = "pto_power_kW";
    a.demand = "pto_demand_kW";
    a.recoverable = "pto_recoverable_kW";
    return a;
}

} // namespace lpg::parts
