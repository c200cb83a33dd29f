#include "actuators.h"

#include "plan/plan.h"

#include <numbers>
#include <variant>

namespace lpg {

ChannelSpec makeChannel(std::string name, std::string label, std::string unit, double scale,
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

HydraulicCylinder::HydraulicCylinder(double n, double bore_mm, double rod_mm) {
    const double D = bore_mm * 1e-3;
    const double d = rod_mm * 1e-3;
    A_piston = n * std::numbers::pi * D * D / 4;
    A_annulus = n * std::numbers::pi * (D * D - d * d) / 4;
}

void appendCylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                            const std::string& label, bool withTorque, double p_max_Pa) {
    if (withTorque)
        out.push_back(makeChannel(id + "_torque_kNm", label + " joint torque", "kNm", 1e-3,
                                  ChannelRole::Torque, id));
    out.push_back(makeChannel(id + "_cyl_speed_m_s", label + " cylinder speed", "m/s", 1,
                              ChannelRole::RodSpeed, id));
    out.push_back(makeChannel(id + "_cyl_force_kN", label + " cylinder force", "kN", 1e-3,
                              ChannelRole::Force, id));
    ChannelSpec p = makeChannel(id + "_cyl_pressure_bar", label + " cylinder pressure", "bar", 1e-5,
                                ChannelRole::Pressure, id);
    if (p_max_Pa > 0) {
        p.limit.upper = p_max_Pa;
        p.limit.name = "p_max";
        p.limit.param = "p_max_bar";
    }
    out.push_back(std::move(p));
    out.push_back(
        makeChannel(id + "_power_kW", label + " power", "kW", 1e-3, ChannelRole::Power, id));
    out.push_back(
        makeChannel(id + "_demand_kW", label + " demand", "kW", 1e-3, ChannelRole::Demand, id));
    out.push_back(makeChannel(id + "_recoverable_kW", label + " recoverable", "kW", 1e-3,
                              ChannelRole::Recoverable, id));
}

std::optional<double> taskNumber(const Task& task, std::string_view key) {
    if (const TaskValue* v = task.findExtra(key); v && std::holds_alternative<double>(*v))
        return std::get<double>(*v);
    return std::nullopt;
}

std::optional<std::string> taskString(const Task& task, std::string_view key) {
    if (const TaskValue* v = task.findExtra(key); v && std::holds_alternative<std::string>(*v))
        return std::get<std::string>(*v);
    return std::nullopt;
}

} // namespace lpg
