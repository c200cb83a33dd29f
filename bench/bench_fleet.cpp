// Fleets (fleet.md; issue goal ≤ 5 s): a 50-class scenario, every class with two bundled
// example plans and two powertrains (load-sensing diesel, load-sensing battery with a charging
// window), read, computed (the plans in parallel on every core) and turned into the annual
// figures and the hourly load curve of 2030 in Europe/Berlin by io::runFleetFile.
// Arg 0: the classes share their (plan, powertrain) jobs (8 distinct plan computations);
// Arg 1: every class's diesel has its own work share, so all 100 (class, plan) jobs are distinct.

#include "io/fleetio.h"

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

using namespace lpg;

namespace {

constexpr int kClasses = 50;

const char* const kPlanPairs[][2] = {
    {"material_handler_cycle", "material_handler_listing2"},
    {"forest_forwarder_cycle", "forest_forwarder_listing3"},
    {"excavator_truck_loading", "wheel_loader_v_cycle"},
    {"tractor_ploughing_pass", "material_handler_cycle"},
};

std::string scenarioText(bool distinct) {
    std::string s = R"({"format": "lpg-fleet", "version": 1, "name": "bench 50 classes",
  "year": 2030, "timezone": "Europe/Berlin", "classes": [)";
    for (int i = 0; i < kClasses; ++i) {
        const auto& pair = kPlanPairs[i % 4];
        const std::string shift = distinct ? R"(, "shift": {"hours": 8, "work_share": )" +
                                                 std::to_string(0.5 + 0.01 * i) + "}"
                                           : std::string();
        s += (i ? ",\n" : "\n");
        s += R"({"id": "class_)" + std::to_string(i) + R"(", "category": "cat_)" +
             std::to_string(i % 5) + R"(", "count": )" + std::to_string(100 + 10 * i) +
             R"(, "hours_per_year": 1000,
    "plans": [{"plan": ")" +
             pair[0] + R"(", "share": 0.6}, {"plan": ")" + pair[1] + R"(", "share": 0.4}],
    "powertrains": [{"share": 0.7, "powertrain": {"supply": "load_sensing", "drive": "diesel")" +
             shift + R"(}},
                    {"share": 0.3, "powertrain": {"supply": "load_sensing", "drive": "battery"},
                     "charging": {"start_h": 18, "hours": 8}}],
    "schedule": {"weekdays": [1, 2, 3, 4, 5], "start_h": 7, "end_h": 17}})";
    }
    return s + "]}\n";
}

void BM_Fleet50Classes(benchmark::State& state) {
    namespace fs = std::filesystem;
    const fs::path dir =
        fs::temp_directory_path() / ("lpg_bench_fleet_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path file = dir / "bench.lpg-fleet.json";
    {
        std::ofstream out(file);
        out << scenarioText(state.range(0) != 0);
    }
    double twh = 0, hours = 0;
    for (auto _ : state) {
        const io::FleetRun run = io::runFleetFile(file.string());
        if (!run.ok()) {
            std::fprintf(stderr, "%s\n", run.messages.items().front().text.c_str());
            state.SkipWithError("the scenario has errors");
            break;
        }
        twh = (run.result.total.use.diesel_kWh + run.result.total.use.grid_kWh) * 1e-9;
        hours = static_cast<double>(run.calendar.hours.size());
        benchmark::DoNotOptimize(run.result.total_hourly.data());
    }
    state.counters["classes"] = kClasses;
    state.counters["hours"] = hours;
    state.counters["TWh"] = twh;
    std::error_code ec;
    fs::remove_all(dir, ec);
}
BENCHMARK(BM_Fleet50Classes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
