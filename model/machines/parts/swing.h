#pragma once

// The slewing ring and swing motor as a machine part (model.md §4.4): bearing friction after the
// Liebherr rule, the swing torque M = I·ψ̈ + İ·ψ̇ + M_f, the six swing channels and their
// per-sample values, and the actuator port.

#include "core/messages.h"
#include "machines/machine.h"
#include "machines/parts/binding.h"

#include <cstddef>
#include <string>
#include <vector>

namespace lpg::parts {

struct SlewingRingParams {
    double mu = 0;  //!< slewing-ring friction coefficient μ [-]
    double D_L = 0; //!< raceway diameter D_L [m]
};

ParamSpec slewingFrictionSpec();
ParamSpec slewingDiameterSpec();

//! mu, D_L of the SlewingRingParams at member M.
template <class P, auto M>
std::vector<ParamBinding<P>> slewingRingBindings() {
    return {LPG_PART_NUMBER(P, M, mu, slewingFrictionSpec()),
            LPG_PART_NUMBER(P, M, D_L, slewingDiameterSpec())};
}

//! D_L > 0 when μ > 0.
void checkSlewingRing(const Machine& m, Messages& out, const SlewingRingParams& r);

//! Bearing friction torque M_f = μ/2·(4.4·M_k + F_a·D_L) from the tilting moment M_k [N m] and
//! the axial load F_a [N] (Liebherr; model.md §4.4).
inline double slewingRingFriction(double mu, double D_L, double Mk, double Fa) {
    return mu / 2 * (4.4 * Mk + Fa * D_L);
}

//! One sample of the swing.
struct SwingSample {
    double inertia = 0;     //!< I about the slew axis [kg m²]
    double torque = 0;      //!< M [N m]
    double friction = 0;    //!< signed bearing friction [N m]
    double power = 0;       //!< M·ψ̇ [W]
    double demand = 0;      //!< [W]
    double recoverable = 0; //!< [W]
};

//! M = I·ψ̈ + İ·ψ̇ + sgn(ψ̇)·M_f; demand P when P ≥ 0, else the braking demand brake·|ψ̇|
//! (brake = p_back·D_sw of the swing motor, 0 without one).
inline SwingSample swingSample(double I, double Id, double alpha, double w, double Mf,
                               double brake) {
    SwingSample s;
    s.inertia = I;
    s.friction = w > 0 ? Mf : (w < 0 ? -Mf : 0.0);
    s.torque = I * alpha + Id * w + s.friction;
    s.power = s.torque * w;
    s.demand = s.power >= 0 ? s.power : brake * (w < 0 ? -w : w);
    s.recoverable = s.power < 0 ? -s.power : 0.0;
    return s;
}

//! The six swing channels (inertia, torque, friction, power, demand, recoverable); a torque
//! limit > 0 [N m] is checked on |M| (parameter `limitParam`).
void appendSwingChannels(std::vector<ChannelSpec>& out, double torque_limit_Nm = 0,
                         const std::string& limitParam = {});

inline void writeSwing(double* const* out, std::size_t first, std::size_t i, const SwingSample& s) {
    out[first + 0][i] = s.inertia;
    out[first + 1][i] = s.torque;
    out[first + 2][i] = s.friction;
    out[first + 3][i] = s.power;
    out[first + 4][i] = s.demand;
    out[first + 5][i] = s.recoverable;
}

//! The port of the swing moving DOF `swing`; D_eff is the motor's displacement per radian of
//! the upper carriage [m³/rad] (0 = not given).
ActuatorPort swingPort(const DofInfo& swing, double D_eff);

} // namespace lpg::parts
