#pragma once

// What a machine notices while it evaluates a block, as plan-check events (EvalEvent): the
// first sample where a condition holds, with the count of such samples.

#include "machines/machine.h"

#include <cmath>
#include <cstddef>
#include <string_view>

namespace lpg::parts {

//! Records one event for the samples of a block where `hit(i)` is true: the first such
//! sample's time and value(i), the count of such samples. Does nothing without hits.
template <class Hit, class Value, class Text>
void recordFirst(const SampleBlock& b, Severity severity, const char* code, const char* actuator,
                 Hit hit, Value value, Text text) {
    if (!b.events)
        return;
    std::size_t count = 0;
    std::size_t first = 0;
    for (std::size_t i = 0; i < b.size; ++i)
        if (hit(i)) {
            if (count == 0)
                first = i;
            ++count;
        }
    if (count == 0)
        return;
    EvalEvent e;
    e.severity = severity;
    e.code = code;
    e.actuator = actuator;
    e.time_s = b.time[first];
    e.value = value(first);
    e.count = count;
    e.text = text(first);
    b.events->push_back(std::move(e));
}

//! The task governing DOF `dof` at sample i of the block, -1 while it holds.
inline int governingTask(const SampleBlock& b, int dof, std::size_t i) {
    return b.dof_task.empty() ? -1 : b.dof_task[static_cast<std::size_t>(dof)][i];
}

//! A moment arm below this counts as vanished [m].
constexpr double kMinArm = 1e-5;

//! The plan-check error for samples where a cylinder's moment arm vanished.
EvalEvent vanishedArmEvent(const char* actuator, double time_s, double arm_m, std::size_t count);

//! Collects, sample by sample, where a cylinder's moment arm vanished and reports the first of
//! them with the count (error "mechanics.moment_arm").
struct VanishedArm {
    const char* actuator;     //!< "boom", "lift" …
    double min_arm = kMinArm; //!< [m]
    std::size_t count = 0;    //!< samples affected
    std::size_t first = 0;    //!< first of them (index in the block)
    double value = 0;         //!< its moment arm [m]
    void check(std::size_t i, double rho) {
        if (std::fabs(rho) >= min_arm)
            return;
        if (count++ == 0) {
            first = i;
            value = rho;
        }
    }
    void report(const SampleBlock& b) const;
};

//! The same for a block's moment arms held in an array (vectorised count).
void reportVanishedArms(const SampleBlock& b, const double* arm, const char* actuator);

//! Warns (once, in the block at t = 0) that a plan asked for "dynamics": "rigid_body" on a
//! machine whose torques are quasi-static only.
void reportQuasiStaticOnly(const SampleBlock& b, std::string_view machineName);

} // namespace lpg::parts
