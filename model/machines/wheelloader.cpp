// Wheel loader (machines.md §2, CAT 950 GC / Volvo L120 class for the preset): travel x, lift
// arm θ1 at the front-frame pin A, bucket attitude ψ (parallel lift: the tilt cylinder follows
// θ_rel = ψ − θ1). Quasi-static torques with the breakout force at the cutting edge (S2, S6),
// lift cylinders between pins (S3), a constant-arm tilt cylinder, travel after S5 with the
// penetration resistance of the pile. The payload follows the dig, breakout and dump tasks,
// so the evaluator runs sequentially.

#include "machines/wheelloader.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "machines/machinetypes.h"
#include "machines/parts/bucket.h"
#include "machines/parts/taskparams.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>

namespace lpg {

using P = WheelLoaderParams;
using namespace parts;

const MachineType& wheelLoaderType() {
    static const MachineType type{"wheel_loader",
                                  "Wheel loader",
                                  Category::Construction,
                                  {},
                                  "wheel_loader_19t",
                                  []() -> std::unique_ptr<Machine> {
                                      return std::make_unique<WheelLoader>(wheelLoaderType());
                                  },
                                  {"Bucket", "Tilt"}}; // Schaufel; Kippen (the bucket tips)
    return type;
}

// --- parameters ----------------------------------------------------------------------------

namespace {

ParamSpec ratio(std::string_view key, std::string_view group, std::string_view label,
                std::string_view symbol, double max, std::string_view help) {
    return spec::number(key, group, label, symbol, "", 0, max, true, ScaleLaw::None, help);
}

} // namespace

const std::vector<ParamBinding<P>>& WheelLoader::bindings() {
    static const std::vector<ParamBinding<P>> table = [] {
        std::vector<ParamBinding<P>> t = {
            LPG_NUMBER(P, operating_mass, operatingMassSpec("m₀")),
            LPG_NUMBER(P, engine_power_kW, enginePowerSpec()),
            LPG_NUMBER(P, L_arm,
                       spec::length("L_arm", "Geometry", "Lift arm length", "L",
                                    "Lift arm from the frame pin A to the bucket hinge E.")),
            LPG_NUMBER(P, L_bucket, bucketLengthSpec()),
            LPG_NUMBER(P, pin_height,
                       spec::length("pin_A_height", "Geometry", "Lift-arm pin above ground", "h_A",
                                    "Height of A above the ground (drawing).")),
            LPG_NUMBER(
                P, m_arm,
                spec::mass("m_arm", "Masses", "Lift arm mass", "m_arm", "Centre of mass at E/2.")),
            LPG_NUMBER(P, m_bucket, bucketMassSpec()),
        };
        parts::append(
            t, parts::pinCylinderBindings<P, &P::lift_cylinder>(
                   {"lift_cylinder", "Lift"},
                   {"A", "θ1", "frame pin from A",
                    "Distance of the cylinder's pin on the front frame from A.", "arm pin from A",
                    "Distance of the cylinder's pin on the lift arm from A.",
                    "+1 when extending the cylinder raises the arm (γ = γ₀ + s·θ1)."}));
        const parts::CylinderText tilt{"tilt_cylinder", "Tilt"};
        parts::append(t, parts::boreBindings<P, &P::tilt_cylinder>(tilt));
        t.push_back(
            LPG_NUMBER(P, tilt_cylinder.rho,
                       spec::number("tilt_cylinder.rho", "Cylinders", "Tilt cylinder moment arm",
                                    "ρ_t", "m", -100, 100, false, ScaleLaw::Length,
                                    "Constant signed moment arm of the tilt linkage: rod speed "
                                    "ρ_t·θ̇_rel with θ_rel = ψ − θ1 (positive: racking back extends "
                                    "the cylinder).")));
        parts::append(t,
                      parts::strokeBindings<P, &P::tilt_cylinder>(
                          tilt, "Length at the angle below; l = l_min + ρ_t·(θ_rel − θ_rel,min)."));
        t.push_back(
            LPG_NUMBER(P, tilt_cylinder.q_at_l_min_deg,
                       spec::number("tilt_cylinder.q_at_l_min_deg", "Cylinders",
                                    "Bucket-to-arm angle at the shortest length", "θ_rel,min",
                                    "deg", -360, 360, false, ScaleLaw::None,
                                    "θ_rel = ψ − θ1 at which the tilt cylinder is at l_min.")));
        parts::append(t, parts::hydraulicLimitBindings<P, &P::hydraulics>());
        t.insert(
            t.end(),
            {
                LPG_NUMBER(P, bucket.volume,
                           spec::number("bucket.volume", "Bucket", "Bucket capacity", "V", "m³", 0,
                                        1e4, true, ScaleLaw::Mass,
                                        "Heaped capacity; m_max = V·ρ_loose.")),
                LPG_NUMBER(P, bucket.width, bucketWidthSpec()),
                LPG_NUMBER(P, bucket.rho_loose,
                           spec::number("bucket.rho_loose", "Bucket", "Loose density", "ρ_loose",
                                        "kg/m³", 0, 1e5, true, ScaleLaw::None,
                                        "Density of the loose material in the pile.")),
                LPG_NUMBER(P, K_p_gravel_kN_m2,
                           spec::number("K_p_gravel_kN_m2", "Bucket",
                                        "Penetration resistance, gravel", "K_p", "kN/m²", 0, 1e5,
                                        true, ScaleLaw::None,
                                        "F_pen = K_p·b·(x − x_pile); dig material \"gravel\".")),
                LPG_NUMBER(P, K_p_rock_kN_m2,
                           spec::number("K_p_rock_kN_m2", "Bucket",
                                        "Penetration resistance, blasted rock", "K_p", "kN/m²", 0,
                                        1e5, true, ScaleLaw::None,
                                        "Dig material \"blasted_rock\".")),
                LPG_NUMBER(P, k_c_pile_kPa,
                           spec::number("k_c_pile_kPa", "Bucket", "Breakout cutting resistance",
                                        "k_c,pile", "kPa", 0, 1e5, true, ScaleLaw::None,
                                        "F_t = k_c·b·h_bo while curling in the pile.")),
                LPG_NUMBER(P, h_bo,
                           spec::length("h_bo", "Bucket", "Breakout chip thickness", "h_bo",
                                        "Chip thickness during breakout.")),
                LPG_NUMBER(P, f_pen,
                           ratio("f_pen", "Bucket", "Fill by penetration", "f_pen", 1,
                                 "Fraction of m_max in the bucket after penetrating s_p.")),
                LPG_NUMBER(P, adhesion, parts::adhesionSpec()),
            });
        parts::append(t, parts::driveBindings<P, &P::drive>());
        t.push_back(
            LPG_NUMBER(P, f,
                       parts::rollingResistanceSpec(
                           "f", "Rolling resistance", "f",
                           "Rolling-resistance coefficient of drive and dig tasks that give "
                           "no surface.")));
        return t;
    }();
    return table;
}

// --- degrees of freedom and tasks ----------------------------------------------------------

std::span<const DofInfo> WheelLoader::dofs() const {
    static const DofInfo d[] = {
        {"travel", "Travel", "x", DofKind::Length, "travel_position_m", "travel_speed_m_s",
         "travel_accel_m_s2"},
        {"lift", "Lift arm", "θ1", DofKind::Angle, "lift_angle_deg", "lift_rate_deg_s",
         "lift_accel_deg_s2"},
        {"bucket", "Bucket", "ψ", DofKind::Angle, "bucket_angle_deg", "bucket_rate_deg_s",
         "bucket_accel_deg_s2"},
    };
    return d;
}

std::span<const TaskKind> WheelLoader::taskKinds() const {
    static const std::vector<TaskKind> kinds = [] {
        const TaskParamSpec grade = parts::gradeParam();
        const TaskParamSpec surface = parts::groundSurfaceParam();
        const TaskParamSpec rolling =
            parts::rollingResistanceParam("Rolling-resistance coefficient f; overrides surface.");
        const TaskParamSpec sp = parts::numberParam(
            "s_p", "m", 0, 100, true, "Penetration depth: the pile face is at value_fin − s_p.");
        const TaskParamSpec kp = parts::numberParam("K_p", "kN/m²", 0, 1e5, true,
                                                    "Penetration resistance; overrides material.");
        const TaskParamSpec material = parts::textParam(
            "material", {"gravel", "blasted_rock"}, "Sets K_p from the machine (default gravel).");
        const TaskParamSpec fpen =
            parts::numberParam("f_pen", "", 0, 1, true,
                               "Fill fraction after penetrating s_p (default: the machine's).");
        const TaskParamSpec inPile =
            parts::boolParam("in_pile", "Curl in the pile: breakout force and the bucket fills to "
                                        "m_max with the progress.");
        const TaskParamSpec kc = parts::numberParam(
            "k_c", "kPa", 0, 1e5, true, "Breakout cutting resistance (default: the machine's).");
        const TaskParamSpec hbo = parts::numberParam(
            "h_bo", "m", 0, 10, true, "Breakout chip thickness (default: the machine's).");
        return std::vector<TaskKind>{
            parts::driveTask(Travel, {grade, surface, rolling}),
            {"dig",
             {},
             Travel,
             +1,
             false,
             {sp, kp, material, fpen, rolling},
             "Dig",
             "Drive into the pile: penetration force K_p·b·(x − x_pile), the bucket fills to "
             "f_pen·m_max."},
            {"lift_raise", {}, Lift, +1, false, {}, "Lift raise", "Raise the lift arm (θ1 up)."},
            {"lift_lower", {}, Lift, -1, false, {}, "Lift lower", "Lower the lift arm (θ1 down)."},
            {"bucket_curl",
             {},
             Bucket,
             +1,
             false,
             {inPile, kc, hbo},
             "Bucket curl",
             "Rack the bucket back (ψ increases); in_pile: breakout."},
            {"bucket_dump",
             {},
             Bucket,
             -1,
             false,
             {},
             "Bucket dump",
             "Tip the bucket (ψ decreases); the payload ramps to 0 with the progress."},
            parts::waitTask(),
        };
    }();
    return kinds;
}

// --- validation ----------------------------------------------------------------------------

void WheelLoader::validateExtra(Messages& out) const {
    parts::checkPinCylinder(*this, out, "lift_cylinder", params.lift_cylinder);
    parts::checkConstantArmCylinder(*this, out, "tilt_cylinder", params.tilt_cylinder);
}

void WheelLoader::validateTask(const Task& task, int index, Messages& out) const {
    const TaskKind* kind = findTaskKind(task.name);
    if (!kind)
        return;
    if (kind->name == "dig") {
        const std::optional<double> sp = taskNumber(task, "s_p");
        if (!sp)
            taskMessage(out, Severity::Error, task, index, "s_p",
                        translate("Plan", "dig needs the penetration \"s_p\" [m] (the pile face "
                                          "is at value_fin − s_p)"),
                        "task.missing");
        else if (task.value_ini && task.value_fin && std::isfinite(*sp) &&
                 *sp > std::fabs(*task.value_fin - *task.value_ini))
            taskMessage(out, Severity::Warning, task, index, "s_p",
                        substitute(translate("Plan", "\"s_p\" %1 m is longer than the travel "
                                                     "(%2 m): the machine starts inside the pile"),
                                   {formatNumber(*sp),
                                    formatNumber(std::fabs(*task.value_fin - *task.value_ini))}),
                        "task.combination");
        if (taskNumber(task, "K_p") && taskString(task, "material"))
            taskMessage(out, Severity::Warning, task, index, "K_p",
                        translate("Plan", "both \"K_p\" and \"material\" are given; K_p is used"),
                        "task.combination");
    }
    if (kind->name == "bucket_curl") {
        const std::optional<bool> inPile = taskBool(task, "in_pile");
        const bool breakout = inPile && *inPile;
        for (const char* key : {"k_c", "h_bo"})
            if (!breakout && task.findExtra(key))
                taskMessage(out, Severity::Warning, task, index, key,
                            substitute(translate("Plan", "\"%1\" only acts with \"in_pile\": "
                                                         "true; it is ignored"),
                                       {key}),
                            "task.combination");
    }
    if ((kind->name == "bucket_dump" || (kind->name == "bucket_curl" && taskBool(task, "in_pile") &&
                                         *taskBool(task, "in_pile"))) &&
        task.value_ini && task.value_fin && *task.value_ini == *task.value_fin)
        taskMessage(out, Severity::Warning, task, index, "value_fin",
                    substitute(translate("Plan", "%1 does not move the bucket; the payload "
                                                 "changes at once"),
                               {task.name}),
                    "task.combination");
    if (task.load_kg && *task.load_kg > params.maxPayload() * 1.5)
        taskMessage(out, Severity::Warning, task, index, "load",
                    substitute(translate("Plan", "\"load\" %1 kg is far above the bucket's "
                                                 "capacity (m_max = %2 kg)"),
                               {formatRounded(*task.load_kg), formatRounded(params.maxPayload())}),
                    "task.combination");
}

} // namespace lpg
