// Counterbalance forklift (machines.md §4): parameters, DOFs, tasks, checks, mechanics (mast
// lift with chain, tilt about the mast pivot, S5 drive), pose drawing, descriptor.

#include "machines/forklift.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "machines/actuators.h"
#include "machines/machinetypes.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lpg {

namespace {

using P = ForkliftParams;
constexpr double kG = 9.81;     // [m/s²]
constexpr double kRhoAir = 1.2; // [kg/m³]

ParamSpec speedSpec(std::string_view key, std::string_view label, std::string_view symbol,
                    std::string_view help) {
    return spec::number(key, "Limits", label, symbol, "m/s", 0, 100, true, ScaleLaw::None, help);
}

ParamSpec accelSpec(std::string_view key, std::string_view label, std::string_view unit) {
    return spec::number(key, "Limits", label, "a_max", unit, 0, 1e5, false, ScaleLaw::None,
                        "Acceleration limit of the DOF for the motion profile (0 = no limit).");
}

ParamSpec rodSpec(std::string_view key, std::string_view label, std::string_view help) {
    return spec::number(key, "Cylinders", label, "d", "mm", 0, 2000, false, ScaleLaw::Bore, help);
}

} // namespace

const std::vector<ParamBinding<P>>& Forklift::bindings() {
    static const std::vector<ParamBinding<P>> table = {
        LPG_NUMBER(P, operating_mass,
                   spec::mass("operating_mass", "Masses", "Truck mass (with battery)", "m_truck",
                              "Truck without load; the drive moves it plus the load.")),
        LPG_NUMBER(P, capacity,
                   spec::mass("capacity", "Masses", "Rated capacity", "Q_rated",
                              "Rated load at the load centre c; a larger task load is a plan-check "
                              "warning. Scales with the truck mass (machines.md S7).")),
        LPG_NUMBER(
            P, load_centre,
            spec::length("load_centre", "Mast", "Load centre", "c",
                         "Load centre ahead of the fork face (rated capacity refers to it).")),
        LPG_NUMBER(P, m_carriage,
                   spec::mass("m_carriage", "Masses", "Carriage and forks", "m_c",
                              "Rises with the forks at ḣ.")),
        LPG_NUMBER(P, m_inner_mast,
                   spec::mass("m_inner_mast", "Masses", "Inner mast", "m_im",
                              "Rises at ḣ/2 (two-stage mast, 2:1 chain).")),
        LPG_NUMBER(P, m_outer_mast,
                   spec::mass("m_outer_mast", "Masses", "Outer mast", "m_om",
                              "Fixed to the tilt pivot; enters the tilt torque only.")),
        LPG_NUMBER(P, eta_mast,
                   spec::number("eta_mast", "Cylinders", "Mast and chain efficiency", "η_m", "", 0,
                                1, true, ScaleLaw::None,
                                "Cylinder force 2·Q_h/η_m raising, 2·Q_h·η_m lowering.")),
        LPG_NUMBER(P, lift_cylinder.n,
                   spec::count("lift_cylinder.n", "Cylinders", "Lift cylinders",
                               "Number of lift cylinders acting in parallel.")),
        LPG_NUMBER(P, lift_cylinder.bore_mm,
                   spec::diameter("lift_cylinder.bore_mm", "Cylinders", "Lift cylinder bore", "D",
                                  "Plunger diameter of one lift cylinder.")),
        LPG_NUMBER(P, lift_cylinder.rod_mm,
                   rodSpec("lift_cylinder.rod_mm", "Lift cylinder rod",
                           "Rod diameter (< bore); 0 = plunger (single-acting ram).")),
        LPG_NUMBER(P, tilt_cylinder.n,
                   spec::count("tilt_cylinder.n", "Cylinders", "Tilt cylinders",
                               "Number of tilt cylinders acting in parallel.")),
        LPG_NUMBER(P, tilt_cylinder.bore_mm,
                   spec::diameter("tilt_cylinder.bore_mm", "Cylinders", "Tilt cylinder bore", "D",
                                  "Piston diameter of one tilt cylinder.")),
        LPG_NUMBER(P, tilt_cylinder.rod_mm,
                   rodSpec("tilt_cylinder.rod_mm", "Tilt cylinder rod", "Rod diameter (< bore).")),
        LPG_NUMBER(P, tilt_cylinder.rho,
                   spec::coordinate("tilt_cylinder.rho", "Cylinders", "Tilt cylinder moment arm",
                                    "ρ",
                                    "Constant signed moment arm about the tilt pivot: F = τ_β/ρ, "
                                    "v = ρ·β̇ (negative: the cylinders pull to tilt back).")),
        LPG_NUMBER(P, u_f,
                   spec::coordinate("u_f", "Mast", "Fork face ahead of the pivot", "u_f",
                                    "Horizontal distance (mast coordinates) from the tilt pivot to "
                                    "the fork face.")),
        LPG_NUMBER(P, z_p,
                   spec::coordinate("z_p", "Mast", "Tilt pivot height", "z_p",
                                    "Height of the tilt pivot above the ground.")),
        LPG_NUMBER(P, h_L,
                   spec::length("h_L", "Mast", "Load height", "h_L",
                                "Height of the load; its centre of mass is at h + h_L/2.")),
        LPG_NUMBER(P, mast.carriage_du,
                   spec::coordinate("mast.carriage_du", "Mast", "Carriage centre, u offset", "Δu_c",
                                    "Carriage centre of mass at u = u_f + Δu_c.")),
        LPG_NUMBER(P, mast.carriage_dw,
                   spec::coordinate("mast.carriage_dw", "Mast", "Carriage centre, w offset", "Δw_c",
                                    "Carriage centre of mass at w = h + Δw_c − z_p.")),
        LPG_NUMBER(P, mast.mast_u,
                   spec::coordinate("mast.mast_u", "Mast", "Mast centre, u", "u_m",
                                    "Inner and outer mast centres of mass at u = u_m.")),
        LPG_NUMBER(P, mast.inner_mast_dw,
                   spec::coordinate("mast.inner_mast_dw", "Mast", "Inner mast centre, w offset",
                                    "Δw_im", "Inner mast centre of mass at w = h/2 + Δw_im.")),
        LPG_NUMBER(P, mast.outer_mast_w,
                   spec::coordinate("mast.outer_mast_w", "Mast", "Outer mast centre, w", "w_om",
                                    "Outer mast centre of mass at w = w_om.")),
        LPG_NUMBER(P, delta,
                   spec::number("delta", "Drive", "Rotating-mass factor", "δ", "", 1, 3, false,
                                ScaleLaw::None,
                                "Wheels and driveline that spin up with the truck.")),
        LPG_NUMBER(P, f,
                   spec::number("f", "Drive", "Rolling resistance", "f", "", 0, 1, false,
                                ScaleLaw::None,
                                "Default rolling-resistance coefficient of drive tasks.")),
        LPG_NUMBER(P, eta_drive,
                   spec::number("eta_drive", "Drive", "Driveline efficiency", "η_d", "", 0, 1, true,
                                ScaleLaw::None, "From the wheel power to the drive's demand.")),
        LPG_NUMBER(P, c_dA,
                   spec::number("c_dA", "Drive", "Drag area", "c_d·A", "m²", 0, 1000, false,
                                ScaleLaw::Area,
                                "Aerodynamic drag coefficient times frontal area.")),
        LPG_NUMBER(
            P, adhesion,
            spec::number("adhesion", "Limits", "Adhesion coefficient", "μ_adh", "", 0, 2, true,
                         ScaleLaw::None,
                         "The plan check warns where the traction force exceeds μ_adh·m·g.")),
        LPG_NUMBER(P, v_lift_laden,
                   speedSpec("v_lift_laden", "Lifting speed, laden", "v_lift",
                             "Rated lifting speed with load; a faster lift_raise is a plan-check "
                             "warning.")),
        LPG_NUMBER(P, v_lower,
                   speedSpec("v_lower", "Lowering speed", "v_lower",
                             "Rated lowering speed; a faster lift_lower is a plan-check warning.")),
        LPG_NUMBER(P, v_travel,
                   speedSpec("v_travel", "Travel speed", "v_travel",
                             "Rated travel speed; a faster drive is a plan-check warning.")),
        LPG_NUMBER(P, p_back_bar,
                   spec::number("p_back_bar", "Limits", "Back pressure while lowering", "p_back",
                                "bar", 0, 1000, false, ScaleLaw::None,
                                "Pressure held in the filling chamber while a load lowers itself "
                                "(model.md §4.3).")),
        LPG_NUMBER(P, p_max_bar,
                   spec::number("p_max_bar", "Limits", "Maximum pressure", "p_max", "bar", 0, 2000,
                                false, ScaleLaw::None,
                                "Relief pressure; the plan check warns above it (0 = no check).")),
        LPG_NUMBER(P, a_max.travel, accelSpec("a_max.travel", "Travel acceleration limit", "m/s²")),
        LPG_NUMBER(P, a_max.lift, accelSpec("a_max.lift", "Lift acceleration limit", "m/s²")),
        LPG_NUMBER(P, a_max.tilt, accelSpec("a_max.tilt", "Tilt acceleration limit", "deg/s²")),
        LPG_NUMBER(P, default_pose.travel,
                   spec::number("default_pose.travel", "Default pose", "Travel", "x", "m", -1e6,
                                1e6, false, ScaleLaw::None,
                                "Position when neither initial_pose nor a task sets it.")),
        LPG_NUMBER(P, default_pose.lift,
                   spec::number("default_pose.lift", "Default pose", "Fork height", "h", "m", -10,
                                100, false, ScaleLaw::Length, "Fork height when nothing sets it.")),
        LPG_NUMBER(P, default_pose.tilt,
                   spec::number("default_pose.tilt", "Default pose", "Mast tilt", "β", "deg", -90,
                                90, false, ScaleLaw::None, "Mast tilt when nothing sets it.")),
    };
    return table;
}

std::span<const DofInfo> Forklift::dofs() const {
    static const DofInfo d[] = {
        {"travel", "Travel", "x", DofKind::Length, "travel_position_m", "travel_speed_m_s",
         "travel_accel_m_s2"},
        {"lift", "Lift", "h", DofKind::Length, "lift_position_m", "lift_speed_m_s",
         "lift_accel_m_s2"},
        {"tilt", "Tilt", "β", DofKind::Angle, "tilt_angle_deg", "tilt_rate_deg_s",
         "tilt_accel_deg_s2"},
    };
    return d;
}

std::span<const TaskKind> Forklift::taskKinds() const {
    static const std::vector<TaskKind> kinds = [] {
        const TaskParamSpec grade = gradeParam();
        const TaskParamSpec rolling =
            rollingResistanceParam("Rolling-resistance coefficient f; overrides the truck's.");
        return std::vector<TaskKind>{
            {"drive",
             {},
             Travel,
             0,
             true,
             {grade, rolling},
             "Drive",
             "Travel along x (forward or reverse); value_ini/value_fin may be omitted."},
            {"lift_raise",
             {},
             Lift,
             +1,
             false,
             {},
             "Lift raise",
             "Raise the forks (h increases); load picks a load up."},
            {"lift_lower",
             {},
             Lift,
             -1,
             false,
             {},
             "Lift lower",
             "Lower the forks (h decreases); load 0 sets the load down."},
            {"tilt_back",
             {},
             Tilt,
             +1,
             false,
             {},
             "Tilt back",
             "Tilt the mast back (β increases)."},
            {"tilt_fwd",
             {},
             Tilt,
             -1,
             false,
             {},
             "Tilt forward",
             "Tilt the mast forward (β decreases)."},
            {"wait", {}, -1, 0, false, {}, "Wait", "Hold every DOF for the duration."},
        };
    }();
    return kinds;
}

void Forklift::validateExtra(Messages& out) const {
    auto rodCheck = [&](const char* key, double rod, double bore) {
        if (std::isfinite(rod) && std::isfinite(bore) && rod >= bore)
            out.add(
                {Severity::Error,
                 substitute(translate("Machine", "machine %1: \"%2\" must be smaller than the "
                                                 "bore (%3 mm), got %4 mm"),
                            {name.empty() ? id : name, key, formatNumber(bore), formatNumber(rod)}),
                 -1, std::string("machine.") + key, std::nullopt, "machine.rod"});
    };
    rodCheck("lift_cylinder.rod_mm", params.lift_cylinder.rod_mm, params.lift_cylinder.bore_mm);
    rodCheck("tilt_cylinder.rod_mm", params.tilt_cylinder.rod_mm, params.tilt_cylinder.bore_mm);
    if (std::isfinite(params.tilt_cylinder.rho) && params.tilt_cylinder.rho == 0)
        out.add({Severity::Error,
                 substitute(translate("Machine", "machine %1: \"tilt_cylinder.rho\" must not be 0 "
                                                 "(the tilt force would be infinite)"),
                            {name.empty() ? id : name}),
                 -1, "machine.tilt_cylinder.rho", std::nullopt, "machine.range"});
}

void Forklift::validateTask(const Task& task, int index, Messages& out) const {
    const std::string label = taskLabel(index, task.name);
    if (task.load_kg && *task.load_kg > params.capacity)
        out.add({Severity::Warning,
                 label + ": " +
                     substitute(translate("Check", "load %1 kg is above the rated capacity of %2 "
                                                   "kg (at the load centre %3 m)"),
                                {formatRounded(*task.load_kg), formatRounded(params.capacity),
                                 formatRounded(params.load_centre)}),
                 index, "load", std::nullopt, "check.capacity"});
    const TaskKind* kind = findTaskKind(task.name);
    if (!kind || !task.velocity_max)
        return;
    double limit = 0;
    std::string what;
    if (kind->name == "lift_raise" && !(task.load_kg && *task.load_kg == 0)) {
        limit = params.v_lift_laden;
        what = translate("Check", "the rated lifting speed (laden)");
    } else if (kind->name == "lift_lower") {
        limit = params.v_lower;
        what = translate("Check", "the rated lowering speed");
    } else if (kind->name == "drive") {
        limit = params.v_travel;
        what = translate("Check", "the rated travel speed");
    }
    if (limit > 0 && *task.velocity_max > limit * (1 + 1e-9))
        out.add({Severity::Warning,
                 label + ": " +
                     substitute(translate("Check", "velocity_max %1 m/s is above %2 of %3 m/s"),
                                {formatRounded(*task.velocity_max), what, formatRounded(limit)}),
                 index, "velocity_max", std::nullopt, "check.speed"});
}

double Forklift::liftLoad(const ForkliftParams& p, double load_kg) {
    return (load_kg + p.m_carriage) * kG + p.m_inner_mast * kG / 2;
}

double Forklift::tiltTorque(const ForkliftParams& p, double h, double beta, double load_kg) {
    const double c = std::cos(beta);
    const double s = std::sin(beta);
    auto moment = [&](double m, double u, double w) { return m * (u * c - w * s); };
    return kG * (moment(load_kg, p.u_f + p.load_centre, h + p.h_L / 2 - p.z_p) +
                 moment(p.m_carriage, p.u_f + p.mast.carriage_du, h + p.mast.carriage_dw - p.z_p) +
                 moment(p.m_inner_mast, p.mast.mast_u, h / 2 + p.mast.inner_mast_dw) +
                 moment(p.m_outer_mast, p.mast.mast_u, p.mast.outer_mast_w));
}

// --- mechanics ----------------------------------------------------------------------------

namespace {

enum Channel : std::size_t {
    LiftSpeed,
    LiftForce,
    LiftPressure,
    LiftPower,
    LiftDemand,
    LiftRecoverable,
    TiltTorque,
    TiltSpeed,
    TiltForce,
    TiltPressure,
    TiltPower,
    TiltDemand,
    TiltRecoverable,
    DriveForce,
    DrivePower,
    DriveDemand,
    DriveRecoverable,
    ChannelCount
};

struct DriveSetting {
    double f = 0;     //!< rolling resistance [-]
    double sin_a = 0; //!< slope along +x
    double cos_a = 1;
};

class ForkliftEvaluator final : public MachineEvaluator {
public:
    ForkliftEvaluator(const Forklift& machine, const Plan& plan)
        : p_(machine.params)
        , lift_(p_.lift_cylinder.n, p_.lift_cylinder.bore_mm, p_.lift_cylinder.rod_mm)
        , tilt_(p_.tilt_cylinder.n, p_.tilt_cylinder.bore_mm, p_.tilt_cylinder.rod_mm) {
        drive_.resize(plan.tasks.size());
        for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
            const Task& t = plan.tasks[i];
            DriveSetting& d = drive_[i];
            d.f = taskNumber(t, "rolling_resistance").value_or(p_.f);
            if (const auto g = taskNumber(t, "grade_percent")) {
                const double a = std::atan(*g / 100);
                d.sin_a = std::sin(a);
                d.cos_a = std::cos(a);
            }
        }
    }

    void evaluate(const SampleBlock& b) const override;

private:
    ForkliftParams p_;
    HydraulicCylinder lift_;
    HydraulicCylinder tilt_;
    std::vector<DriveSetting> drive_;
};

void ForkliftEvaluator::evaluate(const SampleBlock& b) const {
    using D = Forklift::Dof;
    const std::size_t n = b.size;
    const double* payload = b.payload;
    const double* xd = b.qd[D::Travel];
    const double* xdd = b.qdd[D::Travel];
    const double* h = b.q[D::Lift];
    const double* hd = b.qd[D::Lift];
    const double* beta = b.q[D::Tilt];
    const double* betad = b.qd[D::Tilt];
    const std::int32_t* xTask = b.dof_task.empty() ? nullptr : b.dof_task[D::Travel];
    double* const* out = b.out.data();
    const double pBack = p_.p_back_bar * 1e5;
    const double etaM = p_.eta_mast;
    const double rho = p_.tilt_cylinder.rho;
    const double drag = 0.5 * kRhoAir * p_.c_dA;
    for (std::size_t i = 0; i < n; ++i) {
        const double mL = payload[i];

        // Lift: two-stage mast, 2:1 chain; the cylinders move at ḣ/2.
        {
            const double Q = Forklift::liftLoad(p_, mL);
            const double v = hd[i] / 2;
            const double F = hd[i] > 0 ? 2 * Q / etaM : (hd[i] < 0 ? 2 * Q * etaM : 2 * Q);
            const double P = F * v;
            out[LiftSpeed][i] = v;
            out[LiftForce][i] = F;
            out[LiftPressure][i] = lift_.pressure(F);
            out[LiftPower][i] = P;
            out[LiftDemand][i] = lift_.demand(P, v, pBack);
            out[LiftRecoverable][i] = P < 0 ? -P : 0.0;
        }

        // Tilt about the mast pivot, constant-arm cylinders.
        {
            const double tau = Forklift::tiltTorque(p_, h[i], beta[i], mL);
            const double v = rho * betad[i];
            const double F = tau / rho;
            const double P = tau * betad[i];
            out[TiltTorque][i] = tau;
            out[TiltSpeed][i] = v;
            out[TiltForce][i] = F;
            out[TiltPressure][i] = tilt_.pressure(F);
            out[TiltPower][i] = P;
            out[TiltDemand][i] = tilt_.demand(P, v, pBack);
            out[TiltRecoverable][i] = P < 0 ? -P : 0.0;
        }

        // Drive (S5 with m = m_truck + m_L); F = 0 outside drive tasks.
        {
            const std::int32_t t = xTask ? xTask[i] : -1;
            double F = 0;
            if (t >= 0 && static_cast<std::size_t>(t) < drive_.size()) {
                const DriveSetting& d = drive_[static_cast<std::size_t>(t)];
                const double m = p_.operating_mass + mL;
                const double v = xd[i];
                F = p_.delta * m * xdd[i] + m * kG * d.sin_a +
                    signum(v) * (d.f * m * kG * d.cos_a + drag * v * v);
            }
            const double P = F * xd[i];
            out[DriveForce][i] = F;
            out[DrivePower][i] = P;
            out[DriveDemand][i] = P >= 0 ? P / p_.eta_drive : 0.0;
            out[DriveRecoverable][i] = P < 0 ? -P * p_.eta_drive : 0.0;
        }
    }
    const double mu = p_.adhesion;
    recordFirst(
        b, Severity::Warning, "check.adhesion", "drive",
        [&](std::size_t i) {
            return std::fabs(out[DriveForce][i]) > mu * (p_.operating_mass + payload[i]) * kG;
        },
        [&](std::size_t i) { return out[DriveForce][i]; },
        [&](std::size_t i) {
            return substitute(
                translate("Check", "the traction force %1 kN exceeds the adhesion limit "
                                   "%2·m·g = %3 kN: the wheels would spin"),
                {formatRounded(out[DriveForce][i] * 1e-3, 4), formatRounded(mu, 3),
                 formatRounded(mu * (p_.operating_mass + payload[i]) * kG * 1e-3, 4)});
        });
}

} // namespace

std::vector<ChannelSpec> Forklift::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    appendCylinderChannels(c, "lift", "Lift", false, params.p_max_bar * 1e5);
    appendCylinderChannels(c, "tilt", "Tilt", true, params.p_max_bar * 1e5);
    c.push_back(
        makeChannel("drive_force_kN", "Traction force", "kN", 1e-3, ChannelRole::Force, "drive"));
    c.push_back(
        makeChannel("drive_power_kW", "Drive power", "kW", 1e-3, ChannelRole::Power, "drive"));
    c.push_back(
        makeChannel("drive_demand_kW", "Drive demand", "kW", 1e-3, ChannelRole::Demand, "drive"));
    c.push_back(makeChannel("drive_recoverable_kW", "Drive recoverable", "kW", 1e-3,
                            ChannelRole::Recoverable, "drive"));
    return c;
}

std::unique_ptr<MachineEvaluator> Forklift::prepare(const Plan& plan) const {
    return std::make_unique<ForkliftEvaluator>(*this, plan);
}

// --- pose drawing -------------------------------------------------------------------------

PoseDrawing Forklift::poseDrawing(std::span<const double> q, double payload_kg) const {
    const ForkliftParams& p = params;
    const double h = q.size() > Lift ? q[Lift] : p.default_pose.lift;
    const double beta = q.size() > Tilt ? q[Tilt] : p.default_pose.tilt * std::numbers::pi / 180;
    // Origin at the tilt pivot; the ground at y = −z_p. Mast coordinates (u, w) turn by β.
    const double cb = std::cos(beta);
    const double sb = std::sin(beta);
    auto mast = [&](double u, double w) { return Point2{u * cb - w * sb, u * sb + w * cb}; };
    // Proportions of a 2.5 t truck (drawing only), scaled with the truck like lengths.
    const double s = std::cbrt(std::max(1.0, p.operating_mass) / 4300.0);
    const double ground = -p.z_p;
    const double rFront = 0.33 * s;
    const double rRear = 0.27 * s;
    const double wheelbase = 1.65 * s;
    const double frontX = -0.30 * s; // drive axle, just behind the mast
    PoseDrawing d;
    d.has_top = false;
    auto add = [&](ShapeKind k, std::string actuator, std::vector<Point2> pts, double size = 0,
                   std::string label = {}) {
        d.side.push_back({k, std::move(actuator), std::move(pts), size, std::move(label)});
    };
    add(ShapeKind::Ground, "", {{frontX - wheelbase - 1.2 * s, ground}, {3.0 * s, ground}});
    // Truck body, counterweight at the back, overhead guard.
    const double bodyTop = ground + 1.15 * s;
    add(ShapeKind::Body, "",
        {{frontX - wheelbase + 0.1 * s, ground + 0.15 * s},
         {-0.05 * s, ground + 0.15 * s},
         {-0.05 * s, bodyTop},
         {frontX - wheelbase + 0.1 * s, bodyTop}});
    add(ShapeKind::Body, "",
        {{frontX - wheelbase - 0.55 * s, ground + 0.20 * s},
         {frontX - wheelbase + 0.15 * s, ground + 0.20 * s},
         {frontX - wheelbase + 0.15 * s, bodyTop + 0.05 * s},
         {frontX - wheelbase - 0.45 * s, bodyTop + 0.05 * s},
         {frontX - wheelbase - 0.60 * s, ground + 0.60 * s}},
        0, "counterweight");
    add(ShapeKind::Link, "",
        {{-0.15 * s, bodyTop},
         {-0.15 * s, ground + 2.15 * s},
         {frontX - wheelbase + 0.25 * s, ground + 2.15 * s},
         {frontX - wheelbase + 0.15 * s, bodyTop}},
        0.04 * s);
    add(ShapeKind::Wheel, "drive", {{frontX, ground + rFront}}, rFront);
    add(ShapeKind::Wheel, "drive", {{frontX - wheelbase, ground + rRear}}, rRear);
    // Outer mast (tilts with β), inner mast at h/2, carriage and forks at h.
    const double u = p.mast.mast_u;
    const double outerLow = ground + 0.08 * s;
    const double outerLen = 2 * (p.mast.outer_mast_w - outerLow);
    add(ShapeKind::Link, "tilt", {mast(u, outerLow), mast(u, outerLow + outerLen)}, 0.10 * s);
    const double innerLen = 2 * p.mast.inner_mast_dw;
    const double innerLow = h / 2 + p.mast.inner_mast_dw - innerLen / 2;
    add(ShapeKind::Link, "lift",
        {mast(u + 0.06 * s, innerLow), mast(u + 0.06 * s, innerLow + innerLen)}, 0.07 * s);
    add(ShapeKind::Cylinder, "lift",
        {mast(u - 0.06 * s, outerLow), mast(u - 0.06 * s, innerLow + innerLen - 0.05 * s)},
        0.05 * s);
    const double forkW = h - p.z_p; // fork top in mast coordinates
    const double carriageU = p.u_f + p.mast.carriage_du;
    add(ShapeKind::Body, "lift",
        {mast(carriageU - 0.05 * s, forkW), mast(p.u_f, forkW),
         mast(p.u_f, forkW + 2 * p.mast.carriage_dw),
         mast(carriageU - 0.05 * s, forkW + 2 * p.mast.carriage_dw)});
    const double forkLen = std::max(2 * p.load_centre, 0.8 * s) + 0.15 * s;
    add(ShapeKind::Link, "lift",
        {mast(p.u_f, forkW + 0.6 * s), mast(p.u_f, forkW), mast(p.u_f + forkLen, forkW)}, 0.04 * s);
    if (payload_kg > 0)
        add(ShapeKind::Payload, "",
            {mast(p.u_f + 0.02 * s, forkW + 0.03 * s),
             mast(p.u_f + 2 * p.load_centre, forkW + 0.03 * s),
             mast(p.u_f + 2 * p.load_centre, forkW + p.h_L),
             mast(p.u_f + 0.02 * s, forkW + p.h_L)});
    // Tilt cylinders from the frame to the mast (about |ρ| above the pivot).
    const double arm = std::fabs(p.tilt_cylinder.rho);
    add(ShapeKind::Cylinder, "tilt", {{-0.75 * s, arm}, mast(0, arm)}, 0.05 * s);
    add(ShapeKind::Pin, "", {{0, 0}}, 0, "pivot");
    d.tip = mast(p.u_f, forkW);
    return d;
}

// --- descriptor ---------------------------------------------------------------------------

const MachineType& forkliftType() {
    static const MachineType type{
        "forklift",
        "Counterbalance forklift",
        Category::Industry,
        {"battery", "diesel"},
        "forklift_2_5t",
        []() -> std::unique_ptr<Machine> { return std::make_unique<Forklift>(forkliftType()); }};
    return type;
}

} // namespace lpg
