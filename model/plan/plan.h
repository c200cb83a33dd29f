#pragma once

// Plan types (model.md §1): a machine plus an ordered task list. Plain structs; values in the
// plan's units (deg, deg/s, m, m/s, kg, s).

#include "machines/machinejson.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace lpg {

//! How a task's start is given ("time_ini").
enum class StartMode {
    Append,       //!< "append": when all earlier tasks have ended (the latest end so far)
    Simultaneous, //!< "simultan": together with the previous task('s first copy)
    Absolute      //!< a number: seconds from the start of the cycle
};

//! The keywords of "time_ini" (model.md §1). Plan files, the plan table and the spreadsheet
//! format write the first keyword of a mode and read all of them.
struct StartKeyword {
    std::string_view keyword;
    StartMode mode;
};
inline constexpr StartKeyword kStartKeywords[] = {{"append", StartMode::Append},
                                                  {"simultan", StartMode::Simultaneous},
                                                  {"simultaneous", StartMode::Simultaneous}};

//! The keyword written for `mode` ("append", "simultan"); empty for StartMode::Absolute (a
//! number is written instead).
constexpr std::string_view startKeyword(StartMode mode) {
    for (const StartKeyword& k : kStartKeywords)
        if (k.mode == mode)
            return k.keyword;
    return {};
}

//! The start mode a keyword stands for; nullopt for anything else (e.g. a number).
constexpr std::optional<StartMode> startModeOf(std::string_view keyword) {
    for (const StartKeyword& k : kStartKeywords)
        if (k.keyword == keyword)
            return k.mode;
    return std::nullopt;
}

//! Value of a machine-specific or context parameter.
using TaskValue = std::variant<double, std::string, bool>;

struct TaskParam {
    std::string key; //!< JSON key inside "params"
    TaskValue value;
};

//! One entry of task_list.
struct Task {
    std::string name; //!< task kind as written ("boom_lift", "arm_lift_mh", "wait")
    int repeats = 1;  //!< task_repeats: copies in a row [-], ≥ 1
    StartMode start = StartMode::Append; //!< meaning of time_ini
    double time_ini_s = 0;               //!< start within the cycle for StartMode::Absolute [s]
    std::optional<double> duration_s;    //!< set duration D [s]
    std::optional<double> value_ini;     //!< start value [deg | m]
    std::optional<double> value_fin;     //!< end value [deg | m]
    std::optional<double> velocity_max;  //!< set peak speed [deg/s | m/s]
    std::optional<double> ramp;          //!< "ramp %": ramp fraction of D per ramp, (0, 0.5]
    std::optional<double> load_kg;       //!< payload from the task's start on [kg]
    std::vector<TaskParam> extra;        //!< context angles and machine-specific keys, file order

    const TaskValue* findExtra(std::string_view key) const;
};

enum class Dynamics {
    QuasiStatic, //!< joint torques from gravity alone (the paper's model, default)
    RigidBody    //!< planar two-link equations of motion (model.md §4.2)
};

//! A value of initial_pose.
struct PoseValue {
    std::string dof;  //!< DOF id ("boom")
    double value = 0; //!< [deg | m]

    bool operator==(const PoseValue&) const = default;
};

//! The plan-wide settings of a plan file (model.md §2.1), edited together (Edit → Plan
//! Settings…): everything but the machine and the task list. A Plan is its settings plus those,
//! so `plan.default_ramp` is the setting itself and `plan.settings()` all of them at once.
struct PlanSettings {
    std::string name;                //!< title shown in the GUI and reports
    double sample_interval_s = 0.01; //!< Δt of the output grid [s], 1e-4 … 1
    double default_ramp = 0.25;      //!< ramp fraction used for unreachable tasks [-]
    int cycle_repeats = 1;           //!< how many times the whole task list runs [-]
    Dynamics dynamics = Dynamics::QuasiStatic;
    std::vector<PoseValue> initial_pose; //!< joint values at t = 0 [deg | m]

    bool operator==(const PlanSettings&) const = default;
};

struct Plan : PlanSettings {
    MachineRef machine;      //!< the machine the plan runs on
    std::vector<Task> tasks; //!< task_list
    //! "powertrain" and "compare" as written (powertrain.md §6.1): null when absent; resolved
    //! over the machine type's defaults when the plan is computed (pt::planVariants).
    json::Value powertrain;
    json::Value compare;
    //! "variability" as written (variability.md §1): null when absent; used by ensembles only.
    json::Value variability;

    PlanSettings& settings() { return *this; }
    const PlanSettings& settings() const { return *this; }
    const PoseValue* findInitialPose(std::string_view dof) const;
};

//! Key of the "ramp %" parameter (it has a space and a percent sign, as in the paper).
inline constexpr std::string_view kRampKey = "ramp %";

//! The common params keys, in the order the writer uses.
inline constexpr std::string_view kCommonParamKeys[] = {
    "time_ini", "duration", "value_ini", "value_fin", "velocity_max", "ramp %", "load"};

} // namespace lpg
