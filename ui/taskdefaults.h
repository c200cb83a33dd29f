#pragma once

// Defaults for a task the user adds: it continues the plan where it is inserted, so a new user
// gets a plan that runs without jumps.

#include "machines/machine.h"
#include "plan/plan.h"

namespace lpg::ui {

class PlanDocument;

//! Start time [s] of a task appended before row `row`: the latest end of tasks 0 … row−1 in
//! the first cycle (0 for row 0). Uses the current computation; 0 without one.
double appendTimeBefore(const PlanDocument& document, int row);

//! Value of DOF `dof` when tasks 0 … row−1 have run [plan unit]. From the schedule's timeline
//! where it is current, else from the plan: the last value_fin before `row`, else the joint's
//! initial value (initialDofValues(), the scheduler's rule, with the set durations).
double jointValueBefore(const PlanDocument& document, int dof, int row);

//! A task of `kind` for insertion at `row`: start "append", value_ini where the joint is, a
//! value_fin that moves the joint a typical step in the kind's direction, the velocity of the
//! last task on that joint (or a typical one) and a duration that fits them.
Task defaultTask(const PlanDocument& document, const TaskKind& kind, int row);

} // namespace lpg::ui
