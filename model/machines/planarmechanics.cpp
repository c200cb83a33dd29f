#include "machines/planarmechanics.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "machines/machine.h"
#include "plan/plan.h"

namespace lpg::planar {

void VanishedArm::report(const SampleBlock& b) const {
    if (!b.events || count == 0)
        return;
    EvalEvent e;
    e.severity = Severity::Error;
    e.code = "mechanics.moment_arm";
    e.actuator = actuator;
    e.time_s = b.time[first];
    e.value = value;
    e.count = count;
    e.text = substitute(translate("Mechanics",
                                  "the %1 cylinder's moment arm vanishes (%2 m): the cylinder "
                                  "line passes through its joint and the force would be infinite"),
                        {actuator, formatRounded(value, 3)});
    b.events->push_back(std::move(e));
}

void reportQuasiStaticOnly(const SampleBlock& b, std::string_view machineName) {
    if (!b.events || b.first != 0 || b.size == 0)
        return;
    EvalEvent e;
    e.severity = Severity::Warning;
    e.code = "mechanics.dynamics";
    e.time_s = b.time[0];
    e.text = substitute(translate("Mechanics", "\"dynamics\": \"rigid_body\" is not available for "
                                               "the %1; its joint torques are quasi-static"),
                        {machineName});
    b.events->push_back(std::move(e));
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

ChannelSpec channel(const std::string& name, const std::string& label, const std::string& unit,
                    double scale, ChannelRole role, const std::string& actuator) {
    ChannelSpec c;
    c.name = name;
    c.label = label;
    c.unit = unit;
    c.scale = scale;
    c.role = role;
    c.actuator = actuator;
    return c;
}

void cylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                      const std::string& label, double p_max_Pa, double l_min, double l_max,
                      const std::string& prefix) {
    out.push_back(
        channel(id + "_torque_kNm", label + " joint torque", "kNm", 1e-3, ChannelRole::Torque, id));
    ChannelSpec l =
        channel(id + "_cyl_length_m", label + " cylinder length", "m", 1, ChannelRole::Length, id);
    l.limit.lower = l_min;
    l.limit.upper = l_max;
    l.limit.name = "the stroke";
    l.limit.param = prefix + ".l_max";
    out.push_back(l);
    out.push_back(channel(id + "_cyl_speed_m_s", label + " cylinder speed", "m/s", 1,
                          ChannelRole::RodSpeed, id));
    out.push_back(channel(id + "_cyl_force_kN", label + " cylinder force", "kN", 1e-3,
                          ChannelRole::Force, id));
    ChannelSpec p = channel(id + "_cyl_pressure_bar", label + " cylinder pressure", "bar", 1e-5,
                            ChannelRole::Pressure, id);
    p.limit.upper = p_max_Pa;
    p.limit.name = "p_max";
    p.limit.param = "p_max_bar";
    out.push_back(p);
    out.push_back(channel(id + "_power_kW", label + " power", "kW", 1e-3, ChannelRole::Power, id));
    out.push_back(
        channel(id + "_demand_kW", label + " demand", "kW", 1e-3, ChannelRole::Demand, id));
    out.push_back(channel(id + "_recoverable_kW", label + " recoverable", "kW", 1e-3,
                          ChannelRole::Recoverable, id));
}

void driveChannels(std::vector<ChannelSpec>& out) {
    out.push_back(
        channel("drive_force_kN", "Traction force", "kN", 1e-3, ChannelRole::Force, "drive"));
    out.push_back(
        channel("drive_power_kW", "Drive power", "kW", 1e-3, ChannelRole::Power, "drive"));
    out.push_back(
        channel("drive_demand_kW", "Drive demand", "kW", 1e-3, ChannelRole::Demand, "drive"));
    out.push_back(channel("drive_recoverable_kW", "Drive recoverable", "kW", 1e-3,
                          ChannelRole::Recoverable, "drive"));
}

void machineError(const Machine& m, Messages& out, const std::string& key,
                  const std::string& text) {
    std::string field = "machine.";
    field.append(key);
    out.add(
        {Severity::Error,
         substitute(translate("Machine", "machine %1: %2"), {m.name.empty() ? m.id : m.name, text}),
         -1, field, std::nullopt, "machine.range"});
}

namespace {

void checkRod(const Machine& m, Messages& out, const std::string& prefix, double rod, double bore) {
    if (std::isfinite(rod) && std::isfinite(bore) && rod >= bore) {
        std::string key = prefix;
        key.append(".rod_mm");
        machineError(
            m, out, key,
            substitute(translate("Machine", "\"%1\" must be smaller than the bore (%2 mm), "
                                            "got %3 mm"),
                       {key, formatNumber(bore), formatNumber(rod)}));
    }
}

void checkStroke(const Machine& m, Messages& out, const std::string& prefix, double lmin,
                 double lmax) {
    if (std::isfinite(lmin) && std::isfinite(lmax) && !(lmin < lmax)) {
        std::string key = prefix;
        key.append(".l_max");
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" (%2 m) must be greater than l_min "
                                                     "(%3 m)"),
                                {key, formatNumber(lmax), formatNumber(lmin)}));
    }
}

} // namespace

void checkPinCylinder(const Machine& m, Messages& out, const std::string& prefix,
                      const PinCylinderParams& c) {
    checkRod(m, out, prefix, c.rod_mm, c.bore_mm);
    checkStroke(m, out, prefix, c.l_min, c.l_max);
    if (c.s == 0) {
        std::string key = prefix;
        key.append(".s");
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" must be +1 or −1, got 0"), {key}));
    }
}

void checkConstantArmCylinder(const Machine& m, Messages& out, const std::string& prefix,
                              const ConstantArmCylinderParams& c) {
    checkRod(m, out, prefix, c.rod_mm, c.bore_mm);
    checkStroke(m, out, prefix, c.l_min, c.l_max);
    if (c.rho == 0) {
        std::string key = prefix;
        key.append(".rho");
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" must not be 0 (the cylinder would "
                                                     "need an infinite force)"),
                                {key}));
    }
}

const double* taskNumber(const Task& t, std::string_view key) {
    const TaskValue* v = t.findExtra(key);
    return v ? std::get_if<double>(v) : nullptr;
}

const std::string* taskString(const Task& t, std::string_view key) {
    const TaskValue* v = t.findExtra(key);
    return v ? std::get_if<std::string>(v) : nullptr;
}

const bool* taskBool(const Task& t, std::string_view key) {
    const TaskValue* v = t.findExtra(key);
    return v ? std::get_if<bool>(v) : nullptr;
}

void taskMessage(Messages& out, Severity s, const Task& t, int index, const std::string& field,
                 const std::string& text, const char* code) {
    out.add({s, taskLabel(index, t.name) + ": " + text, index, field, std::nullopt, code});
}

} // namespace lpg::planar
