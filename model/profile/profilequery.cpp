#include "profilequery.h"

#include "machines/machine.h"
#include "schedule/scheduler.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lpg {

namespace {

//! k clamped to 0 … samples − 1 (samples > 0).
std::size_t clampSample(double k, std::size_t samples) {
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(samples - 1)));
}

} // namespace

double gridEnd(double dt, std::size_t samples) {
    return samples == 0 ? 0 : static_cast<double>(samples - 1) * dt;
}

std::size_t nearestSample(double t, double dt, std::size_t samples) {
    return samples == 0 ? 0 : clampSample(std::round(t / dt), samples);
}

std::size_t sampleAtOrBefore(double t, double dt, std::size_t samples) {
    return samples == 0 ? 0 : clampSample(std::floor(t / dt + 1e-9), samples);
}

std::size_t sampleAtOrAfter(double t, double dt, std::size_t samples) {
    return samples == 0 ? 0 : clampSample(std::ceil(t / dt - 1e-9), samples);
}

double profileEnd(const Profile& p) {
    return gridEnd(p.dt, p.size);
}

std::size_t nearestSample(const Profile& p, double t) {
    return nearestSample(t, p.dt, p.size);
}

std::size_t sampleAtOrBefore(const Profile& p, double t) {
    return sampleAtOrBefore(t, p.dt, p.size);
}

std::size_t sampleAtOrAfter(const Profile& p, double t) {
    return sampleAtOrAfter(t, p.dt, p.size);
}

double sampleTime(const Profile& p, std::size_t k) {
    return static_cast<double>(k) * p.dt;
}

double channelValue(const Profile& p, std::size_t channel, std::size_t k) {
    return p.columns[channel][static_cast<Eigen::Index>(k)];
}

double displayValue(const Profile& p, std::size_t channel, std::size_t k) {
    return channelValue(p, channel, k) * p.layout.specs[channel].scale;
}

double channelValueAt(const Profile& p, std::size_t channel, double t) {
    return channelValue(p, channel, nearestSample(p, t));
}

const std::string& activeTaskSet(const Profile& p, std::size_t k) {
    static const std::string none;
    if (p.active.runs.empty())
        return none;
    return p.active.sets[p.active.setAt(k)];
}

// --- TaskWindows ------------------------------------------------------------------------------

TaskWindows::TaskWindows(const Schedule& schedule, double end)
    : windows_(schedule.tasks.size())
    , end_(end) {
    for (const TaskInstance& i : schedule.instances)
        if (i.task >= 0 && static_cast<std::size_t>(i.task) < windows_.size())
            windows_[static_cast<std::size_t>(i.task)].emplace_back(i.start_s, i.end_s);
    for (auto& w : windows_)
        std::sort(w.begin(), w.end());
}

const std::vector<TaskWindows::Window>& TaskWindows::windows(int task) const {
    static const std::vector<Window> none;
    if (task < 0 || static_cast<std::size_t>(task) >= windows_.size())
        return none;
    return windows_[static_cast<std::size_t>(task)];
}

std::vector<int> TaskWindows::activeAt(double t) const {
    std::vector<int> tasks;
    for (std::size_t task = 0; task < windows_.size(); ++task) {
        const auto& w = windows_[task];
        // The last window starting at or before t.
        auto it = std::upper_bound(w.begin(), w.end(),
                                   std::make_pair(t, std::numeric_limits<double>::infinity()));
        if (it == w.begin())
            continue;
        --it;
        if (t >= it->first && (t < it->second || (t == it->second && t >= end_)))
            tasks.push_back(static_cast<int>(task));
    }
    return tasks;
}

// --- pose state -------------------------------------------------------------------------------

int positionChannel(const ChannelLayout& layout, std::string_view dof) {
    for (std::size_t c = 0; c < layout.specs.size(); ++c)
        if (layout.specs[c].role == ChannelRole::Position && layout.specs[c].dof == dof)
            return static_cast<int>(c);
    return -1;
}

PoseState poseState(const Profile& p, const Machine& machine, std::size_t k) {
    const auto dofs = machine.dofs();
    PoseState s;
    s.q.resize(dofs.size());
    const bool samples = p.size > 0 && !p.columns.empty();
    for (std::size_t d = 0; d < dofs.size(); ++d) {
        const int c = samples ? positionChannel(p.layout, dofs[d].id) : -1;
        s.q[d] = c >= 0 ? channelValue(p, static_cast<std::size_t>(c), k)
                        : machine.defaultPose(static_cast<int>(d)) * dofToSI(dofs[d].kind);
    }
    if (samples)
        s.payload_kg = channelValue(p, p.layout.payload, k);
    return s;
}

PoseState poseStateAt(const Profile& p, const Machine& machine, double t) {
    return poseState(p, machine, nearestSample(p, t));
}

std::vector<CycleFigures> cycleFigures(const Profile& p, double cycleTime_s, int cycles) {
    std::vector<CycleFigures> out;
    if (cycles < 2 || !(cycleTime_s > 0) || !p.layout.hasTotals() || p.columns.empty() ||
        p.size == 0)
        return out;
    out.resize(static_cast<std::size_t>(cycles));
    for (int c = 0; c < cycles; ++c)
        out[static_cast<std::size_t>(c)].cycle = c + 1;
    const double* d = p.columns[p.layout.total_demand].data();
    auto cycleOf = [&](double t) {
        return static_cast<std::size_t>(
            std::clamp(static_cast<int>(std::floor(t / cycleTime_s)), 0, cycles - 1));
    };
    for (std::size_t k = 0; k < p.size; ++k) {
        const double t = static_cast<double>(k) * p.dt;
        CycleFigures& c = out[cycleOf(t)];
        c.peak_demand_W = std::max(c.peak_demand_W, d[k]);
        if (k + 1 < p.size)
            out[cycleOf(t + 0.5 * p.dt)].energy_demand_J += 0.5 * p.dt * (d[k] + d[k + 1]);
    }
    return out;
}

} // namespace lpg
