// Display decimation (model/profile/decimate.h) on the 1-hour material-handler shift at
// Δt = 0.01 s (360 000 samples): min/max per pixel column of one channel, for the whole plan
// and for a zoomed window, at chart widths of 800 and 2000 pixels; and every chart channel
// of a redraw (what the chart panel does after each edit).

#include "benchplans.h"

#include "profile/compute.h"
#include "profile/decimate.h"

#include <benchmark/benchmark.h>

using namespace lpg;

namespace {

const Computation& shift() {
    static const Computation c = [] {
        Computation r = compute(bench::shiftPlan(1));
        if (!r.ok()) {
            std::fprintf(stderr, "the benchmark plan has errors\n");
            std::exit(1);
        }
        return r;
    }();
    return c;
}

std::span<const double> column(std::size_t c) {
    const auto& col = shift().profile.columns[c];
    return {col.data(), static_cast<std::size_t>(col.size())};
}

// Args: pixel columns, window in per mille of the plan (1000 = all of it).
void BM_DecimateOneChannel(benchmark::State& state) {
    const Profile& p = shift().profile;
    const auto columns = static_cast<std::size_t>(state.range(0));
    const double window = static_cast<double>(state.range(1)) / 1000.0;
    const double end = static_cast<double>(p.size - 1) * p.dt;
    const SampleRange r = sampleRange(0.3 * end * (1 - window),
                                      0.3 * end * (1 - window) + window * end, p.dt, p.size);
    const std::span<const double> v = column(p.layout.total_demand);
    std::vector<std::size_t> out;
    for (auto _ : state) {
        decimateMinMax(v, r, columns, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["samples_in"] = static_cast<double>(r.size());
    state.counters["points_out"] = static_cast<double>(out.size());
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(r.size()));
}
BENCHMARK(BM_DecimateOneChannel)
    ->Args({800, 1000})
    ->Args({2000, 1000})
    ->Args({2000, 100})
    ->Args({2000, 10})
    ->Unit(benchmark::kMicrosecond);

// Every DOF value and rate, every force, demand and recoverable channel and the totals over
// the whole plan at 1200 pixels: the decimation work of one chart redraw.
void BM_DecimateRedraw(benchmark::State& state) {
    const Profile& p = shift().profile;
    std::vector<std::size_t> channels;
    for (std::size_t c = 0; c < p.layout.specs.size(); ++c) {
        const ChannelRole role = p.layout.specs[c].role;
        if (role == ChannelRole::Position || role == ChannelRole::Velocity ||
            role == ChannelRole::Force || role == ChannelRole::Demand ||
            role == ChannelRole::Recoverable || role == ChannelRole::TotalDemand ||
            role == ChannelRole::TotalRecoverable)
            channels.push_back(c);
    }
    const SampleRange r{0, p.size};
    std::vector<std::size_t> out;
    std::size_t points = 0;
    for (auto _ : state) {
        points = 0;
        for (std::size_t c : channels) {
            decimateMinMax(column(c), r, 1200, out);
            points += out.size();
            benchmark::DoNotOptimize(out.data());
        }
    }
    state.counters["channels"] = static_cast<double>(channels.size());
    state.counters["points_out"] = static_cast<double>(points);
    state.SetItemsProcessed(state.iterations() *
                            static_cast<std::int64_t>(r.size() * channels.size()));
}
BENCHMARK(BM_DecimateRedraw)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
