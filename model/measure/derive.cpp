#include "measure/derive.h"

#include "core/numberformat.h"
#include "core/text.h"
#include "machines/machine.h"
#include "measure/compare.h"
#include "profile/compute.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lpg::meas {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kJoinGap_s = 0.2, kMinStretch_s = 0.3, kWiden_s = 1.0;
constexpr double kHold_s = 0.5; //!< stillness averaged for the hold values [s]

double sse(const Trapezoid& m, const std::vector<double>& y, std::size_t k0, double dt) {
    double s = 0;
    for (std::size_t k = 0; k < y.size(); ++k)
        if (std::isfinite(y[k])) {
            const double e = m.at(static_cast<double>(k0 + k) * dt) - y[k];
            s += e * e;
        }
    return s;
}

//! Centred moving average over `w` samples (odd), of the finite values.
std::vector<double> smooth(const std::vector<double>& x, std::size_t w) {
    const std::size_t h = w / 2, n = x.size();
    std::vector<double> out(n, kNaN);
    std::vector<double> sum(n + 1, 0.0), cnt(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const bool ok = std::isfinite(x[i]);
        sum[i + 1] = sum[i] + (ok ? x[i] : 0.0);
        cnt[i + 1] = cnt[i] + (ok ? 1.0 : 0.0);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t a = i >= h ? i - h : 0, b = std::min(n, i + h + 1);
        const double c = cnt[b] - cnt[a];
        if (c > 0)
            out[i] = (sum[b] - sum[a]) / c;
    }
    return out;
}

double meanOf(const std::vector<double>& x, std::size_t a, std::size_t b) {
    double s = 0, n = 0;
    for (std::size_t i = a; i < b && i < x.size(); ++i)
        if (std::isfinite(x[i])) {
            s += x[i];
            n += 1;
        }
    return n > 0 ? s / n : kNaN;
}

double medianOf(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty())
        return kNaN;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

struct Stretch {
    std::size_t a, b; //!< samples [a, b)
};

} // namespace

double Trapezoid::at(double t) const {
    const double tau = t - start;
    if (tau <= 0)
        return from;
    if (tau >= duration)
        return to;
    const double S = to - from;
    const double Ta = ramp * duration;
    const double v = S / (duration - Ta);
    const double a = v / Ta;
    if (tau < Ta)
        return from + 0.5 * a * tau * tau;
    if (tau <= duration - Ta)
        return from + 0.5 * a * Ta * Ta + v * (tau - Ta);
    const double rest = duration - tau;
    return to - 0.5 * a * rest * rest;
}

Trapezoid fitTrapezoid(const std::vector<double>& y, std::size_t k0, double dt, Trapezoid m) {
    // Pattern search over (start, end, ramp): start and end are nearly independent where start
    // and duration are not. Each step tries ± on every coordinate, and halves when none helps.
    m.ramp = std::clamp(m.ramp, 0.05, 0.5);
    m.duration = std::max(m.duration, 4 * dt);
    double x[3] = {m.start, m.start + m.duration, m.ramp};
    const auto model = [&](const double* p) {
        return Trapezoid{p[0], p[1] - p[0], p[2], m.from, m.to};
    };
    double best = sse(model(x), y, k0, dt);
    double steps[3] = {std::max(0.1, 10 * dt), std::max(0.1, 10 * dt), 0.05};
    for (int iter = 0; iter < 4000 && (steps[0] > 1e-5 || steps[2] > 1e-5); ++iter) {
        bool improved = false;
        for (int p = 0; p < 3; ++p)
            for (double sign : {-1.0, 1.0}) {
                double t[3] = {x[0], x[1], x[2]};
                t[p] += sign * steps[p];
                t[2] = std::clamp(t[2], 0.05, 0.5);
                if (t[1] - t[0] < 4 * dt)
                    continue;
                const double e = sse(model(t), y, k0, dt);
                if (e < best) {
                    best = e;
                    std::copy(t, t + 3, x);
                    improved = true;
                }
            }
        if (!improved)
            for (double& s : steps)
                s /= 2;
    }
    return model(x);
}

Derivation derivePlan(const Log& log, const LogMap& map, const MachineRef& machineRef,
                      const DeriveOptions& options, Messages& messages) {
    Derivation d;
    Plan& plan = d.plan;
    plan.machine = machineRef;
    plan.sample_interval_s = options.dt;
    const std::string file = log.path.substr(log.path.find_last_of('/') + 1);
    plan.name = substitute(translate("Measurements", "Derived from %1"), {file});
    const Machine* machine = machineRef.machine.get();
    if (!machine || log.rows() < 2)
        return d;
    const double dt = options.dt;
    const std::size_t N = static_cast<std::size_t>(std::floor(log.time.back() / dt + 1e-9)) + 1;
    const auto channelIndex = [&](std::string_view name) -> int {
        for (std::size_t i = 0; i < map.channels.size(); ++i)
            if (map.channels[i].channel == name)
                return static_cast<int>(i);
        return -1;
    };
    std::vector<double> payload;
    if (const int p = channelIndex("payload_kg"); p >= 0)
        payload = resample(log.time, log.values[static_cast<std::size_t>(p)], dt, N, 1.0);
    struct Motion {
        Task task;
        double start, end;
    };
    std::vector<Motion> motions;
    const auto dofs = machine->dofs();
    const auto kinds = machine->taskKinds();
    for (std::size_t j = 0; j < dofs.size(); ++j) {
        const DofInfo& dof = dofs[j];
        const int ci = channelIndex(dof.value_name);
        if (ci < 0)
            continue;
        const bool angle = dof.kind == DofKind::Angle;
        const double minMove = angle ? 0.5 : 0.005;
        const double vMin = angle ? 0.5 : 0.005;
        const std::vector<double> y =
            resample(log.time, log.values[static_cast<std::size_t>(ci)], dt, N, 1.0);
        const std::size_t w =
            std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(options.smooth_s / dt))) |
            1u;
        const std::vector<double> s = smooth(y, w);
        std::vector<double> v(N, 0.0);
        double vmax = 0;
        for (std::size_t k = 1; k + 1 < N; ++k) {
            v[k] = (s[k + 1] - s[k - 1]) / (2 * dt);
            if (std::isfinite(v[k]))
                vmax = std::max(vmax, std::fabs(v[k]));
            else
                v[k] = 0;
        }
        const double thr = std::max(options.threshold_fraction * vmax, vMin);
        // Moving stretches, joined across short pauses, short ones dropped.
        std::vector<Stretch> runs;
        for (std::size_t k = 0; k < N;) {
            if (std::fabs(v[k]) <= thr) {
                ++k;
                continue;
            }
            std::size_t e = k;
            while (e < N && std::fabs(v[e]) > thr)
                ++e;
            if (!runs.empty() && static_cast<double>(k - runs.back().b) * dt < kJoinGap_s)
                runs.back().b = e;
            else
                runs.push_back({k, e});
            k = e;
        }
        std::vector<Stretch> stretches;
        for (const Stretch& r : runs)
            if (static_cast<double>(r.b - r.a) * dt >= kMinStretch_s)
                stretches.push_back(r);
        const std::size_t hold = static_cast<std::size_t>(std::lround(kHold_s / dt));
        // The hold values: one per stillness (before the first stretch, between two, after the
        // last), so that a motion starts where the previous one of its joint ended. A stretch
        // that moves less than the minimum is dropped and its stillnesses joined.
        const auto holds = [&](const std::vector<Stretch>& st) {
            std::vector<double> h(st.size() + 1, kNaN);
            for (std::size_t i = 0; i <= st.size(); ++i) {
                const std::size_t a0 = i > 0 ? st[i - 1].b : 0;
                const std::size_t b0 = i < st.size() ? st[i].a : N;
                // The stillness without its first and last 0.1 s (the ends of the motions),
                // at most kHold_s on the side of a motion that is averaged.
                const std::size_t edge =
                    std::min((b0 - a0) / 4, static_cast<std::size_t>(std::lround(0.1 / dt)));
                std::size_t lo = a0 + (i > 0 ? edge : 0), hi = b0 - (i < st.size() ? edge : 0);
                if (i == 0 && hi > lo + hold)
                    lo = hi - hold; // before the first motion: its last 0.5 s
                if (i == st.size() && hi > lo + hold)
                    hi = lo + hold; // after the last: its first 0.5 s
                h[i] = meanOf(s, lo, std::max(lo + 1, hi));
                if (!std::isfinite(h[i]))
                    h[i] = s[std::min(a0, N - 1)];
            }
            return h;
        };
        std::vector<double> h = holds(stretches);
        {
            std::vector<Stretch> kept;
            for (std::size_t i = 0; i < stretches.size(); ++i)
                if (std::isfinite(h[i]) && std::isfinite(h[i + 1]) &&
                    std::fabs(h[i + 1] - h[i]) >= minMove)
                    kept.push_back(stretches[i]);
            if (kept.size() != stretches.size()) {
                stretches = std::move(kept);
                h = holds(stretches);
            }
        }
        DerivedJoint joint{std::string(dof.id), std::string(dof.value_name), 0, 0};
        // Four decimals (0.0001° or 0.1 mm, 0.1 ms): far below what a log resolves.
        const auto round4 = [](double x) { return std::round(x * 1e4) / 1e4; };
        // The initial pose: the hold before the first motion (the first smoothed value).
        if (std::isfinite(h[0]))
            plan.initial_pose.push_back({std::string(dof.id), round4(h[0])});
        for (std::size_t i = 0; i < stretches.size(); ++i) {
            const Stretch& r = stretches[i];
            const std::size_t prevEnd = i > 0 ? stretches[i - 1].b : 0;
            const std::size_t nextStart = i + 1 < stretches.size() ? stretches[i + 1].a : N;
            const double from = round4(h[i]), to = round4(h[i + 1]);
            // Fit window: the stretch widened by 1 s, not past the middle of the stillness.
            const std::size_t widen = static_cast<std::size_t>(std::lround(kWiden_s / dt));
            const std::size_t lo = std::max(
                {r.a > widen ? r.a - widen : 0, i > 0 ? (prevEnd + r.a) / 2 : std::size_t{0}});
            const std::size_t hi =
                std::min({r.b + widen, i + 1 < stretches.size() ? (r.b + nextStart) / 2 : N, N});
            const std::vector<double> window(y.begin() + static_cast<long>(lo),
                                             y.begin() + static_cast<long>(hi));
            const double len = static_cast<double>(r.b - r.a) * dt;
            Trapezoid guess{static_cast<double>(r.a) * dt - 0.1 * len, 1.2 * len, 0.25, from, to};
            const Trapezoid m = fitTrapezoid(window, lo, dt, guess);
            // The task kind of this joint and direction.
            const int dir = to > from ? 1 : -1;
            const TaskKind* kind = nullptr;
            for (const TaskKind& k : kinds)
                if (k.dof == static_cast<int>(j) && (k.direction == dir || k.direction == 0) &&
                    (!kind || k.direction == dir))
                    kind = &k;
            if (!kind)
                continue;
            Task t;
            t.name = std::string(kind->name);
            t.start = StartMode::Absolute;
            t.time_ini_s = std::max(0.0, round4(std::round(m.start / dt) * dt));
            t.duration_s = round4(m.duration);
            t.value_ini = from;
            t.value_fin = to;
            t.ramp = round4(m.ramp);
            // Not rounded: D, r and S give it exactly, or the plan check would adjust it.
            t.velocity_max =
                std::fabs(*t.value_fin - *t.value_ini) / (*t.duration_s * (1 - *t.ramp));
            double load = 0;
            if (!payload.empty()) {
                const std::size_t a = static_cast<std::size_t>(std::max(0.0, m.start / dt));
                const std::size_t b = std::min(
                    N, static_cast<std::size_t>(std::max(0.0, (m.start + m.duration) / dt)) + 1);
                if (b > a)
                    load = std::max(
                        0.0, medianOf(std::vector<double>(payload.begin() + static_cast<long>(a),
                                                          payload.begin() + static_cast<long>(b))));
                if (!std::isfinite(load))
                    load = 0;
            }
            t.load_kg = std::round(load * 10) / 10;
            motions.push_back({t, t.time_ini_s, t.time_ini_s + *t.duration_s});
            ++joint.motions;
        }
        d.joints.push_back(joint);
    }
    if (payload.empty())
        messages.add({Severity::Info,
                      translate("Measurements", "no payload_kg channel is mapped: every task's "
                                                "load is 0"),
                      -1, "load", std::nullopt, "derive.load"});
    std::stable_sort(motions.begin(), motions.end(),
                     [](const Motion& a, const Motion& b) { return a.start < b.start; });
    double latestEnd = 0, previousStart = -1;
    for (Motion& m : motions) {
        if (options.relative) {
            if (previousStart >= 0 && std::fabs(m.start - previousStart) <= 0.1 + 1e-9) {
                m.task.start = StartMode::Simultaneous;
            } else if (std::fabs(m.start - latestEnd) <= 0.1 + 1e-9) {
                m.task.start = StartMode::Append;
            } else if (m.start > latestEnd + 0.5) {
                Task wait;
                wait.name = "wait";
                wait.start = StartMode::Append;
                wait.duration_s = std::round((m.start - latestEnd) * 1e4) / 1e4;
                plan.tasks.push_back(wait);
                m.task.start = StartMode::Append;
                latestEnd = m.start;
            }
        }
        previousStart = m.start;
        latestEnd = std::max(latestEnd, m.end);
        plan.tasks.push_back(m.task);
    }
    // Every joint's RMSE against the derived plan's own trace.
    ComputeOptions opt;
    opt.keep_profile = true;
    const Computation c = compute(plan, opt);
    messages.append(c.messages);
    if (!c.ok())
        return d;
    for (DerivedJoint& j : d.joints) {
        const int ci = channelIndex(j.channel);
        const std::vector<double> y =
            resample(log.time, log.values[static_cast<std::size_t>(ci)], dt, N, 1.0);
        const Eigen::ArrayXd sim = c.profile.display(j.channel);
        double se = 0, n = 0;
        for (std::size_t k = 0; k < y.size() && k < static_cast<std::size_t>(sim.size()); ++k)
            if (std::isfinite(y[k])) {
                const double e = sim[static_cast<Eigen::Index>(k)] - y[k];
                se += e * e;
                n += 1;
            }
        j.rmse = n > 0 ? std::sqrt(se / n) : kNaN;
    }
    return d;
}

} // namespace lpg::meas
