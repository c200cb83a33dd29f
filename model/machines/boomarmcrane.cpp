#include "boomarmcrane.h"

#include "core/messages.h"
#include "core/text.h"
#include "machines/parts/taskparams.h"

#include <cmath>

namespace lpg {

namespace {

using P = BoomArmParams;

std::span<const parts::Keyword<ArmLayout>> armLayouts() {
    static constexpr parts::Keyword<ArmLayout> k[] = {{"direct", ArmLayout::Direct},
                                                      {"lever", ArmLayout::Lever}};
    return k;
}

std::span<const parts::Keyword<Undercarriage>> undercarriages() {
    static constexpr parts::Keyword<Undercarriage> k[] = {{"wheels", Undercarriage::Wheels},
                                                          {"tracks", Undercarriage::Tracks}};
    return k;
}

ParamBinding<P> layoutBinding() {
    return parts::choiceBinding<P, [](P& p) -> ArmLayout& { return p.arm_cylinder.layout; },
                                armLayouts>(spec::choice(
        "arm_cylinder.layout", "Cylinders", "Arm cylinder layout", {},
        "direct: arm pin beyond the boom tip (angle B'DC' = θ2, material handler); lever: arm pin "
        "on a lever behind the boom tip (angle 180° − θ2, forwarder)."));
}

ParamBinding<P> undercarriageBinding() {
    return parts::choiceBinding<P, [](P& p) -> Undercarriage& { return p.undercarriage; },
                                undercarriages>(spec::choice(
        "undercarriage", "Drive", "Undercarriage", {},
        "Wheels or tracks (drawing and reports; the rotating-mass factor δ is its own parameter, "
        "usually 1.05 for wheels and 1.10 for tracks)."));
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

} // namespace

const std::vector<ParamBinding<P>>& BoomArmCrane::bindings() {
    static const std::vector<ParamBinding<P>> table = [] {
        std::vector<ParamBinding<P>> t = {
            LPG_NUMBER(
                P, operating_mass,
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
            LPG_NUMBER(
                P, m_grapple,
                spec::mass("m_grapple", "Masses", "Grapple mass", "m_grapple",
                           "Tool at the arm tip E, a point mass together with the payload.")),
            LPG_NUMBER(P, boom_cylinder.l_AB,
                       spec::length("boom_cylinder.l_AB", "Cylinders", "Boom pin distance A–B",
                                    "l_AB",
                                    "Distance from the boom foot A to the cylinder's boom pin B.")),
            LPG_NUMBER(P, boom_cylinder.x_c,
                       spec::coordinate("boom_cylinder.x_c", "Cylinders", "Base pin C, x", "x_c",
                                        "Horizontal position of the boom cylinder's base pin C "
                                        "relative to A (paper Eq. 10).")),
            LPG_NUMBER(P, boom_cylinder.y_c,
                       spec::coordinate("boom_cylinder.y_c", "Cylinders", "Base pin C, y", "y_c",
                                        "Vertical position of C relative to A, negative below A "
                                        "(paper Eq. 11).")),
        };
        parts::append(t, parts::boreBindings<P, &P::boom_cylinder>(
                             {"boom_cylinder", "Boom", "Cylinders", "D_cyl,boom", "D_rod,boom"}));
        t.push_back(layoutBinding());
        t.push_back(LPG_NUMBER(
            P, arm_cylinder.l_BD,
            spec::length("arm_cylinder.l_BD", "Cylinders", "Arm cylinder base pin B'–D", "l_BD",
                         "Distance of the arm cylinder's base pin on the boom from "
                         "the boom tip D.")));
        t.push_back(LPG_NUMBER(
            P, arm_cylinder.l_DC,
            spec::length("arm_cylinder.l_DC", "Cylinders", "Arm cylinder arm pin D–C'", "l_DC",
                         "Distance of the arm cylinder's pin on the arm from D.")));
        parts::append(t, parts::boreBindings<P, &P::arm_cylinder>(
                             {"arm_cylinder", "Arm", "Cylinders", "D_cyl,arm", "D_rod,arm"}));
        t.push_back(boxesBinding());
        parts::append(t, parts::slewingRingBindings<P, &P::slewing>());
        t.push_back(LPG_NUMBER(
            P, swing_motor.D_eff_m3_per_rad,
            spec::number(
                "swing_motor.D_eff_m3_per_rad", "Swing", "Swing motor displacement", "D_eff",
                "m³/rad", 0, 1, false, ScaleLaw::Inertia,
                "Displacement per radian of the upper carriage (motor and gear): the flow the "
                "swing takes from the hydraulic supply (powertrain.md §1.1).")));
        parts::append(t, parts::hydraulicLimitBindings<P, &P::hydraulics>());
        t.push_back(undercarriageBinding());
        parts::append(t, parts::driveBindings<P, &P::drive>());
        t.push_back(LPG_NUMBER(P, f,
                               parts::rollingResistanceSpec(
                                   "f", "Rolling resistance", "f",
                                   "Default rolling-resistance coefficient when a drive task gives "
                                   "no surface.")));
        return t;
    }();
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
        const TaskParamSpec grade = parts::gradeParam();
        const TaskParamSpec surface = parts::groundSurfaceParam();
        const TaskParamSpec rolling =
            parts::rollingResistanceParam("Rolling-resistance coefficient f; overrides surface.");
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
            parts::driveTask(Travel, {grade, surface, rolling}),
            parts::waitTask(),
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
    parts::checkBore(*this, out, "boom_cylinder", params.boom_cylinder);
    parts::checkBore(*this, out, "arm_cylinder", params.arm_cylinder);
    const double cx = params.boom_cylinder.x_c;
    const double cy = params.boom_cylinder.y_c;
    if (std::isfinite(cx) && std::isfinite(cy) && cx * cx + cy * cy <= 0)
        out.add(
            {Severity::Error,
             substitute(translate("Machine", "machine %1: the boom cylinder's base pin C "
                                             "(x_c, y_c) must not coincide with the boom foot A"),
                        {id.empty() ? name : id}),
             -1, "machine.boom_cylinder.x_c", std::nullopt, "machine.geometry"});
    parts::checkSlewingRing(*this, out, params.slewing);
}

std::vector<ActuatorPort> BoomArmCrane::actuatorPorts() const {
    const auto d = dofs();
    return {
        parts::cylinderPort("boom", "Boom", d[Boom].id, params.boom_cylinder,
                            params.hydraulics.p_back()),
        parts::cylinderPort("arm", "Arm", d[Arm].id, params.arm_cylinder,
                            params.hydraulics.p_back()),
        parts::swingPort(d[Swing], params.swing_motor.D_eff_m3_per_rad, params.hydraulics.p_back()),
        parts::drivePort(d[Travel])};
}

} // namespace lpg
