#include "taskdefaults.h"

#include "plandocument.h"

#include "motion/motionprofile.h"
#include "schedule/scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lpg::ui {

namespace {

//! The computation if it belongs to the current plan and has a schedule.
const Computation* currentSchedule(const PlanDocument& document) {
    const auto c = document.computation();
    if (!c || !document.isComputationCurrent() || !c->ok() ||
        c->schedule.tasks.size() != document.plan().tasks.size())
        return nullptr;
    return c.get();
}

int dofOf(const PlanDocument& document, const Task& t) {
    const Machine* m = document.machine();
    const TaskKind* k = m ? m->findTaskKind(t.name) : nullptr;
    return k ? k->dof : -1;
}

//! Typical move of a new task [plan unit] and typical speed [plan unit/s].
struct Typical {
    double step;
    double velocity;
};

Typical typical(DofKind kind) {
    switch (kind) {
    case DofKind::Angle:
        return {20.0, 10.0}; // deg, deg/s: a gentle joint move
    case DofKind::Length:
        return {5.0, 1.0}; // m, m/s: walking pace
    case DofKind::Speed:
        return {100.0, 50.0}; // rpm, rpm/s
    }
    return {1.0, 1.0};
}

} // namespace

double appendTimeBefore(const PlanDocument& document, int row) {
    const Computation* c = currentSchedule(document);
    if (!c)
        return 0;
    double t = 0;
    for (int i = 0; i < row && i < static_cast<int>(c->schedule.tasks.size()); ++i)
        t = std::max(t, c->schedule.tasks[static_cast<std::size_t>(i)].last_end_s);
    return t;
}

double jointValueBefore(const PlanDocument& document, int dof, int row) {
    const Plan& plan = document.plan();
    const Machine* machine = document.machine();
    if (const Computation* c = currentSchedule(document);
        c && dof >= 0 && dof < static_cast<int>(c->schedule.timelines.size())) {
        // Every task before `row` has ended by the insertion time, so the joint is where the
        // latest-ending of their segments left it (or at its initial value).
        const Schedule& s = c->schedule;
        const DofTimeline& timeline = s.timelines[static_cast<std::size_t>(dof)];
        double value = timeline.initial;
        double latestEnd = -std::numeric_limits<double>::infinity();
        for (const Segment& seg : timeline.segments) {
            const bool firstCycle = seg.instance >= 0 &&
                                    seg.instance < static_cast<int>(s.instances.size()) &&
                                    s.instances[static_cast<std::size_t>(seg.instance)].cycle == 0;
            if (seg.task < row && firstCycle && seg.end_s >= latestEnd) {
                latestEnd = seg.end_s;
                value = seg.valueFin();
            }
        }
        return value;
    }
    // No schedule (the plan has errors, or it is being computed): follow the plan's own
    // numbers — the last value_fin before `row`, else the scheduler's initial value with the
    // set durations.
    for (int i = std::min(row, document.taskCount()) - 1; i >= 0; --i) {
        const Task& t = plan.tasks[static_cast<std::size_t>(i)];
        if (dofOf(document, t) == dof && t.value_fin)
            return *t.value_fin;
    }
    if (!machine || dof < 0 || dof >= static_cast<int>(machine->dofs().size()))
        return 0;
    std::vector<int> taskDof(plan.tasks.size());
    std::vector<double> duration(plan.tasks.size());
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        taskDof[i] = dofOf(document, plan.tasks[i]);
        duration[i] = plan.tasks[i].duration_s.value_or(0);
    }
    return initialDofValues(plan, taskDof,
                            taskStartTimes(plan, duration))[static_cast<std::size_t>(dof)];
}

Task defaultTask(const PlanDocument& document, const TaskKind& kind, int row) {
    Task t;
    t.name = std::string(kind.name);
    t.start = StartMode::Append;
    const Machine* machine = document.machine();
    if (kind.dof < 0 || !machine || kind.dof >= static_cast<int>(machine->dofs().size())) {
        t.duration_s = 2.0; // a short pause
        return t;
    }
    const DofKind dofKind = machine->dofs()[static_cast<std::size_t>(kind.dof)].kind;
    const Typical typ = typical(dofKind);

    // The speed the user already chose for this joint, nearest before the insertion point.
    double velocity = typ.velocity;
    const int n = document.taskCount();
    for (int pass = 0; pass < 2; ++pass) {
        bool found = false;
        for (int i = pass == 0 ? std::min(row, n) - 1 : n - 1; i >= 0 && !found; --i) {
            const Task& other = document.task(i);
            if (dofOf(document, other) == kind.dof && other.velocity_max &&
                *other.velocity_max > 0) {
                velocity = *other.velocity_max;
                found = true;
            }
        }
        if (found)
            break;
    }
    t.velocity_max = velocity;

    double distance = typ.step;
    if (kind.values_optional) {
        // e.g. drive: no positions; the distance follows from v·D·(1 − r).
        t.duration_s = 5.0;
        return t;
    }
    const double from = jointValueBefore(document, kind.dof, row);
    double to = from + kind.direction * typ.step;
    if (kind.direction == 0) {
        // Either way: go back to zero if away from it, else make a typical move.
        to = std::fabs(from) > 1e-9 ? 0.0 : from + 2 * typ.step;
        distance = std::fabs(to - from);
    }
    t.value_ini = from;
    t.value_fin = to;
    // A duration that covers the move with the plan's default ramp (the ramp itself stays
    // derived).
    const double duration = motionDuration(distance, velocity, document.plan().default_ramp);
    t.duration_s = std::max(1.0, std::ceil(duration * 10 - 1e-9) / 10);
    return t;
}

} // namespace lpg::ui
