// Excavator (machines.md §1, CAT 320 class for the preset): boom θ1, arm θ2, bucket θ3 on an
// upper structure that slews (ψ_s) on a crawler or wheeled undercarriage (x). Quasi-static
// joint torques with the soil-cutting force at the cutting edge (S2, S6), boom and arm
// cylinders between pins (S3), a constant-arm bucket cylinder, swing after model.md §4.4 with
// the upper structure as one block, travel after S5. This file: parameters, tasks, checks;
// excavatormechanics.cpp: the evaluator (sequential: the payload grows while digging and is
// dumped with the bucket) and the drawing.

#include "machines/excavator.h"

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

using P = ExcavatorParams;
using namespace parts;

// --- type descriptor -----------------------------------------------------------------------

const MachineType& excavatorType() {
    static const MachineType type{
        "excavator",
        "Excavator",
        Category::Construction,
        {{"crawler", "undercarriage", "crawler"}, {"wheeled", "undercarriage", "wheeled"}},
        "excavator_20t",
        []() -> std::unique_ptr<Machine> { return std::make_unique<Excavator>(excavatorType()); },
        {"Bucket"}}; // a Löffel in German, not the wheel loader's Schaufel
    return type;
}

// --- parameters ----------------------------------------------------------------------------

namespace {

ParamSpec angleDeg(std::string_view key, std::string_view group, std::string_view label,
                   std::string_view symbol, std::string_view help) {
    return spec::number(key, group, label, symbol, "deg", -360, 360, false, ScaleLaw::None, help);
}

std::span<const Keyword<ExcavatorUndercarriage>> undercarriages() {
    static constexpr Keyword<ExcavatorUndercarriage> k[] = {
        {"crawler", ExcavatorUndercarriage::Crawler}, {"wheeled", ExcavatorUndercarriage::Wheeled}};
    return k;
}

ParamBinding<P> undercarriageBinding() {
    return choiceBinding<P, [](P& p) -> ExcavatorUndercarriage& { return p.undercarriage; },
                         undercarriages>(
        spec::choice("undercarriage", "Drive", "Undercarriage", {},
                     "Crawler or wheeled; chooses the rolling resistance of drive tasks that do "
                     "not name their own."));
}

} // namespace

const std::vector<ParamBinding<P>>& Excavator::bindings() {
    static const std::vector<ParamBinding<P>> table = [] {
        std::vector<ParamBinding<P>> t = {
            LPG_NUMBER(P, operating_mass, operatingMassSpec("m")),
            LPG_NUMBER(P, engine_power_kW, enginePowerSpec()),
            LPG_NUMBER(P, L_boom,
                       spec::length("L_boom", "Geometry", "Boom length", "L_b",
                                    "Boom chord from the foot pin A to the boom tip D.")),
            LPG_NUMBER(P, L_arm,
                       spec::length("L_arm", "Geometry", "Arm length", "L_a",
                                    "Arm from the boom tip D to the bucket hinge E.")),
            LPG_NUMBER(P, L_bucket, bucketLengthSpec()),
            LPG_NUMBER(P, m_boom,
                       spec::mass("m_boom", "Masses", "Boom mass", "m_b",
                                  "Uniform bar, centre of mass at D/2.")),
            LPG_NUMBER(P, m_arm,
                       spec::mass("m_arm", "Masses", "Arm mass", "m_a",
                                  "Uniform bar, centre of mass at (D + E)/2.")),
            LPG_NUMBER(P, m_bucket, bucketMassSpec()),
            LPG_NUMBER(
                P, pin_height,
                spec::length("pin_A_height", "Geometry", "Boom foot pin above ground", "h_A",
                             "Height of A above the ground; the ground is the default digging "
                             "surface (y = −h_A).")),
            LPG_NUMBER(P, r_A,
                       spec::number("r_A", "Geometry", "Slew axis to boom foot", "r_A", "m", 0, 100,
                                    false, ScaleLaw::Length,
                                    "Horizontal distance from the slew axis forward to A.")),
        };
        parts::append(
            t, parts::pinCylinderBindings<P, &P::boom_cylinder>(
                   {"boom_cylinder", "Boom"},
                   {"A", "θ1", "base pin from A",
                    "Distance of the cylinder's pin on the upper structure from A.",
                    "boom pin from A", "Distance of the cylinder's pin on the boom from A.",
                    "+1 when extending the cylinder raises θ1, −1 otherwise (γ = γ₀ + s·θ1)."}));
        parts::append(
            t,
            parts::pinCylinderBindings<P, &P::arm_cylinder>(
                {"arm_cylinder", "Arm"},
                {"D", "θ2", "boom pin from D", "Distance of the cylinder's pin on the boom from D.",
                 "arm pin from D", "Distance of the cylinder's pin on the arm (lever) from D.",
                 "+1 when extending the cylinder opens θ2, −1 when it closes it (arm in)."}));
        const parts::CylinderText bucket{"bucket_cylinder", "Bucket"};
        parts::append(t, parts::boreBindings<P, &P::bucket_cylinder>(bucket));
        t.push_back(LPG_NUMBER(
            P, bucket_cylinder.rho,
            spec::number("bucket_cylinder.rho", "Cylinders", "Bucket cylinder moment arm", "ρ_k",
                         "m", -100, 100, false, ScaleLaw::Length,
                         "Constant signed moment arm standing in for the bucket linkage: "
                         "rod speed ρ·θ̇3 (negative: curling extends the cylinder).")));
        parts::append(t, parts::strokeBindings<P, &P::bucket_cylinder>(
                             bucket, "Length at the angle below; l = l_min + ρ·(θ3 − θ3,min)."));
        t.push_back(
            LPG_NUMBER(P, bucket_cylinder.q_at_l_min_deg,
                       angleDeg("bucket_cylinder.q_at_l_min_deg", "Cylinders",
                                "Bucket angle at the shortest length", "θ3,min",
                                "Bucket angle θ3 at which the bucket cylinder is at l_min.")));
        parts::append(t, parts::hydraulicLimitBindings<P, &P::hydraulics>());
        t.insert(
            t.end(),
            {
                // Upper structure and swing.
                LPG_NUMBER(P, upper_structure.mass,
                           spec::mass("upper_structure.mass", "Upper carriage",
                                      "Upper structure mass", "m_up",
                                      "Frame, cab, engine and counterweight: one rigid block.")),
                LPG_NUMBER(
                    P, upper_structure.I,
                    spec::number("upper_structure.I", "Upper carriage", "Upper structure inertia",
                                 "I_up", "kg m²", 0, 1e9, false, ScaleLaw::Inertia,
                                 "Moment of inertia of the upper structure about the slew axis.")),
                LPG_NUMBER(
                    P, upper_structure.x,
                    spec::coordinate("upper_structure.x", "Upper carriage",
                                     "Upper structure centre of mass", "x_up",
                                     "Horizontal position from the slew axis (behind < 0).")),
            });
        parts::append(t, parts::slewingRingBindings<P, &P::slewing>());
        t.insert(
            t.end(),
            {
                LPG_NUMBER(P, swing_motor.D,
                           spec::number("swing_motor.D_m3_rad", "Swing", "Swing motor displacement",
                                        "D_sw", "m³/rad", 0, 1, true, ScaleLaw::Inertia,
                                        "Displacement per radian of the upper structure (motor and "
                                        "gear); sets the braking demand p_back·D_sw·|ψ̇|.")),
                LPG_NUMBER(P, swing_motor.torque_max_kNm,
                           spec::number("swing_motor.torque_max_kNm", "Swing", "Swing torque limit",
                                        "M_sw,max", "kNm", 0, 1e6, true, ScaleLaw::Inertia,
                                        "The plan check warns when |swing torque| exceeds it.")),
                // Bucket and soil (S6).
                LPG_NUMBER(P, bucket.width, bucketWidthSpec()),
                LPG_NUMBER(P, bucket.volume,
                           spec::number("bucket.volume", "Bucket", "Bucket capacity", "V_b", "m³",
                                        0, 1e4, true, ScaleLaw::Mass, "Heaped capacity (SAE).")),
                LPG_NUMBER(P, bucket.fill_factor,
                           spec::number("bucket.fill_factor", "Bucket", "Fill factor", "f_fill", "",
                                        0, 2, true, ScaleLaw::None,
                                        "Fraction of the capacity a pass fills.")),
                LPG_NUMBER(P, bucket.swell,
                           spec::number("bucket.swell", "Bucket", "Swell factor", "s_w", "", 1, 3,
                                        false, ScaleLaw::None, "Loose volume per bank volume.")),
                LPG_NUMBER(
                    P, bucket.rho_bank,
                    spec::number("bucket.rho_bank", "Bucket", "Bank density", "ρ_bank", "kg/m³", 0,
                                 1e5, true, ScaleLaw::None,
                                 "Density of the soil in place; m_max = V_b·f_fill·ρ_bank/s_w.")),
                LPG_NUMBER(P, k_c.class3_kPa,
                           spec::number(
                               "soil.k_c_class3_kPa", "Bucket", "Cutting resistance, class 3",
                               "k_c", "kPa", 0, 1e5, true, ScaleLaw::None,
                               "Specific cutting resistance of soil class 3 (dig soil_class 3).")),
                LPG_NUMBER(P, k_c.class4_kPa,
                           spec::number("soil.k_c_class4_kPa", "Bucket",
                                        "Cutting resistance, class 4", "k_c", "kPa", 0, 1e5, true,
                                        ScaleLaw::None,
                                        "Specific cutting resistance of soil class 4.")),
                LPG_NUMBER(P, k_c.class5_kPa,
                           spec::number("soil.k_c_class5_kPa", "Bucket",
                                        "Cutting resistance, class 5", "k_c", "kPa", 0, 1e5, true,
                                        ScaleLaw::None,
                                        "Specific cutting resistance of soil class 5.")),
                // Drive (S5).
                undercarriageBinding(),
                LPG_NUMBER(P, f_crawler,
                           parts::rollingResistanceSpec("f_crawler", "Rolling resistance, crawler",
                                                        "f", "Crawler on a firm site.")),
                LPG_NUMBER(P, f_wheeled,
                           parts::rollingResistanceSpec("f_wheeled", "Rolling resistance, wheeled",
                                                        "f", "Wheels on road.")),
            });
        parts::append(t, parts::driveBindings<P, &P::drive>());
        return t;
    }();
    return table;
}

// --- degrees of freedom and tasks ----------------------------------------------------------

std::span<const DofInfo> Excavator::dofs() const {
    static const DofInfo d[] = {
        {"boom", "Boom", "θ1", DofKind::Angle, "boom_angle_deg", "boom_rate_deg_s",
         "boom_accel_deg_s2"},
        {"arm", "Arm", "θ2", DofKind::Angle, "arm_angle_deg", "arm_rate_deg_s", "arm_accel_deg_s2"},
        {"bucket", "Bucket", "θ3", DofKind::Angle, "bucket_angle_deg", "bucket_rate_deg_s",
         "bucket_accel_deg_s2"},
        {"swing", "Swing", "ψ", DofKind::Angle, "swing_angle_deg", "swing_rate_deg_s",
         "swing_accel_deg_s2"},
        {"travel", "Travel", "x", DofKind::Length, "travel_position_m", "travel_speed_m_s",
         "travel_accel_m_s2"},
    };
    return d;
}

std::span<const TaskKind> Excavator::taskKinds() const {
    static const std::vector<TaskKind> kinds = [] {
        const TaskParamSpec soilClass =
            parts::numberParam("soil_class", "", 3, 5, false,
                               "Soil class 3, 4 or 5; sets k_c from the machine's table.");
        const TaskParamSpec kc = parts::numberParam(
            "k_c", "kPa", 0, 1e5, true, "Specific cutting resistance; overrides soil_class.");
        const TaskParamSpec cutDepth =
            parts::numberParam("cut_depth", "m", 0, 10, true, "Chip thickness h (default 0.17 m).");
        const TaskParamSpec surfaceY =
            parts::numberParam("surface_y", "m", -1000, 1000, false,
                               "Height of the soil surface relative to the boom foot pin A "
                               "(default: the ground, −pin_A_height).");
        const TaskParamSpec undercarriage =
            parts::textParam("undercarriage", {"crawler", "wheeled"},
                             "Sets the rolling resistance (crawler f_crawler, wheeled "
                             "f_wheeled); default: the machine's undercarriage.");
        const TaskParamSpec grade = parts::gradeParam();
        const TaskParamSpec rolling = parts::rollingResistanceParam(
            "Rolling-resistance coefficient f; overrides undercarriage.");
        return std::vector<TaskKind>{
            {"boom_lift", {}, Boom, +1, false, {}, "Boom lift", "Raise the boom (θ1 increases)."},
            {"boom_lower", {}, Boom, -1, false, {}, "Boom lower", "Lower the boom (θ1 decreases)."},
            {"arm_in",
             {"arm_lower"},
             Arm,
             -1,
             false,
             {},
             "Arm in",
             "Pull the arm in (θ2 decreases)."},
            {"arm_out",
             {"arm_lift"},
             Arm,
             +1,
             false,
             {},
             "Arm out",
             "Push the arm out (θ2 increases)."},
            {"bucket_curl",
             {},
             Bucket,
             -1,
             false,
             {},
             "Bucket curl",
             "Curl the bucket in (θ3 decreases)."},
            {"bucket_dump",
             {},
             Bucket,
             +1,
             false,
             {},
             "Bucket dump",
             "Open the bucket (θ3 increases); the payload ramps to 0 with the progress."},
            {"dig",
             {},
             Arm,
             -1,
             false,
             {soilClass, kc, cutDepth, surfaceY},
             "Dig",
             "Pull the arm in through the soil (cutting force k_c·b·h below the surface, payload "
             "grows); run a bucket_curl at the same time."},
            {"rotate", {}, Swing, 0, false, {}, "Rotate", "Slew the upper structure (ψ)."},
            parts::driveTask(Travel, {undercarriage, grade, rolling}),
            parts::waitTask(),
        };
    }();
    return kinds;
}

// --- validation ----------------------------------------------------------------------------

void Excavator::validateExtra(Messages& out) const {
    parts::checkPinCylinder(*this, out, "boom_cylinder", params.boom_cylinder);
    parts::checkPinCylinder(*this, out, "arm_cylinder", params.arm_cylinder);
    parts::checkConstantArmCylinder(*this, out, "bucket_cylinder", params.bucket_cylinder);
    parts::checkSlewingRing(*this, out, params.slewing);
}

void Excavator::validateTask(const Task& task, int index, Messages& out) const {
    const TaskKind* kind = findTaskKind(task.name);
    if (!kind)
        return;
    if (kind->name == "dig") {
        const std::optional<double> cls = taskNumber(task, "soil_class");
        const std::optional<double> kc = taskNumber(task, "k_c");
        if (!cls && !kc)
            taskMessage(out, Severity::Error, task, index, "soil_class",
                        translate("Plan", "dig needs the soil: give \"soil_class\" (3, 4 or 5) or "
                                          "\"k_c\" [kPa]"),
                        "task.missing");
        if (cls && std::isfinite(*cls) && *cls != 3 && *cls != 4 && *cls != 5)
            taskMessage(out, Severity::Error, task, index, "soil_class",
                        substitute(translate("Plan", "\"soil_class\" must be 3, 4 or 5, got %1"),
                                   {formatNumber(*cls)}),
                        "task.range");
        if (cls && kc)
            taskMessage(out, Severity::Warning, task, index, "k_c",
                        substitute(translate("Plan", "both \"soil_class\" and \"k_c\" are given; "
                                                     "k_c = %1 kPa is used"),
                                   {formatNumber(*kc)}),
                        "task.combination");
        if (const std::optional<double> h = taskNumber(task, "cut_depth");
            h && std::isfinite(*h) && *h > params.L_bucket)
            taskMessage(out, Severity::Warning, task, index, "cut_depth",
                        substitute(translate("Plan", "\"cut_depth\" %1 m is more than the bucket "
                                                     "length L_bucket (%2 m)"),
                                   {formatNumber(*h), formatNumber(params.L_bucket)}),
                        "task.combination");
    }
    if (kind->name == "bucket_dump" && task.value_ini && task.value_fin &&
        *task.value_ini == *task.value_fin)
        taskMessage(out, Severity::Warning, task, index, "value_fin",
                    translate("Plan", "bucket_dump does not move the bucket; the payload is "
                                      "emptied at once"),
                    "task.combination");
    if (task.load_kg && *task.load_kg > params.maxPayload() * 1.5)
        taskMessage(out, Severity::Warning, task, index, "load",
                    substitute(translate("Plan", "\"load\" %1 kg is far above the bucket's "
                                                 "capacity (m_max = %2 kg)"),
                               {formatRounded(*task.load_kg), formatRounded(params.maxPayload())}),
                    "task.combination");
}

} // namespace lpg
