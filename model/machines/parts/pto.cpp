#include "machines/parts/pto.h"

#include "machines/parts/channels.h"

namespace lpg::parts {

ParamSpec ptoRatedSpeedSpec() {
    return spec::number("pto.n_rated_rpm", "PTO", "Rated PTO speed", "n_n", "rpm", 0, 1e4, true,
                        ScaleLaw::None, "ω_n = π·n_n/30; P_ss applies at it.");
}

ParamSpec ptoInertiaSpec() {
    return spec::number("pto.J", "PTO", "PTO driveline inertia", "J", "kg m²", 0, 1e5, false,
                        ScaleLaw::None, "Inertia at the PTO shaft when a pto task gives no J.");
}

void appendPtoChannels(std::vector<ChannelSpec>& out) {
    out.push_back(channel("pto_torque_kNm", "PTO torque", "kNm", 1e-3, ChannelRole::Torque, "pto"));
    appendPowerChannels(out, "pto", "PTO");
}

ActuatorPort ptoPort(const DofInfo& shaft) {
    // The PTO's DOF is its speed.
    return actuatorPort("pto", "PTO", ActuatorKind::Pto, shaft.id, std::string(shaft.value_name),
                        "pto_torque_kNm");
}

} // namespace lpg::parts
