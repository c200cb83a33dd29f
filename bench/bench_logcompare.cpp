// Measured logs (measurements.md §4 speed goal): a 1-hour log at 100 Hz with 10 mapped columns
// (≈ 40 MB) read, aligned and compared faster than pandas reads the same file with read_csv
// (bench/pandas_read_csv.py, side by side). The plan (material_handler_cycle repeated to fill
// 1 h) is computed once outside the timing; the log is written once from it (2.5 s of
// stillness before the plan, seeded noise, ',' and '.') into $TMPDIR/lpg_bench_logcompare/ and
// kept there for the pandas script. BM_ReadLog times the reader alone, BM_ReadAndCompare
// readLog + compareLog (the default ±5 s lag search).

#include "benchplans.h"

#include "core/memory.h"
#include "measure/compare.h"
#include "measure/logmap.h"
#include "measure/logreader.h"
#include "profile/compute.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace lpg;

namespace {

namespace fs = std::filesystem;

//! The mapped channels: the plan's name, the log's column, its unit, the digits it is written
//! with and the noise [display unit].
struct Column {
    const char* channel;
    const char* header;
    const char* unit;
    int decimals;
    double sigma;
};
constexpr Column kColumns[] = {
    {"boom_angle_deg", "boom angle [deg]", "deg", 4, 0.05},
    {"arm_angle_deg", "arm angle [deg]", "deg", 4, 0.05},
    {"swing_angle_deg", "swing angle [deg]", "deg", 4, 0.05},
    {"boom_cyl_length_m", "boom cylinder [mm]", "mm", 3, 0.0005},
    {"arm_cyl_length_m", "arm cylinder [mm]", "mm", 3, 0.0005},
    {"boom_cyl_force_kN", "boom force [kN]", "kN", 4, 0.5},
    {"arm_cyl_force_kN", "arm force [kN]", "kN", 4, 0.5},
    {"boom_cyl_pressure_bar", "p boom [MPa]", "MPa", 6, 0.5},
    {"arm_cyl_pressure_bar", "p arm [MPa]", "MPa", 6, 0.5},
    {"total_demand_kW", "P hyd [W]", "W", 2, 0.3},
};
constexpr double kLead = 2.5; //!< the log starts 2.5 s before the plan

const Computation& plan() {
    static const Computation c = [] {
        ComputeOptions opt;
        opt.keep_profile = true;
        Computation r = compute(bench::shiftPlan(1.0), opt);
        if (!r.ok()) {
            std::fprintf(stderr, "the 1-hour plan has errors\n");
            std::exit(1);
        }
        return r;
    }();
    return c;
}

fs::path directory() {
    return fs::temp_directory_path() / "lpg_bench_logcompare";
}

//! The log's and the mapping's paths; both written on the first call.
std::pair<std::string, std::string> files() {
    static const std::pair<std::string, std::string> f = [] {
        fs::create_directories(directory());
        const fs::path log = directory() / "log_1h_100Hz.csv";
        const fs::path map = directory() / "log_1h_100Hz.lpg-map.json";
        const Profile& p = plan().profile;
        std::FILE* out = std::fopen(log.c_str(), "wb");
        if (!out) {
            std::fprintf(stderr, "cannot write %s\n", log.c_str());
            std::exit(1);
        }
        std::fputs("time [s]", out);
        for (const Column& c : kColumns)
            std::fprintf(out, ",%s", c.header);
        std::fputc('\n', out);
        std::vector<Eigen::ArrayXd> display;
        std::vector<double> toLog;
        for (const Column& c : kColumns) {
            display.push_back(p.display(c.channel));
            const std::string u = c.unit;
            toLog.push_back(u == "mm" ? 1000 : u == "MPa" ? 0.1 : u == "W" ? 1000 : 1);
        }
        std::mt19937_64 rng(4711);
        std::normal_distribution<double> gauss(0, 1);
        const long lead = std::lround(kLead / p.dt);
        const long rows = lead + static_cast<long>(p.size);
        for (long j = 0; j < rows; ++j) {
            const Eigen::Index k = static_cast<Eigen::Index>(std::max(0L, j - lead));
            std::fprintf(out, "%.3f", static_cast<double>(j) * p.dt);
            for (std::size_t i = 0; i < std::size(kColumns); ++i) {
                const double v = (display[i][k] + kColumns[i].sigma * gauss(rng)) * toLog[i];
                std::fprintf(out, ",%.*f", kColumns[i].decimals, v);
            }
            std::fputc('\n', out);
        }
        std::fclose(out);
        std::FILE* m = std::fopen(map.c_str(), "wb");
        std::fputs(R"({"format": "lpg-log-map", "version": 1, "delimiter": "auto",
 "decimal": "auto", "time": {"column": "time [s]", "unit": "s"}, "channels": {)",
                   m);
        for (std::size_t i = 0; i < std::size(kColumns); ++i)
            std::fprintf(m, "%s\n  \"%s\": {\"column\": \"%s\", \"unit\": \"%s\"}", i ? "," : "",
                         kColumns[i].channel, kColumns[i].header, kColumns[i].unit);
        std::fputs("}}\n", m);
        std::fclose(m);
        std::fprintf(stderr, "log: %s (%.1f MB, %ld rows)\n", log.c_str(),
                     static_cast<double>(fs::file_size(log)) / 1e6, rows);
        return std::pair{log.string(), map.string()};
    }();
    return f;
}

meas::LogMap mapping() {
    meas::LogMap map;
    map.time_column = "time [s]";
    for (const Column& c : kColumns)
        map.channels.push_back({c.channel, c.header, c.unit, 1, 0});
    Messages m;
    meas::resolveUnits(
        map,
        [](const std::string& ch) -> std::optional<std::string> {
            const int i = plan().profile.find(ch);
            if (i < 0)
                return std::nullopt;
            return plan().profile.layout.specs[static_cast<std::size_t>(i)].unit;
        },
        m);
    if (m.hasErrors()) {
        std::fprintf(stderr, "%s\n", m.items().front().text.c_str());
        std::exit(1);
    }
    return map;
}

// As lpg-cli compare does: the heap on huge pages before anything is allocated (the page
// faults of ~200 MB of fresh columns dominate otherwise on a VM).
[[maybe_unused]] const bool kHugePages = (useHugePageHeap(std::size_t{512} << 20), true);

void BM_ReadLog(benchmark::State& state) {
    const auto [log, mapFile] = files();
    const meas::LogMap map = mapping();
    std::size_t rows = 0;
    for (auto _ : state) {
        Messages m;
        const meas::Log l = meas::readLog(log, map, m);
        if (m.hasErrors()) {
            state.SkipWithError(m.items().front().text.c_str());
            break;
        }
        rows = l.rows();
        benchmark::DoNotOptimize(l.values.data());
    }
    state.counters["rows"] = static_cast<double>(rows);
    state.counters["MB"] = static_cast<double>(fs::file_size(log)) / 1e6;
}
BENCHMARK(BM_ReadLog)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadAndCompare(benchmark::State& state) {
    const auto [log, mapFile] = files();
    const meas::LogMap map = mapping();
    double lag = 0, rmse = 0;
    for (auto _ : state) {
        Messages m;
        const meas::Log l = meas::readLog(log, map, m);
        const meas::Comparison c = meas::compareLog(plan().profile, l, map, {}, m);
        if (m.hasErrors()) {
            state.SkipWithError(m.items().front().text.c_str());
            break;
        }
        lag = c.lag_s;
        rmse = c.channels.front().rmse;
        benchmark::DoNotOptimize(c.channels.data());
    }
    state.counters["lag_s"] = lag;
    state.counters["rmse_boom_deg"] = rmse;
    state.counters["MB"] = static_cast<double>(fs::file_size(log)) / 1e6;
}
BENCHMARK(BM_ReadAndCompare)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
