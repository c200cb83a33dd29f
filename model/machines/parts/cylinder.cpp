#include "machines/parts/cylinder.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "machines/machine.h"
#include "machines/parts/channels.h"
#include "machines/parts/geometry.h"
#include "machines/parts/taskparams.h"

#include <numbers>

namespace lpg::parts {

std::string_view cylinderKey(std::string_view prefix, std::string_view field) {
    std::string key(prefix);
    key += '.';
    key += field;
    return intern(std::move(key));
}

ParamSpec strokeMinSpec(const CylinderText& t, std::string_view help) {
    return spec::length(cylinderKey(t.prefix, "l_min"), t.group,
                        intern(std::string(t.label) + " cylinder shortest length"), "l_min", help);
}

ParamSpec strokeMaxSpec(const CylinderText& t) {
    return spec::length(cylinderKey(t.prefix, "l_max"), t.group,
                        intern(std::string(t.label) + " cylinder longest length"), "l_max",
                        "End of the stroke; the plan check warns above it.");
}

ParamSpec pinSpec(const CylinderText& t, std::string_view field, std::string_view label,
                  std::string_view symbol, std::string_view help) {
    return spec::length(cylinderKey(t.prefix, field), t.group,
                        intern(std::string(t.label) + " cylinder " + std::string(label)), symbol,
                        help);
}

ParamSpec gammaSpec(const CylinderText& t, const PinText& pin) {
    return spec::number(cylinderKey(t.prefix, "gamma0_deg"), t.group,
                        intern(std::string(t.label) + " cylinder angle γ₀"), "γ₀", "deg", -360, 360,
                        false, ScaleLaw::None,
                        intern("Included angle between the two pins at " + std::string(pin.joint) +
                               " when " + std::string(pin.q) + " = 0."));
}

ParamSpec senseSpec(const CylinderText& t, const PinText& pin) {
    ParamSpec s = spec::number(cylinderKey(t.prefix, "s"), t.group,
                               intern(std::string(t.label) + " cylinder sense"), "s", "", -1, 1,
                               false, ScaleLaw::None, pin.s_help);
    s.integer = true;
    return s;
}

// --- checks ----------------------------------------------------------------------------------

void checkBore(const Machine& m, Messages& out, std::string_view prefix, const CylinderBore& c) {
    if (std::isfinite(c.rod_mm) && std::isfinite(c.bore_mm) && c.rod_mm >= c.bore_mm) {
        const std::string key(cylinderKey(prefix, "rod_mm"));
        machineError(
            m, out, key,
            substitute(translate("Machine", "\"%1\" must be smaller than the bore (%2 mm), "
                                            "got %3 mm"),
                       {key, formatNumber(c.bore_mm), formatNumber(c.rod_mm)}));
    }
}

namespace {

void checkStroke(const Machine& m, Messages& out, std::string_view prefix, double lmin,
                 double lmax) {
    if (std::isfinite(lmin) && std::isfinite(lmax) && !(lmin < lmax)) {
        const std::string key(cylinderKey(prefix, "l_max"));
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" (%2 m) must be greater than l_min "
                                                     "(%3 m)"),
                                {key, formatNumber(lmax), formatNumber(lmin)}));
    }
}

} // namespace

void checkPinCylinder(const Machine& m, Messages& out, std::string_view prefix,
                      const PinCylinderParams& c) {
    checkBore(m, out, prefix, c);
    checkStroke(m, out, prefix, c.l_min, c.l_max);
    if (c.s == 0) {
        const std::string key(cylinderKey(prefix, "s"));
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" must be +1 or −1, got 0"), {key}));
    }
}

void checkMomentArm(const Machine& m, Messages& out, std::string_view prefix, double rho) {
    if (rho == 0) {
        const std::string key(cylinderKey(prefix, "rho"));
        machineError(m, out, key,
                     substitute(translate("Machine", "\"%1\" must not be 0 (the cylinder would "
                                                     "need an infinite force)"),
                                {key}));
    }
}

void checkConstantArmCylinder(const Machine& m, Messages& out, std::string_view prefix,
                              const ConstantArmCylinderParams& c) {
    checkBore(m, out, prefix, c);
    checkStroke(m, out, prefix, c.l_min, c.l_max);
    checkMomentArm(m, out, prefix, c.rho);
}

// --- mechanics -------------------------------------------------------------------------------

CylinderAreas::CylinderAreas(const CylinderBore& c) {
    const double D = c.bore_mm * 1e-3;
    const double d = c.rod_mm * 1e-3;
    A_piston = c.n * std::numbers::pi * D * D / 4;
    A_annulus = c.n * std::numbers::pi * (D * D - d * d) / 4;
}

JointCylinder::JointCylinder(const PinCylinderParams& p)
    : a(p.a)
    , b(p.b)
    , gamma0(p.gamma0_deg * kDeg)
    , s(p.s) {}

ConstantArmCylinder::ConstantArmCylinder(const ConstantArmCylinderParams& p)
    : rho(p.rho)
    , l_min(p.l_min)
    , q_lmin(p.q_at_l_min_deg * kDeg) {}

void appendCylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                            const std::string& label, const CylinderChannels& what) {
    if (what.torque)
        out.push_back(channel(id + "_torque_kNm", label + " joint torque", "kNm", 1e-3,
                              ChannelRole::Torque, id));
    if (what.length) {
        ChannelSpec l = channel(id + "_cyl_length_m", label + " cylinder length", "m", 1,
                                ChannelRole::Length, id);
        if (what.l_max > what.l_min) {
            l.limit.lower = what.l_min;
            l.limit.upper = what.l_max;
            l.limit.name = "the stroke";
            l.limit.param = what.stroke_param;
        }
        out.push_back(std::move(l));
    }
    out.push_back(channel(id + "_cyl_speed_m_s", label + " cylinder speed", "m/s", 1,
                          ChannelRole::RodSpeed, id));
    out.push_back(channel(id + "_cyl_force_kN", label + " cylinder force", "kN", 1e-3,
                          ChannelRole::Force, id));
    ChannelSpec p = channel(id + "_cyl_pressure_bar", label + " cylinder pressure", "bar", 1e-5,
                            ChannelRole::Pressure, id);
    if (what.p_max_Pa > 0) {
        p.limit.upper = what.p_max_Pa;
        p.limit.name = "p_max";
        p.limit.param = "p_max_bar";
    }
    out.push_back(std::move(p));
    appendPowerChannels(out, id, label);
}

void appendCylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                            const std::string& label, double p_max_Pa, double l_min, double l_max,
                            const std::string& prefix) {
    CylinderChannels what;
    what.p_max_Pa = p_max_Pa;
    what.l_min = l_min;
    what.l_max = l_max;
    what.stroke_param = prefix + ".l_max";
    appendCylinderChannels(out, id, label, what);
}

ActuatorPort cylinderPort(const std::string& id, const std::string& label, std::string_view dof,
                          const CylinderBore& bore, double p_back) {
    const CylinderAreas areas(bore);
    ActuatorPort a = actuatorPort(id, label, ActuatorKind::Cylinder, dof, id + "_cyl_speed_m_s",
                                  id + "_cyl_force_kN");
    a.pressure = id + "_cyl_pressure_bar";
    a.A_p = areas.A_piston;
    a.single_acting = bore.rod_mm == 0;
    a.A_a = a.single_acting ? 0.0 : areas.A_annulus;
    a.p_back = p_back;
    return a;
}

} // namespace lpg::parts
