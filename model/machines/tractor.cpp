// Agricultural tractor (machines.md §3): parameters, DOFs, tasks, the D497 draft and
// tractive-efficiency data, task resolution and checks, descriptor. The mechanics and the
// drawing: tractormechanics.cpp.

#include "machines/tractor.h"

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

// --- model data ------------------------------------------------------------------------------

std::span<const DraftImplement> draftImplements() {
    // machines.md Table 3.1 (ASABE D497 as reproduced in public code). The grain drill's A is
    // the 2–4 m class here; coefficientA() picks the class from the width.
    // Texture factors F_i shared by implements of one kind (the seeding tools keep 1, 1, 1).
    constexpr std::array<double, 3> plough{1, 0.70, 0.45};
    constexpr std::array<double, 3> disk{1, 0.88, 0.78};
    constexpr std::array<double, 3> cultivator{1, 0.85, 0.65};
    static const DraftImplement table[] = {
        {"moldboard_plough", "Moldboard plough", 652, 0, 5.1, DraftUnit::WidthDepth, plough},
        {"subsoiler", "Subsoiler", 226, 0, 1.8, DraftUnit::ToolDepth, plough},
        {"tandem_disk_primary", "Tandem disk harrow, primary tillage", 309, 16, 0, DraftUnit::Width,
         disk},
        {"tandem_disk_secondary", "Tandem disk harrow, secondary tillage", 216, 11.2, 0,
         DraftUnit::Width, disk},
        {"field_cultivator_primary", "Field cultivator, primary tillage", 46, 2.8, 0,
         DraftUnit::ToolDepth, cultivator},
        {"field_cultivator_secondary", "Field cultivator, secondary tillage", 32, 1.9, 0,
         DraftUnit::ToolDepth, cultivator},
        {"grain_drill", "Grain drill", 300, 0, 0, DraftUnit::Row},
        {"row_planter_mounted", "Row planter, mounted", 500, 0, 0, DraftUnit::Row},
        {"row_planter_drawn", "Row planter, drawn", 900, 0, 0, DraftUnit::Row},
    };
    return table;
}

namespace {

//! The row of a model-data table with that key, or nullptr.
template <class Row>
const Row* findByKey(std::span<const Row> table, std::string_view key) {
    for (const Row& r : table)
        if (r.key == key)
            return &r;
    return nullptr;
}

//! The keys of a model-data table (the choices of a task parameter).
template <class Row>
std::vector<std::string_view> keysOf(std::span<const Row> table) {
    std::vector<std::string_view> k;
    for (const Row& r : table)
        k.push_back(r.key);
    return k;
}

} // namespace

const DraftImplement* findDraftImplement(std::string_view key) {
    return findByKey(draftImplements(), key);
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
    return findByKey(ptoImplements(), key);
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
using parts::taskNumber;
using parts::taskString;

//! An implement's name for messages, translated ("Moldboard plough" → "Streichblechpflug").
std::string implementLabel(std::string_view label) {
    return translate("Implement", std::string(label).c_str());
}

std::vector<std::string_view> draftKeys() {
    return keysOf(draftImplements());
}

std::vector<std::string_view> ptoKeys() {
    return keysOf(ptoImplements());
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

} // namespace

const std::vector<ParamBinding<P>>& Tractor::bindings() {
    static const std::vector<ParamBinding<P>> table = [] {
        std::vector<ParamBinding<P>> t = {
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
        };
        parts::append(t, parts::driveBindings<P, &P::drive>());
        t.insert(t.end(), {
                              LPG_NUMBER(P, f_road,
                                         parts::rollingResistanceSpec(
                                             "f_road", "Rolling resistance, road", "f_road",
                                             "Drive tasks with surface \"road\" (S5).")),
                              LPG_NUMBER(P, f_field,
                                         parts::rollingResistanceSpec(
                                             "f_field", "Rolling resistance, field", "f_field",
                                             "Drive tasks with surface \"field\" (headland; S5).")),
                              LPG_NUMBER(P, adhesion, parts::adhesionSpec()),
                          });
        parts::append(t, parts::hitchBindings<P, &P::hitch>());
        t.insert(
            t.end(),
            {
                implementTypeBinding(),
                LPG_NUMBER(P, implement.width,
                           spec::number("implement.width", "Implement", "Working width", "W", "m",
                                        0, 100, true, ScaleLaw::Mass,
                                        "Working width of the mounted implement; scales with the "
                                        "operating mass (machines.md S7).")),
                LPG_NUMBER(P, implement.tools,
                           integerSpec("implement.tools", "Implement", "Bottoms / tools / rows",
                                       "N", 1, 500, "Number of plough bottoms, tools or rows.")),
                LPG_NUMBER(P, implement.depth_cm,
                           spec::number("implement.depth_cm", "Implement", "Working depth", "T",
                                        "cm", 0, 200, false, ScaleLaw::None,
                                        "Tillage depth (implements with a depth term).")),
                LPG_NUMBER(
                    P, implement.mass,
                    spec::mass("implement.mass", "Implement", "Implement mass", "m_impl",
                               "Mass of the mounted implement; carried by the hitch when the plan "
                               "sets no load.")),
            });
        parts::append(t, parts::ptoBindings<P, &P::pto>());
        parts::append(t, parts::hydraulicLimitBindings<P, &P::hydraulics>());
        return t;
    }();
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
        const auto number = parts::numberParam;
        const auto text = parts::textParam;
        const TaskParamSpec grade = parts::gradeParam();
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
              parts::rollingResistanceParam(
                  "Rolling-resistance coefficient f; overrides surface.")},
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
            parts::waitTask(),
        };
    }();
    return kinds;
}

void Tractor::validateExtra(Messages& out) const {
    parts::checkBore(*this, out, "hitch", params.hitch);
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
    const parts::Surface roads[] = {{"road", params.f_road}, {"field", params.f_field}};
    s.drive = parts::resolveDrive(task, params.f_road, "surface", roads);
    const std::string_view name = kind->name;
    if (name == "drive") {
        s.kind = TaskSetting::Drive;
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

std::vector<std::pair<const char*, std::string_view>> Tractor::messageTerms() const {
    std::vector<std::pair<const char*, std::string_view>> terms;
    for (const DraftImplement& d : draftImplements())
        terms.emplace_back("Implement", d.label);
    for (const PtoImplement& p : ptoImplements())
        terms.emplace_back("Implement", p.label);
    return terms;
}

void Tractor::validateTask(const Task& task, int index, Messages& out) const {
    (void)resolveTask(task, index, &out);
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
