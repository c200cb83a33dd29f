#pragma once

// The payload as a state that tasks change (machines.md S6): a plan `load` sets it, digging adds
// to it, a dump ramps it to zero. Evaluators that use it carry it from block to block
// (MachineEvaluator::sequential()).

#include <algorithm>

namespace lpg::parts {

struct PayloadState {
    double mass = 0;      //!< current payload [kg]
    double plan_mass = 0; //!< the plan's payload at the previous sample [kg]
    bool started = false; //!< false until the first sample

    //! Takes the plan's payload at a sample: a change (a task with `load`) sets the state.
    void follow(double plan) {
        if (!started || plan != plan_mass)
            mass = plan;
        plan_mass = plan;
        started = true;
    }
};

//! The run of a task that changes the payload with its progress (a dig, a breakout, a dump):
//! the payload when the run started and the payload the task ends with. A new run starts when
//! the governing task changes or its progress falls back (the next copy of a repeated task).
//! A run that ends sets its final payload, also when the task's end falls between two samples.
struct TaskRun {
    int task = -1;         //!< task of the run, -1 = none
    double from = 0;       //!< payload at its start [kg]
    double progress = 0;   //!< progress at the previous sample [-]
    double final_mass = 0; //!< payload at the task's end, set by the caller every sample [kg]

    //! The payload at the start of the run of task `t` at progress `p` (`mass` = the current
    //! payload; a previous run is completed first).
    double start(int t, double p, double& mass) {
        if (t != task || p < progress - 1e-12) {
            end(mass);
            task = t;
            from = mass;
        }
        progress = p;
        return from;
    }
    //! A dump of task `t` at progress `p`: the payload ramps from the run's start to 0.
    void dump(int t, double p, double& mass) {
        const double m0 = start(t, p, mass);
        mass = m0 * (1 - p);
        final_mass = 0;
    }
    //! No run governs this sample: a run that was active completes.
    void end(double& mass) {
        if (task >= 0)
            mass = final_mass;
        task = -1;
    }
};

//! Progress of a joint from q0 to q1 at q, clamped to [0, 1]; 1 if q0 = q1.
inline double progressOf(double q, double q0, double q1) {
    return q1 != q0 ? std::clamp((q - q0) / (q1 - q0), 0.0, 1.0) : 1.0;
}

} // namespace lpg::parts
