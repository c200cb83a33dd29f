#include "machines/parts/swing.h"

#include "core/text.h"
#include "machines/parts/channels.h"
#include "machines/parts/taskparams.h"

namespace lpg::parts {

ParamSpec slewingFrictionSpec() {
    return spec::number("mu", "Swing", "Slewing-ring friction", "μ", "", 0, 1, false,
                        ScaleLaw::None,
                        "Friction coefficient of the slewing ring (0 disables bearing friction; "
                        "paper ref. 24).");
}

ParamSpec slewingDiameterSpec() {
    return spec::number("D_L", "Swing", "Slewing-ring diameter", "D_L", "m", 0, 100, false,
                        ScaleLaw::Length,
                        "Raceway diameter of the slewing ring (needed when μ > 0).");
}

void checkSlewingRing(const Machine& m, Messages& out, const SlewingRingParams& r) {
    if (r.mu > 0 && !(r.D_L > 0))
        machineError(m, out, "D_L", translate("Machine", "\"D_L\" must be > 0 when \"mu\" > 0"));
}

void appendSwingChannels(std::vector<ChannelSpec>& out, double torque_limit_Nm,
                         const std::string& limitParam) {
    out.push_back(
        channel("swing_inertia_kgm2", "Swing inertia", "kg m²", 1, ChannelRole::Inertia, "swing"));
    ChannelSpec torque =
        channel("swing_torque_kNm", "Swing torque", "kNm", 1e-3, ChannelRole::Torque, "swing");
    if (torque_limit_Nm > 0) {
        torque.limit.upper = torque_limit_Nm;
        torque.limit.absolute = true;
        torque.limit.name = "the swing torque limit";
        torque.limit.param = limitParam;
    }
    out.push_back(torque);
    out.push_back(channel("swing_friction_kNm", "Slewing-ring friction", "kNm", 1e-3,
                          ChannelRole::Friction, "swing"));
    appendPowerChannels(out, "swing", "Swing");
}

ActuatorPort swingPort(const DofInfo& swing, double D_eff, double p_back) {
    ActuatorPort a = actuatorPort("swing", "Swing", ActuatorKind::Rotary, swing.id,
                                  std::string(swing.rate_name), "swing_torque_kNm");
    a.D_eff = D_eff;
    a.p_back = p_back;
    return a;
}

} // namespace lpg::parts
