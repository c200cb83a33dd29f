// The in-process parts of `lpg-cli run` besides the computation (scripts/startup_timing.sh
// measures the whole process): the machine presets and powertrain defaults read from the data
// directory, the plan file read and parsed, and the 8-hour shift's schedule alone.

#include "benchplans.h"

#include "io/files.h"
#include "io/library.h"
#include "plan/planvalidator.h"
#include "schedule/scheduler.h"
#include "json/jsonparser.h"

#include <benchmark/benchmark.h>

using namespace lpg;

namespace {

void BM_LoadPresets(benchmark::State& state) {
    for (auto _ : state) {
        Messages m;
        PresetCatalog presets = io::loadPresets(m);
        benchmark::DoNotOptimize(presets.ids().size());
    }
}
BENCHMARK(BM_LoadPresets)->Unit(benchmark::kMicrosecond);

void BM_LoadPowertrainDefaults(benchmark::State& state) {
    for (auto _ : state) {
        Messages m;
        pt::PowertrainDefaults defaults = io::loadPowertrainDefaults(m);
        benchmark::DoNotOptimize(defaults.size());
    }
}
BENCHMARK(BM_LoadPowertrainDefaults)->Unit(benchmark::kMicrosecond);

//! The machine files alone: read and parsed as JSON (no machines built).
void BM_ParsePresetFiles(benchmark::State& state) {
    std::vector<std::string> texts;
    for (const char* id : {"excavator_20t", "forest_forwarder_crane", "forklift_2_5t",
                           "material_handler_35t", "tractor_120kw", "wheel_loader_19t"}) {
        std::string error;
        if (auto t = io::readFile(io::dataDirectory() + "/machines/" + id + ".json", error))
            texts.push_back(*t);
    }
    for (auto _ : state)
        for (const std::string& t : texts) {
            json::ParseResult r = json::parse(t);
            benchmark::DoNotOptimize(r.value.isNull());
        }
}
BENCHMARK(BM_ParsePresetFiles)->Unit(benchmark::kMicrosecond);

void BM_LoadPlanFile(benchmark::State& state) {
    Messages m;
    const PresetCatalog presets = io::loadPresets(m);
    const std::string path = io::examplePlanPath("material_handler_cycle");
    for (auto _ : state) {
        io::LoadedPlan l = io::loadPlanFile(path, presets);
        benchmark::DoNotOptimize(l.plan.tasks.size());
    }
}
BENCHMARK(BM_LoadPlanFile)->Unit(benchmark::kMicrosecond);

//! The 8-hour shift's plan check and schedule (part of every compute()).
void BM_Schedule8h(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(8);
    for (auto _ : state) {
        Messages check = validatePlan(plan);
        Schedule s = schedulePlan(plan, {});
        benchmark::DoNotOptimize(s.samples);
    }
}
BENCHMARK(BM_Schedule8h)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
