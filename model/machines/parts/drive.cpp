#include "machines/parts/drive.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "machines/parts/channels.h"
#include "machines/parts/taskparams.h"

#include <cmath>

namespace lpg::parts {

ParamSpec rotatingMassSpec() {
    return spec::number("delta", "Drive", "Rotating-mass factor", "δ", "", 1, 3, false,
                        ScaleLaw::None,
                        "The wheels, tracks and driveline that spin up with the machine (about "
                        "1.05 on wheels, 1.10 on tracks).");
}

ParamSpec drivelineEfficiencySpec() {
    return spec::number("eta_drive", "Drive", "Driveline efficiency", "η_d", "", 0, 1, true,
                        ScaleLaw::None,
                        "From the traction power at the wheels or tracks to the drive's demand.");
}

ParamSpec dragAreaSpec() {
    return spec::number("c_dA", "Drive", "Drag area", "c_d·A", "m²", 0, 1000, false, ScaleLaw::Area,
                        "Aerodynamic drag coefficient times frontal area.");
}

ParamSpec rollingResistanceSpec(std::string_view key, std::string_view label,
                                std::string_view symbol, std::string_view help) {
    return spec::number(key, "Drive", label, symbol, "", 0, 1, false, ScaleLaw::None, help);
}

ParamSpec adhesionSpec() {
    return spec::number("adhesion", "Limits", "Adhesion coefficient", "μ_adh", "", 0, 2, true,
                        ScaleLaw::None,
                        "The plan check warns where the traction force exceeds μ_adh·m·g.");
}

std::span<const Surface> groundSurfaces() {
    static constexpr Surface surfaces[] = {
        {"asphalt", 0.015}, {"gravel", 0.04}, {"soil", 0.08}, {"forest", 0.15}, {"sand", 0.15}};
    return surfaces;
}

TaskParamSpec groundSurfaceParam() {
    std::vector<std::string_view> names;
    for (const Surface& s : groundSurfaces())
        names.push_back(s.name);
    return textParam("surface", std::move(names),
                     "Ground; sets the rolling resistance (asphalt 0.015, gravel 0.04, soil 0.08, "
                     "forest 0.15, sand 0.15).");
}

TaskParamSpec gradeParam() {
    return numberParam("grade_percent", "%", -100, 100, false,
                       "Slope along +x in percent (default 0).");
}

TaskParamSpec rollingResistanceParam(std::string_view help) {
    return numberParam("rolling_resistance", "", 0, 1, false, help);
}

DriveSettings resolveDrive(const Task& task, double f, std::string_view surfaceKey,
                           std::span<const Surface> surfaces) {
    DriveSettings d;
    d.f = f;
    if (!surfaceKey.empty())
        if (const std::optional<std::string> name = taskString(task, surfaceKey))
            for (const Surface& s : surfaces)
                if (s.name == *name)
                    d.f = s.f;
    if (const std::optional<double> r = taskNumber(task, "rolling_resistance"))
        d.f = *r;
    if (const std::optional<double> g = taskNumber(task, "grade_percent")) {
        const double a = std::atan(*g / 100);
        d.sin_a = std::sin(a);
        d.cos_a = std::cos(a);
    }
    return d;
}

void appendDriveChannels(std::vector<ChannelSpec>& out) {
    out.push_back(
        channel("drive_force_kN", "Traction force", "kN", 1e-3, ChannelRole::Force, "drive"));
    appendPowerChannels(out, "drive", "Drive");
}

void checkAdhesion(const SampleBlock& b, const double* force, double mu, double mass) {
    const double* payload = b.payload;
    recordFirst(
        b, Severity::Warning, "check.adhesion", "drive",
        [&](std::size_t i) { return std::fabs(force[i]) > mu * (mass + payload[i]) * kG; },
        [&](std::size_t i) { return force[i]; },
        [&](std::size_t i) {
            return substitute(translate("Check",
                                        "the traction force %1 kN exceeds the adhesion limit "
                                        "%2·m·g = %3 kN: the wheels would spin"),
                              {formatRounded(force[i] * 1e-3, 4), formatRounded(mu, 3),
                               formatRounded(mu * (mass + payload[i]) * kG * 1e-3, 4)});
        });
}

ActuatorPort drivePort(const DofInfo& travel, const std::string& power) {
    ActuatorPort a = actuatorPort("drive", "Drive", ActuatorKind::Traction, travel.id,
                                  std::string(travel.rate_name), "drive_force_kN");
    a.power = power;
    return a;
}

} // namespace lpg::parts
