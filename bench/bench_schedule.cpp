// Schedule and sample an 8-hour material-handler shift at Δt = 0.01 s (issue: < 50 ms,
// ≤ 8 bytes per sample per channel). Kinematic channels only: per DOF value, rate and
// acceleration, plus the payload and the time column, stored column-wise.

#include "benchplans.h"

#include "core/memory.h"
#include "core/parallel.h"
#include "plan/planvalidator.h"
#include "schedule/scheduler.h"

#include <Eigen/Core>
#include <benchmark/benchmark.h>

using namespace lpg;

namespace {

struct KinematicColumns {
    std::vector<Eigen::ArrayXd> columns;
    void allocate(std::size_t dofs, std::size_t n) {
        columns.assign(3 * dofs + 2, Eigen::ArrayXd());
        for (auto& c : columns)
            resizeColumn(c, static_cast<Eigen::Index>(n)); // as the profile's columns
    }
    std::size_t bytes() const {
        std::size_t b = 0;
        for (const auto& c : columns)
            b += static_cast<std::size_t>(c.size()) * sizeof(double);
        return b;
    }
};

void sampleAll(const Schedule& s, KinematicColumns& k, unsigned threads) {
    const std::size_t B = 65536;
    const std::size_t blocks = (s.samples + B - 1) / B;
    parallelFor(blocks, threads, [&](std::size_t b) {
        const std::size_t k0 = b * B;
        const std::size_t n = std::min(B, s.samples - k0);
        double* time = k.columns[0].data() + k0;
        for (std::size_t i = 0; i < n; ++i)
            time[i] = static_cast<double>(k0 + i) * s.dt;
        for (std::size_t d = 0; d < s.timelines.size(); ++d)
            s.timelines[d].sample(k0, n, s.dt, k.columns[1 + 3 * d].data() + k0,
                                  k.columns[2 + 3 * d].data() + k0,
                                  k.columns[3 + 3 * d].data() + k0);
        s.payload.sample(k0, n, s.dt, k.columns.back().data() + k0);
    });
}

void BM_ScheduleAndSample8h(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(8);
    const unsigned threads = static_cast<unsigned>(state.range(0));
    const bool reuse = state.range(1) != 0;
    KinematicColumns cols;
    std::size_t samples = 0;
    for (auto _ : state) {
        Schedule s = schedulePlan(plan);
        if (!reuse || cols.columns.empty())
            cols.allocate(s.timelines.size(), s.samples);
        sampleAll(s, cols, threads);
        samples = s.samples;
        benchmark::DoNotOptimize(cols.columns[1].data());
        benchmark::ClobberMemory();
        if (!reuse)
            cols.columns.clear();
    }
    if (cols.columns.empty())
        cols.allocate(plan.machine.machine->dofs().size(), samples);
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["channels"] = static_cast<double>(cols.columns.size());
    state.counters["bytes_per_sample_per_channel"] = static_cast<double>(cols.bytes()) /
                                                     static_cast<double>(samples) /
                                                     static_cast<double>(cols.columns.size());
}
// Args: threads, reuse buffers (0 = allocate every iteration, as a fresh computation does).
BENCHMARK(BM_ScheduleAndSample8h)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond);

void BM_ScheduleOnly8h(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(8);
    for (auto _ : state) {
        Schedule s = schedulePlan(plan);
        benchmark::DoNotOptimize(s.samples);
    }
}
BENCHMARK(BM_ScheduleOnly8h)->Unit(benchmark::kMillisecond);

//! A plan of `n` tasks as JSON text: boom and arm moves that append, swings that run
//! simultaneously with them, waits and repeated copies — every scheduling rule at scale.
std::string bigPlanText(int n) {
    std::string t =
        R"({"format": "lpg-plan", "version": 1, "name": "scale", )"
        R"("machine": {"preset": "material_handler_35t"}, "initial_pose": {"boom": 45, "arm": 90, "swing": 0}, )"
        R"("task_list": [)";
    for (int i = 0; i < n; ++i) {
        if (i)
            t += ',';
        switch (i % 5) {
        case 0:
            t +=
                R"({"task": "boom_lift", "params": {"time_ini": "append", "duration": 3, "value_ini": 45, "value_fin": 60, "velocity_max": 8, "load": 1000}})";
            break;
        case 1:
            t +=
                R"({"task": "rotate", "params": {"time_ini": "simultan", "duration": 4, "value_ini": 0, "value_fin": 30, "velocity_max": 12, "ramp %": 0.3}})";
            break;
        case 2:
            t +=
                R"({"task": "boom_lower", "params": {"time_ini": "append", "duration": 3, "value_ini": 60, "value_fin": 45, "velocity_max": 8, "load": 0}})";
            break;
        case 3:
            t +=
                R"({"task": "rotate", "task_repeats": 2, "params": {"time_ini": "append", "duration": 2, "value_ini": 30, "value_fin": 0, "velocity_max": 20}})";
            break;
        default:
            t += R"({"task": "wait", "params": {"time_ini": "append", "duration": 1}})";
        }
    }
    t += "]}";
    return t;
}

//! Issue goal: a plan of 100 000 tasks schedules in under a second (no quadratic steps).
void BM_ParseValidateSchedule(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    const std::string text = bigPlanText(n);
    Messages m;
    const PresetCatalog presets = io::loadPresets(m);
    std::size_t jumps = 0;
    for (auto _ : state) {
        io::LoadedPlan l = io::parsePlanText(text, "bench", presets);
        const Messages v = validatePlan(l.plan);
        Schedule s = schedulePlan(l.plan);
        if (!l.ok() || v.hasErrors() || !s.ok())
            state.SkipWithError("the generated plan has errors");
        jumps = s.messages.count(Severity::Warning);
        benchmark::DoNotOptimize(s.end_time_s);
    }
    state.counters["tasks"] = n;
    state.counters["MB_json"] = static_cast<double>(text.size()) / 1e6;
    state.counters["warnings"] = static_cast<double>(jumps);
}
BENCHMARK(BM_ParseValidateSchedule)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
