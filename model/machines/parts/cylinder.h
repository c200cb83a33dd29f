#pragma once

// The hydraulic cylinder as a machine part (model.md §4.3, machines.md S3): n cylinders of one
// bore acting in parallel, mounted between two pins of a joint or with a constant moment arm.
// The part holds the parameters and their table fragments, the rod-versus-bore and stroke
// checks, the channels in model.md §8 order, the per-sample values, and the actuator port the
// powertrain reads (chamber areas, rod speed, force, pressure).

#include "core/messages.h"
#include "machines/parts/binding.h"
#include "profile/channel.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace lpg {
class Machine;
}

namespace lpg::parts {

// --- parameters ------------------------------------------------------------------------------

//! n cylinders of bore D and rod d acting in parallel.
struct CylinderBore {
    double n = 1;       //!< number of cylinders in parallel [-]
    double bore_mm = 0; //!< piston diameter D [mm]
    double rod_mm = 0;  //!< rod diameter d [mm]; 0 = plunger (single-acting ram) where allowed
};

//! A cylinder between a pin at distance a on the proximal body and one at distance b on the
//! distal link of a joint (machines.md S3).
struct PinCylinderParams : CylinderBore {
    double a = 0;          //!< pin distance on the proximal body from the joint [m]
    double b = 0;          //!< pin distance on the distal link from the joint [m]
    double gamma0_deg = 0; //!< included angle at q = 0 [deg]
    double s = 1;          //!< +1: extension increases the joint angle, −1: decreases it
    double l_min = 0;      //!< shortest length (stroke start) [m]
    double l_max = 0;      //!< longest length (stroke end) [m]
};

//! A cylinder with a constant moment arm standing in for a linkage (machines.md S3: fixed ρ).
struct ConstantArmCylinderParams : CylinderBore {
    double rho = 0;            //!< signed moment arm ρ, v = ρ·q̇ [m]
    double l_min = 0;          //!< shortest length [m]
    double l_max = 0;          //!< longest length [m]
    double q_at_l_min_deg = 0; //!< joint angle at which the cylinder is shortest [deg]
};

//! Texts of a cylinder's table fragment.
struct CylinderText {
    std::string_view prefix; //!< key prefix: "boom_cylinder"
    std::string_view label;  //!< "Boom": labels "Boom cylinder bore" …
    std::string_view group = "Cylinders";
    std::string_view D = "D"; //!< symbol of the bore
    std::string_view d = "d"; //!< symbol of the rod
    bool plunger = false;     //!< rod 0 (a single-acting ram) is allowed
};

//! The pin-specific texts of a pin-mounted cylinder.
struct PinText {
    std::string_view joint;   //!< the joint's pin name: "A"
    std::string_view q;       //!< its angle: "θ1"
    std::string_view a_label; //!< "base pin from A"
    std::string_view a_help;
    std::string_view b_label; //!< "boom pin from A"
    std::string_view b_help;
    std::string_view s_help; //!< what +1 means
};

std::string_view cylinderKey(std::string_view prefix, std::string_view field);

//! n, bore_mm, rod_mm of the CylinderBore at member M.
template <class P, auto M>
std::vector<ParamBinding<P>> boreBindings(const CylinderText& t) {
    const std::string low = lowerFirst(t.label);
    const std::string label(t.label);
    ParamSpec rod = spec::diameter(
        cylinderKey(t.prefix, "rod_mm"), t.group, intern(label + " cylinder rod"), t.d,
        t.plunger ? std::string_view("Rod diameter (< bore); 0 = single-acting plunger.")
                  : intern("Rod diameter of one " + low + " cylinder (< bore)."));
    rod.min_open = !t.plunger;
    return {
        LPG_PART_NUMBER(P, M, n,
                        spec::count(cylinderKey(t.prefix, "n"), t.group,
                                    intern(label + " cylinders"),
                                    intern("Number of " + low + " cylinders acting in parallel."))),
        LPG_PART_NUMBER(P, M, bore_mm,
                        spec::diameter(cylinderKey(t.prefix, "bore_mm"), t.group,
                                       intern(label + " cylinder bore"), t.D,
                                       intern("Piston diameter of one " + low + " cylinder."))),
        LPG_PART_NUMBER(P, M, rod_mm, rod),
    };
}

ParamSpec strokeMinSpec(const CylinderText& t, std::string_view help);
ParamSpec strokeMaxSpec(const CylinderText& t);
ParamSpec pinSpec(const CylinderText& t, std::string_view field, std::string_view label,
                  std::string_view symbol, std::string_view help);
ParamSpec gammaSpec(const CylinderText& t, const PinText& pin);
ParamSpec senseSpec(const CylinderText& t, const PinText& pin);

//! l_min, l_max of the part at member M (`minHelp` says what l_min means for it).
template <class P, auto M>
std::vector<ParamBinding<P>>
strokeBindings(const CylinderText& t,
               std::string_view minHelp = "Start of the stroke; the plan check warns below it.") {
    return {LPG_PART_NUMBER(P, M, l_min, strokeMinSpec(t, minHelp)),
            LPG_PART_NUMBER(P, M, l_max, strokeMaxSpec(t))};
}

//! The whole table of a pin-mounted cylinder: bore, pins, γ₀, sense, stroke.
template <class P, auto M>
std::vector<ParamBinding<P>> pinCylinderBindings(const CylinderText& t, const PinText& pin) {
    std::vector<ParamBinding<P>> b = boreBindings<P, M>(t);
    b.push_back(LPG_PART_NUMBER(P, M, a, pinSpec(t, "a", pin.a_label, "a", pin.a_help)));
    b.push_back(LPG_PART_NUMBER(P, M, b, pinSpec(t, "b", pin.b_label, "b", pin.b_help)));
    b.push_back(LPG_PART_NUMBER(P, M, gamma0_deg, gammaSpec(t, pin)));
    b.push_back(LPG_PART_NUMBER(P, M, s, senseSpec(t, pin)));
    append(b, strokeBindings<P, M>(t));
    return b;
}

// --- checks ----------------------------------------------------------------------------------

//! rod < bore (a plunger's rod 0 passes).
void checkBore(const Machine& m, Messages& out, std::string_view prefix, const CylinderBore& c);
//! rod < bore, l_min < l_max, s = ±1.
void checkPinCylinder(const Machine& m, Messages& out, std::string_view prefix,
                      const PinCylinderParams& c);
//! rod < bore, l_min < l_max, ρ ≠ 0.
void checkConstantArmCylinder(const Machine& m, Messages& out, std::string_view prefix,
                              const ConstantArmCylinderParams& c);
//! ρ ≠ 0 (a constant-arm cylinder without a stroke).
void checkMomentArm(const Machine& m, Messages& out, std::string_view prefix, double rho);

// --- mechanics -------------------------------------------------------------------------------

//! The chamber areas of n cylinders in parallel. A plunger (rod 0) has one chamber, which the
//! annulus stands for here (a pressure in both directions, as model.md §4.3 counts it).
struct CylinderAreas {
    double A_piston = 0;  //!< [m²]
    double A_annulus = 0; //!< [m²]
    CylinderAreas() = default;
    explicit CylinderAreas(const CylinderBore& c);
    //! F/A_piston when pushing, |F|/A_annulus when pulling [Pa].
    double pressure(double F) const { return F >= 0 ? F / A_piston : -F / A_annulus; }
    //! P when P ≥ 0, else the lowering case p_back·A_fill·|v| (A_fill by the rod's direction).
    double demand(double P, double v, double p_back) const {
        if (P >= 0)
            return P;
        return p_back * (v > 0 ? A_piston : A_annulus) * (v < 0 ? -v : v);
    }
};

//! S3: a cylinder between pins a and b of a joint, included angle γ = γ₀ + s·q.
struct JointCylinder {
    double a = 0;      //!< [m]
    double b = 0;      //!< [m]
    double gamma0 = 0; //!< [rad]
    double s = 1;      //!< +1 when extension increases q, −1 otherwise
    JointCylinder() = default;
    explicit JointCylinder(const PinCylinderParams& p);
    //! Length l = √(a² + b² − 2ab·cos γ) and signed moment arm ρ = s·a·b·sin γ / l at q [rad].
    void evaluate(double q, double& l, double& rho) const {
        const double g = gamma0 + s * q;
        l = std::sqrt(a * a + b * b - 2 * a * b * std::cos(g));
        rho = l > 0 ? s * a * b * std::sin(g) / l : 0.0;
    }
};

//! A constant-arm cylinder: v = ρ·q̇, l = l_min + ρ·(q − q_lmin).
struct ConstantArmCylinder {
    double rho = 0;    //!< signed moment arm [m]
    double l_min = 0;  //!< shortest length [m]
    double q_lmin = 0; //!< joint angle at l_min [rad]
    ConstantArmCylinder() = default;
    explicit ConstantArmCylinder(const ConstantArmCylinderParams& p);
    double length(double q) const { return l_min + rho * (q - q_lmin); }
};

//! One sample of a cylinder actuator.
struct CylinderSample {
    double torque = 0;      //!< joint torque [N m]
    double length = 0;      //!< [m]
    double speed = 0;       //!< rod speed [m/s]
    double force = 0;       //!< [N]
    double pressure = 0;    //!< [Pa]
    double power = 0;       //!< F·v [W]
    double demand = 0;      //!< [W]
    double recoverable = 0; //!< [W]
};

//! A sample from the joint torque τ, the moment arm ρ, the joint rate q̇ and the length:
//! v = ρ·q̇, F = τ/ρ (0 if ρ vanishes), P = τ·q̇ (= F·v).
inline CylinderSample cylinderSample(double tau, double rho, double qd, double length,
                                     const CylinderAreas& areas, double p_back,
                                     double min_arm = 1e-5) {
    CylinderSample c;
    c.torque = tau;
    c.length = length;
    c.speed = rho * qd;
    c.force = std::fabs(rho) >= min_arm ? tau / rho : 0.0;
    c.pressure = areas.pressure(c.force);
    c.power = tau * qd;
    c.demand = areas.demand(c.power, c.speed, p_back);
    c.recoverable = c.power < 0 ? -c.power : 0.0;
    return c;
}

//! A sample of a cylinder driven through a chain or linkage: force F, rod speed v, power P.
inline CylinderSample cylinderSampleOfForce(double F, double v, double P,
                                            const CylinderAreas& areas, double p_back) {
    CylinderSample c;
    c.speed = v;
    c.force = F;
    c.pressure = areas.pressure(F);
    c.power = P;
    c.demand = areas.demand(P, v, p_back);
    c.recoverable = P < 0 ? -P : 0.0;
    return c;
}

//! Which channels a cylinder actuator has, and their plan-check limits.
struct CylinderChannels {
    bool torque = true;       //!< joint torque (a plunger on a chain has none)
    bool length = true;       //!< cylinder length
    double p_max_Pa = 0;      //!< pressure limit, 0 = none
    double l_min = 0;         //!< stroke [m]; l_min = l_max = 0: no stroke check
    double l_max = 0;         //!< [m]
    std::string stroke_param; //!< parameter key of the stroke, e.g. "boom_cylinder.l_max"
};

//! Appends the channels of cylinder actuator `id` in model.md §8 order: [torque,] [length,] rod
//! speed, force, pressure, power, demand, recoverable.
void appendCylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                            const std::string& label, const CylinderChannels& what);
//! The eight channels with the stroke of the parameters at `prefix` ("boom_cylinder").
void appendCylinderChannels(std::vector<ChannelSpec>& out, const std::string& id,
                            const std::string& label, double p_max_Pa, double l_min, double l_max,
                            const std::string& prefix);

//! Writes a sample into the consecutive channels from `first` ([torque,] [length,] speed …).
template <bool Torque = true, bool Length = true>
inline void writeCylinder(double* const* out, std::size_t first, std::size_t i,
                          const CylinderSample& c) {
    std::size_t k = first;
    if constexpr (Torque)
        out[k++][i] = c.torque;
    if constexpr (Length)
        out[k++][i] = c.length;
    out[k++][i] = c.speed;
    out[k++][i] = c.force;
    out[k++][i] = c.pressure;
    out[k++][i] = c.power;
    out[k++][i] = c.demand;
    out[k][i] = c.recoverable;
}

//! The port of cylinder actuator `id` moving DOF `dof` (its channels as appendCylinderChannels
//! names them).
ActuatorPort cylinderPort(const std::string& id, const std::string& label, std::string_view dof,
                          const CylinderBore& bore);

} // namespace lpg::parts
