// Excavator (machines.md §1, CAT 320 class for the preset): boom θ1, arm θ2, bucket θ3 on an
// upper structure that slews (ψ_s) on a crawler or wheeled undercarriage (x). Quasi-static
// joint torques with the soil-cutting force at the cutting edge (S2, S6), boom and arm
// cylinders between pins (S3), a constant-arm bucket cylinder, swing after model.md §4.4 with
// the upper structure as one block, travel after S5. The payload grows while digging and is
// dumped with the bucket, so the evaluator runs sequentially.

#include "machines/excavator.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "machines/actuators.h"
#include "machines/machinetypes.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>

namespace lpg {

using P = ExcavatorParams;
using namespace planar;

// --- type descriptor -----------------------------------------------------------------------

const MachineType& excavatorType() {
    static const MachineType type{
        "excavator",
        "Excavator",
        Category::Construction,
        {"crawler", "wheeled"},
        "excavator_20t",
        []() -> std::unique_ptr<Machine> { return std::make_unique<Excavator>(excavatorType()); }};
    return type;
}

// --- parameters ----------------------------------------------------------------------------

namespace {

ParamSpec len(std::string_view key, std::string_view group, std::string_view label,
              std::string_view symbol, std::string_view help) {
    return spec::length(key, group, label, symbol, help);
}

ParamSpec angleDeg(std::string_view key, std::string_view group, std::string_view label,
                   std::string_view symbol, std::string_view help) {
    return spec::number(key, group, label, symbol, "deg", -360, 360, false, ScaleLaw::None, help);
}

ParamSpec sign(std::string_view key, std::string_view group, std::string_view label,
               std::string_view help) {
    ParamSpec s = spec::number(key, group, label, "s", "", -1, 1, false, ScaleLaw::None, help);
    s.integer = true;
    return s;
}

ParamBinding<P> undercarriageBinding() {
    ParamBinding<P> b;
    b.spec = spec::choice("undercarriage", "Drive", "Undercarriage", {"crawler", "wheeled"},
                          "Crawler or wheeled; chooses the rolling resistance of drive tasks "
                          "that do not name their own.");
    b.getChoice = [](const P& p) -> std::string {
        return p.undercarriage == ExcavatorUndercarriage::Crawler ? "crawler" : "wheeled";
    };
    b.setChoice = [](P& p, std::string_view v) {
        p.undercarriage =
            v == "wheeled" ? ExcavatorUndercarriage::Wheeled : ExcavatorUndercarriage::Crawler;
    };
    return b;
}

ParamSpec accel(std::string_view key, std::string_view label, std::string_view unit) {
    return spec::number(key, "Limits", label, "a_max", unit, 0, 1e4, false, ScaleLaw::None,
                        "Acceleration limit of the joint for the motion profile (0 = no limit).");
}

ParamSpec pose(std::string_view key, std::string_view label, std::string_view unit,
               std::string_view symbol) {
    return spec::number(key, "Default pose", label, symbol, unit, -360, 360, false,
                        unit == "m" ? ScaleLaw::Length : ScaleLaw::None,
                        "Value of the joint when neither initial_pose nor a task sets it.");
}

} // namespace

const std::vector<ParamBinding<P>>& Excavator::bindings() {
    static const std::vector<ParamBinding<P>> table = {
        LPG_NUMBER(P, operating_mass,
                   spec::mass("operating_mass", "Masses", "Operating mass", "m",
                              "Mass of the whole machine; the reference for scaling and the "
                              "mass the drive moves (plus the payload).")),
        LPG_NUMBER(P, engine_power_kW,
                   spec::number("engine_power_kW", "Drive", "Rated engine power", "P_eng", "kW", 0,
                                1e5, true, ScaleLaw::Mass,
                                "For comparison with the peak total demand (not used by the "
                                "mechanics).")),
        LPG_NUMBER(P, L_boom,
                   len("L_boom", "Geometry", "Boom length", "L_b",
                       "Boom chord from the foot pin A to the boom tip D.")),
        LPG_NUMBER(P, L_arm,
                   len("L_arm", "Geometry", "Arm length", "L_a",
                       "Arm from the boom tip D to the bucket hinge E.")),
        LPG_NUMBER(P, L_bucket,
                   len("L_bucket", "Geometry", "Bucket length", "L_k",
                       "Bucket hinge E to the cutting edge T.")),
        LPG_NUMBER(P, m_boom,
                   spec::mass("m_boom", "Masses", "Boom mass", "m_b",
                              "Uniform bar, centre of mass at D/2.")),
        LPG_NUMBER(P, m_arm,
                   spec::mass("m_arm", "Masses", "Arm mass", "m_a",
                              "Uniform bar, centre of mass at (D + E)/2.")),
        LPG_NUMBER(P, m_bucket,
                   spec::mass("m_bucket", "Masses", "Bucket mass", "m_k",
                              "Empty bucket; with the soil a point mass at (E + T)/2.")),
        LPG_NUMBER(P, pin_height,
                   len("pin_A_height", "Geometry", "Boom foot pin above ground", "h_A",
                       "Height of A above the ground; the ground is the default digging "
                       "surface (y = −h_A).")),
        LPG_NUMBER(P, r_A,
                   spec::number("r_A", "Geometry", "Slew axis to boom foot", "r_A", "m", 0, 100,
                                false, ScaleLaw::Length,
                                "Horizontal distance from the slew axis forward to A.")),
        // Boom cylinders (S3, joint A, q = θ1).
        LPG_NUMBER(P, boom_cylinder.n,
                   spec::count("boom_cylinder.n", "Cylinders", "Boom cylinders",
                               "Number of boom cylinders acting in parallel.")),
        LPG_NUMBER(P, boom_cylinder.bore_mm,
                   spec::diameter("boom_cylinder.bore_mm", "Cylinders", "Boom cylinder bore", "D",
                                  "Piston diameter of one boom cylinder.")),
        LPG_NUMBER(P, boom_cylinder.rod_mm,
                   spec::diameter("boom_cylinder.rod_mm", "Cylinders", "Boom cylinder rod", "d",
                                  "Rod diameter of one boom cylinder (< bore).")),
        LPG_NUMBER(P, boom_cylinder.a,
                   len("boom_cylinder.a", "Cylinders", "Boom cylinder base pin from A", "a",
                       "Distance of the cylinder's pin on the upper structure from A.")),
        LPG_NUMBER(P, boom_cylinder.b,
                   len("boom_cylinder.b", "Cylinders", "Boom cylinder boom pin from A", "b",
                       "Distance of the cylinder's pin on the boom from A.")),
        LPG_NUMBER(P, boom_cylinder.gamma0_deg,
                   angleDeg("boom_cylinder.gamma0_deg", "Cylinders", "Boom cylinder angle γ₀", "γ₀",
                            "Included angle between the two pins at A when θ1 = 0.")),
        LPG_NUMBER(P, boom_cylinder.s,
                   sign("boom_cylinder.s", "Cylinders", "Boom cylinder sense",
                        "+1 when extending the cylinder raises θ1, −1 otherwise (γ = γ₀ + s·θ1).")),
        LPG_NUMBER(P, boom_cylinder.l_min,
                   len("boom_cylinder.l_min", "Cylinders", "Boom cylinder shortest length", "l_min",
                       "Start of the stroke; the plan check warns below it.")),
        LPG_NUMBER(P, boom_cylinder.l_max,
                   len("boom_cylinder.l_max", "Cylinders", "Boom cylinder longest length", "l_max",
                       "End of the stroke; the plan check warns above it.")),
        // Arm cylinder (S3, joint D, q = θ2).
        LPG_NUMBER(P, arm_cylinder.n,
                   spec::count("arm_cylinder.n", "Cylinders", "Arm cylinders",
                               "Number of arm cylinders acting in parallel.")),
        LPG_NUMBER(P, arm_cylinder.bore_mm,
                   spec::diameter("arm_cylinder.bore_mm", "Cylinders", "Arm cylinder bore", "D",
                                  "Piston diameter of one arm cylinder.")),
        LPG_NUMBER(P, arm_cylinder.rod_mm,
                   spec::diameter("arm_cylinder.rod_mm", "Cylinders", "Arm cylinder rod", "d",
                                  "Rod diameter of one arm cylinder (< bore).")),
        LPG_NUMBER(P, arm_cylinder.a,
                   len("arm_cylinder.a", "Cylinders", "Arm cylinder boom pin from D", "a",
                       "Distance of the cylinder's pin on the boom from D.")),
        LPG_NUMBER(P, arm_cylinder.b,
                   len("arm_cylinder.b", "Cylinders", "Arm cylinder arm pin from D", "b",
                       "Distance of the cylinder's pin on the arm (lever) from D.")),
        LPG_NUMBER(P, arm_cylinder.gamma0_deg,
                   angleDeg("arm_cylinder.gamma0_deg", "Cylinders", "Arm cylinder angle γ₀", "γ₀",
                            "Included angle between the two pins at D when θ2 = 0.")),
        LPG_NUMBER(P, arm_cylinder.s,
                   sign("arm_cylinder.s", "Cylinders", "Arm cylinder sense",
                        "+1 when extending the cylinder opens θ2, −1 when it closes it (arm in).")),
        LPG_NUMBER(P, arm_cylinder.l_min,
                   len("arm_cylinder.l_min", "Cylinders", "Arm cylinder shortest length", "l_min",
                       "Start of the stroke; the plan check warns below it.")),
        LPG_NUMBER(P, arm_cylinder.l_max,
                   len("arm_cylinder.l_max", "Cylinders", "Arm cylinder longest length", "l_max",
                       "End of the stroke; the plan check warns above it.")),
        // Bucket cylinder (constant arm, joint E, q = θ3).
        LPG_NUMBER(P, bucket_cylinder.n,
                   spec::count("bucket_cylinder.n", "Cylinders", "Bucket cylinders",
                               "Number of bucket cylinders acting in parallel.")),
        LPG_NUMBER(P, bucket_cylinder.bore_mm,
                   spec::diameter("bucket_cylinder.bore_mm", "Cylinders", "Bucket cylinder bore",
                                  "D", "Piston diameter of one bucket cylinder.")),
        LPG_NUMBER(P, bucket_cylinder.rod_mm,
                   spec::diameter("bucket_cylinder.rod_mm", "Cylinders", "Bucket cylinder rod", "d",
                                  "Rod diameter of one bucket cylinder (< bore).")),
        LPG_NUMBER(P, bucket_cylinder.rho,
                   spec::number("bucket_cylinder.rho", "Cylinders", "Bucket cylinder moment arm",
                                "ρ_k", "m", -100, 100, false, ScaleLaw::Length,
                                "Constant signed moment arm standing in for the bucket linkage: "
                                "rod speed ρ·θ̇3 (negative: curling extends the cylinder).")),
        LPG_NUMBER(P, bucket_cylinder.l_min,
                   len("bucket_cylinder.l_min", "Cylinders", "Bucket cylinder shortest length",
                       "l_min", "Length at the angle below; l = l_min + ρ·(θ3 − θ3,min).")),
        LPG_NUMBER(P, bucket_cylinder.l_max,
                   len("bucket_cylinder.l_max", "Cylinders", "Bucket cylinder longest length",
                       "l_max", "End of the stroke; the plan check warns above it.")),
        LPG_NUMBER(P, bucket_cylinder.q_at_l_min_deg,
                   angleDeg("bucket_cylinder.q_at_l_min_deg", "Cylinders",
                            "Bucket angle at the shortest length", "θ3,min",
                            "Bucket angle θ3 at which the bucket cylinder is at l_min.")),
        LPG_NUMBER(P, p_back_bar,
                   spec::number("p_back_bar", "Limits", "Back pressure while lowering", "p_back",
                                "bar", 0, 1000, false, ScaleLaw::None,
                                "Pressure held in the filling chamber (or at the swing motor) "
                                "while a load drives the actuator.")),
        LPG_NUMBER(P, p_max_bar,
                   spec::number("p_max_bar", "Limits", "Maximum pressure", "p_max", "bar", 0, 2000,
                                true, ScaleLaw::None,
                                "Relief pressure; the plan check warns above it.")),
        // Upper structure and swing.
        LPG_NUMBER(P, upper_structure.mass,
                   spec::mass("upper_structure.mass", "Upper carriage", "Upper structure mass",
                              "m_up", "Frame, cab, engine and counterweight: one rigid block.")),
        LPG_NUMBER(P, upper_structure.I,
                   spec::number("upper_structure.I", "Upper carriage", "Upper structure inertia",
                                "I_up", "kg m²", 0, 1e9, false, ScaleLaw::Inertia,
                                "Moment of inertia of the upper structure about the slew axis.")),
        LPG_NUMBER(P, upper_structure.x,
                   spec::coordinate("upper_structure.x", "Upper carriage",
                                    "Upper structure centre of mass", "x_up",
                                    "Horizontal position from the slew axis (behind < 0).")),
        LPG_NUMBER(P, mu,
                   spec::number("mu", "Swing", "Slewing-ring friction", "μ", "", 0, 1, false,
                                ScaleLaw::None,
                                "Friction coefficient of the slewing ring (0 = no friction).")),
        LPG_NUMBER(P, D_L,
                   spec::number("D_L", "Swing", "Slewing-ring diameter", "D_L", "m", 0, 100, false,
                                ScaleLaw::Length, "Raceway diameter of the slewing ring.")),
        LPG_NUMBER(P, swing_motor.D,
                   spec::number("swing_motor.D_m3_rad", "Swing", "Swing motor displacement", "D_sw",
                                "m³/rad", 0, 1, true, ScaleLaw::Inertia,
                                "Displacement per radian of the upper structure (motor and "
                                "gear); sets the braking demand p_back·D_sw·|ψ̇|.")),
        LPG_NUMBER(P, swing_motor.torque_max_kNm,
                   spec::number("swing_motor.torque_max_kNm", "Swing", "Swing torque limit",
                                "M_sw,max", "kNm", 0, 1e6, true, ScaleLaw::Inertia,
                                "The plan check warns when |swing torque| exceeds it.")),
        // Bucket and soil (S6).
        LPG_NUMBER(
            P, bucket.width,
            len("bucket.width", "Bucket", "Bucket width", "b", "Cutting width of the bucket.")),
        LPG_NUMBER(P, bucket.volume,
                   spec::number("bucket.volume", "Bucket", "Bucket capacity", "V_b", "m³", 0, 1e4,
                                true, ScaleLaw::Mass, "Heaped capacity (SAE).")),
        LPG_NUMBER(P, bucket.fill_factor,
                   spec::number("bucket.fill_factor", "Bucket", "Fill factor", "f_fill", "", 0, 2,
                                true, ScaleLaw::None, "Fraction of the capacity a pass fills.")),
        LPG_NUMBER(P, bucket.swell,
                   spec::number("bucket.swell", "Bucket", "Swell factor", "s_w", "", 1, 3, false,
                                ScaleLaw::None, "Loose volume per bank volume.")),
        LPG_NUMBER(P, bucket.rho_bank,
                   spec::number("bucket.rho_bank", "Bucket", "Bank density", "ρ_bank", "kg/m³", 0,
                                1e5, true, ScaleLaw::None,
                                "Density of the soil in place; m_max = V_b·f_fill·ρ_bank/s_w.")),
        LPG_NUMBER(P, k_c.class3_kPa,
                   spec::number("soil.k_c_class3_kPa", "Bucket", "Cutting resistance, class 3",
                                "k_c", "kPa", 0, 1e5, true, ScaleLaw::None,
                                "Specific cutting resistance of soil class 3 (dig soil_class 3).")),
        LPG_NUMBER(P, k_c.class4_kPa,
                   spec::number("soil.k_c_class4_kPa", "Bucket", "Cutting resistance, class 4",
                                "k_c", "kPa", 0, 1e5, true, ScaleLaw::None,
                                "Specific cutting resistance of soil class 4.")),
        LPG_NUMBER(P, k_c.class5_kPa,
                   spec::number("soil.k_c_class5_kPa", "Bucket", "Cutting resistance, class 5",
                                "k_c", "kPa", 0, 1e5, true, ScaleLaw::None,
                                "Specific cutting resistance of soil class 5.")),
        // Drive (S5).
        undercarriageBinding(),
        LPG_NUMBER(P, f_crawler,
                   spec::number("f_crawler", "Drive", "Rolling resistance, crawler", "f", "", 0, 1,
                                false, ScaleLaw::None, "Crawler on a firm site.")),
        LPG_NUMBER(P, f_wheeled,
                   spec::number("f_wheeled", "Drive", "Rolling resistance, wheeled", "f", "", 0, 1,
                                false, ScaleLaw::None, "Wheels on road.")),
        LPG_NUMBER(P, delta,
                   spec::number("delta", "Drive", "Rotating-mass factor", "δ", "", 1, 3, false,
                                ScaleLaw::None,
                                "Accounts for the parts that spin up with travel.")),
        LPG_NUMBER(P, eta_drive,
                   spec::number("eta_drive", "Drive", "Driveline efficiency", "η_d", "", 0, 1, true,
                                ScaleLaw::None, "From the traction power to the drive's demand.")),
        LPG_NUMBER(P, c_dA,
                   spec::number("c_dA", "Drive", "Drag area", "c_d·A", "m²", 0, 1000, false,
                                ScaleLaw::Area, "Drag coefficient times frontal area.")),
        LPG_NUMBER(P, a_max.boom, accel("a_max.boom", "Boom acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.arm, accel("a_max.arm", "Arm acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.bucket, accel("a_max.bucket", "Bucket acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.swing, accel("a_max.swing", "Swing acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.travel, accel("a_max.travel", "Travel acceleration limit", "m/s²")),
        LPG_NUMBER(P, default_pose.boom, pose("default_pose.boom", "Boom", "deg", "θ1")),
        LPG_NUMBER(P, default_pose.arm, pose("default_pose.arm", "Arm", "deg", "θ2")),
        LPG_NUMBER(P, default_pose.bucket, pose("default_pose.bucket", "Bucket", "deg", "θ3")),
        LPG_NUMBER(P, default_pose.swing, pose("default_pose.swing", "Swing", "deg", "ψ")),
        LPG_NUMBER(P, default_pose.travel, pose("default_pose.travel", "Travel", "m", "x")),
    };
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
        const TaskParamSpec soilClass{"soil_class",
                                      TaskParamType::Number,
                                      "",
                                      3,
                                      5,
                                      false,
                                      {},
                                      "Soil class 3, 4 or 5; sets k_c from the machine's table."};
        const TaskParamSpec kc{"k_c", TaskParamType::Number,
                               "kPa", 0,
                               1e5,   true,
                               {},    "Specific cutting resistance; overrides soil_class."};
        const TaskParamSpec cutDepth{"cut_depth", TaskParamType::Number,
                                     "m",         0,
                                     10,          true,
                                     {},          "Chip thickness h (default 0.17 m)."};
        const TaskParamSpec surfaceY{"surface_y",
                                     TaskParamType::Number,
                                     "m",
                                     -1000,
                                     1000,
                                     false,
                                     {},
                                     "Height of the soil surface relative to the boom foot pin A "
                                     "(default: the ground, −pin_A_height)."};
        const TaskParamSpec undercarriage{"undercarriage",
                                          TaskParamType::String,
                                          "",
                                          0,
                                          0,
                                          false,
                                          {"crawler", "wheeled"},
                                          "Sets the rolling resistance (crawler f_crawler, wheeled "
                                          "f_wheeled); default: the machine's undercarriage."};
        const TaskParamSpec grade = gradeParam();
        const TaskParamSpec rolling =
            rollingResistanceParam("Rolling-resistance coefficient f; overrides undercarriage.");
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
            {"drive",
             {},
             Travel,
             0,
             true,
             {undercarriage, grade, rolling},
             "Drive",
             "Travel along x; value_ini/value_fin may be omitted (distance v·D·(1 − r))."},
            {"wait", {}, -1, 0, false, {}, "Wait", "Hold every joint for the duration."},
        };
    }();
    return kinds;
}

// --- validation ----------------------------------------------------------------------------

void Excavator::validateExtra(Messages& out) const {
    checkPinCylinder(*this, out, "boom_cylinder", params.boom_cylinder);
    checkPinCylinder(*this, out, "arm_cylinder", params.arm_cylinder);
    checkConstantArmCylinder(*this, out, "bucket_cylinder", params.bucket_cylinder);
    if (params.mu > 0 && !(params.D_L > 0))
        machineError(*this, out, "D_L",
                     translate("Machine", "\"D_L\" must be > 0 when \"mu\" > 0"));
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

// --- mechanics -----------------------------------------------------------------------------

namespace {

constexpr double kMinArm = 1e-5; // a moment arm below this [m] counts as vanished

enum Channel : std::size_t {
    BoomFirst = 0,
    ArmFirst = 8,
    BucketFirst = 16,
    SwingInertia = 24,
    SwingTorque,
    SwingFriction,
    SwingPower,
    SwingDemand,
    SwingRecoverable,
    DriveFirst,
    CuttingForce = DriveFirst + 4,
    CuttingPower,
    TipX,
    TipY,
    ChannelCount
};

struct TaskSetting {
    enum Kind { Other, Dig, Dump, Drive } kind = Other;
    double k_c = 0;        //!< dig: [Pa]
    double h = 0;          //!< dig: cut depth [m]
    double surface_y = 0;  //!< dig: [m]
    double q0 = 0, q1 = 0; //!< dump: bucket angle at start and end [rad]
    DriveSettings drive;
};

class ExcavatorEvaluator final : public MachineEvaluator {
public:
    ExcavatorEvaluator(const ExcavatorParams& p, const Plan& plan);
    void evaluate(const SampleBlock& b) const override;
    bool sequential() const override { return true; }

private:
    ExcavatorParams p_;
    CylinderAreas boomA_, armA_, bucketA_;
    JointCylinder boomC_, armC_;
    ConstantArmCylinder bucketC_;
    double p_back_ = 0;
    double m_max_ = 0;
    std::vector<TaskSetting> tasks_;
    bool rigidRequested_ = false; //!< the plan asked for rigid-body dynamics (not available)
    // State carried from sample to sample (sequential evaluation).
    mutable PayloadState payload_;
    mutable TaskRun dump_;
    mutable double lastRate_ = 0; //!< payload growth rate at the previous sample [kg/s]
};

ExcavatorEvaluator::ExcavatorEvaluator(const ExcavatorParams& p, const Plan& plan)
    : p_(p)
    , boomA_(p.boom_cylinder.n, p.boom_cylinder.bore_mm, p.boom_cylinder.rod_mm)
    , armA_(p.arm_cylinder.n, p.arm_cylinder.bore_mm, p.arm_cylinder.rod_mm)
    , bucketA_(p.bucket_cylinder.n, p.bucket_cylinder.bore_mm, p.bucket_cylinder.rod_mm) {
    boomC_ = {p.boom_cylinder.a, p.boom_cylinder.b, p.boom_cylinder.gamma0_deg * kDeg,
              p.boom_cylinder.s};
    armC_ = {p.arm_cylinder.a, p.arm_cylinder.b, p.arm_cylinder.gamma0_deg * kDeg,
             p.arm_cylinder.s};
    bucketC_ = {p.bucket_cylinder.rho, p.bucket_cylinder.l_min,
                p.bucket_cylinder.q_at_l_min_deg * kDeg};
    p_back_ = p.p_back_bar * 1e5;
    m_max_ = p.maxPayload();
    rigidRequested_ = plan.dynamics == Dynamics::RigidBody;
    tasks_.resize(plan.tasks.size());
    const Machine& machine = *plan.machine.machine;
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        const Task& t = plan.tasks[i];
        TaskSetting& s = tasks_[i];
        const TaskKind* kind = machine.findTaskKind(t.name);
        if (!kind)
            continue;
        if (kind->name == "dig") {
            s.kind = TaskSetting::Dig;
            double kc = p.k_c.class4_kPa;
            if (const std::optional<double> c = taskNumber(t, "soil_class"))
                kc = *c == 3 ? p.k_c.class3_kPa : (*c == 5 ? p.k_c.class5_kPa : p.k_c.class4_kPa);
            if (const std::optional<double> c = taskNumber(t, "k_c"))
                kc = *c;
            s.k_c = kc * 1e3;
            const std::optional<double> h = taskNumber(t, "cut_depth");
            s.h = h ? *h : 0.17;
            const std::optional<double> y = taskNumber(t, "surface_y");
            s.surface_y = y ? *y : -p.pin_height;
        } else if (kind->name == "bucket_dump") {
            s.kind = TaskSetting::Dump;
            s.q0 = t.value_ini.value_or(0) * kDeg;
            s.q1 = t.value_fin.value_or(0) * kDeg;
        } else if (kind->name == "drive") {
            s.kind = TaskSetting::Drive;
            s.drive.f =
                p.undercarriage == ExcavatorUndercarriage::Crawler ? p.f_crawler : p.f_wheeled;
            if (const std::optional<std::string> u = taskString(t, "undercarriage"))
                s.drive.f = *u == "wheeled" ? p.f_wheeled : p.f_crawler;
            if (const std::optional<double> f = taskNumber(t, "rolling_resistance"))
                s.drive.f = *f;
            if (const std::optional<double> g = taskNumber(t, "grade_percent")) {
                const double a = std::atan(*g / 100);
                s.drive.sin_a = std::sin(a);
                s.drive.cos_a = std::cos(a);
            }
        }
    }
}

void ExcavatorEvaluator::evaluate(const SampleBlock& b) const {
    using D = Excavator::Dof;
    if (b.first == 0) {
        if (rigidRequested_)
            reportQuasiStaticOnly(b, "excavator");
        payload_ = PayloadState{};
        dump_ = TaskRun{};
        lastRate_ = 0;
    }
    const ExcavatorParams& p = p_;
    const double Lb = p.L_boom, La = p.L_arm, Lk = p.L_bucket;
    const double mb = p.m_boom, ma = p.m_arm, mk = p.m_bucket;
    const double rA = p.r_A;
    const double bw = p.bucket.width;
    double* const* out = b.out.data();
    VanishedArm boomArm{"boom"}, armArm{"arm"};
    const auto taskAt = [&](int dof, std::size_t i) -> int {
        return b.dof_task.empty() ? -1 : b.dof_task[static_cast<std::size_t>(dof)][i];
    };
    for (std::size_t i = 0; i < b.size; ++i) {
        // Kinematics (machines.md §1): absolute angles, points, tool-tip velocity.
        const double th1 = b.q[D::Boom][i], th2 = b.q[D::Arm][i], th3 = b.q[D::Bucket][i];
        const double w1 = b.qd[D::Boom][i], w2 = b.qd[D::Arm][i], w3 = b.qd[D::Bucket][i];
        const double phi = th1 + th2 - std::numbers::pi;
        const double psi = phi + th3 - std::numbers::pi;
        const double phid = w1 + w2;
        const double psid = phid + w3;
        const Vec2 Dp = Lb * u(th1);
        const Vec2 Ep = Dp + La * u(phi);
        const Vec2 Tp = Ep + Lk * u(psi);
        const Vec2 vT = Lb * w1 * n(th1) + La * phid * n(phi) + Lk * psid * n(psi);
        const double speed = std::hypot(vT.x, vT.y);

        // Soil cutting (S6) while a dig task governs the arm and the edge is below the surface.
        const int armTask = taskAt(D::Arm, i);
        const TaskSetting* dig =
            armTask >= 0 && tasks_[static_cast<std::size_t>(armTask)].kind == TaskSetting::Dig
                ? &tasks_[static_cast<std::size_t>(armTask)]
                : nullptr;
        const bool cutting = dig && Tp.y < dig->surface_y;
        const double Ft = cutting && speed > 0 ? dig->k_c * bw * dig->h : 0.0;
        const Vec2 F = Ft > 0 ? (-Ft / speed) * vT : Vec2{};

        // Payload: the plan's loads, growth while cutting (trapezoid in time, capped at m_max),
        // the dump's linear ramp to zero with the bucket's progress.
        payload_.follow(b.payload[i]);
        const double rate = cutting ? p.bucket.rho_bank * bw * dig->h * speed : 0.0;
        if ((rate > 0 || lastRate_ > 0) && payload_.mass < m_max_ && (b.first + i) > 0)
            payload_.mass = std::min(m_max_, payload_.mass + 0.5 * b.dt * (rate + lastRate_));
        lastRate_ = rate;
        const int bucketTask = taskAt(D::Bucket, i);
        if (bucketTask >= 0 &&
            tasks_[static_cast<std::size_t>(bucketTask)].kind == TaskSetting::Dump) {
            const TaskSetting& s = tasks_[static_cast<std::size_t>(bucketTask)];
            const double progress =
                s.q1 != s.q0 ? std::clamp((th3 - s.q0) / (s.q1 - s.q0), 0.0, 1.0) : 1.0;
            const double m0 = dump_.start(bucketTask, progress, payload_.mass);
            payload_.mass = m0 * (1 - progress);
            dump_.final_mass = 0;
        } else {
            dump_.end(payload_.mass);
        }
        const double mp = payload_.mass;
        b.payload[i] = mp;
        const double mkt = mk + mp;

        // Joint torques (S2): gravity of the distal masses minus the moment of the soil force.
        const double c1 = std::cos(th1), cp = std::cos(phi), cs = std::cos(psi);
        const double tauA = kG * ((mb * Lb / 2 + (ma + mkt) * Lb) * c1 +
                                  (ma * La / 2 + mkt * La) * cp + mkt * (Lk / 2) * cs) -
                            forceMoment(Tp, {0, 0}, F);
        const double tauD =
            kG * ((ma * La / 2 + mkt * La) * cp + mkt * (Lk / 2) * cs) - forceMoment(Tp, Dp, F);
        const double tauE = kG * mkt * (Lk / 2) * cs - forceMoment(Tp, Ep, F);

        // Cylinders (S3).
        double lb = 0, rb = 0, la = 0, ra = 0;
        boomC_.evaluate(th1, lb, rb);
        armC_.evaluate(th2, la, ra);
        boomArm.check(i, rb);
        armArm.check(i, ra);
        writeCylinder(out, BoomFirst, i,
                      cylinderSample(tauA, rb, w1, lb, boomA_, p_back_, kMinArm));
        writeCylinder(out, ArmFirst, i, cylinderSample(tauD, ra, w2, la, armA_, p_back_, kMinArm));
        writeCylinder(out, BucketFirst, i,
                      cylinderSample(tauE, bucketC_.rho, w3, bucketC_.length(th3), bucketA_,
                                     p_back_, kMinArm));

        // Swing (model.md §4.4): the upper structure as one block, links m·(r² + (L·cos α)²/12),
        // bucket + soil a point mass at (E + T)/2; positions from the slew axis (+ r_A).
        {
            const double s1 = std::sin(th1), sp = std::sin(phi), ss = std::sin(psi);
            const double xb = rA + Lb / 2 * c1;
            const double xa = rA + Dp.x + La / 2 * cp;
            const double xk = rA + (Ep.x + Tp.x) / 2;
            const double I = p.upper_structure.I + mb * (xb * xb + Lb * Lb * c1 * c1 / 12) +
                             ma * (xa * xa + La * La * cp * cp / 12) + mkt * xk * xk;
            const double xbd = -Lb / 2 * s1 * w1;
            const double xEd = -Lb * s1 * w1 - La * sp * phid;
            const double xad = -Lb * s1 * w1 - La / 2 * sp * phid;
            const double xkd = xEd - Lk / 2 * ss * psid;
            const double Id = mb * (2 * xb * xbd - Lb * Lb / 6 * c1 * s1 * w1) +
                              ma * (2 * xa * xad - La * La / 6 * cp * sp * phid) +
                              mkt * 2 * xk * xkd;
            const double Mk = kG * std::fabs(p.upper_structure.mass * p.upper_structure.x +
                                             mb * xb + ma * xa + mkt * xk);
            const double Fa = kG * (p.upper_structure.mass + mb + ma + mkt);
            const double Mf = p.mu / 2 * (4.4 * Mk + Fa * p.D_L);
            const double w = b.qd[D::Swing][i];
            const double friction = w > 0 ? Mf : (w < 0 ? -Mf : 0.0);
            const double M = I * b.qdd[D::Swing][i] + Id * w + friction;
            const double Pw = M * w;
            out[SwingInertia][i] = I;
            out[SwingTorque][i] = M;
            out[SwingFriction][i] = friction;
            out[SwingPower][i] = Pw;
            out[SwingDemand][i] = Pw >= 0 ? Pw : p_back_ * p.swing_motor.D * std::fabs(w);
            out[SwingRecoverable][i] = Pw < 0 ? -Pw : 0.0;
        }

        // Travel (S5): force only while a drive task governs x.
        const int driveTask = taskAt(D::Travel, i);
        double Fd = 0;
        const double v = b.qd[D::Travel][i];
        if (driveTask >= 0)
            Fd = driveForce(tasks_[static_cast<std::size_t>(driveTask)].drive,
                            p.operating_mass + mp, p.delta, p.c_dA, v, b.qdd[D::Travel][i], 0.0);
        writeDrive(out, DriveFirst, i, Fd, v, p.eta_drive);

        out[CuttingForce][i] = Ft;
        out[CuttingPower][i] = Ft * speed;
        out[TipX][i] = Tp.x;
        out[TipY][i] = Tp.y;
    }
    boomArm.report(b);
    armArm.report(b);
}

} // namespace

std::vector<ChannelSpec> Excavator::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    const double pmax = params.p_max_bar * 1e5;
    cylinderChannels(c, "boom", "Boom", pmax, params.boom_cylinder.l_min,
                     params.boom_cylinder.l_max, "boom_cylinder");
    cylinderChannels(c, "arm", "Arm", pmax, params.arm_cylinder.l_min, params.arm_cylinder.l_max,
                     "arm_cylinder");
    cylinderChannels(c, "bucket", "Bucket", pmax, params.bucket_cylinder.l_min,
                     params.bucket_cylinder.l_max, "bucket_cylinder");
    c.push_back(makeChannel("swing_inertia_kgm2", "Swing inertia", "kg m²", 1, ChannelRole::Inertia,
                            "swing"));
    ChannelSpec torque =
        makeChannel("swing_torque_kNm", "Swing torque", "kNm", 1e-3, ChannelRole::Torque, "swing");
    torque.limit.upper = params.swing_motor.torque_max_kNm * 1e3;
    torque.limit.absolute = true;
    torque.limit.name = "the swing torque limit";
    torque.limit.param = "swing_motor.torque_max_kNm";
    c.push_back(torque);
    c.push_back(makeChannel("swing_friction_kNm", "Slewing-ring friction", "kNm", 1e-3,
                            ChannelRole::Friction, "swing"));
    c.push_back(
        makeChannel("swing_power_kW", "Swing power", "kW", 1e-3, ChannelRole::Power, "swing"));
    c.push_back(
        makeChannel("swing_demand_kW", "Swing demand", "kW", 1e-3, ChannelRole::Demand, "swing"));
    c.push_back(makeChannel("swing_recoverable_kW", "Swing recoverable", "kW", 1e-3,
                            ChannelRole::Recoverable, "swing"));
    driveChannels(c);
    c.push_back(
        makeChannel("cutting_force_kN", "Soil cutting force", "kN", 1e-3, ChannelRole::Other, ""));
    c.push_back(
        makeChannel("cutting_power_kW", "Soil cutting power", "kW", 1e-3, ChannelRole::Other, ""));
    c.push_back(makeChannel("tip_x_m", "Cutting edge x", "m", 1, ChannelRole::Other, ""));
    c.push_back(makeChannel("tip_y_m", "Cutting edge y", "m", 1, ChannelRole::Other, ""));
    return c;
}

std::unique_ptr<MachineEvaluator> Excavator::prepare(const Plan& plan) const {
    return std::make_unique<ExcavatorEvaluator>(params, plan);
}

// --- drawing -------------------------------------------------------------------------------

PoseDrawing Excavator::poseDrawing(std::span<const double> q, double payload_kg) const {
    // The geometry of the mechanics (machines.md §1), origin at the boom foot pin A; the parts
    // the parameters do not describe (tracks, cab, linkage) are drawn in proportion to L_boom.
    const ExcavatorParams& p = params;
    auto at = [&](int d, double fallback) {
        return q.size() > static_cast<std::size_t>(d) ? q[static_cast<std::size_t>(d)] : fallback;
    };
    const double th1 = at(Boom, 0.0);
    const double th2 = at(Arm, std::numbers::pi / 2);
    const double th3 = at(Bucket, std::numbers::pi);
    const double psiS = at(Swing, 0.0);
    const double phi = th1 + th2 - std::numbers::pi;
    const double psi = phi + th3 - std::numbers::pi;
    const Vec2 A{0, 0};
    const Vec2 D = p.L_boom * u(th1);
    const Vec2 E = D + p.L_arm * u(phi);
    const Vec2 T = E + p.L_bucket * u(psi);
    // Cylinder pins at the included angle γ = γ₀ + s·q (S3): on the boom at b·u(θ1), on the
    // upper structure at a·u(θ1 − γ).
    const double gb = p.boom_cylinder.gamma0_deg * kDeg + p.boom_cylinder.s * th1;
    const Vec2 Bb = p.boom_cylinder.b * u(th1);
    const Vec2 Cb = p.boom_cylinder.a * u(th1 - gb);
    // Arm cylinder: the boom pin slightly above the boom line (8°), the arm-lever pin at the
    // included angle γ = γ₀ + s·θ2 from it.
    const double ga = p.arm_cylinder.gamma0_deg * kDeg + p.arm_cylinder.s * th2;
    const double boomPinDir = th1 + std::numbers::pi - 8 * kDeg;
    const Vec2 Ba = D + p.arm_cylinder.a * u(boomPinDir);
    const Vec2 Ca = D + p.arm_cylinder.b * u(boomPinDir - ga);
    // Bucket cylinder (stands in for the linkage): from the arm near D to a lever on the bucket.
    const double lever = std::max(0.15, std::fabs(p.bucket_cylinder.rho));
    const Vec2 Bk = D + 0.3 * p.L_arm * u(phi) + 0.35 * lever * n(phi);
    const Vec2 Ck = E + lever * n(psi) - 0.3 * lever * u(psi);

    const double scale = std::max(1.0, p.L_boom);
    const double ground = -p.pin_height;
    const double axisX = -p.r_A;
    const double trackH = 0.16 * scale;
    const double trackL = 0.75 * scale;

    PoseDrawing d;
    d.tip = {T.x, T.y};
    d.has_top = true;
    auto add = [&](ShapeKind k, const char* actuator, std::vector<Vec2> pts, double size = 0,
                   const char* label = "") {
        std::vector<Point2> out;
        for (const Vec2& v : pts)
            out.push_back({v.x, v.y});
        d.side.push_back({k, actuator, std::move(out), size, label});
    };
    add(ShapeKind::Ground, "", {{axisX - 0.9 * scale, ground}, {axisX + 2.0 * scale, ground}});
    // Undercarriage: tracks with rollers, or a chassis on wheels.
    const bool wheeled = p.undercarriage == ExcavatorUndercarriage::Wheeled;
    if (wheeled) {
        const double r = 0.09 * scale;
        add(ShapeKind::Body, "drive",
            {{axisX - 0.3 * scale, ground + r},
             {axisX + 0.3 * scale, ground + r},
             {axisX + 0.3 * scale, ground + trackH + 0.05 * scale},
             {axisX - 0.3 * scale, ground + trackH + 0.05 * scale}});
        for (double wx : {-0.22, 0.22})
            add(ShapeKind::Wheel, "drive", {{axisX + wx * scale, ground + r}}, r);
    } else {
        add(ShapeKind::Body, "drive",
            {{axisX - trackL / 2, ground},
             {axisX + trackL / 2, ground},
             {axisX + trackL / 2 + 0.06 * scale, ground + trackH},
             {axisX - trackL / 2 - 0.06 * scale, ground + trackH}});
        for (double wx = -0.32; wx <= 0.33; wx += 0.16)
            add(ShapeKind::Wheel, "drive", {{axisX + wx * scale, ground + 0.03 * scale}},
                0.03 * scale);
    }
    // Upper structure: frame with counterweight behind the slew axis, and the cab.
    const double frameBottom = ground + trackH + 0.08 * scale;
    const double frameTop = std::max(frameBottom + 0.12 * scale, Cb.y + 0.02 * scale);
    const double back = axisX + std::min(-0.45 * scale, 1.6 * p.upper_structure.x);
    const double front = std::max(0.05 * scale, Cb.x + 0.05 * scale);
    add(ShapeKind::Body, "swing",
        {{back, frameBottom}, {front, frameBottom}, {front, frameTop}, {back, frameTop}});
    add(ShapeKind::Body, "swing",
        {{0.02 * scale, frameTop},
         {0.17 * scale, frameTop},
         {0.17 * scale, frameTop + 0.2 * scale},
         {0.02 * scale, frameTop + 0.2 * scale}});
    add(ShapeKind::Axis, "swing",
        {{axisX, ground - 0.05 * scale}, {axisX, frameTop + 0.3 * scale}});
    // Front: boom, arm with its lever, bucket, cylinders.
    add(ShapeKind::Link, "boom", {A, D}, 0.04 * scale);
    add(ShapeKind::Link, "arm", {D, E}, 0.03 * scale);
    add(ShapeKind::Link, "arm", {D, Ca}, 0.02 * scale);
    const Vec2 back1 = E + 0.55 * p.L_bucket * u(psi) + 0.45 * p.L_bucket * n(psi);
    const Vec2 heel = E + 0.15 * p.L_bucket * n(psi);
    if (payload_kg > 0) {
        const double f = std::clamp(payload_kg / std::max(1.0, p.maxPayload()), 0.1, 1.0);
        add(ShapeKind::Payload, "",
            {E + 0.2 * (T - E), E + (0.2 + 0.7 * f) * (T - E),
             E + (0.2 + 0.5 * f) * (T - E) + 0.35 * f * p.L_bucket * n(psi)});
    }
    add(ShapeKind::Body, "bucket", {E, heel, back1, T});
    add(ShapeKind::Cylinder, "boom", {Cb, Bb}, 0.025 * scale);
    add(ShapeKind::Cylinder, "arm", {Ba, Ca}, 0.022 * scale);
    add(ShapeKind::Cylinder, "bucket", {Bk, Ck}, 0.018 * scale);
    add(ShapeKind::Pin, "", {A}, 0, "A");
    add(ShapeKind::Pin, "", {D}, 0, "D");
    add(ShapeKind::Pin, "", {E}, 0, "E");
    add(ShapeKind::Pin, "", {T}, 0, "T");

    // Top view: the undercarriage fixed, the upper structure and the front rotated by ψ_s.
    auto rot = [&](double x, double y) {
        return Point2{x * std::cos(psiS) - y * std::sin(psiS),
                      x * std::sin(psiS) + y * std::cos(psiS)};
    };
    auto top = [&](ShapeKind k, const char* actuator, std::vector<Point2> pts, double size = 0) {
        d.top.push_back({k, actuator, std::move(pts), size, {}});
    };
    const double halfW = 0.24 * scale;
    for (double side : {-1.0, 1.0})
        top(ShapeKind::Body, "drive",
            {{-trackL / 2, side * halfW},
             {trackL / 2, side * halfW},
             {trackL / 2, side * (halfW - 0.1 * scale)},
             {-trackL / 2, side * (halfW - 0.1 * scale)}});
    const double topBack = std::min(-0.45 * scale, 1.6 * p.upper_structure.x);
    top(ShapeKind::Body, "swing",
        {rot(topBack, -0.2 * scale), rot(p.r_A + 0.05 * scale, -0.2 * scale),
         rot(p.r_A + 0.05 * scale, 0.2 * scale), rot(topBack, 0.2 * scale)});
    const double reachD = p.r_A + D.x, reachE = p.r_A + E.x, reachT = p.r_A + T.x;
    top(ShapeKind::Link, "boom", {rot(p.r_A, 0), rot(reachD, 0)}, 0.04 * scale);
    top(ShapeKind::Link, "arm", {rot(reachD, 0), rot(reachE, 0)}, 0.03 * scale);
    const double hb = p.bucket.width / 2;
    top(ShapeKind::Body, "bucket",
        {rot(reachE, -hb), rot(reachT, -hb), rot(reachT, hb), rot(reachE, hb)});
    top(ShapeKind::Pin, "", {rot(0, 0)});
    return d;
}

} // namespace lpg
