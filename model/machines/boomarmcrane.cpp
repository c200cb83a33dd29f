#include "boomarmcrane.h"

#include "core/messages.h"
#include "core/numberformat.h"
#include "core/text.h"
#include "machines/actuators.h"

#include <cmath>

namespace lpg {

namespace {

using P = BoomArmParams;

ParamBinding<P> layoutBinding() {
    ParamBinding<P> b;
    b.spec =
        spec::choice("arm_cylinder.layout", "Cylinders", "Arm cylinder layout", {"direct", "lever"},
                     "direct: arm pin beyond the boom tip (angle B'DC' = θ2, material handler); "
                     "lever: arm pin on a lever behind the boom tip (angle 180° − θ2, forwarder).");
    b.getChoice = [](const P& p) -> std::string {
        return p.arm_cylinder.layout == ArmLayout::Direct ? "direct" : "lever";
    };
    b.setChoice = [](P& p, std::string_view v) {
        p.arm_cylinder.layout = v == "lever" ? ArmLayout::Lever : ArmLayout::Direct;
    };
    return b;
}

ParamBinding<P> undercarriageBinding() {
    ParamBinding<P> b;
    b.spec =
        spec::choice("undercarriage", "Drive", "Undercarriage", {"wheels", "tracks"},
                     "Wheels or tracks (drawing and reports; the rotating-mass factor δ is its own "
                     "parameter, usually 1.05 for wheels and 1.10 for tracks).");
    b.getChoice = [](const P& p) -> std::string {
        return p.undercarriage == Undercarriage::Wheels ? "wheels" : "tracks";
    };
    b.setChoice = [](P& p, std::string_view v) {
        p.undercarriage = v == "tracks" ? Undercarriage::Tracks : Undercarriage::Wheels;
    };
    return b;
}

ParamBinding<P> boxesBinding() {
    ParamBinding<P> b;
    b.spec = spec::boxes("boxes", "Upper carriage", "Upper-carriage blocks",
                         "Rigid blocks that slew with the boom (frame, cab, counterweight): mass, "
                         "length along the boom, width, and signed centre offset d from the slew "
                         "axis (negative = behind). Inertia m·((l² + w²)/12 + d²).");
    b.boxes = [](P& p) -> std::vector<Box>& { return p.boxes; };
    return b;
}

ParamSpec accelSpec(std::string_view key, std::string_view label, std::string_view unit) {
    return spec::number(key, "Limits", label, "a_max", unit, 0, 1e4, false, ScaleLaw::None,
                        "Acceleration limit of the joint for the motion profile (0 = no limit).");
}

ParamSpec poseSpec(std::string_view key, std::string_view label, std::string_view unit,
                   std::string_view symbol) {
    return spec::number(key, "Default pose", label, symbol, unit, -360, 360, false,
                        unit == "m" ? ScaleLaw::Length : ScaleLaw::None,
                        "Value of the joint when neither initial_pose nor a task sets it.");
}

} // namespace

const std::vector<ParamBinding<P>>& BoomArmCrane::bindings() {
    static const std::vector<ParamBinding<P>> table = {
        LPG_NUMBER(P, operating_mass,
                   spec::mass("operating_mass", "Masses", "Operating mass", "m",
                              "Mass of the whole machine; the reference for scaling and for the "
                              "drive.")),
        LPG_NUMBER(
            P, L_boom,
            spec::length("L_boom", "Geometry", "Boom length", "L_b",
                         "Boom chord from the foot pin A to the boom tip D (paper L_boom).")),
        LPG_NUMBER(P, L_arm,
                   spec::length("L_arm", "Geometry", "Arm length", "L_a",
                                "Arm from the boom tip D to the tool point E (paper L_arm).")),
        LPG_NUMBER(P, r_A,
                   spec::number("r_A", "Geometry", "Slew axis to boom foot", "r_A", "m", 0, 100,
                                false, ScaleLaw::Length,
                                "Horizontal distance from the slew axis forward to A.")),
        LPG_NUMBER(P, m_boom,
                   spec::mass("m_boom", "Masses", "Boom mass", "m_b",
                              "Uniform bar, centre of mass at mid-length (paper m_boom).")),
        LPG_NUMBER(P, m_arm,
                   spec::mass("m_arm", "Masses", "Arm mass", "m_a",
                              "Uniform bar, centre of mass at mid-length (paper m_arm).")),
        LPG_NUMBER(P, m_grapple,
                   spec::mass("m_grapple", "Masses", "Grapple mass", "m_grapple",
                              "Tool at the arm tip E, a point mass together with the payload.")),
        LPG_NUMBER(P, boom_cylinder.l_AB,
                   spec::length("boom_cylinder.l_AB", "Cylinders", "Boom pin distance A–B", "l_AB",
                                "Distance from the boom foot A to the cylinder's boom pin B.")),
        LPG_NUMBER(P, boom_cylinder.x_c,
                   spec::coordinate("boom_cylinder.x_c", "Cylinders", "Base pin C, x", "x_c",
                                    "Horizontal position of the boom cylinder's base pin C "
                                    "relative to A (paper Eq. 10).")),
        LPG_NUMBER(P, boom_cylinder.y_c,
                   spec::coordinate("boom_cylinder.y_c", "Cylinders", "Base pin C, y", "y_c",
                                    "Vertical position of C relative to A, negative below A "
                                    "(paper Eq. 11).")),
        LPG_NUMBER(P, boom_cylinder.n,
                   spec::count("boom_cylinder.n", "Cylinders", "Boom cylinders",
                               "Number of boom cylinders acting in parallel.")),
        LPG_NUMBER(P, boom_cylinder.bore_mm,
                   spec::diameter("boom_cylinder.bore_mm", "Cylinders", "Boom cylinder bore",
                                  "D_cyl,boom", "Piston diameter of one boom cylinder.")),
        LPG_NUMBER(P, boom_cylinder.rod_mm,
                   spec::diameter("boom_cylinder.rod_mm", "Cylinders", "Boom cylinder rod",
                                  "D_rod,boom", "Rod diameter of one boom cylinder (< bore).")),
        layoutBinding(),
        LPG_NUMBER(P, arm_cylinder.l_BD,
                   spec::length("arm_cylinder.l_BD", "Cylinders", "Arm cylinder base pin B'–D",
                                "l_BD",
                                "Distance of the arm cylinder's base pin on the boom from "
                                "the boom tip D.")),
        LPG_NUMBER(P, arm_cylinder.l_DC,
                   spec::length("arm_cylinder.l_DC", "Cylinders", "Arm cylinder arm pin D–C'",
                                "l_DC", "Distance of the arm cylinder's pin on the arm from D.")),
        LPG_NUMBER(P, arm_cylinder.n,
                   spec::count("arm_cylinder.n", "Cylinders", "Arm cylinders",
                               "Number of arm cylinders acting in parallel.")),
        LPG_NUMBER(P, arm_cylinder.bore_mm,
                   spec::diameter("arm_cylinder.bore_mm", "Cylinders", "Arm cylinder bore",
                                  "D_cyl,arm", "Piston diameter of one arm cylinder.")),
        LPG_NUMBER(P, arm_cylinder.rod_mm,
                   spec::diameter("arm_cylinder.rod_mm", "Cylinders", "Arm cylinder rod",
                                  "D_rod,arm", "Rod diameter of one arm cylinder (< bore).")),
        boxesBinding(),
        LPG_NUMBER(P, mu,
                   spec::number("mu", "Swing", "Slewing-ring friction", "μ", "", 0, 1, false,
                                ScaleLaw::None,
                                "Friction coefficient of the slewing ring (0 disables bearing "
                                "friction; paper ref. 24).")),
        LPG_NUMBER(P, D_L,
                   spec::number("D_L", "Swing", "Slewing-ring diameter", "D_L", "m", 0, 100, false,
                                ScaleLaw::Length,
                                "Raceway diameter of the slewing ring (needed when μ > 0).")),
        LPG_NUMBER(P, p_back_bar,
                   spec::number("p_back_bar", "Limits", "Back pressure while lowering", "p_back",
                                "bar", 0, 1000, false, ScaleLaw::None,
                                "Pressure the pump holds in the filling chamber while a load "
                                "lowers itself (paper: 2.5 bar).")),
        LPG_NUMBER(P, p_max_bar,
                   spec::number("p_max_bar", "Limits", "Maximum pressure", "p_max", "bar", 0, 2000,
                                true, ScaleLaw::None,
                                "Relief pressure; the plan check warns above it.")),
        LPG_NUMBER(P, a_max.boom, accelSpec("a_max.boom", "Boom acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.arm, accelSpec("a_max.arm", "Arm acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.swing, accelSpec("a_max.swing", "Swing acceleration limit", "deg/s²")),
        LPG_NUMBER(P, a_max.travel, accelSpec("a_max.travel", "Travel acceleration limit", "m/s²")),
        undercarriageBinding(),
        LPG_NUMBER(P, delta,
                   spec::number("delta", "Drive", "Rotating-mass factor", "δ", "", 1, 3, false,
                                ScaleLaw::None,
                                "Accounts for wheels, gears and tracks that spin up with the "
                                "machine (1.05 wheels, 1.10 tracks).")),
        LPG_NUMBER(P, eta_drive,
                   spec::number("eta_drive", "Drive", "Driveline efficiency", "η_drive", "", 0, 1,
                                true, ScaleLaw::None,
                                "From the traction power to the drive's demand.")),
        LPG_NUMBER(P, c_dA,
                   spec::number("c_dA", "Drive", "Drag area", "c_d·A", "m²", 0, 1000, false,
                                ScaleLaw::Area,
                                "Aerodynamic drag coefficient times frontal area.")),
        LPG_NUMBER(P, f,
                   spec::number("f", "Drive", "Rolling resistance", "f", "", 0, 1, false,
                                ScaleLaw::None,
                                "Default rolling-resistance coefficient when a drive task gives "
                                "no surface.")),
        LPG_NUMBER(P, default_pose.boom, poseSpec("default_pose.boom", "Boom", "deg", "θ1")),
        LPG_NUMBER(P, default_pose.arm, poseSpec("default_pose.arm", "Arm", "deg", "θ2")),
        LPG_NUMBER(P, default_pose.swing, poseSpec("default_pose.swing", "Swing", "deg", "ψ")),
        LPG_NUMBER(P, default_pose.travel, poseSpec("default_pose.travel", "Travel", "m", "x")),
    };
    return table;
}

std::span<const DofInfo> BoomArmCrane::dofs() const {
    static const DofInfo d[] = {
        {"boom", "Boom", "θ1", DofKind::Angle, "boom_angle_deg", "boom_rate_deg_s",
         "boom_accel_deg_s2"},
        {"arm", "Arm", "θ2", DofKind::Angle, "arm_angle_deg", "arm_rate_deg_s", "arm_accel_deg_s2"},
        {"swing", "Swing", "ψ", DofKind::Angle, "swing_angle_deg", "swing_rate_deg_s",
         "swing_accel_deg_s2"},
        {"travel", "Travel", "x", DofKind::Length, "travel_position_m", "travel_speed_m_s",
         "travel_accel_m_s2"},
    };
    return d;
}

std::span<const TaskKind> BoomArmCrane::taskKinds() const {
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
        return std::vector<TaskKind>{
            {"boom_lift", {}, Boom, +1, false, {}, "Boom lift", "Raise the boom (θ1 increases)."},
            {"boom_lower", {}, Boom, -1, false, {}, "Boom lower", "Lower the boom (θ1 decreases)."},
            {"arm_lift",
             {"arm_lift_mh"},
             Arm,
             +1,
             false,
             {},
             "Arm lift",
             "Open the arm (θ2 increases)."},
            {"arm_lower",
             {"arm_lower_mh"},
             Arm,
             -1,
             false,
             {},
             "Arm lower",
             "Close the arm (θ2 decreases)."},
            {"rotate", {}, Swing, 0, false, {}, "Rotate", "Slew the upper carriage (ψ)."},
            {"drive",
             {},
             Travel,
             0,
             true,
             {grade, surface, rolling},
             "Drive",
             "Travel along x; value_ini/value_fin may be omitted (distance v·D·(1 − r))."},
            {"wait", {}, -1, 0, false, {}, "Wait", "Hold every joint for the duration."},
        };
    }();
    return kinds;
}

std::span<const ContextKey> BoomArmCrane::contextKeys() const {
    static const ContextKey keys[] = {
        {"boom_fin_ang", Boom}, {"ang_boom", Boom}, {"arm_fin_ang", Arm}, {"ang_arm", Arm}};
    return keys;
}

void BoomArmCrane::validateExtra(Messages& out) const {
    auto rodCheck = [&](const char* key, double rod, double bore) {
        if (std::isfinite(rod) && std::isfinite(bore) && rod >= bore)
            out.add(
                {Severity::Error,
                 substitute(translate("Machine", "machine %1: \"%2\" must be smaller than the "
                                                 "bore (%3 mm), got %4 mm"),
                            {id.empty() ? name : id, key, formatNumber(bore), formatNumber(rod)}),
                 -1, std::string("machine.") + key, std::nullopt, "machine.rod"});
    };
    rodCheck("boom_cylinder.rod_mm", params.boom_cylinder.rod_mm, params.boom_cylinder.bore_mm);
    rodCheck("arm_cylinder.rod_mm", params.arm_cylinder.rod_mm, params.arm_cylinder.bore_mm);
    const double cx = params.boom_cylinder.x_c;
    const double cy = params.boom_cylinder.y_c;
    if (std::isfinite(cx) && std::isfinite(cy) && cx * cx + cy * cy <= 0)
        out.add(
            {Severity::Error,
             substitute(translate("Machine", "machine %1: the boom cylinder's base pin C "
                                             "(x_c, y_c) must not coincide with the boom foot A"),
                        {id.empty() ? name : id}),
             -1, "machine.boom_cylinder.x_c", std::nullopt, "machine.geometry"});
    if (params.mu > 0 && !(params.D_L > 0))
        out.add({Severity::Error,
                 substitute(translate("Machine", "machine %1: \"D_L\" must be > 0 when \"mu\" > 0"),
                            {id.empty() ? name : id}),
                 -1, "machine.D_L", std::nullopt, "machine.range"});
}

} // namespace lpg
