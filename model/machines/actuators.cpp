#include "actuators.h"

#include "core/numberformat.h"
#include "core/text.h"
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
                            const std::string& label, const CylinderChannels& what) {
    if (what.torque)
        out.push_back(makeChannel(id + "_torque_kNm", label + " joint torque", "kNm", 1e-3,
                                  ChannelRole::Torque, id));
    if (what.length) {
        ChannelSpec l = makeChannel(id + "_cyl_length_m", label + " cylinder length", "m", 1,
                                    ChannelRole::Length, id);
        if (what.l_max > what.l_min) {
            l.limit.lower = what.l_min;
            l.limit.upper = what.l_max;
            l.limit.name = "the stroke";
            l.limit.param = what.stroke_param;
        }
        out.push_back(std::move(l));
    }
    out.push_back(makeChannel(id + "_cyl_speed_m_s", label + " cylinder speed", "m/s", 1,
                              ChannelRole::RodSpeed, id));
    out.push_back(makeChannel(id + "_cyl_force_kN", label + " cylinder force", "kN", 1e-3,
                              ChannelRole::Force, id));
    ChannelSpec p = makeChannel(id + "_cyl_pressure_bar", label + " cylinder pressure", "bar", 1e-5,
                                ChannelRole::Pressure, id);
    if (what.p_max_Pa > 0) {
        p.limit.upper = what.p_max_Pa;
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

void appendDriveChannels(std::vector<ChannelSpec>& out) {
    out.push_back(
        makeChannel("drive_force_kN", "Traction force", "kN", 1e-3, ChannelRole::Force, "drive"));
    out.push_back(
        makeChannel("drive_power_kW", "Drive power", "kW", 1e-3, ChannelRole::Power, "drive"));
    out.push_back(
        makeChannel("drive_demand_kW", "Drive demand", "kW", 1e-3, ChannelRole::Demand, "drive"));
    out.push_back(makeChannel("drive_recoverable_kW", "Drive recoverable", "kW", 1e-3,
                              ChannelRole::Recoverable, "drive"));
}

double surfaceRollingResistance(const std::string& s) {
    if (s == "asphalt")
        return 0.015;
    if (s == "gravel")
        return 0.04;
    if (s == "soil")
        return 0.08;
    if (s == "forest" || s == "sand")
        return 0.15;
    return -1;
}

TaskParamSpec gradeParam() {
    return {"grade_percent",
            TaskParamType::Number,
            "%",
            -100,
            100,
            false,
            {},
            "Slope along +x in percent (default 0)."};
}

TaskParamSpec rollingResistanceParam(std::string_view help) {
    return {"rolling_resistance", TaskParamType::Number, "", 0, 1, false, {}, help};
}

EvalEvent vanishedArmEvent(const char* actuator, double time_s, double arm_m, std::size_t count) {
    EvalEvent e;
    e.severity = Severity::Error;
    e.code = "mechanics.moment_arm";
    e.actuator = actuator;
    e.time_s = time_s;
    e.value = arm_m;
    e.count = count;
    e.text = substitute(translate("Mechanics",
                                  "the %1 cylinder's moment arm vanishes (%2 m): the cylinder "
                                  "line passes through its joint and the force would be infinite"),
                        {actuator, formatRounded(arm_m, 3)});
    return e;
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

std::optional<bool> taskBool(const Task& task, std::string_view key) {
    if (const TaskValue* v = task.findExtra(key); v && std::holds_alternative<bool>(*v))
        return std::get<bool>(*v);
    return std::nullopt;
}

} // namespace lpg
