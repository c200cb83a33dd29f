#pragma once

// Queries on a computed profile at a time: the sample behind a time, a channel's value there,
// the tasks active then and the machine's pose state. The charts, their readouts, the CSV of
// a time window and the pose view ask these instead of each rebuilding them. Pure C++, no Qt.

#include "profile/profile.h"

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace lpg {

class Machine;
struct Schedule;

// --- samples of a grid t_k = k·dt, k = 0 … samples − 1 ----------------------------------------

//! Time of the last sample [s]: (samples − 1)·dt; 0 for an empty grid.
double gridEnd(double dt, std::size_t samples);
//! The sample nearest to t (halfway rounds away from 0), clamped to the grid; 0 if it is empty.
std::size_t nearestSample(double t, double dt, std::size_t samples);
//! The last sample at or before t, clamped to the grid. A sample within 10⁻⁹·dt after t counts
//! as at t (t = 0.3 on a 0.1 s grid is sample 3, though 0.3/0.1 < 3 in binary).
std::size_t sampleAtOrBefore(double t, double dt, std::size_t samples);
//! The first sample at or after t, clamped to the grid (with the same tolerance).
std::size_t sampleAtOrAfter(double t, double dt, std::size_t samples);

// --- the same on a profile --------------------------------------------------------------------

double profileEnd(const Profile& p);
std::size_t nearestSample(const Profile& p, double t);
std::size_t sampleAtOrBefore(const Profile& p, double t);
std::size_t sampleAtOrAfter(const Profile& p, double t);
//! t_k = k·dt [s].
double sampleTime(const Profile& p, std::size_t k);

//! SI value of a channel (index into layout.specs) at sample k (which must exist).
double channelValue(const Profile& p, std::size_t channel, std::size_t k);
//! The same in the display unit (× ChannelSpec::scale).
double displayValue(const Profile& p, std::size_t channel, std::size_t k);
//! SI value of a channel at the sample nearest to t.
double channelValueAt(const Profile& p, std::size_t channel, double t);

// --- active tasks -----------------------------------------------------------------------------

//! The active_tasks field of sample k ("1+2": 1-based task numbers; "" while no task runs or
//! the profile carries no active-task runs).
const std::string& activeTaskSet(const Profile& p, std::size_t k);

//! The time windows of every plan task (each copy in each cycle), from the schedule the
//! computation carries: the active tasks in continuous time, where the profile's active_tasks
//! column is their sampled form (closed sample intervals: a sample where one task ends and the
//! next begins lists both).
class TaskWindows {
public:
    using Window = std::pair<double, double>; //!< start, end [s]

    TaskWindows() = default;
    //! `end` is the end of the profile's grid [s]: a task that ends there is active at it.
    TaskWindows(const Schedule& schedule, double end);

    //! Number of plan tasks.
    std::size_t taskCount() const { return windows_.size(); }
    //! The windows of a task (0-based), sorted by start; empty for a task that does not exist.
    const std::vector<Window>& windows(int task) const;
    //! The tasks (0-based, plan order) with a window start ≤ t < end — or t = end = the end of
    //! the grid — among their windows.
    std::vector<int> activeAt(double t) const;

private:
    std::vector<std::vector<Window>> windows_;
    double end_ = 0;
};

// --- pose state -------------------------------------------------------------------------------

//! The channel of a DOF's value (role Position, ChannelSpec::dof == dof), −1 if there is none.
int positionChannel(const ChannelLayout& layout, std::string_view dof);

//! What Machine::poseDrawing() draws: every DOF's value in SI units (rad, m, rad/s) in the
//! machine's dofs() order, and the payload at the tool.
struct PoseState {
    std::vector<double> q;
    double payload_kg = 0;
};

//! The machine's state at sample k of the profile: each DOF's Position column, or its default
//! pose for a DOF the profile has no column of (a profile of the machine before an edit); the
//! payload column. On an empty profile every default pose and no payload.
PoseState poseState(const Profile& p, const Machine& machine, std::size_t k);
//! The same at the sample nearest to t.
PoseState poseStateAt(const Profile& p, const Machine& machine, double t);

//! The figures of one cycle of a multi-cycle plan (the per-cycle trend of a shift).
struct CycleFigures {
    int cycle = 0;              //!< 1-based
    double energy_demand_J = 0; //!< ∫ total demand dt over the cycle (trapezoid) [J]
    double peak_demand_W = 0;   //!< max total demand in the cycle [W]
};

//! Per cycle c (1-based, of length `cycleTime_s`): the energy demand and the peak of the total
//! demand. Each trapezoid interval [t_k, t_k+1] counts for the cycle its midpoint lies in, so
//! the cycles' energies add up to the plan's; a sample belongs to the cycle its time lies in
//! (the plan's end to the last). Empty without the totals or for one cycle.
std::vector<CycleFigures> cycleFigures(const Profile& p, double cycleTime_s, int cycles);

} // namespace lpg
