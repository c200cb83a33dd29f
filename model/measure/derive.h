#pragma once

// Deriving a plan from a measured log (measurements.md §3): per mapped joint, the moving
// stretches of the smoothed trace, each fitted by a trapezoid motion (least squares on the
// logged position), as ordinary tasks with absolute or relative starts, waits, loads from a
// payload channel and the log's first pose. Qt-free.

#include "core/messages.h"
#include "machines/machinejson.h"
#include "measure/logmap.h"
#include "measure/logreader.h"
#include "plan/plan.h"

#include <string>
#include <vector>

namespace lpg::meas {

struct DeriveOptions {
    bool relative = false;            //!< "append"/"simultan" starts and wait tasks
    double dt = 0.01;                 //!< the plan's sample interval [s]
    double smooth_s = 0.2;            //!< centred moving average [s]
    double threshold_fraction = 0.02; //!< of max |v| of the joint
};

//! A trapezoid motion (model.md §2) from `from` to `to`: start, duration, ramp fraction.
struct Trapezoid {
    double start = 0, duration = 1, ramp = 0.25, from = 0, to = 0;
    //! The position at time t.
    double at(double t) const;
};

//! The trapezoid with fixed end values whose start, duration and ramp (in [0.05, 0.5])
//! minimise Σ (position(t_k) − y_k)² over the finite samples y_k at t_k = k0·dt + k·dt,
//! starting from `guess`.
Trapezoid fitTrapezoid(const std::vector<double>& y, std::size_t k0, double dt, Trapezoid guess);

struct DerivedJoint {
    std::string dof;
    std::string channel;
    std::size_t motions = 0;
    double rmse = 0; //!< between the log and the derived plan's trace [deg | m]
};

struct Derivation {
    Plan plan;
    std::vector<DerivedJoint> joints;
};

//! Derives a plan on `machine` from `log` mapped by `map` (joint channels: each DOF's value
//! channel, e.g. boom_angle_deg; optional payload_kg). The plan is then computed once to give
//! every joint's RMSE; its plan-check messages go to `messages`.
Derivation derivePlan(const Log& log, const LogMap& map, const MachineRef& machine,
                      const DeriveOptions& options, Messages& messages);

} // namespace lpg::meas
