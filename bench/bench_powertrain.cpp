// The powertrain stage on the 8-hour material-handler shift (powertrain.md goals): the summary
// with one LS diesel variant at most 1.5× the actuator-only summary, each further variant at
// most 0.5× the mechanics. Compare BM_Powertrain8hSummary/0 (no variant) with /1, /2, /4.

#include "benchplans.h"

#include "profile/compute.h"

#include <benchmark/benchmark.h>

using namespace lpg;

namespace {

pt::PowertrainConfig variant(pt::Supply s, pt::Drive d, const char* id) {
    pt::PowertrainConfig c; // the material handler's defaults (§2.5)
    c.supply = s;
    c.drive = d;
    c.id = id;
    c.battery.E_nom_kWh = 300;
    return c;
}

std::vector<pt::PowertrainConfig> variants() {
    return {variant(pt::Supply::LoadSensing, pt::Drive::Diesel, "ls_diesel"),
            variant(pt::Supply::OpenCentre, pt::Drive::Diesel, "oc_diesel"),
            variant(pt::Supply::ElectroHydraulic, pt::Drive::DieselElectric, "eh_diesel_electric"),
            variant(pt::Supply::ElectroHydraulic, pt::Drive::Battery, "eh_battery")};
}

void BM_Powertrain8hSummary(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(8);
    ComputeOptions opt;
    opt.keep_profile = false;
    opt.threads = 2;
    const std::vector<pt::PowertrainConfig> all = variants();
    opt.powertrains.assign(all.begin(), all.begin() + state.range(0));
    for (auto _ : state) {
        Computation c = compute(plan, opt);
        if (!c.ok())
            state.SkipWithError("plan has errors");
        benchmark::DoNotOptimize(c.summary.energy_demand_J);
        benchmark::DoNotOptimize(c.powertrain.data());
    }
}
BENCHMARK(BM_Powertrain8hSummary)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

//! One variant alone (0 LS diesel, 1 OC diesel, 2 EH diesel-electric, 3 EH battery): what each
//! architecture costs on top of /0.
void BM_Powertrain8hVariant(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(8);
    ComputeOptions opt;
    opt.keep_profile = false;
    opt.threads = 2;
    opt.powertrains = {variants()[static_cast<std::size_t>(state.range(0))]};
    for (auto _ : state) {
        Computation c = compute(plan, opt);
        if (!c.ok())
            state.SkipWithError("plan has errors");
        benchmark::DoNotOptimize(c.powertrain.data());
    }
}
BENCHMARK(BM_Powertrain8hVariant)
    ->DenseRange(0, 3)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
