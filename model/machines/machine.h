#pragma once

// The machine interface: the one seam where machine types differ (ARCHITECTURE.md).
//
// A machine type declares its degrees of freedom, the task kinds that move them, its
// parameters (typed struct + ParamSpec table), its actuators and channels, and evaluates the
// channels from the sampled kinematics. Scheduler, CLI, CSV and GUI iterate over what the
// machine declares; none of them names a machine type.

#include "core/messages.h"
#include "machines/parameters.h"
#include "machines/pose.h"
#include "profile/channel.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lpg {

class Messages;
struct Plan;
struct Task;

//! Physical kind of a degree of freedom; fixes its plan unit and its SI unit.
enum class DofKind {
    Angle,  //!< plan: deg, deg/s, deg/s²; SI: rad
    Length, //!< plan: m, m/s, m/s²; SI: m
    Speed   //!< plan: rpm, rpm/s; SI: rad/s (a PTO shaft's speed)
};

//! Plan-unit value × factor = SI value.
double dofToSI(DofKind kind);
//! Plan unit of the value, its rate and its acceleration: "deg", "deg/s", "deg/s²".
std::string_view dofUnit(DofKind kind, int derivative = 0);
//! Unit spelled for CSV column names: "deg", "deg_s", "deg_s2", "m", "m_s", "m_s2".
std::string_view dofCsvUnit(DofKind kind, int derivative = 0);

struct DofInfo {
    std::string_view id;     //!< "boom", "arm", "swing", "travel" — CSV prefix and plan key
    std::string_view label;  //!< "Boom"
    std::string_view symbol; //!< "θ1"
    DofKind kind = DofKind::Angle;
    //! CSV column names of value, rate and acceleration (model.md §8 naming pattern).
    std::string_view value_name, rate_name, accel_name;
};

//! Type of an extra (machine-specific) task parameter.
enum class TaskParamType { Number, String, Bool };

struct TaskParamSpec {
    std::string_view key; //!< JSON key inside "params"
    TaskParamType type = TaskParamType::Number;
    std::string_view unit; //!< display unit
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool min_open = false;
    std::vector<std::string_view> choices; //!< allowed strings of a String parameter (empty = any)
    std::string_view help;
};

//! One operational function of a machine ("boom_lift", "rotate", "wait").
struct TaskKind {
    std::string_view name;                 //!< canonical task name
    std::vector<std::string_view> aliases; //!< accepted spellings ("arm_lift_mh")
    int dof = -1;                          //!< index into dofs() it moves; -1 = holds all (wait)
    int direction = 0;                     //!< +1 value should increase, -1 decrease, 0 either
    bool values_optional = false;          //!< value_ini/value_fin may be omitted (drive)
    std::vector<TaskParamSpec> params;     //!< extra keys this task accepts
    std::string_view label;                //!< "Boom lift" for the task selector
    std::string_view help;                 //!< one-sentence description
};

//! A paper context key ("boom_fin_ang") and the DOF whose tracked value it repeats.
struct ContextKey {
    std::string_view key;
    int dof = -1;
};

//! The selector categories of the paper's Fig. 2 / machines.md §5.
enum class Category { Construction, Industry, Forestry, Agriculture };
std::string_view categoryName(Category c);

class Machine;

//! A selector sub-entry of a machine type ("crawler") and the choice parameter value it sets.
struct MachineVariant {
    std::string_view name;  //!< shown in the working-task selector: "crawler"
    std::string_view param; //!< key of the Choice parameter it sets ("undercarriage"), "" = none
    std::string_view value; //!< the value it sets ("tracks")
};

//! Static description and factory of a machine type.
struct MachineType {
    std::string_view id;   //!< "material_handler" (the "type" key of machine files)
    std::string_view name; //!< "Material handler"
    Category category = Category::Construction;
    std::vector<MachineVariant> variants;           //!< selector sub-entries, e.g. crawler, wheeled
    std::string_view default_preset;                //!< preset chosen when the user picks this type
    std::unique_ptr<Machine> (*create)() = nullptr; //!< a machine with all parameters zero
    //! Words this type names differently from other machines (German: an excavator's bucket is
    //! a Löffel, a wheel loader's a Schaufel): its labels that start with one of them get a
    //! translation entry of their own, disambiguated by the type id.
    std::vector<std::string_view> own_words = {};
};

//! Something a machine noticed while evaluating a block (a vanishing moment arm, a cylinder
//! outside its stroke). compute() merges the events of all blocks into plan-check messages.
struct EvalEvent {
    Severity severity = Severity::Error;
    std::string code;      //!< stable id, e.g. "mechanics.moment_arm"
    std::string actuator;  //!< "boom", "arm" …
    double time_s = 0;     //!< first sample where it happened [s]
    double value = 0;      //!< the offending value (SI)
    std::string text;      //!< complete message without the time
    std::size_t count = 1; //!< samples affected
};

//! A block of consecutive grid samples handed to MachineEvaluator::evaluate. Every pointer
//! addresses `size` values in SI units.
struct SampleBlock {
    std::size_t first = 0;                     //!< grid index of the first sample
    std::size_t size = 0;                      //!< number of samples
    double dt = 0;                             //!< grid spacing [s]
    const double* time = nullptr;              //!< [s]
    std::vector<const double*> q;              //!< per DOF: value
    std::vector<const double*> qd;             //!< per DOF: rate
    std::vector<const double*> qdd;            //!< per DOF: acceleration
    std::vector<const std::int32_t*> dof_task; //!< per DOF: task governing the sample, -1 = holding
    double* payload = nullptr;                 //!< [kg]; a machine may change it (dig, dump)
    std::vector<double*> out;                  //!< one per channel of Machine::channels()
    std::vector<EvalEvent>* events = nullptr;  //!< block-local; record the first of each kind
    //! Per DOF: the task governing the sample or, while the DOF holds, the task that moved it
    //! last (-1 before its first task) — for settings that outlast their task (a PTO implement).
    std::vector<const std::int32_t*> dof_last_task;
};

//! A machine prepared for one plan: parameters converted to SI, per-task settings resolved.
//! Immutable, so blocks can be evaluated on several threads.
class MachineEvaluator {
public:
    virtual ~MachineEvaluator() = default;
    //! Fills block.out for every channel; a pure function of the block unless sequential().
    virtual void evaluate(const SampleBlock& block) const = 0;
    //! True if evaluate() carries state from block to block (they then run in order).
    virtual bool sequential() const { return false; }
};

//! A machine = a type plus its parameter values.
class Machine {
public:
    virtual ~Machine() = default;

    virtual const MachineType& type() const = 0;
    virtual std::unique_ptr<Machine> clone() const = 0;

    std::string id;   //!< preset id this machine came from ("material_handler_35t"), or a user id
    std::string name; //!< display name

    // --- degrees of freedom and tasks --------------------------------------------------
    virtual std::span<const DofInfo> dofs() const = 0;
    virtual std::span<const TaskKind> taskKinds() const = 0;
    virtual std::span<const ContextKey> contextKeys() const { return {}; }
    //! Task kind by canonical name or alias, or nullptr.
    const TaskKind* findTaskKind(std::string_view name) const;
    int findDof(std::string_view id) const;

    //! Pose used when neither the plan nor a task sets a DOF [plan units]: the parameter
    //! "default_pose.<dof id>" that MachineBase declares for every DOF, 0 if unset.
    double defaultPose(int dof) const { return dofValue(default_pose_, dof); }
    //! Acceleration limit of a DOF [plan units/s²], 0 = none: the parameter "a_max.<dof id>".
    double accelLimit(int dof) const { return dofValue(accel_limit_, dof); }
    //! Operating mass [kg] — the reference for scaling.
    virtual double operatingMass() const = 0;

    // --- parameters --------------------------------------------------------------------
    virtual std::span<const ParamSpec> parameterSpecs() const = 0;
    virtual double number(std::size_t param) const = 0;
    virtual void setNumber(std::size_t param, double value) = 0;
    virtual std::string choice(std::size_t param) const = 0;
    virtual void setChoice(std::size_t param, std::string_view value) = 0;
    virtual std::vector<Box> boxes(std::size_t param) const = 0;
    virtual void setBoxes(std::size_t param, std::vector<Box> value) = 0;
    //! Index of a parameter by JSON path, or -1.
    int findParameter(std::string_view key) const;

    //! Machine-specific checks of one task beyond the generic ones (parameter combinations,
    //! a load above the rated capacity …). `index` is 0-based; messages name task and field.
    virtual void validateTask(const Task& task, int index, Messages& out) const {
        (void)task, (void)index, (void)out;
    }

    //! Texts the machine's messages name beyond its parameters, tasks and channels (the
    //! implements of a tractor's tables), as (translation context, English text), so that the
    //! translation extractor lists them without knowing the machine.
    virtual std::vector<std::pair<const char*, std::string_view>> messageTerms() const {
        return {};
    }

    //! Checks every parameter against its range and the cross-parameter rules (rod < bore …).
    //! Messages name the parameter by its JSON key.
    void validate(Messages& out) const;

    // --- mechanics ---------------------------------------------------------------------
    //! The machine's channels, appended after the kinematic ones (model.md §8 order).
    virtual std::vector<ChannelSpec> channels() const = 0;
    //! The machine's actuators in one form (chamber areas, the channels with their speed,
    //! force or torque, pressure and powers), in the order of their channels; `colour` is set
    //! to that position.
    std::vector<ActuatorPort> actuators() const;
    //! The machine drawn at a state: `q` holds every DOF's value in SI units (rad, m, rad/s)
    //! in dofs() order, `payload_kg` the payload at the tool.
    virtual PoseDrawing poseDrawing(std::span<const double> q, double payload_kg) const = 0;
    //! Prepares the mechanics for a validated plan on this machine.
    virtual std::unique_ptr<MachineEvaluator> prepare(const Plan& plan) const = 0;

protected:
    //! Cross-parameter checks beyond the per-parameter ranges.
    virtual void validateExtra(Messages& out) const;
    //! The actuator ports (actuators() numbers their colours).
    virtual std::vector<ActuatorPort> actuatorPorts() const = 0;

    //! Per DOF (dofs() order): "a_max.<id>" and "default_pose.<id>" [plan units].
    std::vector<double> accel_limit_;
    std::vector<double> default_pose_;

private:
    static double dofValue(const std::vector<double>& v, int dof) {
        return dof >= 0 && static_cast<std::size_t>(dof) < v.size()
                   ? v[static_cast<std::size_t>(dof)]
                   : 0.0;
    }
};

//! Every machine type LPG knows — the one list (machinetypes.cpp).
std::span<const MachineType* const> machineTypes();
const MachineType* findMachineType(std::string_view id);

} // namespace lpg
