#include "summary.h"

#include "core/numberformat.h"
#include "core/simd.h"
#include "core/text.h"
#include "machines/machine.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace lpg {

const ActuatorSummary* Summary::findActuator(std::string_view id) const {
    for (const ActuatorSummary& a : actuators)
        if (a.id == id)
            return &a;
    return nullptr;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

//! What is reduced for one channel.
struct Tracked {
    std::size_t channel = 0;
    bool sum = false;    //!< trapezoid integral
    bool max = false;    //!< largest value
    bool maxAbs = false; //!< largest |value|
    bool range = false;  //!< min and max per cycle
    ChannelLimit limit;  //!< range to check
};

} // namespace

struct SummaryAccumulator::Impl {
    const Plan& plan;
    const Schedule& schedule;
    const ChannelLayout& layout;
    std::vector<Tracked> tracked;
    std::vector<std::string> actuators; // ids in channel order
    std::vector<std::string> actuatorLabels;
    std::vector<std::size_t> demandTracked; // per actuator: index into tracked, or SIZE_MAX
    std::size_t totalTracked = SIZE_MAX;
    std::size_t totalRecTracked = SIZE_MAX;
    struct LedgerInstance {
        std::size_t ka, kb; // sample range [ka, kb] whose intervals have midpoints in the window
        int task;
    };
    std::vector<LedgerInstance> ledgerInstances; // sorted by ka
    std::size_t maxSpan = 0;

    // Merged state.
    bool started = false;
    double firstSample = 0;
    std::vector<double> first, last, sum;
    std::vector<Peak> max, maxAbs;
    std::vector<Exceedance> exceed;
    std::vector<double> ledger; // task·A + actuator
    std::map<std::pair<std::size_t, int>, std::pair<double, double>> ranges;

    Impl(const Plan& p, const Schedule& s, const ChannelLayout& l)
        : plan(p)
        , schedule(s)
        , layout(l) {}

    std::size_t actuatorIndex(const std::string& id) {
        for (std::size_t i = 0; i < actuators.size(); ++i)
            if (actuators[i] == id)
                return i;
        actuators.push_back(id);
        actuatorLabels.push_back(id);
        demandTracked.push_back(SIZE_MAX);
        return actuators.size() - 1;
    }
};

SummaryAccumulator::SummaryAccumulator(const Plan& plan, const Schedule& schedule,
                                       const ChannelLayout& layout)
    : d(std::make_unique<Impl>(plan, schedule, layout)) {
    for (std::size_t c = 0; c < layout.specs.size(); ++c) {
        const ChannelSpec& s = layout.specs[c];
        Tracked t;
        t.channel = c;
        t.limit = s.limit;
        switch (s.role) {
        case ChannelRole::Demand:
        case ChannelRole::TotalDemand:
            t.sum = true;
            t.max = true;
            break;
        case ChannelRole::Recoverable:
        case ChannelRole::TotalRecoverable:
        case ChannelRole::Power:
            t.sum = true;
            break;
        case ChannelRole::Force:
        case ChannelRole::RodSpeed:
            t.maxAbs = true;
            break;
        case ChannelRole::Torque: {
            // A joint torque is summarised only for actuators without a force (swing, PTO):
            // for cylinders the force says the same and costs one reduction less.
            bool hasForce = false;
            for (const ChannelSpec& o : layout.specs)
                hasForce = hasForce || (o.actuator == s.actuator && o.role == ChannelRole::Force);
            t.maxAbs = !hasForce;
            if (hasForce && !t.limit.active())
                continue;
            break;
        }
        case ChannelRole::Pressure:
            t.max = true;
            break;
        case ChannelRole::Length:
            t.range = true;
            break;
        default:
            if (!t.limit.active())
                continue;
        }
        if (!s.actuator.empty()) {
            const std::size_t a = d->actuatorIndex(s.actuator);
            if (s.role == ChannelRole::Demand)
                d->demandTracked[a] = d->tracked.size();
            if (d->actuatorLabels[a] == s.actuator && !s.label.empty()) {
                // "Boom demand" → "Boom"
                const auto space = s.label.find(' ');
                d->actuatorLabels[a] =
                    space == std::string::npos ? s.label : s.label.substr(0, space);
            }
        }
        if (s.role == ChannelRole::TotalDemand)
            d->totalTracked = d->tracked.size();
        if (s.role == ChannelRole::TotalRecoverable)
            d->totalRecTracked = d->tracked.size();
        d->tracked.push_back(t);
    }
    // Ledger windows: interval [t_k, t_{k+1}] belongs to a task copy when its midpoint lies in
    // [start, end). Samples ka … kb carry those intervals.
    const double dt = schedule.dt;
    for (const TaskInstance& in : schedule.instances) {
        const double a = std::ceil(in.start_s / dt - 0.5 - 1e-9);
        const double b = std::ceil(in.end_s / dt - 0.5 - 1e-9);
        if (b <= a || a < 0)
            continue;
        Impl::LedgerInstance li{static_cast<std::size_t>(a),
                                std::min(static_cast<std::size_t>(b), schedule.samples - 1),
                                in.task};
        if (li.kb <= li.ka)
            continue;
        d->maxSpan = std::max(d->maxSpan, li.kb - li.ka);
        d->ledgerInstances.push_back(li);
    }
    std::sort(d->ledgerInstances.begin(), d->ledgerInstances.end(),
              [](const auto& x, const auto& y) { return x.ka < y.ka; });
    const std::size_t T = d->tracked.size();
    d->first.assign(T, 0);
    d->last.assign(T, 0);
    d->sum.assign(T, 0);
    d->max.assign(T, Peak{-kInf, 0});
    d->maxAbs.assign(T, Peak{-kInf, 0});
    d->exceed.assign(T, Exceedance{});
    d->ledger.assign(plan.tasks.size() * d->actuators.size(), 0.0);
}

SummaryAccumulator::~SummaryAccumulator() = default;

void SummaryAccumulator::reduce(std::size_t k0, std::size_t n,
                                const std::vector<const double*>& cols, BlockStats& stats) const {
    BlockStats* st = &stats;
    st->ledger.clear();
    st->ranges.clear();
    st->k0 = k0;
    st->n = n;
    const std::size_t T = d->tracked.size();
    st->first.resize(T);
    st->last.resize(T);
    st->sum.assign(T, 0);
    st->max.assign(T, Peak{-kInf, 0});
    st->maxAbs.assign(T, Peak{-kInf, 0});
    st->exceed.assign(T, Exceedance{});
    const double* time = cols[d->layout.time];
    const double Tc = d->schedule.cycle_time_s;
    for (std::size_t t = 0; t < T; ++t) {
        const Tracked& tr = d->tracked[t];
        const double* x = cols[tr.channel];
        st->first[t] = x[0];
        st->last[t] = x[n - 1];
        if (tr.sum)
            st->sum[t] = simd::sum(x, n);
        std::size_t at = 0;
        if (tr.max) {
            const double m = simd::maxWithIndex(x, n, at);
            st->max[t] = {m, time[at]};
        }
        if (tr.maxAbs) {
            const double m = simd::maxAbsWithIndex(x, n, at);
            st->maxAbs[t] = {m, time[at]};
        }
        if (tr.limit.active()) {
            // Cheap test first: the block's extremes (the maximum is known for upper-only limits).
            double lo = -kInf, hi = kInf;
            if (tr.max && !tr.limit.absolute && !std::isfinite(tr.limit.lower))
                hi = st->max[t].value;
            else
                simd::minMax(x, n, lo, hi);
            if (tr.limit.violated(lo) || tr.limit.violated(hi)) {
                Exceedance& e = st->exceed[t];
                for (std::size_t i = 0; i < n; ++i) {
                    if (!tr.limit.violated(x[i]))
                        continue;
                    if (!e.any) {
                        e.any = true;
                        e.first_time = time[i];
                    }
                    ++e.count;
                    const double v = x[i];
                    const double beyond = tr.limit.absolute
                                              ? std::fabs(v) - tr.limit.upper
                                              : std::max(v - tr.limit.upper, tr.limit.lower - v);
                    if (beyond > e.beyond) {
                        e.beyond = beyond;
                        e.max = {v, time[i]};
                    }
                }
            }
        }
        if (tr.range) {
            // Split the block at cycle boundaries (a sample at a boundary opens the next cycle).
            std::size_t i = 0;
            while (i < n) {
                const int cycle = std::min(d->schedule.cycles - 1,
                                           static_cast<int>(std::floor(time[i] / Tc + 1e-12)));
                std::size_t j = n;
                if (cycle < d->schedule.cycles - 1) {
                    const double cycleEnd = (cycle + 1) * Tc;
                    j = i + 1;
                    while (j < n && time[j] < cycleEnd - 1e-9)
                        ++j;
                }
                double lo = 0, hi = 0;
                simd::minMax(x + i, j - i, lo, hi);
                st->ranges.push_back({t, cycle, lo, hi});
                i = j;
            }
        }
    }
    // Ledger: per task copy overlapping the block, h·(2·Σ x − x_ka − x_kb) over its samples.
    const std::size_t A = d->actuators.size();
    if (A > 0 && !d->ledgerInstances.empty()) {
        const std::size_t kEnd = k0 + n - 1;
        const std::size_t lowKa = k0 > d->maxSpan ? k0 - d->maxSpan : 0;
        auto it = std::lower_bound(d->ledgerInstances.begin(), d->ledgerInstances.end(), lowKa,
                                   [](const auto& li, std::size_t v) { return li.ka < v; });
        const double h = 0.5 * d->schedule.dt;
        for (; it != d->ledgerInstances.end() && it->ka <= kEnd; ++it) {
            if (it->kb < k0)
                continue;
            const std::size_t a = std::max(it->ka, k0);
            const std::size_t b = std::min(it->kb, kEnd);
            for (std::size_t act = 0; act < A; ++act) {
                const std::size_t tr = d->demandTracked[act];
                if (tr == SIZE_MAX)
                    continue;
                const double* x = cols[d->tracked[tr].channel];
                double s = 2 * simd::sum(x + (a - k0), b - a + 1);
                if (it->ka >= k0)
                    s -= x[it->ka - k0];
                if (it->kb <= kEnd)
                    s -= x[it->kb - k0];
                st->ledger.emplace_back(static_cast<std::size_t>(it->task) * A + act, h * s);
            }
        }
    }
}

namespace {

//! Folds the per-channel stats of the blocks that follow into the running ones: sums add, the
//! first of equal peaks stays, exceedances keep their first time and their worst sample.
void foldTracked(const BlockStats& next, std::vector<double>& sum, std::vector<Peak>& max,
                 std::vector<Peak>& maxAbs, std::vector<Exceedance>& exceed) {
    for (std::size_t t = 0; t < sum.size(); ++t) {
        sum[t] += next.sum[t];
        if (next.max[t].value > max[t].value)
            max[t] = next.max[t];
        if (next.maxAbs[t].value > maxAbs[t].value)
            maxAbs[t] = next.maxAbs[t];
        const Exceedance& e = next.exceed[t];
        if (e.any) {
            Exceedance& g = exceed[t];
            if (!g.any) {
                g.any = true;
                g.first_time = e.first_time;
            }
            g.count += e.count;
            if (e.beyond > g.beyond) {
                g.beyond = e.beyond;
                g.max = e.max;
            }
        }
    }
}

} // namespace

void BlockStats::append(const BlockStats& b) {
    if (n == 0) {
        *this = b;
        return;
    }
    n += b.n;
    last = b.last;
    foldTracked(b, sum, max, maxAbs, exceed);
    // A task copy or a cycle that continues from the previous block has its entry among the
    // last few: add to it instead of growing the lists block by block.
    const std::size_t ledgerTail = ledger.size();
    for (const auto& [slot, J] : b.ledger) {
        bool found = false;
        for (std::size_t i = ledgerTail; i-- > 0 && ledgerTail - i <= 2 * b.ledger.size();)
            if (ledger[i].first == slot) {
                ledger[i].second += J;
                found = true;
                break;
            }
        if (!found)
            ledger.emplace_back(slot, J);
    }
    const std::size_t rangeTail = ranges.size();
    for (const Range& r : b.ranges) {
        bool found = false;
        for (std::size_t i = rangeTail; i-- > 0 && rangeTail - i <= 2 * b.ranges.size();)
            if (ranges[i].tracked == r.tracked && ranges[i].cycle == r.cycle) {
                ranges[i].min = std::min(ranges[i].min, r.min);
                ranges[i].max = std::max(ranges[i].max, r.max);
                found = true;
                break;
            }
        if (!found)
            ranges.push_back(r);
    }
}

void SummaryAccumulator::merge(const BlockStats& st) {
    if (!d->started) {
        d->first = st.first;
        d->started = true;
    }
    d->last = st.last;
    foldTracked(st, d->sum, d->max, d->maxAbs, d->exceed);
    for (const auto& [slot, J] : st.ledger)
        d->ledger[slot] += J;
    for (const BlockStats::Range& r : st.ranges) {
        auto [it, inserted] =
            d->ranges.emplace(std::make_pair(r.tracked, r.cycle), std::make_pair(r.min, r.max));
        if (!inserted) {
            it->second.first = std::min(it->second.first, r.min);
            it->second.second = std::max(it->second.second, r.max);
        }
    }
}

Summary SummaryAccumulator::finish(Messages& messages) const {
    Summary s;
    const Schedule& sch = d->schedule;
    const Machine& machine = *d->plan.machine.machine;
    s.cycle_time_s = sch.cycle_time_s;
    s.cycles = sch.cycles;
    s.duration_s = sch.end_time_s;
    const double h = 0.5 * sch.dt;
    auto integral = [&](std::size_t t) { return h * (2 * d->sum[t] - d->first[t] - d->last[t]); };

    std::vector<ActuatorSummary> acts(d->actuators.size());
    for (std::size_t a = 0; a < acts.size(); ++a) {
        acts[a].id = d->actuators[a];
        acts[a].label = d->actuatorLabels[a];
    }
    for (std::size_t t = 0; t < d->tracked.size(); ++t) {
        const ChannelSpec& spec = d->layout.specs[d->tracked[t].channel];
        if (spec.actuator.empty())
            continue;
        ActuatorSummary* a = nullptr;
        for (ActuatorSummary& x : acts)
            if (x.id == spec.actuator)
                a = &x;
        switch (spec.role) {
        case ChannelRole::Demand:
            a->energy_demand_J = integral(t);
            a->peak_demand = d->max[t];
            break;
        case ChannelRole::Recoverable:
            a->energy_recoverable_J = integral(t);
            break;
        case ChannelRole::Power:
            a->energy_power_J = integral(t);
            break;
        case ChannelRole::Force:
            a->peak_force = d->maxAbs[t];
            break;
        case ChannelRole::RodSpeed:
            a->peak_rod_speed = d->maxAbs[t];
            break;
        case ChannelRole::Torque:
            a->peak_torque = d->maxAbs[t];
            break;
        case ChannelRole::Pressure:
            a->peak_pressure = d->max[t];
            break;
        case ChannelRole::Length: {
            std::vector<CycleRange> ranges;
            double lo = kInf, hi = -kInf;
            for (const auto& [key, mm] : d->ranges) {
                if (key.first != t)
                    continue;
                ranges.push_back({key.second, mm.first, mm.second});
                lo = std::min(lo, mm.first);
                hi = std::max(hi, mm.second);
            }
            if (!ranges.empty()) {
                a->min_length_m = lo;
                a->max_length_m = hi;
                s.cylinder_ranges.emplace_back(spec.actuator, std::move(ranges));
            }
            break;
        }
        default:
            break;
        }
        if (d->exceed[t].any) {
            const Exceedance& e = d->exceed[t];
            const double sc = spec.scale;
            // Task active when the limit is first exceeded, for the GUI to select; at an instant
            // where one task ends and the next starts, the later-starting one governs (§3).
            int task = -1;
            double latest = -kInf;
            for (const TaskInstance& in : sch.instances)
                if (in.start_s <= e.first_time + kTimeEps && e.first_time <= in.end_s + kTimeEps &&
                    in.start_s > latest) {
                    task = in.task;
                    latest = in.start_s;
                }
            const ChannelLimit& lim = spec.limit;
            std::string range;
            if (lim.absolute)
                range = substitute(translate("Check", "beyond ±%1 %2"),
                                   {formatRounded(lim.upper * sc, 4), spec.unit});
            else if (!std::isfinite(lim.lower))
                range = substitute(translate("Check", "above %1 %2"),
                                   {formatRounded(lim.upper * sc, 4), spec.unit});
            else if (!std::isfinite(lim.upper))
                range = substitute(translate("Check", "below %1 %2"),
                                   {formatRounded(lim.lower * sc, 4), spec.unit});
            else
                range = substitute(translate("Check", "outside %1 … %2 %3"),
                                   {formatRounded(lim.lower * sc, 4),
                                    formatRounded(lim.upper * sc, 4), spec.unit});
            messages.add(
                {Severity::Warning,
                 substitute(
                     translate("Check", "%1 reaches %2 %3 at t = %4 s, %5 (%6; first at t = %7 s, "
                                        "%8 samples)"),
                     {translate("Channel", spec.label.c_str()), formatRounded(e.max.value * sc, 4),
                      spec.unit, formatRounded(e.max.time_s), range,
                      translate("Limit", lim.name.c_str()), formatRounded(e.first_time),
                      std::to_string(e.count)}),
                 task, lim.param.empty() ? std::string() : "machine." + lim.param, e.first_time,
                 "check.limit"});
        }
    }
    for (ActuatorSummary& a : acts)
        a.mean_demand_W = s.duration_s > 0 ? a.energy_demand_J / s.duration_s : 0;
    if (d->totalTracked != SIZE_MAX) {
        s.energy_demand_J = integral(d->totalTracked);
        s.peak_total_demand = d->max[d->totalTracked];
    }
    if (d->totalRecTracked != SIZE_MAX)
        s.energy_recoverable_J = integral(d->totalRecTracked);
    s.mean_power_W = s.duration_s > 0 ? s.energy_demand_J / s.duration_s : 0;
    s.energy_per_hour_J = s.mean_power_W * 3600;
    s.energy_per_cycle_J = s.cycles > 0 ? s.energy_demand_J / s.cycles : 0;

    // Cylinder length range per cycle (plan check).
    for (const auto& cylinder : s.cylinder_ranges) {
        const std::string& id = cylinder.first; // not a structured binding: captured below
        const std::vector<CycleRange>& ranges = cylinder.second;
        bool same = true;
        for (const CycleRange& r : ranges)
            same = same && std::fabs(r.min - ranges.front().min) < 1e-9 &&
                   std::fabs(r.max - ranges.front().max) < 1e-9;
        auto text = [&](const CycleRange& r) {
            return substitute(translate("Check", "%1 cylinder length %2 … %3 m (stroke used %4 m)"),
                              {id, formatRounded(r.min, 4), formatRounded(r.max, 4),
                               formatRounded(r.max - r.min > 1e-9 ? r.max - r.min : 0.0, 4)});
        };
        if (same || ranges.size() == 1) {
            messages.add({Severity::Info,
                          text(ranges.front()) +
                              (ranges.size() > 1
                                   ? substitute(translate("Check", " in each of the %1 cycles"),
                                                {std::to_string(ranges.size())})
                                   : translate("Check", " in the cycle")),
                          -1, "", std::nullopt, "check.cylinder_range"});
        } else {
            for (std::size_t i = 0; i < ranges.size() && i < 5; ++i)
                messages.add({Severity::Info,
                              text(ranges[i]) + substitute(translate("Check", " in cycle %1"),
                                                           {std::to_string(ranges[i].cycle + 1)}),
                              -1, "", std::nullopt, "check.cylinder_range"});
            if (ranges.size() > 5)
                messages.add(
                    {Severity::Info,
                     substitute(
                         translate("Check",
                                   "%1 cylinder: %2 more cycles (all of them in the summary JSON)"),
                         {id, std::to_string(ranges.size() - 5)}),
                     -1, "", std::nullopt, "check.cylinder_range"});
        }
    }

    // Per task.
    const auto dofs = machine.dofs();
    s.tasks.reserve(d->plan.tasks.size());
    for (std::size_t i = 0; i < d->plan.tasks.size(); ++i) {
        const Task& t = d->plan.tasks[i];
        const ScheduledTask& st = sch.tasks[i];
        TaskSummary ts;
        ts.task = static_cast<int>(i);
        ts.name = t.name;
        ts.start_s = st.first_start_s;
        ts.end_s = st.last_end_s;
        ts.set_duration_s = t.duration_s.value_or(0);
        ts.duration_s = st.duration_s;
        if (st.dof >= 0) {
            ts.velocity_unit = std::string(dofUnit(dofs[static_cast<std::size_t>(st.dof)].kind, 1));
            ts.set_velocity = t.velocity_max;
            ts.velocity = st.motion.profile.velocity;
            ts.set_ramp = t.ramp;
            ts.ramp = st.motion.profile.rampFraction();
            switch (st.motion.rule) {
            case MotionRule::Extended:
                ts.adjustment = translate("Summary", "duration extended (Eq. 2)");
                break;
            case MotionRule::SlowedDown:
                ts.adjustment = translate("Summary", "velocity reduced (Eq. 3)");
                break;
            case MotionRule::Triangle:
                ts.adjustment = translate("Summary", "triangle, velocity reduced");
                break;
            case MotionRule::Unreachable:
                ts.adjustment =
                    translate("Summary", "unreachable: default ramp, duration extended");
                break;
            case MotionRule::DerivedRamp:
                ts.adjustment = translate("Summary", "ramp derived");
                break;
            default:
                break;
            }
            if (st.motion.accel_limited)
                ts.adjustment += (ts.adjustment.empty() ? "" : "; ") +
                                 translate("Summary", "a_max: ramps lengthened");
        }
        const std::size_t A = d->actuators.size();
        ts.energy_J.assign(A, 0.0);
        for (std::size_t a = 0; a < A; ++a) {
            ts.energy_J[a] = d->ledger[i * A + a];
            ts.energy_total_J += ts.energy_J[a];
        }
        s.tasks.push_back(std::move(ts));
    }
    s.actuators = std::move(acts);
    return s;
}

} // namespace lpg
