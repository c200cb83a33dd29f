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
#include "machines/actuators.h"
#include "machines/machinetypes.h"
#include "plan/plan.h"

#include <algorithm>
#include <cmath>

namespace lpg {

using P = WheelLoaderParams;
using namespace planar;

const MachineType& wheelLoaderType() {
    static const MachineType type{"wheel_loader",
                                  "Wheel loader",
                                  Category::Construction,
                                  {},
                                  "wheel_loader_19t",
                                  []() -> std::unique_ptr<Machine> {
                                      return std::make_unique<WheelLoader>(wheelLoaderType());
                                  }};
    return type;
}

// --- parameters ----------------------------------------------------------------------------

namespace {

ParamSpec len(std::string_view key, std::string_view group, std::string_view label,
              std::string_view symbol, std::string_view help) {
    return spec::length(key, group, label, symbol, help);
}

ParamSpec ratio(std::string_view key, std::string_view group, std::string_view label,
                std::string_view symbol, double max, std::string_view help) {
    return spec::number(key, group, label, symbol, "", 0, max, true, ScaleLaw::None, help);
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

ParamSpec sign(std::string_view key, std::string_view label, std::string_view help) {
    ParamSpec s =
        spec::number(key, "Cylinders", label, "s", "", -1, 1, false, ScaleLaw::None, help);
    s.integer = true;
    return s;
}

} // namespace

const std::vector<ParamBinding<P>>& WheelLoader::bindings() {
    static const std::vector<ParamBinding<P>> table = {
        LPG_NUMBER(P, operating_mass,
                   spec::mass("operating_mass", "Masses", "Operating mass", "m₀",
                              "Mass of the whole machine; the reference for scaling and the mass "
                              "the drive moves (plus the payload).")),
        LPG_NUMBER(P, engine_power_kW,
                   spec::number("engine_power_kW", "Drive", "Rated engine power", "P_eng", "kW", 0,
                                1e5, true, ScaleLaw::Mass,
                                "For comparison with the peak total demand (not used by the "
                                "mechanics).")),
        LPG_NUMBER(P, L_arm,
                   len("L_arm", "Geometry", "Lift arm length", "L",
                       "Lift arm from the frame pin A to the bucket hinge E.")),
        LPG_NUMBER(P, L_bucket,
                   len("L_bucket", "Geometry", "Bucket length", "L_k",
                       "Bucket hinge E to the cutting edge T.")),
        LPG_NUMBER(P, pin_height,
                   len("pin_A_height", "Geometry", "Lift-arm pin above ground", "h_A",
                       "Height of A above the ground (drawing).")),
        LPG_NUMBER(
            P, m_arm,
            spec::mass("m_arm", "Masses", "Lift arm mass", "m_arm", "Centre of mass at E/2.")),
        LPG_NUMBER(P, m_bucket,
                   spec::mass("m_bucket", "Masses", "Bucket mass", "m_k",
                              "Empty bucket; with the payload a point mass at (E + T)/2.")),
        LPG_NUMBER(P, lift_cylinder.n,
                   spec::count("lift_cylinder.n", "Cylinders", "Lift cylinders",
                               "Number of lift cylinders acting in parallel.")),
        LPG_NUMBER(P, lift_cylinder.bore_mm,
                   spec::diameter("lift_cylinder.bore_mm", "Cylinders", "Lift cylinder bore", "D",
                                  "Piston diameter of one lift cylinder.")),
        LPG_NUMBER(P, lift_cylinder.rod_mm,
                   spec::diameter("lift_cylinder.rod_mm", "Cylinders", "Lift cylinder rod", "d",
                                  "Rod diameter of one lift cylinder (< bore).")),
        LPG_NUMBER(P, lift_cylinder.a,
                   len("lift_cylinder.a", "Cylinders", "Lift cylinder frame pin from A", "a",
                       "Distance of the cylinder's pin on the front frame from A.")),
        LPG_NUMBER(P, lift_cylinder.b,
                   len("lift_cylinder.b", "Cylinders", "Lift cylinder arm pin from A", "b",
                       "Distance of the cylinder's pin on the lift arm from A.")),
        LPG_NUMBER(P, lift_cylinder.gamma0_deg,
                   spec::number("lift_cylinder.gamma0_deg", "Cylinders", "Lift cylinder angle γ₀",
                                "γ₀", "deg", -360, 360, false, ScaleLaw::None,
                                "Included angle between the two pins at A when θ1 = 0.")),
        LPG_NUMBER(P, lift_cylinder.s,
                   sign("lift_cylinder.s", "Lift cylinder sense",
                        "+1 when extending the cylinder raises the arm (γ = γ₀ + s·θ1).")),
        LPG_NUMBER(P, lift_cylinder.l_min,
                   len("lift_cylinder.l_min", "Cylinders", "Lift cylinder shortest length", "l_min",
                       "Start of the stroke; the plan check warns below it.")),
        LPG_NUMBER(P, lift_cylinder.l_max,
                   len("lift_cylinder.l_max", "Cylinders", "Lift cylinder longest length", "l_max",
                       "End of the stroke; the plan check warns above it.")),
        LPG_NUMBER(P, tilt_cylinder.n,
                   spec::count("tilt_cylinder.n", "Cylinders", "Tilt cylinders",
                               "Number of tilt cylinders acting in parallel.")),
        LPG_NUMBER(P, tilt_cylinder.bore_mm,
                   spec::diameter("tilt_cylinder.bore_mm", "Cylinders", "Tilt cylinder bore", "D",
                                  "Piston diameter of one tilt cylinder.")),
        LPG_NUMBER(P, tilt_cylinder.rod_mm,
                   spec::diameter("tilt_cylinder.rod_mm", "Cylinders", "Tilt cylinder rod", "d",
                                  "Rod diameter of one tilt cylinder (< bore).")),
        LPG_NUMBER(P, tilt_cylinder.rho,
                   spec::number("tilt_cylinder.rho", "Cylinders", "Tilt cylinder moment arm", "ρ_t",
                                "m", -100, 100, false, ScaleLaw::Length,
                                "Constant signed moment arm of the tilt linkage: rod speed "
                                "ρ_t·θ̇_rel with θ_rel = ψ − θ1 (positive: racking back extends "
                                "the cylinder).")),
        LPG_NUMBER(P, tilt_cylinder.l_min,
                   len("tilt_cylinder.l_min", "Cylinders", "Tilt cylinder shortest length", "l_min",
                       "Length at the angle below; l = l_min + ρ_t·(θ_rel − θ_rel,min).")),
        LPG_NUMBER(P, tilt_cylinder.l_max,
                   len("tilt_cylinder.l_max", "Cylinders", "Tilt cylinder longest length", "l_max",
                       "End of the stroke; the plan check warns above it.")),
        LPG_NUMBER(P, tilt_cylinder.q_at_l_min_deg,
                   spec::number("tilt_cylinder.q_at_l_min_deg", "Cylinders",
                                "Bucket-to-arm angle at the shortest length", "θ_rel,min", "deg",
                                -360, 360, false, ScaleLaw::None,
                                "θ_rel = ψ − θ1 at which the tilt cylinder is at l_min.")),
        LPG_NUMBER(P, p_back_bar,
                   spec::number("p_back_bar", "Limits", "Back pressure while lowering", "p_back",
                                "bar", 0, 1000, false, ScaleLaw::None,
                                "Pressure held in the filling chamber while a load lowers "
                                "itself.")),
        LPG_NUMBER(P, p_max_bar,
                   spec::number("p_max_bar", "Limits", "Maximum pressure", "p_max", "bar", 0, 2000,
                                true, ScaleLaw::None,
                                "Relief pressure; the plan check warns above it.")),
        LPG_NUMBER(P, bucket.volume,
                   spec::number("bucket.volume", "Bucket", "Bucket capacity", "V", "m³", 0, 1e4,
                                true, ScaleLaw::Mass, "Heaped capacity; m_max = V·ρ_loose.")),
        LPG_NUMBER(P, bucket.width,
                   len("bucket.width", "Bucket", "Bucket width", "b",
                       "Width of the bucket (penetration and breakout).")),
        LPG_NUMBER(P, bucket.rho_loose,
                   spec::number("bucket.rho_loose", "Bucket", "Loose density", "ρ_loose", "kg/m³",
                                0, 1e5, true, ScaleLaw::None,
                                "Density of the loose material in the pile.")),
        LPG_NUMBER(P, K_p_gravel_kN_m2,
                   spec::number("K_p_gravel_kN_m2", "Bucket", "Penetration resistance, gravel",
                                "K_p", "kN/m²", 0, 1e5, true, ScaleLaw::None,
                                "F_pen = K_p·b·(x − x_pile); dig material \"gravel\".")),
        LPG_NUMBER(P, K_p_rock_kN_m2,
                   spec::number("K_p_rock_kN_m2", "Bucket", "Penetration resistance, blasted rock",
                                "K_p", "kN/m²", 0, 1e5, true, ScaleLaw::None,
                                "Dig material \"blasted_rock\".")),
        LPG_NUMBER(P, k_c_pile_kPa,
                   spec::number("k_c_pile_kPa", "Bucket", "Breakout cutting resistance", "k_c,pile",
                                "kPa", 0, 1e5, true, ScaleLaw::None,
                                "F_t = k_c·b·h_bo while curling in the pile.")),
        LPG_NUMBER(P, h_bo,
                   len("h_bo", "Bucket", "Breakout chip thickness", "h_bo",
                       "Chip thickness during breakout.")),
        LPG_NUMBER(P, f_pen,
                   ratio("f_pen", "Bucket", "Fill by penetration", "f_pen", 1,
                         "Fraction of m_max in the bucket after penetrating s_p.")),
        LPG_NUMBER(P, adhesion,
                   ratio("adhesion", "Limits", "Adhesion coefficient", "μ_adh", 2,
                         "The plan check warns when the traction force exceeds μ_adh·m·g.")),
        LPG_NUMBER(P, delta,
                   spec::number("delta", "Drive", "Rotating-mass factor", "δ", "", 1, 3, false,
                                ScaleLaw::None,
                                "Accounts for the parts that spin up with travel.")),
        LPG_NUMBER(P, f,
                   spec::number("f", "Drive", "Rolling resistance", "f", "", 0, 1, false,
                                ScaleLaw::None,
                                "Rolling-resistance coefficient of drive and dig tasks that give "
                                "no surface.")),
        LPG_NUMBER(P, c_dA,
                   spec::number("c_dA", "Drive", "Drag area", "c_d·A", "m²", 0, 1000, false,
                                ScaleLaw::Area, "Drag coefficient times frontal area.")),
        LPG_NUMBER(P, eta_drive,
                   spec::number("eta_drive", "Drive", "Driveline efficiency", "η_d", "", 0, 1, true,
                                ScaleLaw::None,
                                "Axles and final drives, from the traction power to the demand.")),
        LPG_NUMBER(P, a_max.travel, accel("a_max.travel", "Travel acceleration limit", "m/s²")),
        LPG_NUMBER(P, a_max.lift, accel("a_max.lift", "Lift acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.bucket, accel("a_max.bucket", "Bucket acceleration limit", "deg/s²")),
        LPG_NUMBER(P, default_pose.travel, pose("default_pose.travel", "Travel", "m", "x")),
        LPG_NUMBER(P, default_pose.lift, pose("default_pose.lift", "Lift arm", "deg", "θ1")),
        LPG_NUMBER(P, default_pose.bucket, pose("default_pose.bucket", "Bucket", "deg", "ψ")),
    };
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
        const TaskParamSpec grade = gradeParam();
        const TaskParamSpec surface{"surface",
                                    TaskParamType::String,
                                    "",
                                    0,
                                    0,
                                    false,
                                    {"asphalt", "gravel", "soil", "forest", "sand"},
                                    "Ground; sets the rolling resistance (asphalt 0.015, gravel "
                                    "0.04, soil 0.08, forest 0.15, sand 0.15)."};
        const TaskParamSpec rolling =
            rollingResistanceParam("Rolling-resistance coefficient f; overrides surface.");
        const TaskParamSpec sp{"s_p", TaskParamType::Number,
                               "m",   0,
                               100,   true,
                               {},    "Penetration depth: the pile face is at value_fin − s_p."};
        const TaskParamSpec kp{"K_p",   TaskParamType::Number,
                               "kN/m²", 0,
                               1e5,     true,
                               {},      "Penetration resistance; overrides material."};
        const TaskParamSpec material{"material",
                                     TaskParamType::String,
                                     "",
                                     0,
                                     0,
                                     false,
                                     {"gravel", "blasted_rock"},
                                     "Sets K_p from the machine (default gravel)."};
        const TaskParamSpec fpen{
            "f_pen", TaskParamType::Number,
            "",      0,
            1,       true,
            {},      "Fill fraction after penetrating s_p (default: the machine's)."};
        const TaskParamSpec inPile{"in_pile",
                                   TaskParamType::Bool,
                                   "",
                                   0,
                                   0,
                                   false,
                                   {},
                                   "Curl in the pile: breakout force and the bucket fills to "
                                   "m_max with the progress."};
        const TaskParamSpec kc{"k_c", TaskParamType::Number,
                               "kPa", 0,
                               1e5,   true,
                               {},    "Breakout cutting resistance (default: the machine's)."};
        const TaskParamSpec hbo{"h_bo", TaskParamType::Number,
                                "m",    0,
                                10,     true,
                                {},     "Breakout chip thickness (default: the machine's)."};
        return std::vector<TaskKind>{
            {"drive",
             {},
             Travel,
             0,
             true,
             {grade, surface, rolling},
             "Drive",
             "Travel along x; value_ini/value_fin may be omitted (distance v·D·(1 − r))."},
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
            {"wait", {}, -1, 0, false, {}, "Wait", "Hold every joint for the duration."},
        };
    }();
    return kinds;
}

// --- validation ----------------------------------------------------------------------------

void WheelLoader::validateExtra(Messages& out) const {
    checkPinCylinder(*this, out, "lift_cylinder", params.lift_cylinder);
    checkConstantArmCylinder(*this, out, "tilt_cylinder", params.tilt_cylinder);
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

// --- mechanics -----------------------------------------------------------------------------

namespace {

enum Channel : std::size_t {
    LiftFirst = 0,
    TiltFirst = 8,
    DriveFirst = 16,
    PenetrationForce = DriveFirst + 4,
    CuttingForce,
    CuttingPower,
    TipX,
    TipY,
    ChannelCount
};

struct TaskSetting {
    enum Kind { Other, Drive, Dig, Breakout, Dump } kind = Other;
    DriveSettings drive;   //!< drive and dig
    double x0 = 0, x1 = 0; //!< dig: travel start and end [m]
    double x_pile = 0;     //!< dig: pile face [m]
    double s_p = 1;        //!< dig: penetration [m]
    double K_p = 0;        //!< dig: [N/m²]
    double f_pen = 0;      //!< dig: [-]
    double q0 = 0, q1 = 0; //!< breakout, dump: bucket attitude at start and end [rad]
    double k_c = 0;        //!< breakout: [Pa]
    double h_bo = 0;       //!< breakout: [m]
};

double progressOf(double q, double q0, double q1) {
    return q1 != q0 ? std::clamp((q - q0) / (q1 - q0), 0.0, 1.0) : 1.0;
}

class WheelLoaderEvaluator final : public MachineEvaluator {
public:
    WheelLoaderEvaluator(const WheelLoaderParams& p, const Plan& plan);
    void evaluate(const SampleBlock& b) const override;
    bool sequential() const override { return true; }

private:
    WheelLoaderParams p_;
    CylinderAreas liftA_, tiltA_;
    JointCylinder liftC_;
    ConstantArmCylinder tiltC_;
    double p_back_ = 0;
    double m_max_ = 0;
    std::vector<TaskSetting> tasks_;
    bool rigidRequested_ = false; //!< the plan asked for rigid-body dynamics (not available)
    // State carried from sample to sample (sequential evaluation).
    mutable PayloadState payload_;
    mutable TaskRun travelRun_, bucketRun_;
};

WheelLoaderEvaluator::WheelLoaderEvaluator(const WheelLoaderParams& p, const Plan& plan)
    : p_(p)
    , liftA_(p.lift_cylinder.n, p.lift_cylinder.bore_mm, p.lift_cylinder.rod_mm)
    , tiltA_(p.tilt_cylinder.n, p.tilt_cylinder.bore_mm, p.tilt_cylinder.rod_mm) {
    liftC_ = {p.lift_cylinder.a, p.lift_cylinder.b, p.lift_cylinder.gamma0_deg * kDeg,
              p.lift_cylinder.s};
    tiltC_ = {p.tilt_cylinder.rho, p.tilt_cylinder.l_min, p.tilt_cylinder.q_at_l_min_deg * kDeg};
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
        if (kind->name == "drive" || kind->name == "dig") {
            s.kind = kind->name == "dig" ? TaskSetting::Dig : TaskSetting::Drive;
            s.drive.f = p.f;
            if (const std::optional<std::string> surf = taskString(t, "surface")) {
                const double f = surfaceRollingResistance(*surf);
                if (f >= 0)
                    s.drive.f = f;
            }
            if (const std::optional<double> f = taskNumber(t, "rolling_resistance"))
                s.drive.f = *f;
            if (const std::optional<double> g = taskNumber(t, "grade_percent")) {
                const double a = std::atan(*g / 100);
                s.drive.sin_a = std::sin(a);
                s.drive.cos_a = std::cos(a);
            }
        }
        if (kind->name == "dig") {
            s.x0 = t.value_ini.value_or(0);
            s.x1 = t.value_fin.value_or(0);
            const std::optional<double> sp = taskNumber(t, "s_p");
            s.s_p = sp ? *sp : 1.0;
            s.x_pile = s.x1 - s.s_p;
            const std::optional<std::string> mat = taskString(t, "material");
            s.K_p = (mat && *mat == "blasted_rock" ? p.K_p_rock_kN_m2 : p.K_p_gravel_kN_m2) * 1e3;
            if (const std::optional<double> kp = taskNumber(t, "K_p"))
                s.K_p = *kp * 1e3;
            const std::optional<double> fp = taskNumber(t, "f_pen");
            s.f_pen = fp ? *fp : p.f_pen;
        } else if (kind->name == "bucket_curl" || kind->name == "bucket_dump") {
            const std::optional<bool> inPile = taskBool(t, "in_pile");
            if (kind->name == "bucket_dump")
                s.kind = TaskSetting::Dump;
            else if (inPile && *inPile)
                s.kind = TaskSetting::Breakout;
            s.q0 = t.value_ini.value_or(0) * kDeg;
            s.q1 = t.value_fin.value_or(0) * kDeg;
            const std::optional<double> kc = taskNumber(t, "k_c");
            s.k_c = (kc ? *kc : p.k_c_pile_kPa) * 1e3;
            const std::optional<double> h = taskNumber(t, "h_bo");
            s.h_bo = h ? *h : p.h_bo;
        }
    }
}

void WheelLoaderEvaluator::evaluate(const SampleBlock& b) const {
    using D = WheelLoader::Dof;
    if (b.first == 0) {
        if (rigidRequested_)
            reportQuasiStaticOnly(b, "wheel loader");
        payload_ = PayloadState{};
        travelRun_ = TaskRun{};
        bucketRun_ = TaskRun{};
    }
    const WheelLoaderParams& p = p_;
    const double L = p.L_arm, Lk = p.L_bucket, bw = p.bucket.width;
    double* const* out = b.out.data();
    const auto taskAt = [&](int dof, std::size_t i) -> int {
        return b.dof_task.empty() ? -1 : b.dof_task[static_cast<std::size_t>(dof)][i];
    };
    VanishedArm liftArm{"lift"};
    EvalEvent adhesion;
    adhesion.count = 0;
    for (std::size_t i = 0; i < b.size; ++i) {
        const double x = b.q[D::Travel][i], xd = b.qd[D::Travel][i], xdd = b.qdd[D::Travel][i];
        const double th1 = b.q[D::Lift][i], w1 = b.qd[D::Lift][i];
        const double psi = b.q[D::Bucket][i], wpsi = b.qd[D::Bucket][i];
        const int travelTask = taskAt(D::Travel, i);
        const int bucketTask = taskAt(D::Bucket, i);
        const TaskSetting* ts =
            travelTask >= 0 ? &tasks_[static_cast<std::size_t>(travelTask)] : nullptr;
        const TaskSetting* bs =
            bucketTask >= 0 ? &tasks_[static_cast<std::size_t>(bucketTask)] : nullptr;

        // Payload: the plan's loads; penetration fills f_pen·m_max over s_p, breakout fills
        // on to m_max with the curl's progress, the dump empties it with its progress.
        payload_.follow(b.payload[i]);
        double Fpen = 0;
        if (ts && ts->kind == TaskSetting::Dig) {
            const double m0 =
                travelRun_.start(travelTask, progressOf(x, ts->x0, ts->x1), payload_.mass);
            auto filled = [&](double depth) {
                const double fill = ts->f_pen * m_max_ * std::clamp(depth / ts->s_p, 0.0, 1.0);
                return std::max(m0, std::min(m_max_, m0 + fill));
            };
            const double depth = x - ts->x_pile;
            if (depth > 0 && xd > 0)
                Fpen = ts->K_p * bw * depth;
            payload_.mass = filled(depth);
            travelRun_.final_mass = filled(ts->x1 - ts->x_pile);
        } else {
            travelRun_.end(payload_.mass);
        }
        double Ft = 0;
        if (bs && (bs->kind == TaskSetting::Breakout || bs->kind == TaskSetting::Dump)) {
            const double prog = progressOf(psi, bs->q0, bs->q1);
            const double m0 = bucketRun_.start(bucketTask, prog, payload_.mass);
            if (bs->kind == TaskSetting::Dump) {
                payload_.mass = m0 * (1 - prog);
                bucketRun_.final_mass = 0;
            } else {
                const double full = std::max(m0, m_max_);
                payload_.mass = m0 + (full - m0) * prog;
                bucketRun_.final_mass = full;
                Ft = bs->k_c * bw * bs->h_bo;
            }
        } else {
            bucketRun_.end(payload_.mass);
        }
        const double mp = payload_.mass;
        b.payload[i] = mp;
        const double mkt = p.m_bucket + mp;

        // Kinematics and the breakout force at the cutting edge (S6), opposite to its velocity.
        const Vec2 E = L * u(th1);
        const Vec2 T = E + Lk * u(psi);
        const Vec2 vT = L * w1 * n(th1) + Lk * wpsi * n(psi);
        const double speed = std::hypot(vT.x, vT.y);
        if (speed <= 0)
            Ft = 0;
        const Vec2 F = Ft > 0 ? (-Ft / speed) * vT : Vec2{};

        // Torques (machines.md §2) and the cylinders.
        const double c1 = std::cos(th1), cs = std::cos(psi);
        const double tauA = kG * (p.m_arm * (L / 2) * c1 + mkt * (L * c1 + (Lk / 2) * cs)) -
                            forceMoment(T, {0, 0}, F);
        const double tauE = kG * mkt * (Lk / 2) * cs - forceMoment(T, E, F);
        double l = 0, rho = 0;
        liftC_.evaluate(th1, l, rho);
        liftArm.check(i, rho);
        writeCylinder(out, LiftFirst, i,
                      cylinderSample(tauA, rho, w1, l, liftA_, p_back_, liftArm.min_arm));
        const double rel = psi - th1;
        writeCylinder(out, TiltFirst, i,
                      cylinderSample(tauE, tiltC_.rho, wpsi - w1, tiltC_.length(rel), tiltA_,
                                     p_back_, liftArm.min_arm));

        // Travel (S5) with the penetration force; the adhesion check.
        double Fd = 0;
        const double m = p.operating_mass + mp;
        if (ts)
            Fd = driveForce(ts->drive, m, p.delta, p.c_dA, xd, xdd, Fpen);
        writeDrive(out, DriveFirst, i, Fd, xd, p.eta_drive);
        const double limit = p.adhesion * m * kG;
        if (std::fabs(Fd) > limit) {
            if (adhesion.count++ == 0) {
                adhesion.time_s = b.time[i];
                adhesion.value = Fd;
                adhesion.text = substitute(
                    translate("Mechanics", "the traction force %1 kN exceeds the adhesion limit "
                                           "%2·m·g = %3 kN: the wheels would slip"),
                    {formatRounded(Fd * 1e-3, 4), formatRounded(p.adhesion, 3),
                     formatRounded(limit * 1e-3, 4)});
            }
        }

        out[PenetrationForce][i] = Fpen;
        out[CuttingForce][i] = Ft;
        out[CuttingPower][i] = Ft * speed;
        out[TipX][i] = T.x;
        out[TipY][i] = T.y;
    }
    liftArm.report(b);
    if (b.events && adhesion.count > 0) {
        adhesion.severity = Severity::Warning;
        adhesion.code = "mechanics.adhesion";
        adhesion.actuator = "drive";
        b.events->push_back(std::move(adhesion));
    }
}

} // namespace

std::vector<ChannelSpec> WheelLoader::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    const double pmax = params.p_max_bar * 1e5;
    cylinderChannels(c, "lift", "Lift", pmax, params.lift_cylinder.l_min,
                     params.lift_cylinder.l_max, "lift_cylinder");
    cylinderChannels(c, "tilt", "Tilt", pmax, params.tilt_cylinder.l_min,
                     params.tilt_cylinder.l_max, "tilt_cylinder");
    driveChannels(c);
    c.push_back(makeChannel("penetration_force_kN", "Penetration force", "kN", 1e-3,
                            ChannelRole::Other, ""));
    c.push_back(
        makeChannel("cutting_force_kN", "Breakout force", "kN", 1e-3, ChannelRole::Other, ""));
    c.push_back(
        makeChannel("cutting_power_kW", "Breakout power", "kW", 1e-3, ChannelRole::Other, ""));
    c.push_back(makeChannel("tip_x_m", "Cutting edge x", "m", 1, ChannelRole::Other, ""));
    c.push_back(makeChannel("tip_y_m", "Cutting edge y", "m", 1, ChannelRole::Other, ""));
    return c;
}

std::unique_ptr<MachineEvaluator> WheelLoader::prepare(const Plan& plan) const {
    return std::make_unique<WheelLoaderEvaluator>(params, plan);
}

// --- drawing -------------------------------------------------------------------------------

PoseDrawing WheelLoader::poseDrawing(std::span<const double> q, double payload_kg) const {
    // The geometry of the mechanics (machines.md §2), origin at the lift-arm pin A; frames,
    // cab, wheels and the tilt linkage are drawn in proportion to the lift arm length.
    const WheelLoaderParams& p = params;
    auto at = [&](int d, double fallback) {
        return q.size() > static_cast<std::size_t>(d) ? q[static_cast<std::size_t>(d)] : fallback;
    };
    const double th1 = at(Lift, 0.0);
    const double psi = at(Bucket, 0.0);
    const Vec2 A{0, 0};
    const Vec2 E = p.L_arm * u(th1);
    const Vec2 T = E + p.L_bucket * u(psi);
    const double g = p.lift_cylinder.gamma0_deg * kDeg + p.lift_cylinder.s * th1;
    const Vec2 Bl = p.lift_cylinder.b * u(th1);
    const Vec2 Cl = p.lift_cylinder.a * u(th1 - g);

    const double s = std::max(0.5, p.L_arm) / 3.1; // drawing scale (1 for the preset)
    const double ground = -p.pin_height;
    const double r = 0.8 * s;           // tyre radius
    const double frontAxle = -0.15 * s; // below and slightly behind A
    const double rearAxle = frontAxle - 3.35 * s;

    PoseDrawing d;
    d.tip = {T.x, T.y};
    d.has_top = false;
    auto add = [&](ShapeKind k, const char* actuator, std::vector<Vec2> pts, double size = 0,
                   const char* label = "") {
        std::vector<Point2> out;
        for (const Vec2& v : pts)
            out.push_back({v.x, v.y});
        d.side.push_back({k, actuator, std::move(out), size, label});
    };
    add(ShapeKind::Ground, "", {{rearAxle - 1.8 * s, ground}, {T.x + 1.5 * s, ground}});
    const double axleY = ground + r;
    // Rear frame (engine, counterweight) and front frame, joined at the articulation.
    add(ShapeKind::Body, "drive",
        {{rearAxle - 1.5 * s, axleY - 0.3 * s},
         {frontAxle - 1.4 * s, axleY - 0.3 * s},
         {frontAxle - 1.4 * s, axleY + 0.9 * s},
         {rearAxle - 1.4 * s, axleY + 0.9 * s}});
    add(ShapeKind::Body, "drive",
        {{frontAxle - 1.4 * s, axleY - 0.2 * s},
         {0.45 * s, axleY - 0.2 * s},
         {0.45 * s, 0.25 * s},
         {-0.5 * s, 0.35 * s},
         {frontAxle - 1.4 * s, axleY + 0.9 * s}});
    // Cab.
    add(ShapeKind::Body, "",
        {{frontAxle - 2.3 * s, axleY + 0.9 * s},
         {frontAxle - 1.2 * s, axleY + 0.9 * s},
         {frontAxle - 1.3 * s, axleY + 2.4 * s},
         {frontAxle - 2.3 * s, axleY + 2.4 * s}});
    add(ShapeKind::Wheel, "drive", {{frontAxle, axleY}}, r);
    add(ShapeKind::Wheel, "drive", {{rearAxle, axleY}}, r);
    // Lift arm, bucket (floor E–T, back wall up from the hinge), payload.
    add(ShapeKind::Link, "lift", {A, E}, 0.12 * s);
    const Vec2 top = E + 0.85 * p.L_bucket * n(psi);
    const Vec2 lip = top + 0.35 * p.L_bucket * u(psi);
    if (payload_kg > 0) {
        const double f = std::clamp(payload_kg / std::max(1.0, p.maxPayload()), 0.1, 1.0);
        add(ShapeKind::Payload, "",
            {E + 0.05 * (T - E), T, E + 0.05 * (T - E) + 0.95 * f * (top - E) + 0.3 * f * (T - E)});
    }
    add(ShapeKind::Body, "tilt", {E, T, lip, top});
    // Cylinders: lift between its pins (S3); the tilt cylinder from the front frame to a lever
    // on the arm, a link from there to the top of the bucket (the linkage ρ_t stands in for).
    add(ShapeKind::Cylinder, "lift", {Cl, Bl}, 0.08 * s);
    const Vec2 frameTilt{0.1 * s, 0.75 * s};
    const Vec2 lever = 0.55 * E + 0.45 * s * n(th1);
    add(ShapeKind::Cylinder, "tilt", {frameTilt, lever}, 0.09 * s);
    add(ShapeKind::Link, "tilt", {lever, top}, 0.05 * s);
    add(ShapeKind::Pin, "", {A}, 0, "A");
    add(ShapeKind::Pin, "", {E}, 0, "E");
    add(ShapeKind::Pin, "", {T}, 0, "T");
    return d;
}

} // namespace lpg
