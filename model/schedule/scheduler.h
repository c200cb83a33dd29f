#pragma once

// The scheduler (model.md §1, §3): effective start and end of every task copy in every cycle,
// the motion profile of each task, per-DOF timelines, the payload timeline, and the plan-check
// messages about them (adjustments, jumps, overlaps).

#include "core/messages.h"
#include "motion/motionprofile.h"
#include "plan/plan.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace lpg {

//! The effective motion of one task (the same for all its copies and cycles).
struct ScheduledTask {
    int dof = -1;             //!< DOF it moves, -1 = wait
    bool relative = false;    //!< starts from the joint's current value (drive without values)
    MotionResult motion;      //!< effective profile and the adjustments applied
    double duration_s = 0;    //!< effective duration of one copy [s]
    double first_start_s = 0; //!< start of the first copy in cycle 0 [s]
    double last_end_s = 0;    //!< end of the last copy in cycle 0 [s]
};

//! One copy of one task in one cycle.
struct TaskInstance {
    int task = 0;       //!< 0-based index into plan.tasks
    int copy = 0;       //!< 0-based copy (task_repeats)
    int cycle = 0;      //!< 0-based cycle (cycle_repeats)
    double start_s = 0; //!< [s]
    double end_s = 0;   //!< [s]
};

//! A motion segment on one DOF's timeline.
struct Segment {
    double start_s = 0;   //!< [s]
    double end_s = 0;     //!< [s]
    double value_ini = 0; //!< value at the start [plan unit]
    int task = 0;         //!< task index
    int instance = 0;     //!< index into Schedule::instances
    const MotionProfile* profile = nullptr;
    double valueFin() const { return value_ini + profile->distance; }
};

//! Piecewise motion of one DOF over the whole plan: follows its segments, holds in between.
struct DofTimeline {
    int dof = 0;
    double initial = 0;            //!< value before the first segment [plan unit]
    double to_si = 1;              //!< plan unit × to_si = SI unit
    std::vector<Segment> segments; //!< sorted by start, non-overlapping

    //! Value, rate and acceleration at time t [plan units] (slow path, for checks and tests).
    void evaluate(double t, double& q, double& qd, double& qdd) const;
    double valueAt(double t) const;

    //! Fills SI values for grid samples k0 … k0+n−1 (t_k = k·dt); if `task` is given, the
    //! index of the task governing each sample (-1 while the joint holds); if `last` is given,
    //! the task governing the sample or, while the joint holds, the task that moved it last
    //! (-1 before its first task).
    void sample(std::size_t k0, std::size_t n, double dt, double* q, double* qd, double* qdd,
                std::int32_t* task = nullptr, std::int32_t* last = nullptr) const;
};

//! Payload as a step function of time.
struct PayloadTimeline {
    struct Step {
        double time_s;  //!< [s]
        double mass_kg; //!< payload from time_s on [kg]
        int task;
    };
    std::vector<Step> steps; //!< sorted by time
    double valueAt(double t) const;
    void sample(std::size_t k0, std::size_t n, double dt, double* out) const;
};

//! Which tasks are active at each sample, run-length encoded (model.md §8 "active_tasks").
struct ActiveTasks {
    struct Run {
        std::size_t first_sample; //!< the run starts here and lasts until the next run
        std::uint32_t set;        //!< index into sets
    };
    std::vector<Run> runs;
    std::vector<std::string> sets; //!< "1+2", "" when idle
    //! Index into sets at sample k.
    std::uint32_t setAt(std::size_t k) const;
};

//! Tolerance for "the same instant" [s].
inline constexpr double kTimeEps = 1e-9;

struct Schedule {
    std::vector<ScheduledTask> tasks;    //!< per plan task
    std::vector<TaskInstance> instances; //!< every copy of every task in every cycle, in plan order
    std::vector<DofTimeline> timelines;  //!< per machine DOF
    PayloadTimeline payload;
    double cycle_time_s = 0; //!< T_cycle [s]
    int cycles = 1;          //!< cycle_repeats used
    double end_time_s = 0;   //!< cycles × T_cycle [s]
    double dt = 0.01;        //!< sample interval [s]
    std::size_t samples = 0; //!< ⌈T_end/Δt⌉ + 1
    Messages messages;       //!< adjustments, warnings, errors

    bool ok() const { return !messages.hasErrors(); }
    //! Builds the active-task runs for the sampling grid.
    ActiveTasks activeTasks() const;
};

//! The most task instances (copies × cycles) a plan may expand to.
inline constexpr std::size_t kMaxInstances = 5'000'000;
//! The most samples a plan may have (a year at 0.01 s is 3.2e9: far beyond any shift).
inline constexpr double kMaxSamples = 1e9;

struct ScheduleOptions {
    std::optional<double> sample_interval_s; //!< overrides the plan's Δt (lpg-cli --dt)
    std::optional<int> cycle_repeats;        //!< overrides the plan's cycle_repeats (--repeat)
};

//! Step 1 of schedulePlan(): the effective motion of every task of a validated plan (its DOF,
//! profile and copy duration; start times left at 0).
std::vector<ScheduledTask> scheduleTaskMotions(const Plan& plan);

//! Schedules a validated plan (validatePlan() without errors). Never throws.
Schedule schedulePlan(const Plan& plan, const ScheduleOptions& options = {});

//! Start of the first copy of every task in cycle 0 [s] (model.md §1): "append" when every
//! earlier task has ended (the latest end so far), "simultan" with the previous task's first
//! copy (0 for the first task), a number at that time. `copyDuration[i]` is the duration of one
//! copy of task i [s] (the scheduler passes the effective ones).
std::vector<double> taskStartTimes(const Plan& plan, std::span<const double> copyDuration);

//! The value of every DOF of the plan's machine before its first motion [plan unit] (model.md
//! §3): its initial_pose entry; else value_ini of the task that moves it first in time (the
//! earliest start, on a tie the earlier in the list); else — no task moves it, or that task
//! has no value_ini (a drive without end values) — the machine's default pose. `taskDof[i]` is
//! the DOF task i moves (-1 for none), `taskStart[i]` its start (taskStartTimes()). The
//! scheduler's timelines start here, and so does a task the GUI inserts before any other.
std::vector<double> initialDofValues(const Plan& plan, std::span<const int> taskDof,
                                     std::span<const double> taskStart);

//! Number of grid samples for an end time: ⌈T_end/Δt⌉ + 1.
std::size_t sampleCount(double endTime, double dt);

} // namespace lpg
