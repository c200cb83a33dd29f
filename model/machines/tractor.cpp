// Agricultural tractor (machines.md §3): parameters, DOFs, tasks, the D497 draft and
// tractive-efficiency data, task resolution and checks, mechanics, pose drawing, descriptor.

#include "machines/tractor.h"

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

// --- model data ------------------------------------------------------------------------------

std::span<const DraftImplement> draftImplements() {
    // machines.md Table 3.1 (ASABE D497 as reproduced in public code). The grain drill's A is
    // the 2–4 m class here; coefficientA() picks the class from the width.
    static const DraftImplement table[] = {
        {"moldboard_plough",
         "Moldboard plough",
         652,
         0,
         5.1,
         DraftUnit::WidthDepth,
         {1, 0.70, 0.45}},
        {"subsoiler", "Subsoiler", 226, 0, 1.8, DraftUnit::ToolDepth, {1, 0.70, 0.45}},
        {"tandem_disk_primary",
         "Tandem disk harrow, primary tillage",
         309,
         16,
         0,
         DraftUnit::Width,
         {1, 0.88, 0.78}},
        {"tandem_disk_secondary",
         "Tandem disk harrow, secondary tillage",
         216,
         11.2,
         0,
         DraftUnit::Width,
         {1, 0.88, 0.78}},
        {"field_cultivator_primary",
         "Field cultivator, primary tillage",
         46,
         2.8,
         0,
         DraftUnit::ToolDepth,
         {1, 0.85, 0.65}},
        {"field_cultivator_secondary",
         "Field cultivator, secondary tillage",
         32,
         1.9,
         0,
         DraftUnit::ToolDepth,
         {1, 0.85, 0.65}},
        {"grain_drill", "Grain drill", 300, 0, 0, DraftUnit::Row, {1, 1, 1}},
        {"row_planter_mounted", "Row planter, mounted", 500, 0, 0, DraftUnit::Row, {1, 1, 1}},
        {"row_planter_drawn", "Row planter, drawn", 900, 0, 0, DraftUnit::Row, {1, 1, 1}},
    };
    return table;
}

const DraftImplement* findDraftImplement(std::string_view key) {
    for (const DraftImplement& d : draftImplements())
        if (d.key == key)
            return &d;
    return nullptr;
}

double tractiveEfficiency(DriveType drive, TractionSurface surface) {
    // machines.md §3: firm / tilled / soft.
    static constexpr double te[3][3] = {
        {0.72, 0.67, 0.55}, // 2WD
        {0.77, 0.73, 0.65}, // MFWD
        {0.78, 0.75, 0.70}, // 4WD
    };
    return te[static_cast<int>(drive)][static_cast<int>(surface)];
}

std::span<const PtoImplement> ptoImplements() {
    static const PtoImplement table[] = {
        {"disk_mower", "Disk mower", 0, 5.0, 0},
        {"small_square_baler", "Small square baler", 2, 0, 1.0},
        {"large_round_baler", "Large round baler", 4, 0, 1.1},
        {"large_square_baler", "Large square baler", 4, 0, 1.3},
    };
    return table;
}

const PtoImplement* findPtoImplement(std::string_view key) {
    for (const PtoImplement& p : ptoImplements())
        if (p.key == key)
            return &p;
    return nullptr;
}

double Tractor::coefficientA(const DraftImplement& imp, double width_m) {
    if (imp.key != "grain_drill")
        return imp.A;
    // Grain drill: 400 / 300 / 200 N per row below 2 m, 2–4 m (both ends included), above 4 m.
    if (width_m < 2)
        return 400;
    return width_m <= 4 ? 300 : 200;
}

namespace {

using P = TractorParams;
constexpr double kG = 9.81;     // [m/s²]
constexpr double kRhoAir = 1.2; // [kg/m³]

//! An implement's name for messages, translated ("Moldboard plough" → "Streichblechpflug").
std::string implementLabel(std::string_view label) {
    return translate("Implement", std::string(label).c_str());
}

std::vector<std::string_view> draftKeys() {
    std::vector<std::string_view> k;
    for (const DraftImplement& d : draftImplements())
        k.push_back(d.key);
    return k;
}

std::vector<std::string_view> ptoKeys() {
    std::vector<std::string_view> k;
    for (const PtoImplement& p : ptoImplements())
        k.push_back(p.key);
    return k;
}

std::string_view driveTypeName(DriveType d) {
    switch (d) {
    case DriveType::TwoWD:
        return "2WD";
    case DriveType::MFWD:
        return "MFWD";
    case DriveType::FourWD:
        return "4WD";
    }
    return "MFWD";
}

std::optional<DriveType> parseDriveType(std::string_view s) {
    if (s == "2WD")
        return DriveType::TwoWD;
    if (s == "MFWD")
        return DriveType::MFWD;
    if (s == "4WD")
        return DriveType::FourWD;
    return std::nullopt;
}

ParamBinding<P> driveTypeBinding() {
    ParamBinding<P> b;
    b.spec = spec::choice("drive_type", "Drive", "Drive type", {"2WD", "MFWD", "4WD"},
                          "Driven axles: 2WD, MFWD (mechanical front-wheel drive) or 4WD; with the "
                          "surface it sets the tractive efficiency TE of field work.");
    b.getChoice = [](const P& p) -> std::string {
        return std::string(driveTypeName(p.drive_type));
    };
    b.setChoice = [](P& p, std::string_view v) {
        p.drive_type = parseDriveType(v).value_or(DriveType::MFWD);
    };
    return b;
}

ParamBinding<P> implementTypeBinding() {
    ParamBinding<P> b;
    b.spec = spec::choice("implement.type", "Implement", "Mounted implement", draftKeys(),
                          "The tractor's own implement (machines.md Table 3.1 key); plough and "
                          "till tasks use it, with its width, tools and depth, unless they name "
                          "another.");
    b.getChoice = [](const P& p) -> std::string { return p.implement.type; };
    b.setChoice = [](P& p, std::string_view v) { p.implement.type = std::string(v); };
    return b;
}

ParamSpec integerSpec(std::string_view key, std::string_view group, std::string_view label,
                      std::string_view symbol, double min, double max, std::string_view help) {
    ParamSpec s =
        spec::number(key, group, label, symbol, "", min, max, false, ScaleLaw::None, help);
    s.integer = true;
    return s;
}

ParamSpec accelSpec(std::string_view key, std::string_view label, std::string_view unit) {
    return spec::number(key, "Limits", label, "a_max", unit, 0, 1e5, false, ScaleLaw::None,
                        "Acceleration limit of the DOF for the motion profile (0 = no limit).");
}

} // namespace

const std::vector<ParamBinding<P>>& Tractor::bindings() {
    static const std::vector<ParamBinding<P>> table = {
        LPG_NUMBER(P, operating_mass,
                   spec::mass("operating_mass", "Masses", "Operating mass (ballasted)", "m",
                              "Tractor with ballast; traction uses it plus the mounted "
                              "implement (the payload).")),
        LPG_NUMBER(P, P_rated_kW,
                   spec::number("P_rated_kW", "Drive", "Rated engine power", "P_rated", "kW", 0,
                                1e5, true, ScaleLaw::Mass,
                                "The plan check warns where the demand of drive, hitch and PTO "
                                "together exceeds it.")),
        driveTypeBinding(),
        LPG_NUMBER(P, eta_drive,
                   spec::number("eta_drive", "Drive", "Transmission efficiency", "η_d", "", 0, 1,
                                true, ScaleLaw::None,
                                "From the axle power to the transmission input (the drive's "
                                "demand).")),
        LPG_NUMBER(P, delta,
                   spec::number("delta", "Drive", "Rotating-mass factor", "δ", "", 1, 3, false,
                                ScaleLaw::None,
                                "Wheels and driveline that spin up with the tractor.")),
        LPG_NUMBER(P, f_road,
                   spec::number("f_road", "Drive", "Rolling resistance, road", "f_road", "", 0, 1,
                                false, ScaleLaw::None, "Drive tasks with surface \"road\" (S5).")),
        LPG_NUMBER(P, f_field,
                   spec::number("f_field", "Drive", "Rolling resistance, field", "f_field", "", 0,
                                1, false, ScaleLaw::None,
                                "Drive tasks with surface \"field\" (headland; S5).")),
        LPG_NUMBER(P, c_dA,
                   spec::number("c_dA", "Drive", "Drag area", "c_d·A", "m²", 0, 1000, false,
                                ScaleLaw::Area, "Aerodynamic drag of road and headland drives.")),
        LPG_NUMBER(
            P, adhesion,
            spec::number("adhesion", "Limits", "Adhesion coefficient", "μ_adh", "", 0, 2, true,
                         ScaleLaw::None,
                         "The plan check warns where the traction force exceeds μ_adh·m·g.")),
        LPG_NUMBER(P, hitch.i_h,
                   spec::number("hitch.i_h", "Hitch", "Hitch ratio", "i_h", "", 0, 100, true,
                                ScaleLaw::None,
                                "Lift-cylinder force per unit of the implement's weight; the rod "
                                "moves at ż/i_h.")),
        LPG_NUMBER(P, hitch.n,
                   spec::count("hitch.n", "Hitch", "Lift cylinders",
                               "Number of hitch lift cylinders acting in parallel.")),
        LPG_NUMBER(P, hitch.bore_mm,
                   spec::diameter("hitch.bore_mm", "Hitch", "Lift cylinder bore", "D",
                                  "Piston diameter of one lift cylinder.")),
        LPG_NUMBER(P, hitch.rod_mm,
                   spec::number("hitch.rod_mm", "Hitch", "Lift cylinder rod", "d", "mm", 0, 2000,
                                false, ScaleLaw::Bore,
                                "Rod diameter (< bore); 0 = single-acting plunger.")),
        implementTypeBinding(),
        LPG_NUMBER(P, implement.width,
                   spec::number("implement.width", "Implement", "Working width", "W", "m", 0, 100,
                                true, ScaleLaw::Mass,
                                "Working width of the mounted implement; scales with the "
                                "operating mass (machines.md S7).")),
        LPG_NUMBER(P, implement.tools,
                   integerSpec("implement.tools", "Implement", "Bottoms / tools / rows", "N", 1,
                               500, "Number of plough bottoms, tools or rows.")),
        LPG_NUMBER(P, implement.depth_cm,
                   spec::number("implement.depth_cm", "Implement", "Working depth", "T", "cm", 0,
                                200, false, ScaleLaw::None,
                                "Tillage depth (implements with a depth term).")),
        LPG_NUMBER(P, implement.mass,
                   spec::mass("implement.mass", "Implement", "Implement mass", "m_impl",
                              "Mass of the mounted implement; carried by the hitch when the plan "
                              "sets no load.")),
        LPG_NUMBER(P, pto.n_rated_rpm,
                   spec::number("pto.n_rated_rpm", "PTO", "Rated PTO speed", "n_n", "rpm", 0, 1e4,
                                true, ScaleLaw::None, "ω_n = π·n_n/30; P_ss applies at it.")),
        LPG_NUMBER(P, pto.J,
                   spec::number("pto.J", "PTO", "PTO driveline inertia", "J", "kg m²", 0, 1e5,
                                false, ScaleLaw::None,
                                "Inertia at the PTO shaft when a pto task gives no J.")),
        LPG_NUMBER(P, p_back_bar,
                   spec::number("p_back_bar", "Limits", "Back pressure while lowering", "p_back",
                                "bar", 0, 1000, false, ScaleLaw::None,
                                "Pressure held in the filling chamber while the hitch lowers "
                                "(model.md §4.3).")),
        LPG_NUMBER(P, p_max_bar,
                   spec::number("p_max_bar", "Limits", "Maximum pressure", "p_max", "bar", 0, 2000,
                                false, ScaleLaw::None,
                                "Relief pressure; the plan check warns above it (0 = no check).")),
        LPG_NUMBER(P, a_max.travel, accelSpec("a_max.travel", "Travel acceleration limit", "m/s²")),
        LPG_NUMBER(P, a_max.hitch, accelSpec("a_max.hitch", "Hitch acceleration limit", "m/s²")),
        LPG_NUMBER(P, a_max.pto, accelSpec("a_max.pto", "PTO acceleration limit", "rpm/s²")),
        LPG_NUMBER(P, default_pose.travel,
                   spec::number("default_pose.travel", "Default pose", "Travel", "x", "m", -1e6,
                                1e6, false, ScaleLaw::None,
                                "Position when neither initial_pose nor a task sets it.")),
        LPG_NUMBER(P, default_pose.hitch,
                   spec::number("default_pose.hitch", "Default pose", "Hitch height", "z", "m", -10,
                                10, false, ScaleLaw::Length,
                                "Height of the lower-link ends when nothing sets it.")),
        LPG_NUMBER(P, default_pose.pto,
                   spec::number("default_pose.pto", "Default pose", "PTO speed", "n", "rpm", -1e4,
                                1e4, false, ScaleLaw::None, "PTO speed when nothing sets it.")),
    };
    return table;
}

std::span<const DofInfo> Tractor::dofs() const {
    static const DofInfo d[] = {
        {"travel", "Travel", "x", DofKind::Length, "travel_position_m", "travel_speed_m_s",
         "travel_accel_m_s2"},
        {"hitch", "Hitch", "z", DofKind::Length, "hitch_position_m", "hitch_speed_m_s",
         "hitch_accel_m_s2"},
        {"pto", "PTO", "n", DofKind::Speed, "pto_speed_rpm", "pto_accel_rpm_s", "pto_jerk_rpm_s2"},
    };
    return d;
}

std::span<const TaskKind> Tractor::taskKinds() const {
    static const std::vector<TaskKind> kinds = [] {
        auto number = [](std::string_view key, std::string_view unit, double min, double max,
                         bool minOpen, std::string_view help) {
            return TaskParamSpec{key, TaskParamType::Number, unit, min, max, minOpen, {}, help};
        };
        auto text = [](std::string_view key, std::vector<std::string_view> choices,
                       std::string_view help) {
            return TaskParamSpec{key,   TaskParamType::String, "",  0, 0,
                                 false, std::move(choices),    help};
        };
        const TaskParamSpec grade = gradeParam();
        const std::vector<TaskParamSpec> field = {
            text("implement", draftKeys(),
                 "Table 3.1 implement (default: the tractor's mounted implement)."),
            number("width", "m", 0, 100, true, "Working width W."),
            number("tools", "", 0, 1000, true, "Number of tools (subsoiler, cultivator)."),
            number("rows", "", 0, 1000, true, "Number of rows (drill, planter)."),
            number("depth_cm", "cm", 0, 200, true, "Working depth T."),
            text("texture", {"fine", "medium", "coarse"}, "Soil texture; sets F_i."),
            text("surface", {"firm", "tilled", "soft"},
                 "Traction surface; with the drive type it "
                 "sets the tractive efficiency TE."),
            text("drive_type", {"2WD", "MFWD", "4WD"}, "Overrides the tractor's drive type."),
            grade,
        };
        return std::vector<TaskKind>{
            {"drive",
             {},
             Travel,
             0,
             true,
             {text("surface", {"road", "field"},
                   "road (f_road, default) or field (f_field): road and headland travel (S5)."),
              grade,
              rollingResistanceParam("Rolling-resistance coefficient f; overrides surface.")},
             "Drive",
             "Travel without implement draft (road or headland)."},
            {"plough",
             {},
             Travel,
             0,
             true,
             field,
             "Plough",
             "Travel with the implement's D497 draft through the soil."},
            {"till",
             {},
             Travel,
             0,
             true,
             field,
             "Till",
             "Travel with a tillage, seeding or planting implement's D497 draft."},
            {"hitch_raise",
             {},
             Hitch,
             +1,
             false,
             {},
             "Hitch raise",
             "Raise the three-point hitch (z increases); load = implement mass."},
            {"hitch_lower",
             {},
             Hitch,
             -1,
             false,
             {},
             "Hitch lower",
             "Lower the three-point hitch (z decreases); load = implement mass."},
            {"pto",
             {},
             Pto,
             0,
             false,
             {text("implement", ptoKeys(), "PTO implement (P_ss = a + b·w + c·Q)."),
              number("width", "m", 0, 100, true, "Working width w (mower)."),
              number("throughput_t_h", "t/h", 0, 1e4, false, "Crop throughput Q (balers)."),
              number("P_set_kW", "kW", 0, 1e4, false,
                     "Steady-state PTO power at the rated speed; replaces the implement's."),
              number("J", "kg m²", 0, 1e5, false,
                     "Driveline inertia at the PTO shaft (default: the tractor's pto.J).")},
             "PTO",
             "Run the PTO from value_ini to value_fin [rpm] with an implement; it stays coupled "
             "after the task."},
            {"wait", {}, -1, 0, false, {}, "Wait", "Hold every DOF for the duration."},
        };
    }();
    return kinds;
}

void Tractor::validateExtra(Messages& out) const {
    const double rod = params.hitch.rod_mm;
    const double bore = params.hitch.bore_mm;
    if (std::isfinite(rod) && std::isfinite(bore) && rod >= bore)
        out.add({Severity::Error,
                 substitute(translate("Machine", "machine %1: \"%2\" must be smaller than the "
                                                 "bore (%3 mm), got %4 mm"),
                            {name.empty() ? id : name, "hitch.rod_mm", formatNumber(bore),
                             formatNumber(rod)}),
                 -1, "machine.hitch.rod_mm", std::nullopt, "machine.rod"});
}

// --- task resolution and checks -----------------------------------------------------------

Tractor::TaskSetting Tractor::resolveTask(const Task& task, int index, Messages* out) const {
    TaskSetting s;
    const TaskKind* kind = findTaskKind(task.name);
    if (!kind)
        return s;
    auto problem = [&](Severity sev, std::string_view field, const std::string& text) {
        if (out)
            out->add({sev, taskLabel(index, task.name) + ": " + text, index, std::string(field),
                      std::nullopt, sev == Severity::Error ? "task.missing" : "task.ignored"});
    };
    if (const auto g = taskNumber(task, "grade_percent")) {
        const double a = std::atan(*g / 100);
        s.sin_a = std::sin(a);
        s.cos_a = std::cos(a);
    }
    const std::string_view name = kind->name;
    if (name == "drive") {
        s.kind = TaskSetting::Drive;
        s.f = taskString(task, "surface").value_or("road") == "field" ? params.f_field
                                                                      : params.f_road;
        if (const auto f = taskNumber(task, "rolling_resistance"))
            s.f = *f;
        return s;
    }
    if (name == "plough" || name == "till") {
        s.kind = TaskSetting::Draft;
        const std::string key = taskString(task, "implement").value_or(params.implement.type);
        const DraftImplement* imp = findDraftImplement(key);
        if (!imp) {
            problem(Severity::Error, "implement",
                    substitute(translate("Check", "unknown implement \"%1\""), {key}));
            s.kind = TaskSetting::None;
            return s;
        }
        const bool own = key == params.implement.type;
        std::optional<double> width = taskNumber(task, "width");
        std::optional<double> depth = taskNumber(task, "depth_cm");
        std::optional<double> count = taskNumber(task, "tools");
        const std::optional<double> rows = taskNumber(task, "rows");
        if (count && rows)
            problem(Severity::Error, "rows",
                    translate("Check", "give \"tools\" or \"rows\", not both"));
        if (!count)
            count = rows;
        if (own) {
            width = width ? width : std::optional<double>(params.implement.width);
            depth = depth ? depth : std::optional<double>(params.implement.depth_cm);
            count = count ? count : std::optional<double>(params.implement.tools);
        }
        const bool perWidth = imp->unit == DraftUnit::WidthDepth || imp->unit == DraftUnit::Width;
        const bool perDepth =
            imp->unit == DraftUnit::WidthDepth || imp->unit == DraftUnit::ToolDepth;
        const bool needsWidth = perWidth || imp->key == "grain_drill";
        double units = 1;
        if (needsWidth && !width) {
            problem(Severity::Error, "width",
                    substitute(translate("Check", "the %1 needs its working width \"width\" [m]%2"),
                               {implementLabel(imp->label),
                                perWidth ? std::string()
                                         : translate("Check", " (it sets the size class)")}));
            s.kind = TaskSetting::None;
        }
        if (perWidth) {
            units = width.value_or(0);
        } else if (!count) {
            problem(Severity::Error, "tools",
                    substitute(translate("Check", "the %1's draft is per %2: give \"%3\""),
                               {implementLabel(imp->label),
                                imp->unit == DraftUnit::Row ? translate("Check", "row")
                                                            : translate("Check", "tool"),
                                imp->unit == DraftUnit::Row ? "rows" : "tools"}));
            s.kind = TaskSetting::None;
        } else {
            units = *count;
        }
        double T = 1;
        if (perDepth) {
            if (!depth || !(*depth > 0)) {
                problem(Severity::Error, "depth_cm",
                        substitute(translate("Check", "the %1 needs its working depth "
                                                      "\"depth_cm\" [cm]"),
                                   {implementLabel(imp->label)}));
                s.kind = TaskSetting::None;
            } else {
                T = *depth;
            }
        } else if (taskNumber(task, "depth_cm")) {
            problem(Severity::Info, "depth_cm",
                    substitute(translate("Check", "the %1's draft has no depth term; "
                                                  "\"depth_cm\" is ignored"),
                               {implementLabel(imp->label)}));
        }
        const std::optional<std::string> texture = taskString(task, "texture");
        const std::optional<std::string> surface = taskString(task, "surface");
        if (!texture) {
            problem(Severity::Error, "texture",
                    translate("Check", "give the soil \"texture\" (fine, medium or coarse)"));
            s.kind = TaskSetting::None;
        }
        if (!surface) {
            problem(Severity::Error, "surface",
                    translate("Check", "give the traction \"surface\" (firm, tilled or soft)"));
            s.kind = TaskSetting::None;
        }
        const int ti = texture == "fine" ? 0 : (texture == "coarse" ? 2 : 1);
        const TractionSurface ts =
            surface == "tilled"
                ? TractionSurface::Tilled
                : (surface == "soft" ? TractionSurface::Soft : TractionSurface::Firm);
        const DriveType dt =
            parseDriveType(taskString(task, "drive_type").value_or("")).value_or(params.drive_type);
        s.A = coefficientA(*imp, width.value_or(0));
        s.B = imp->B;
        s.C = imp->C;
        s.draft_scale = imp->F[static_cast<std::size_t>(ti)] * units * T;
        s.TE = tractiveEfficiency(dt, ts);
        return s;
    }
    if (name == "pto") {
        s.kind = TaskSetting::Pto;
        s.J = taskNumber(task, "J").value_or(params.pto.J);
        if (const auto p = taskNumber(task, "P_set_kW")) {
            s.P_ss_W = *p * 1e3;
            return s;
        }
        const std::optional<std::string> key = taskString(task, "implement");
        const PtoImplement* imp = key ? findPtoImplement(*key) : nullptr;
        if (!imp) {
            problem(Severity::Error, "implement",
                    translate("Check", "give the PTO \"implement\" or its power \"P_set_kW\""));
            s.kind = TaskSetting::None;
            return s;
        }
        const std::optional<double> w = taskNumber(task, "width");
        const std::optional<double> q = taskNumber(task, "throughput_t_h");
        if (imp->b_kW_m > 0 && !w) {
            problem(Severity::Error, "width",
                    substitute(translate("Check", "the %1 needs its working width \"width\" [m]"),
                               {implementLabel(imp->label)}));
            s.kind = TaskSetting::None;
        }
        if (imp->c_kWh_t > 0 && !q) {
            problem(Severity::Error, "throughput_t_h",
                    substitute(
                        translate("Check", "the %1 needs its throughput \"throughput_t_h\" [t/h]"),
                        {implementLabel(imp->label)}));
            s.kind = TaskSetting::None;
        }
        s.P_ss_W = (imp->a_kW + imp->b_kW_m * w.value_or(0) + imp->c_kWh_t * q.value_or(0)) * 1e3;
        return s;
    }
    return s;
}

void Tractor::validateTask(const Task& task, int index, Messages& out) const {
    (void)resolveTask(task, index, &out);
}

// --- mechanics ----------------------------------------------------------------------------

namespace {

enum Channel : std::size_t {
    HitchSpeed,
    HitchForce,
    HitchPressure,
    HitchPower,
    HitchDemand,
    HitchRecoverable,
    PtoTorque,
    PtoPower,
    PtoDemand,
    PtoRecoverable,
    DraftForce,
    DriveForce,
    DrawbarPower,
    AxlePower,
    DriveDemand,
    DriveRecoverable,
    ChannelCount
};

class TractorEvaluator final : public MachineEvaluator {
public:
    TractorEvaluator(const Tractor& machine, const Plan& plan)
        : p_(machine.params)
        , hitch_(p_.hitch.n, p_.hitch.bore_mm, p_.hitch.rod_mm) {
        settings_.reserve(plan.tasks.size());
        for (std::size_t i = 0; i < plan.tasks.size(); ++i)
            settings_.push_back(machine.resolveTask(plan.tasks[i], static_cast<int>(i), nullptr));
        implementDefault_ = std::none_of(plan.tasks.begin(), plan.tasks.end(),
                                         [](const Task& t) { return t.load_kg.has_value(); });
        omegaN_ = p_.pto.n_rated_rpm * std::numbers::pi / 30;
    }

    void evaluate(const SampleBlock& b) const override;

private:
    const Tractor::TaskSetting* setting(std::int32_t task) const {
        return task >= 0 && static_cast<std::size_t>(task) < settings_.size()
                   ? &settings_[static_cast<std::size_t>(task)]
                   : nullptr;
    }

    TractorParams p_;
    HydraulicCylinder hitch_;
    std::vector<Tractor::TaskSetting> settings_;
    bool implementDefault_ = false; //!< the plan sets no load: the mounted implement is carried
    double omegaN_ = 0;             //!< rated PTO speed [rad/s]
};

void TractorEvaluator::evaluate(const SampleBlock& b) const {
    using D = Tractor::Dof;
    const std::size_t n = b.size;
    double* payload = b.payload;
    if (implementDefault_)
        std::fill(payload, payload + n, p_.implement.mass);
    const double* xd = b.qd[D::Travel];
    const double* xdd = b.qdd[D::Travel];
    const double* zd = b.qd[D::Hitch];
    const double* w = b.q[D::Pto];
    const double* wd = b.qd[D::Pto];
    const std::int32_t* xTask = b.dof_task.empty() ? nullptr : b.dof_task[D::Travel];
    const std::int32_t* ptoTask = b.dof_last_task.empty() ? nullptr : b.dof_last_task[D::Pto];
    double* const* out = b.out.data();
    const double pBack = p_.p_back_bar * 1e5;
    const double drag = 0.5 * kRhoAir * p_.c_dA;
    const double eta = p_.eta_drive;
    for (std::size_t i = 0; i < n; ++i) {
        const double mImpl = payload[i];
        const double m = p_.operating_mass + mImpl;

        // Three-point hitch: generalised force m_impl·g, cylinder F = m_impl·g·i_h, v = ż/i_h.
        {
            const double F = mImpl * kG * p_.hitch.i_h;
            const double v = zd[i] / p_.hitch.i_h;
            const double P = mImpl * kG * zd[i];
            out[HitchSpeed][i] = v;
            out[HitchForce][i] = F;
            out[HitchPressure][i] = hitch_.pressure(F);
            out[HitchPower][i] = P;
            out[HitchDemand][i] = hitch_.demand(P, v, pBack);
            out[HitchRecoverable][i] = P < 0 ? -P : 0.0;
        }

        // PTO: T = (P_ss/ω_n)·(ω/ω_n)² + J·ω̇ with the implement of the last pto task.
        {
            const Tractor::TaskSetting* s = setting(ptoTask ? ptoTask[i] : -1);
            double T = 0;
            if (s && s->kind == Tractor::TaskSetting::Pto && omegaN_ > 0) {
                const double r = w[i] / omegaN_;
                T = s->P_ss_W / omegaN_ * r * r + s->J * wd[i];
            }
            const double P = T * w[i];
            out[PtoTorque][i] = T;
            out[PtoPower][i] = P;
            out[PtoDemand][i] = P > 0 ? P : 0.0;
            out[PtoRecoverable][i] = P < 0 ? -P : 0.0;
        }

        // Travel: field work with D497 draft and TE, or road/headland drive (S5).
        {
            const Tractor::TaskSetting* s = setting(xTask ? xTask[i] : -1);
            const double v = xd[i];
            double draftF = 0, F = 0, Pdb = 0, Paxle = 0, demand = 0, recoverable = 0;
            if (s && s->kind == Tractor::TaskSetting::Draft) {
                draftF = signum(v) * s->draft(3.6 * std::fabs(v));
                F = draftF + p_.delta * m * xdd[i] + m * kG * s->sin_a;
                Pdb = F * v;
                if (Pdb >= 0) {
                    Paxle = Pdb / s->TE;
                    demand = Paxle / eta;
                } else {
                    Paxle = Pdb;
                    recoverable = -Pdb;
                }
            } else if (s && s->kind == Tractor::TaskSetting::Drive) {
                F = p_.delta * m * xdd[i] + m * kG * s->sin_a +
                    signum(v) * (s->f * m * kG * s->cos_a + drag * v * v);
                Pdb = F * v;
                Paxle = Pdb;
                demand = Pdb >= 0 ? Pdb / eta : 0.0;
                recoverable = Pdb < 0 ? -Pdb * eta : 0.0;
            }
            out[DraftForce][i] = draftF;
            out[DriveForce][i] = F;
            out[DrawbarPower][i] = Pdb;
            out[AxlePower][i] = Paxle;
            out[DriveDemand][i] = demand;
            out[DriveRecoverable][i] = recoverable;
        }
    }

    // Plan checks: adhesion limit and rated power.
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
    const double rated = p_.P_rated_kW * 1e3;
    auto engine = [&](std::size_t i) {
        return out[DriveDemand][i] + out[HitchDemand][i] + out[PtoDemand][i];
    };
    recordFirst(
        b, Severity::Warning, "check.rated_power", "drive",
        [&](std::size_t i) { return engine(i) > rated * (1 + 1e-12); },
        [&](std::size_t i) { return engine(i); },
        [&](std::size_t i) {
            return substitute(
                translate("Check", "the tractor needs %1 kW (drive %2, PTO %3, hitch %4 kW) at "
                                   "%5 km/h, above its rated power of %6 kW"),
                {formatRounded(engine(i) * 1e-3, 4), formatRounded(out[DriveDemand][i] * 1e-3, 4),
                 formatRounded(out[PtoDemand][i] * 1e-3, 4),
                 formatRounded(out[HitchDemand][i] * 1e-3, 4),
                 formatRounded(3.6 * std::fabs(xd[i]), 3), formatRounded(p_.P_rated_kW, 4)});
        });
}

} // namespace

std::vector<ChannelSpec> Tractor::channels() const {
    std::vector<ChannelSpec> c;
    c.reserve(ChannelCount);
    appendCylinderChannels(c, "hitch", "Hitch", false, params.p_max_bar * 1e5);
    c.push_back(
        makeChannel("pto_torque_kNm", "PTO torque", "kNm", 1e-3, ChannelRole::Torque, "pto"));
    c.push_back(makeChannel("pto_power_kW", "PTO power", "kW", 1e-3, ChannelRole::Power, "pto"));
    c.push_back(makeChannel("pto_demand_kW", "PTO demand", "kW", 1e-3, ChannelRole::Demand, "pto"));
    c.push_back(makeChannel("pto_recoverable_kW", "PTO recoverable", "kW", 1e-3,
                            ChannelRole::Recoverable, "pto"));
    c.push_back(
        makeChannel("draft_force_kN", "Implement draft", "kN", 1e-3, ChannelRole::Other, "drive"));
    c.push_back(
        makeChannel("drive_force_kN", "Traction force", "kN", 1e-3, ChannelRole::Force, "drive"));
    c.push_back(
        makeChannel("drawbar_power_kW", "Drawbar power", "kW", 1e-3, ChannelRole::Power, "drive"));
    c.push_back(
        makeChannel("drive_axle_power_kW", "Axle power", "kW", 1e-3, ChannelRole::Other, "drive"));
    c.push_back(
        makeChannel("drive_demand_kW", "Drive demand", "kW", 1e-3, ChannelRole::Demand, "drive"));
    c.push_back(makeChannel("drive_recoverable_kW", "Drive recoverable", "kW", 1e-3,
                            ChannelRole::Recoverable, "drive"));
    return c;
}

std::unique_ptr<MachineEvaluator> Tractor::prepare(const Plan& plan) const {
    return std::make_unique<TractorEvaluator>(*this, plan);
}

// --- pose drawing -------------------------------------------------------------------------

PoseDrawing Tractor::poseDrawing(std::span<const double> q, double payload_kg) const {
    (void)payload_kg; // the mounted implement is drawn whatever its mass
    const double z = q.size() > Hitch ? q[Hitch] : params.default_pose.hitch;
    // Proportions of a 120 kW tractor (drawing only), scaled with the mass like lengths.
    const double s = std::cbrt(std::max(1.0, params.operating_mass) / 8500.0);
    const double rRear = 0.90 * s;  // rear wheel radius
    const double rFront = 0.62 * s; // front wheel radius
    const double wheelbase = 2.75 * s;
    const double hitchX = -1.15 * s; // lower-link ends behind the rear axle
    PoseDrawing d;
    d.has_top = false;
    auto add = [&](ShapeKind k, std::string actuator, std::vector<Point2> pts, double size = 0,
                   std::string label = {}) {
        d.side.push_back({k, std::move(actuator), std::move(pts), size, std::move(label)});
    };
    // Origin on the ground below the rear axle; x forward, y up.
    add(ShapeKind::Ground, "", {{-5.0 * s, 0}, {wheelbase + 1.8 * s, 0}});
    // Body: rear housing and cab over the rear axle, bonnet to the front.
    add(ShapeKind::Body, "",
        {{-0.45 * s, 0.55 * s},
         {wheelbase + 0.95 * s, 0.70 * s},
         {wheelbase + 0.95 * s, 1.55 * s},
         {0.55 * s, 1.65 * s},
         {0.45 * s, 2.95 * s},
         {-0.55 * s, 2.95 * s},
         {-0.65 * s, 1.60 * s},
         {-0.45 * s, 1.20 * s}});
    add(ShapeKind::Wheel, "drive", {{0, rRear}}, rRear);
    add(ShapeKind::Wheel, "drive", {{wheelbase, rFront}}, rFront);
    // Three-point hitch: lower links to z, top link above, lift arm with the lift cylinder.
    const Point2 lowerPivot{-0.30 * s, 0.55 * s};
    const Point2 hitchPt{hitchX, z};
    const Point2 topPivot{-0.55 * s, 1.30 * s};
    const double mastH = 0.65 * s; // implement mast height above the lower hitch point
    const Point2 topPt{hitchX - 0.05 * s, z + mastH};
    add(ShapeKind::Link, "hitch", {lowerPivot, hitchPt}, 0.06 * s);
    add(ShapeKind::Link, "hitch", {topPivot, topPt}, 0.05 * s);
    // Lift arm: rotates with the lower link; the lift rod hangs from its tip to mid-link.
    const Point2 armPivot{-0.40 * s, 1.45 * s};
    const double linkAngle = std::atan2(hitchPt.y - lowerPivot.y, hitchPt.x - lowerPivot.x);
    const Point2 mid{(lowerPivot.x + hitchPt.x) / 2, (lowerPivot.y + hitchPt.y) / 2};
    const double armLen = 0.55 * s;
    const double armAngle = linkAngle + 0.35;
    const Point2 armTip{armPivot.x + armLen * std::cos(armAngle),
                        armPivot.y + armLen * std::sin(armAngle)};
    add(ShapeKind::Link, "hitch", {armPivot, armTip}, 0.05 * s);
    add(ShapeKind::Link, "hitch", {armTip, mid}, 0.03 * s);
    add(ShapeKind::Cylinder, "hitch",
        {{0.05 * s, 0.95 * s},
         {armPivot.x + 0.25 * s * std::cos(armAngle), armPivot.y + 0.25 * s * std::sin(armAngle)}},
        0.05 * s);
    // The implement: headstock at the hitch, frame backwards, working tools below.
    const DraftImplement* imp = findDraftImplement(params.implement.type);
    const double length = std::clamp(params.implement.width * 1.4, 1.2 * s, 6.0 * s);
    const double frameY = z + 0.35 * s;
    add(ShapeKind::Body, "hitch",
        {{hitchX - 0.1 * s, z - 0.05 * s},
         {hitchX + 0.05 * s, z - 0.05 * s},
         {topPt.x + 0.05 * s, topPt.y + 0.05 * s},
         {topPt.x - 0.1 * s, topPt.y + 0.05 * s}});
    add(ShapeKind::Link, "hitch", {{hitchX - 0.1 * s, frameY}, {hitchX - length, frameY - 0.2 * s}},
        0.08 * s);
    const int tools = std::clamp(static_cast<int>(std::lround(params.implement.tools)), 1, 12);
    const double toolDepth =
        imp && (imp->unit == DraftUnit::WidthDepth || imp->unit == DraftUnit::ToolDepth)
            ? params.implement.depth_cm * 0.01
            : 0.05 * s;
    for (int k = 0; k < tools; ++k) {
        const double fx = tools == 1 ? 0.5 : static_cast<double>(k) / (tools - 1);
        const double x = hitchX - 0.35 * s - fx * (length - 0.5 * s);
        const double y = frameY - 0.2 * s * (x - hitchX) / (-length);
        // Tools reach the working depth when the hitch is down (z at its working height).
        const double tip = z - 0.20 * s - toolDepth;
        add(ShapeKind::Link, "hitch", {{x, y}, {x - 0.25 * s, tip}}, 0.04 * s);
    }
    // PTO shaft from the rear housing to the implement's input (when it has one: drawn always).
    add(ShapeKind::Axis, "pto", {{-0.50 * s, 0.75 * s}, {hitchX - 0.3 * s, frameY + 0.05 * s}});
    add(ShapeKind::Pin, "", {lowerPivot});
    add(ShapeKind::Pin, "", {hitchPt}, 0, "z");
    add(ShapeKind::Pin, "", {topPt});
    d.tip = hitchPt;
    return d;
}

// --- descriptor ---------------------------------------------------------------------------

const MachineType& tractorType() {
    static const MachineType type{
        "tractor",
        "Tractor",
        Category::Agriculture,
        {},
        "tractor_120kw",
        []() -> std::unique_ptr<Machine> { return std::make_unique<Tractor>(tractorType()); }};
    return type;
}

} // namespace lpg
