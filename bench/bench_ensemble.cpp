// Ensembles (variability.md; issue goal): a 1000-variant ensemble of material_handler_cycle
// (about 3.1 M samples in all) should cost at most 3× the 8-hour single-plan summary of about
// the same sample count, with memory flat in N. Both sides use every core.

#include "benchplans.h"

#include "profile/compute.h"
#include "variability/ensemble.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

using namespace lpg;

namespace {

double maxRssMB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void BM_Single8hSummary(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(8);
    ComputeOptions opt;
    opt.keep_profile = false;
    std::size_t samples = 0;
    for (auto _ : state) {
        Computation c = compute(plan, opt);
        samples = c.schedule.samples;
        benchmark::DoNotOptimize(c.summary.energy_demand_J);
    }
    state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_Single8hSummary)->Unit(benchmark::kMillisecond)->UseRealTime();

//! Arg: N. The counters give the samples of all variants and the peak RSS so far (run the
//! benchmark alone per N, --benchmark_filter, to read the RSS of that N).
void BM_EnsembleCycle(benchmark::State& state) {
    Plan plan = bench::shiftPlan(0);
    plan.cycle_repeats = 1;
    var::EnsembleOptions opt;
    opt.variants = static_cast<std::uint64_t>(state.range(0));
    const var::Settings settings;
    double samples = 0;
    for (auto _ : state) {
        Messages m;
        const var::Ensemble e = var::runEnsemble(plan, settings, opt, m);
        if (m.hasErrors() || e.failed() > 0)
            state.SkipWithError("ensemble has errors");
        samples = 0;
        for (const var::Record& r : e.records)
            samples += r.values[0] / plan.sample_interval_s;
        benchmark::DoNotOptimize(e.records.data());
    }
    state.counters["samples"] = samples;
    state.counters["maxrss_MB"] = maxRssMB();
}
BENCHMARK(BM_EnsembleCycle)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
