// Counterbalance forklift (machines.md §4): parameters, DOFs, tasks, checks, descriptor. The
// mechanics and the drawing: forkliftmechanics.cpp.

#include "machines/forklift.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "machines/machinetypes.h"
#include "machines/parts/taskparams.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lpg {

namespace {

using P = ForkliftParams;

ParamSpec speedSpec(std::string_view key, std::string_view label, std::string_view symbol,
                    std::string_view help) {
    return spec::number(key, "Limits", label, symbol, "m/s", 0, 100, true, ScaleLaw::None, help);
}

} // namespace

const std::vector<ParamBinding<P>>& Forklift::bindings() {
    static const std::vector<ParamBinding<P>> table = [] {
        std::vector<ParamBinding<P>> t = {
            LPG_NUMBER(P, operating_mass,
                       spec::mass("operating_mass", "Masses", "Truck mass (with battery)",
                                  "m_truck",
                                  "Truck without load; the drive moves it plus the load.")),
            LPG_NUMBER(
                P, capacity,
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
                       spec::number("eta_mast", "Cylinders", "Mast and chain efficiency", "η_m", "",
                                    0, 1, true, ScaleLaw::None,
                                    "Cylinder force 2·Q_h/η_m raising, 2·Q_h·η_m lowering.")),
        };
        parts::CylinderText lift{"lift_cylinder", "Lift"};
        lift.plunger = true;
        parts::append(t, parts::boreBindings<P, &P::lift_cylinder>(lift));
        parts::append(t, parts::boreBindings<P, &P::tilt_cylinder>({"tilt_cylinder", "Tilt"}));
        t.insert(
            t.end(),
            {
                LPG_NUMBER(P, tilt_cylinder.rho,
                           spec::coordinate(
                               "tilt_cylinder.rho", "Cylinders", "Tilt cylinder moment arm", "ρ",
                               "Constant signed moment arm about the tilt pivot: F = τ_β/ρ, "
                               "v = ρ·β̇ (negative: the cylinders pull to tilt back).")),
                LPG_NUMBER(P, u_f,
                           spec::coordinate(
                               "u_f", "Mast", "Fork face ahead of the pivot", "u_f",
                               "Horizontal distance (mast coordinates) from the tilt pivot to "
                               "the fork face.")),
                LPG_NUMBER(P, z_p,
                           spec::coordinate("z_p", "Mast", "Tilt pivot height", "z_p",
                                            "Height of the tilt pivot above the ground.")),
                LPG_NUMBER(P, h_L,
                           spec::length("h_L", "Mast", "Load height", "h_L",
                                        "Height of the load; its centre of mass is at h + h_L/2.")),
                LPG_NUMBER(P, mast.carriage_du,
                           spec::coordinate("mast.carriage_du", "Mast", "Carriage centre, u offset",
                                            "Δu_c", "Carriage centre of mass at u = u_f + Δu_c.")),
                LPG_NUMBER(P, mast.carriage_dw,
                           spec::coordinate("mast.carriage_dw", "Mast", "Carriage centre, w offset",
                                            "Δw_c",
                                            "Carriage centre of mass at w = h + Δw_c − z_p.")),
                LPG_NUMBER(P, mast.mast_u,
                           spec::coordinate("mast.mast_u", "Mast", "Mast centre, u", "u_m",
                                            "Inner and outer mast centres of mass at u = u_m.")),
                LPG_NUMBER(P, mast.inner_mast_dw,
                           spec::coordinate("mast.inner_mast_dw", "Mast",
                                            "Inner mast centre, w offset", "Δw_im",
                                            "Inner mast centre of mass at w = h/2 + Δw_im.")),
                LPG_NUMBER(P, mast.outer_mast_w,
                           spec::coordinate("mast.outer_mast_w", "Mast", "Outer mast centre, w",
                                            "w_om", "Outer mast centre of mass at w = w_om.")),
            });
        parts::append(t, parts::driveBindings<P, &P::drive>());
        t.insert(
            t.end(),
            {
                LPG_NUMBER(
                    P, f,
                    parts::rollingResistanceSpec("f", "Rolling resistance", "f",
                                                 "Default rolling-resistance coefficient of drive "
                                                 "tasks.")),
                LPG_NUMBER(P, adhesion, parts::adhesionSpec()),
                LPG_NUMBER(
                    P, v_lift_laden,
                    speedSpec("v_lift_laden", "Lifting speed, laden", "v_lift",
                              "Rated lifting speed with load; a faster lift_raise is a plan-check "
                              "warning.")),
                LPG_NUMBER(
                    P, v_lower,
                    speedSpec(
                        "v_lower", "Lowering speed", "v_lower",
                        "Rated lowering speed; a faster lift_lower is a plan-check warning.")),
                LPG_NUMBER(
                    P, v_travel,
                    speedSpec("v_travel", "Travel speed", "v_travel",
                              "Rated travel speed; a faster drive is a plan-check warning.")),
            });
        parts::append(t, parts::hydraulicLimitBindings<P, &P::hydraulics>());
        return t;
    }();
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
        const TaskParamSpec grade = parts::gradeParam();
        const TaskParamSpec rolling = parts::rollingResistanceParam(
            "Rolling-resistance coefficient f; overrides the truck's.");
        return std::vector<TaskKind>{
            parts::driveTask(Travel, {grade, rolling}),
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
            parts::waitTask(),
        };
    }();
    return kinds;
}

void Forklift::validateExtra(Messages& out) const {
    parts::checkBore(*this, out, "lift_cylinder", params.lift_cylinder);
    parts::checkBore(*this, out, "tilt_cylinder", params.tilt_cylinder);
    if (std::isfinite(params.tilt_cylinder.rho))
        parts::checkMomentArm(*this, out, "tilt_cylinder", params.tilt_cylinder.rho);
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

// --- descriptor ---------------------------------------------------------------------------

const MachineType& forkliftType() {
    static const MachineType type{
        "forklift",
        "Counterbalance forklift",
        Category::Industry,
        {{"battery", "", ""}, {"diesel", "", ""}}, // the drive's carrier: no mechanics parameter
        "forklift_2_5t",
        []() -> std::unique_ptr<Machine> { return std::make_unique<Forklift>(forkliftType()); },
        {"Tilt"}}; // Neigen (the mast tilts)
    return type;
}

} // namespace lpg
