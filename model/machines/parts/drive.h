#pragma once

// The travel drive as a machine part (machines.md S5, model.md §4.5): the rotating-mass factor,
// the driveline efficiency and the drag area with their table fragment; how a drive task's
// ground, grade and rolling resistance resolve; the traction force; the four drive channels and
// their per-sample values; the adhesion check; the actuator port.

#include "machines/machine.h"
#include "machines/parts/binding.h"
#include "machines/parts/events.h"
#include "machines/parts/geometry.h"

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lpg::parts {

struct DriveParams {
    double delta = 1.05;     //!< rotating-mass factor δ [-]
    double eta_drive = 0.85; //!< driveline efficiency η_d [-]
    double c_dA = 0;         //!< drag area c_d·A [m²]
};

ParamSpec rotatingMassSpec();
ParamSpec drivelineEfficiencySpec();
ParamSpec dragAreaSpec();
//! A rolling-resistance coefficient parameter (f, 0 … 1) of the machine.
ParamSpec rollingResistanceSpec(std::string_view key, std::string_view label,
                                std::string_view symbol, std::string_view help);
//! The adhesion coefficient μ_adh of the traction limit (group Limits).
ParamSpec adhesionSpec();

//! delta, eta_drive, c_dA of the DriveParams at member M.
template <class P, auto M>
std::vector<ParamBinding<P>> driveBindings() {
    return {LPG_PART_NUMBER(P, M, delta, rotatingMassSpec()),
            LPG_PART_NUMBER(P, M, eta_drive, drivelineEfficiencySpec()),
            LPG_PART_NUMBER(P, M, c_dA, dragAreaSpec())};
}

// --- tasks -----------------------------------------------------------------------------------

//! A named ground (or undercarriage) a drive task may give, with its rolling resistance.
struct Surface {
    std::string_view name;
    double f = 0; //!< rolling-resistance coefficient [-]
};
//! The grounds of model.md §4.5: asphalt 0.015, gravel 0.04, soil 0.08, forest 0.15, sand 0.15.
std::span<const Surface> groundSurfaces();
//! The task key "surface" choosing one of groundSurfaces().
TaskParamSpec groundSurfaceParam();
//! The drive tasks' "grade_percent" parameter: slope along +x, −100 … 100 %.
TaskParamSpec gradeParam();
//! The drive tasks' "rolling_resistance" parameter (f, 0 … 1); `help` names what it overrides.
TaskParamSpec rollingResistanceParam(std::string_view help);

//! Settings of one drive task (S5).
struct DriveSettings {
    double f = 0;     //!< rolling resistance [-]
    double sin_a = 0; //!< sin α of the grade
    double cos_a = 1; //!< cos α
};

//! A drive task's settings: the machine's `f`, replaced by the surface the task names under
//! `surfaceKey` (one of `surfaces`), replaced by its "rolling_resistance"; the grade from
//! "grade_percent" (α = atan(grade/100)).
DriveSettings resolveDrive(const Task& task, double f, std::string_view surfaceKey = {},
                           std::span<const Surface> surfaces = {});

// --- mechanics -------------------------------------------------------------------------------

//! S5: F = δ·m·ẍ + sgn(ẋ)·[f·m·g·cos α + ½·ρ_air·c_dA·ẋ²] + m·g·sin α + F_proc.
inline double driveForce(const DriveSettings& d, double m, double delta, double c_dA, double v,
                         double a, double F_proc) {
    const double sgn = v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0);
    return delta * m * a + sgn * (d.f * m * kG * d.cos_a + 0.5 * kRhoAir * c_dA * v * v) +
           m * kG * d.sin_a + F_proc;
}
inline double driveForce(const DriveSettings& d, const DriveParams& p, double m, double v, double a,
                         double F_proc = 0) {
    return driveForce(d, m, p.delta, p.c_dA, v, a, F_proc);
}

//! The four drive channels: force, power, demand, recoverable.
void appendDriveChannels(std::vector<ChannelSpec>& out);

//! Writes the drive channels from the traction force and speed: P = F·ẋ, demand = P/η for
//! P ≥ 0, recoverable = −P·η for P < 0 (model.md §4.5).
inline void writeDrive(double* const* out, std::size_t first, std::size_t i, double F, double v,
                       double eta) {
    const double P = F * v;
    out[first + 0][i] = F;
    out[first + 1][i] = P;
    out[first + 2][i] = P >= 0 ? P / eta : 0.0;
    out[first + 3][i] = P < 0 ? -P * eta : 0.0;
}

//! Warns at the first sample of a block where |F| > μ_adh·m·g (the wheels would spin), with
//! the count ("check.adhesion"); `force` is the traction-force channel, m = `mass` + payload.
void checkAdhesion(const SampleBlock& b, const double* force, double mu, double mass);

//! The port of the travel drive moving DOF `travel`; `power` is its Power channel.
ActuatorPort drivePort(const DofInfo& travel, const std::string& power = "drive_power_kW");

} // namespace lpg::parts
