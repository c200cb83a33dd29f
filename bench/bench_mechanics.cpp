// Full mechanics: the 8-hour material-handler shift at Δt = 0.01 s with every channel, summary
// only (goal ≤ 55 ms), and the 1-hour shift with its full time-series CSV (goal ≤ 0.34 s).

#include "benchplans.h"

#include "io/csvwriter.h"
#include "profile/compute.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <fstream>

using namespace lpg;

namespace {

void BM_Mechanics8hSummary(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(8);
    ComputeOptions opt;
    opt.keep_profile = false;
    opt.threads = static_cast<unsigned>(state.range(0));
    if (state.range(1) > 0)
        opt.block_size = static_cast<std::size_t>(state.range(1));
    std::size_t samples = 0, channels = 0;
    for (auto _ : state) {
        Computation c = compute(plan, opt);
        if (!c.ok())
            state.SkipWithError("plan has errors");
        samples = c.schedule.samples;
        channels = c.profile.layout.specs.size();
        benchmark::DoNotOptimize(c.summary.energy_demand_J);
    }
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["channels"] = static_cast<double>(channels);
}
// Args: threads, samples per block (0 = the default, kSummaryBlockSize). Blocks larger than the
// core's cache show why the default is small.
BENCHMARK(BM_Mechanics8hSummary)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 128})
    ->Args({1, 1024})
    ->Args({1, 8192})
    ->Args({2, 8192})
    ->Unit(benchmark::kMillisecond);

void BM_Mechanics1hProfile(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(1);
    ComputeOptions opt;
    opt.keep_profile = true;
    for (auto _ : state) {
        Computation c = compute(plan, opt);
        benchmark::DoNotOptimize(c.profile.columns[1].data());
    }
}
BENCHMARK(BM_Mechanics1hProfile)->Unit(benchmark::kMillisecond);

//! Counts the bytes and discards them (formatting cost without the disk).
void BM_Csv1hFormatOnly(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(1);
    ComputeOptions opt;
    opt.keep_profile = false;
    std::size_t bytes = 0;
    for (auto _ : state) {
        bytes = 0;
        io::CsvWriter csv(
            [&](const char*, std::size_t n) {
                bytes += n;
                return true;
            },
            io::CsvFormat{});
        Computation c = compute(plan, opt, &csv);
        csv.finish();
    }
    state.counters["MB"] = static_cast<double>(bytes) / 1e6;
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_Csv1hFormatOnly)->Unit(benchmark::kMillisecond);

//! The whole `lpg-cli run --csv` path: compute, format, write atomically to a file.
void BM_Csv1hToFile(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(1);
    const char* dir = std::getenv("LPG_BENCH_DIR");
    const std::string path = std::string(dir ? dir : "/tmp") + "/lpg_bench_1h.csv";
    ComputeOptions opt;
    opt.keep_profile = false;
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::string error;
        bytes = 0;
        io::writeFileAtomically(
            path,
            [&](const io::ChunkWriter& w) {
                io::CsvWriter csv(
                    [&](const char* d, std::size_t n) {
                        bytes += n;
                        return w(d, n);
                    },
                    io::CsvFormat{});
                Computation c = compute(plan, opt, &csv);
                return c.ok() && csv.finish();
            },
            error);
    }
    std::remove(path.c_str());
    state.counters["MB"] = static_cast<double>(bytes) / 1e6;
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_Csv1hToFile)->Unit(benchmark::kMillisecond);

//! The GUI's export: a computed 1-hour profile in memory written as CSV to a file.
void BM_Csv1hFromProfile(benchmark::State& state) {
    const Plan plan = bench::shiftPlan(1);
    const Computation c = compute(plan);
    const char* dir = std::getenv("LPG_BENCH_DIR");
    const std::string path = std::string(dir ? dir : "/tmp") + "/lpg_bench_1h_profile.csv";
    for (auto _ : state) {
        std::string error;
        if (!io::writeProfileCsv(c.profile, path, io::CsvFormat{}, error))
            state.SkipWithError(error.c_str());
    }
    std::remove(path.c_str());
}
BENCHMARK(BM_Csv1hFromProfile)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
