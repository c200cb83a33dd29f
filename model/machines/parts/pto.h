#pragma once

// The power take-off as a machine part (machines.md §3): rated speed and driveline inertia with
// their table fragment, the shaft torque T = (P_ss/ω_n)·(ω/ω_n)² + J·ω̇, the four PTO channels
// and their per-sample values, and the actuator port.

#include "machines/machine.h"
#include "machines/parts/binding.h"

#include <cstddef>
#include <vector>

namespace lpg::parts {

struct PtoParams {
    double n_rated_rpm = 1000; //!< rated PTO speed n_n [rpm]
    double J = 0;              //!< default driveline inertia at the PTO shaft [kg m²]
};

ParamSpec ptoRatedSpeedSpec();
ParamSpec ptoInertiaSpec();

template <class P, auto M>
std::vector<ParamBinding<P>> ptoBindings() {
    return {LPG_PART_NUMBER(P, M, n_rated_rpm, ptoRatedSpeedSpec()),
            LPG_PART_NUMBER(P, M, J, ptoInertiaSpec())};
}

//! T = (P_ss/ω_n)·(ω/ω_n)² + J·ω̇ [N m]: the steady-state power P_ss [W] at the rated speed
//! ω_n [rad/s], at shaft speed ω [rad/s] and acceleration ω̇ [rad/s²].
inline double ptoTorque(double P_ss, double omega_n, double J, double w, double wd) {
    const double r = w / omega_n;
    return P_ss / omega_n * r * r + J * wd;
}

//! Torque, power, demand, recoverable.
void appendPtoChannels(std::vector<ChannelSpec>& out);

inline void writePto(double* const* out, std::size_t first, std::size_t i, double T, double w) {
    const double P = T * w;
    out[first + 0][i] = T;
    out[first + 1][i] = P;
    out[first + 2][i] = P > 0 ? P : 0.0;
    out[first + 3][i] = P < 0 ? -P : 0.0;
}

ActuatorPort ptoPort(const DofInfo& shaft);

} // namespace lpg::parts
