#include "scheduler.h"

#include "core/numberformat.h"
#include "core/text.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

namespace lpg {

namespace {

//! Jump tolerance of model.md §3 (0.01° for angles) in plan units.
double jumpTolerance(DofKind kind) {
    switch (kind) {
    case DofKind::Angle:
        return 0.01;
    case DofKind::Length:
        return 1e-4;
    case DofKind::Speed:
        return 0.01;
    }
    return 0.01;
}

std::string num(double v) {
    return formatRounded(v, 6);
}

struct MessageBuilder {
    Schedule& s;
    const Plan& plan;

    void add(Severity sev, int task, const std::string& field, const std::string& text,
             const char* code, std::optional<double> time = std::nullopt) {
        s.messages.add(
            {sev, taskLabel(task, plan.tasks[static_cast<std::size_t>(task)].name) + ": " + text,
             task, field, time, code});
    }

    void motion(int task, const Task& t, const DofInfo& dof, const MotionResult& m, double start) {
        const std::string u(dofUnit(dof.kind));
        const std::string vu(dofUnit(dof.kind, 1));
        const std::string au(dofUnit(dof.kind, 2));
        const double D = *t.duration_s;
        const double v = *t.velocity_max;
        const double absS = std::fabs(m.profile.distance);
        switch (m.rule) {
        case MotionRule::Extended:
            add(Severity::Adjustment, task, "duration",
                substitute(
                    translate("Schedule", "duration extended from %1 s to %2 s: %3 %4 at %5 %6 "
                                          "with \"ramp %\" %7 needs it (paper Eq. 2)"),
                    {num(D), num(m.profile.duration_s), num(absS), u, num(v), vu, num(*t.ramp)}),
                "motion.extend", start);
            break;
        case MotionRule::SlowedDown:
            add(Severity::Adjustment, task, "velocity_max",
                substitute(translate("Schedule",
                                     "velocity_max reduced from %1 %2 to %3 %2: at the set "
                                     "speed the move would end before %4 s (paper Eq. 3)"),
                           {num(v), vu, num(m.adjustments.front().effective), num(D)}),
                "motion.slow", start);
            break;
        case MotionRule::Triangle:
            add(Severity::Adjustment, task, "velocity_max",
                substitute(translate("Schedule",
                                     "%1 %2 in %3 s leaves no cruise phase: \"ramp %\" set to "
                                     "0.5 (triangle) and velocity_max reduced from %4 %5 to %6 %5"),
                           {num(absS), u, num(D), num(v), vu, num(2 * absS / D)}),
                "motion.triangle", start);
            break;
        case MotionRule::Unreachable:
            add(Severity::Adjustment, task, "duration",
                substitute(translate("Schedule",
                                     "%1 %2 at %3 %4 cannot be covered in %5 s: \"ramp %\" set "
                                     "to default_ramp %6 and duration extended to %7 s"),
                           {num(absS), u, num(v), vu, num(D), num(m.ramp_used),
                            num(motionDuration(absS, v, m.ramp_used))}),
                "motion.unreachable", start);
            break;
        case MotionRule::DerivedRamp:
            add(Severity::Info, task, std::string(kRampKey),
                substitute(translate("Schedule",
                                     "\"ramp %\" not given: derived %1 from duration, distance "
                                     "and velocity_max"),
                           {num(m.ramp_used)}),
                "motion.derived", start);
            break;
        default:
            break;
        }
        if (m.accel_limited) {
            add(Severity::Adjustment, task, "duration",
                substitute(translate("Schedule",
                                     "acceleration %1 %2 exceeds a_max %3 %2: ramps lengthened to "
                                     "%4 s, duration %5 s → %6 s"),
                           {num(m.accel_unlimited), au, num(m.profile.accel), num(m.profile.ramp_s),
                            num(D), num(m.profile.duration_s)}),
                "motion.accel", start);
        }
    }
};

} // namespace

std::size_t sampleCount(double endTime, double dt) {
    if (!(endTime > 0) || !(dt > 0))
        return 1;
    const double n = std::ceil(endTime / dt - 1e-9);
    return static_cast<std::size_t>(std::max(0.0, n)) + 1;
}

// --- DofTimeline --------------------------------------------------------------------------

void DofTimeline::evaluate(double t, double& q, double& qd, double& qdd) const {
    // The governing segment is the last one starting at or before t (a later-starting task
    // governs the instant where two meet).
    auto it = std::upper_bound(segments.begin(), segments.end(), t + kTimeEps,
                               [](double x, const Segment& s) { return x < s.start_s; });
    if (it == segments.begin()) {
        q = initial;
        qd = qdd = 0;
        return;
    }
    const Segment& s = *(it - 1);
    if (t <= s.end_s + kTimeEps) {
        s.profile->evaluate(t - s.start_s, q, qd, qdd);
        q += s.value_ini;
        return;
    }
    q = s.valueFin();
    qd = qdd = 0;
}

double DofTimeline::valueAt(double t) const {
    double q = 0, qd = 0, qdd = 0;
    evaluate(t, q, qd, qdd);
    return q;
}

namespace {

//! Smallest k ≥ 0 with k·dt ≥ t − eps.
std::size_t firstSampleFrom(double t, double dt) {
    const double x = (t - kTimeEps) / dt;
    if (x <= 0)
        return 0;
    auto k = static_cast<std::size_t>(std::ceil(x));
    while (k > 0 && static_cast<double>(k - 1) * dt >= t - kTimeEps)
        --k;
    while (static_cast<double>(k) * dt < t - kTimeEps)
        ++k;
    return k;
}

//! Smallest k ≥ 0 with k·dt > t + eps (the first sample after the closed interval ending at t).
std::size_t firstSampleAfter(double t, double dt) {
    const double x = (t + kTimeEps) / dt;
    if (x < 0)
        return 0;
    auto k = static_cast<std::size_t>(std::floor(x)) + 1;
    while (k > 0 && static_cast<double>(k - 1) * dt > t + kTimeEps)
        --k;
    while (static_cast<double>(k) * dt <= t + kTimeEps)
        ++k;
    return k;
}

void fill(double* p, std::size_t n, double v) {
    std::fill(p, p + n, v);
}

} // namespace

void DofTimeline::sample(std::size_t k0, std::size_t n, double dt, double* q, double* qd,
                         double* qdd, std::int32_t* task, std::int32_t* last) const {
    const std::size_t kEnd = k0 + n;
    // Segment governing sample k0.
    const double t0 = static_cast<double>(k0) * dt;
    auto it = std::upper_bound(segments.begin(), segments.end(), t0 + kTimeEps,
                               [](double x, const Segment& s) { return x < s.start_s; });
    std::size_t j = static_cast<std::size_t>(it - segments.begin()); // next segment to start
    std::size_t k = k0;
    double hold = j == 0 ? initial : segments[j - 1].valueFin();
    // Is sample k0 inside segment j−1?
    std::size_t inside = j > 0 && t0 <= segments[j - 1].end_s + kTimeEps ? j - 1 : SIZE_MAX;
    while (k < kEnd) {
        if (inside != SIZE_MAX) {
            const Segment& s = segments[inside];
            // Samples of this segment: up to its end, or until the next segment starts.
            std::size_t stop = std::min(kEnd, firstSampleAfter(s.end_s, dt));
            if (inside + 1 < segments.size())
                stop =
                    std::min(stop, std::max(k, firstSampleFrom(segments[inside + 1].start_s, dt)));
            const MotionProfile& p = *s.profile;
            const double sigma = p.distance < 0 ? -1.0 : 1.0;
            const double sa = sigma * p.accel;
            const double sv = sigma * p.velocity;
            const double absS = std::fabs(p.distance);
            const double base = s.value_ini;
            const double D = p.duration_s;
            const double Ta = p.ramp_s;
            const double c = to_si;
            // Phase boundaries as sample indices: the first i in [from, stop) whose local time
            // τ = i·dt − start fails MotionProfile::evaluate's own test τ < bound. A guess from
            // firstSampleFrom(start + bound) can differ by one sample where a boundary falls on
            // the grid (start + bound rounds differently from i·dt − start), which put a triangle's
            // apex into an empty cruise phase (acceleration 0 instead of −σ·a).
            const auto phaseEnd = [&](std::size_t from, double bound) {
                std::size_t e = std::clamp(firstSampleFrom(s.start_s + bound, dt), from, stop);
                while (e > from && !(static_cast<double>(e - 1) * dt - s.start_s < bound))
                    --e;
                while (e < stop && static_cast<double>(e) * dt - s.start_s < bound)
                    ++e;
                return e;
            };
            const std::size_t kCruise = phaseEnd(k, Ta);
            const std::size_t kDecel = phaseEnd(kCruise, D - Ta);
            std::size_t i = k;
            if (p.velocity == 0) { // hold segment
                for (; i < stop; ++i) {
                    q[i - k0] = base * c;
                    qd[i - k0] = 0;
                    qdd[i - k0] = 0;
                }
            } else {
                for (; i < kCruise; ++i) {
                    const double tau = std::max(0.0, static_cast<double>(i) * dt - s.start_s);
                    q[i - k0] = (base + sa * tau * tau * 0.5) * c;
                    qd[i - k0] = sa * tau * c;
                    qdd[i - k0] = sa * c;
                }
                for (; i < kDecel; ++i) {
                    const double tau = static_cast<double>(i) * dt - s.start_s;
                    q[i - k0] = (base + sv * (tau - Ta * 0.5)) * c;
                    qd[i - k0] = sv * c;
                    qdd[i - k0] = 0;
                }
                for (; i < stop; ++i) {
                    const double rest =
                        std::max(0.0, D - (static_cast<double>(i) * dt - s.start_s));
                    q[i - k0] = (base + sigma * (absS - p.accel * rest * rest * 0.5)) * c;
                    qd[i - k0] = sa * rest * c;
                    qdd[i - k0] = -sa * c;
                }
            }
            if (task)
                std::fill(task + (k - k0), task + (stop - k0), static_cast<std::int32_t>(s.task));
            if (last)
                std::fill(last + (k - k0), last + (stop - k0), static_cast<std::int32_t>(s.task));
            k = stop;
            hold = s.valueFin();
            j = inside + 1;
            inside = SIZE_MAX;
            if (j < segments.size() && k < kEnd && firstSampleFrom(segments[j].start_s, dt) <= k) {
                inside = j;
            }
            continue;
        }
        // Holding until the next segment starts.
        std::size_t stop = kEnd;
        if (j < segments.size())
            stop = std::min(kEnd, std::max(k, firstSampleFrom(segments[j].start_s, dt)));
        fill(q + (k - k0), stop - k, hold * to_si);
        fill(qd + (k - k0), stop - k, 0.0);
        fill(qdd + (k - k0), stop - k, 0.0);
        if (task)
            std::fill(task + (k - k0), task + (stop - k0), std::int32_t{-1});
        if (last)
            std::fill(last + (k - k0), last + (stop - k0),
                      j == 0 ? std::int32_t{-1} : static_cast<std::int32_t>(segments[j - 1].task));
        k = stop;
        if (j < segments.size() && k < kEnd)
            inside = j;
    }
}

// --- PayloadTimeline ----------------------------------------------------------------------

double PayloadTimeline::valueAt(double t) const {
    auto it = std::upper_bound(steps.begin(), steps.end(), t + kTimeEps,
                               [](double x, const Step& s) { return x < s.time_s; });
    return it == steps.begin() ? 0.0 : (it - 1)->mass_kg;
}

void PayloadTimeline::sample(std::size_t k0, std::size_t n, double dt, double* out) const {
    std::size_t k = k0;
    const std::size_t kEnd = k0 + n;
    auto it = std::upper_bound(steps.begin(), steps.end(), static_cast<double>(k0) * dt + kTimeEps,
                               [](double x, const Step& s) { return x < s.time_s; });
    double value = it == steps.begin() ? 0.0 : (it - 1)->mass_kg;
    while (k < kEnd) {
        const std::size_t stop =
            it == steps.end() ? kEnd : std::min(kEnd, std::max(k, firstSampleFrom(it->time_s, dt)));
        fill(out + (k - k0), stop - k, value);
        k = stop;
        if (it != steps.end()) {
            value = it->mass_kg;
            ++it;
        }
    }
}

// --- ActiveTasks ----------------------------------------------------------------------------

std::uint32_t ActiveTasks::setAt(std::size_t k) const {
    auto it = std::upper_bound(runs.begin(), runs.end(), k,
                               [](std::size_t x, const Run& r) { return x < r.first_sample; });
    return it == runs.begin() ? 0 : (it - 1)->set;
}

ActiveTasks Schedule::activeTasks() const {
    ActiveTasks out;
    // Events: +task at its first sample, −task after its last sample (closed intervals).
    std::vector<std::pair<std::size_t, int>> events; // (sample, ±(task+1))
    events.reserve(instances.size() * 2);
    for (const TaskInstance& in : instances) {
        const std::size_t a = firstSampleFrom(in.start_s, dt);
        const std::size_t b = firstSampleAfter(in.end_s, dt);
        if (a >= b || a >= samples)
            continue;
        events.emplace_back(a, in.task + 1);
        events.emplace_back(std::min(b, samples), -(in.task + 1));
    }
    std::sort(events.begin(), events.end());
    std::map<int, int> active; // task index -> count
    std::unordered_map<std::string, std::uint32_t> ids;
    auto intern = [&](const std::string& s) {
        auto [it, inserted] = ids.emplace(s, static_cast<std::uint32_t>(out.sets.size()));
        if (inserted)
            out.sets.push_back(s);
        return it->second;
    };
    intern("");
    out.runs.push_back({0, 0});
    std::size_t i = 0;
    while (i < events.size()) {
        const std::size_t k = events[i].first;
        for (; i < events.size() && events[i].first == k; ++i) {
            const int e = events[i].second;
            if (e > 0) {
                ++active[e - 1];
            } else if (--active[-e - 1] == 0) {
                active.erase(-e - 1);
            }
        }
        std::string s;
        for (const auto& [task, count] : active) {
            if (!s.empty())
                s += '+';
            s += std::to_string(task + 1);
        }
        const std::uint32_t id = intern(s);
        if (out.runs.back().first_sample == k)
            out.runs.back().set = id;
        else if (out.runs.back().set != id)
            out.runs.push_back({k, id});
    }
    return out;
}

// --- start times and initial values ---------------------------------------------------------

std::vector<double> taskStartTimes(const Plan& plan, std::span<const double> copyDuration) {
    std::vector<double> start(plan.tasks.size());
    double latestEnd = 0;
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        const Task& t = plan.tasks[i];
        switch (t.start) {
        case StartMode::Append:
            start[i] = latestEnd;
            break;
        case StartMode::Simultaneous:
            start[i] = i == 0 ? 0.0 : start[i - 1];
            break;
        case StartMode::Absolute:
            start[i] = t.time_ini_s;
            break;
        }
        const double D = i < copyDuration.size() ? copyDuration[i] : 0.0;
        latestEnd = std::max(latestEnd, start[i] + D * t.repeats);
    }
    return start;
}

std::vector<double> initialDofValues(const Plan& plan, std::span<const int> taskDof,
                                     std::span<const double> taskStart) {
    const Machine* machine = plan.machine.machine.get();
    if (!machine)
        return {};
    const auto dofs = machine->dofs();
    // The first task in time on each DOF.
    std::vector<int> first(dofs.size(), -1);
    const std::size_t n = std::min({plan.tasks.size(), taskDof.size(), taskStart.size()});
    for (std::size_t i = 0; i < n; ++i) {
        const int d = taskDof[i];
        if (d < 0 || d >= static_cast<int>(dofs.size()))
            continue;
        int& f = first[static_cast<std::size_t>(d)];
        if (f < 0 || taskStart[i] < taskStart[static_cast<std::size_t>(f)])
            f = static_cast<int>(i);
    }
    std::vector<double> initial(dofs.size());
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        if (const PoseValue* p = plan.findInitialPose(dofs[d].id)) {
            initial[d] = p->value;
            continue;
        }
        initial[d] = machine->defaultPose(static_cast<int>(d));
        if (first[d] >= 0)
            if (const Task& t = plan.tasks[static_cast<std::size_t>(first[d])]; t.value_ini)
                initial[d] = *t.value_ini;
    }
    return initial;
}

std::vector<ScheduledTask> scheduleTaskMotions(const Plan& plan) {
    const Machine& machine = *plan.machine.machine;
    const auto dofs = machine.dofs();
    // Acceleration limits per DOF, looked up once (a plan may have 100 000 tasks).
    std::vector<double> aMax(dofs.size());
    for (std::size_t d = 0; d < dofs.size(); ++d)
        aMax[d] = machine.accelLimit(static_cast<int>(d));
    std::vector<ScheduledTask> tasks(plan.tasks.size());
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        const Task& t = plan.tasks[i];
        ScheduledTask& st = tasks[i];
        const TaskKind* kind = machine.findTaskKind(t.name);
        st.dof = kind ? kind->dof : -1;
        const double D = t.duration_s.value_or(0);
        if (st.dof < 0) {
            st.motion.rule = MotionRule::Hold;
            st.motion.profile.duration_s = D;
        } else if (!t.value_ini && !t.value_fin) {
            st.relative = true;
            st.motion = planDistanceFromSpeed(D, t.velocity_max.value_or(0),
                                              t.ramp.value_or(plan.default_ramp));
        } else {
            MotionRequest req;
            req.duration_s = D;
            req.distance = t.value_fin.value_or(0) - t.value_ini.value_or(0);
            req.velocity_max = t.velocity_max.value_or(0);
            req.ramp = t.ramp;
            req.default_ramp = plan.default_ramp;
            req.a_max = aMax[static_cast<std::size_t>(st.dof)];
            st.motion = planMotion(req);
        }
        st.duration_s = st.motion.profile.duration_s;
    }
    return tasks;
}

// --- schedulePlan ---------------------------------------------------------------------------

Schedule schedulePlan(const Plan& plan, const ScheduleOptions& options) {
    Schedule s;
    MessageBuilder msg{s, plan};
    const Machine& machine = *plan.machine.machine;
    const auto dofs = machine.dofs();
    s.dt = options.sample_interval_s.value_or(plan.sample_interval_s);
    s.cycles = options.cycle_repeats.value_or(plan.cycle_repeats);

    // 1. Motion profile and start of every task in cycle 0.
    s.tasks = scheduleTaskMotions(plan);
    std::vector<double> copyDuration(plan.tasks.size());
    std::vector<int> taskDof(plan.tasks.size());
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        copyDuration[i] = s.tasks[i].duration_s;
        taskDof[i] = s.tasks[i].dof;
    }
    const std::vector<double> starts = taskStartTimes(plan, copyDuration);
    double latestEnd = 0;
    std::size_t copiesPerCycle = 0;
    for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
        const Task& t = plan.tasks[i];
        ScheduledTask& st = s.tasks[i];
        st.first_start_s = starts[i];
        st.last_end_s = starts[i] + st.duration_s * t.repeats;
        latestEnd = std::max(latestEnd, st.last_end_s);
        copiesPerCycle += static_cast<std::size_t>(t.repeats);
        if (st.dof >= 0)
            msg.motion(static_cast<int>(i), t, dofs[static_cast<std::size_t>(st.dof)], st.motion,
                       starts[i]);
    }
    s.cycle_time_s = latestEnd;
    s.end_time_s = latestEnd * s.cycles;
    if (!(s.cycle_time_s > 0)) {
        s.messages.add({Severity::Error, translate("Schedule", "the plan has no duration"), -1,
                        "task_list", std::nullopt, "schedule.empty"});
        return s;
    }
    if (copiesPerCycle * static_cast<std::size_t>(s.cycles) > kMaxInstances) {
        s.messages.add(
            {Severity::Error,
             substitute(translate("Schedule", "the plan expands to %1 task runs (task_repeats × "
                                              "cycle_repeats); at most %2 are supported"),
                        {std::to_string(copiesPerCycle * static_cast<std::size_t>(s.cycles)),
                         std::to_string(kMaxInstances)}),
             -1, "cycle_repeats", std::nullopt, "schedule.too_many"});
        return s;
    }
    // A tiny velocity_max stretches a task to astronomical durations: refuse before sampling.
    if (!(s.end_time_s / s.dt < kMaxSamples)) {
        s.messages.add(
            {Severity::Error,
             substitute(translate("Schedule", "the plan lasts %1 s: at Δt = %2 s that is more "
                                              "than %3 samples, the most LPG supports (check "
                                              "velocity_max and duration, or raise the sample "
                                              "interval)"),
                        {formatRounded(s.end_time_s, 4), formatNumber(s.dt),
                         formatRounded(kMaxSamples, 4)}),
             -1, "task_list", std::nullopt, "schedule.too_long"});
        return s;
    }
    s.samples = sampleCount(s.end_time_s, s.dt);

    // 2. Instances of cycle 0, then the other cycles shifted by c·T_cycle.
    s.instances.reserve(copiesPerCycle * static_cast<std::size_t>(s.cycles));
    for (int c = 0; c < s.cycles; ++c) {
        const double shift = c * s.cycle_time_s;
        for (std::size_t i = 0; i < plan.tasks.size(); ++i) {
            const ScheduledTask& st = s.tasks[i];
            for (int k = 0; k < plan.tasks[i].repeats; ++k) {
                const double a = shift + st.first_start_s + k * st.duration_s;
                s.instances.push_back({static_cast<int>(i), k, c, a, a + st.duration_s});
            }
        }
    }

    // 3. Per-DOF order of cycle 0 and overlap errors.
    std::vector<std::vector<int>> cycle0(dofs.size()); // instance indices, sorted by start
    for (std::size_t n = 0; n < copiesPerCycle; ++n) {
        const int dof = s.tasks[static_cast<std::size_t>(s.instances[n].task)].dof;
        if (dof >= 0)
            cycle0[static_cast<std::size_t>(dof)].push_back(static_cast<int>(n));
    }
    std::set<std::pair<int, int>> reported;
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        auto& list = cycle0[d];
        std::stable_sort(list.begin(), list.end(), [&](int a, int b) {
            return s.instances[static_cast<std::size_t>(a)].start_s <
                   s.instances[static_cast<std::size_t>(b)].start_s;
        });
        int holder = -1; // instance with the latest end so far
        for (int n : list) {
            const TaskInstance& in = s.instances[static_cast<std::size_t>(n)];
            if (holder >= 0) {
                const TaskInstance& h = s.instances[static_cast<std::size_t>(holder)];
                if (in.start_s < h.end_s - kTimeEps && h.task != in.task &&
                    reported.insert({h.task, in.task}).second) {
                    const Task& ta = plan.tasks[static_cast<std::size_t>(h.task)];
                    const Task& tb = plan.tasks[static_cast<std::size_t>(in.task)];
                    s.messages.add(
                        {Severity::Error,
                         substitute(translate("Schedule",
                                              "%1 and %2 both move the %3 between %4 s and %5 s"),
                                    {taskLabel(h.task, ta.name), taskLabel(in.task, tb.name),
                                     dofs[d].id, num(in.start_s),
                                     num(std::min(h.end_s, in.end_s))}),
                         in.task, "time_ini", in.start_s, "schedule.overlap"});
                }
                if (in.end_s > h.end_s)
                    holder = n;
            } else {
                holder = n;
            }
        }
    }

    // 4. Timelines over all cycles, with initial values and jump warnings.
    const std::vector<double> initial = initialDofValues(plan, taskDof, starts);
    s.timelines.resize(dofs.size());
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        DofTimeline& tl = s.timelines[d];
        tl.dof = static_cast<int>(d);
        tl.to_si = dofToSI(dofs[d].kind);
        const auto& list = cycle0[d];
        tl.initial = initial[d];
        tl.segments.reserve(list.size() * static_cast<std::size_t>(s.cycles));
        double current = tl.initial;
        std::set<int> warned;
        const double tol = jumpTolerance(dofs[d].kind);
        for (int c = 0; c < s.cycles; ++c) {
            for (int n0 : list) {
                const std::size_t n =
                    static_cast<std::size_t>(n0) + static_cast<std::size_t>(c) * copiesPerCycle;
                const TaskInstance& in = s.instances[n];
                const Task& t = plan.tasks[static_cast<std::size_t>(in.task)];
                const ScheduledTask& st = s.tasks[static_cast<std::size_t>(in.task)];
                Segment seg;
                seg.start_s = in.start_s;
                seg.end_s = in.end_s;
                seg.task = in.task;
                seg.instance = static_cast<int>(n);
                seg.profile = &st.motion.profile;
                if (st.relative || !t.value_ini) {
                    seg.value_ini = current;
                } else {
                    seg.value_ini = *t.value_ini;
                    if (std::fabs(seg.value_ini - current) > tol && warned.insert(in.task).second) {
                        std::string text = substitute(
                            translate("Schedule",
                                      "starts the %1 at %2 %3 but it is at %4 %3; the joint jumps"),
                            {dofs[d].id, num(seg.value_ini), dofUnit(dofs[d].kind), num(current)});
                        if (c > 0)
                            text += substitute(
                                translate("Schedule", " (from cycle %1 on: the cycle does not end "
                                                      "where it starts)"),
                                {std::to_string(c + 1)});
                        msg.add(Severity::Warning, in.task, "value_ini", text, "schedule.jump",
                                in.start_s);
                    }
                }
                current = seg.valueFin();
                tl.segments.push_back(seg);
            }
        }
    }

    // 5. Payload steps at the start of every task that sets a load (later start wins; at the
    //    same instant, the later task in the list).
    std::vector<std::size_t> loadInstances;
    for (std::size_t n = 0; n < s.instances.size(); ++n)
        if (plan.tasks[static_cast<std::size_t>(s.instances[n].task)].load_kg)
            loadInstances.push_back(n);
    std::stable_sort(loadInstances.begin(), loadInstances.end(), [&](std::size_t a, std::size_t b) {
        return s.instances[a].start_s < s.instances[b].start_s;
    });
    double lastLoad = 0;
    for (std::size_t n : loadInstances) {
        const TaskInstance& in = s.instances[n];
        const double m = *plan.tasks[static_cast<std::size_t>(in.task)].load_kg;
        if (!s.payload.steps.empty() &&
            std::fabs(s.payload.steps.back().time_s - in.start_s) <= kTimeEps) {
            s.payload.steps.back().mass_kg = m;
            s.payload.steps.back().task = in.task;
        } else if (m != lastLoad || s.payload.steps.empty()) {
            s.payload.steps.push_back({in.start_s, m, in.task});
        }
        lastLoad = m;
    }
    return s;
}

} // namespace lpg
