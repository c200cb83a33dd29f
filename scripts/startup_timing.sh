#!/usr/bin/env bash
# The whole process against the inner loop: `lpg-cli run` of the 8-hour material-handler shift
# (material_handler_cycle, 927 cycles at Δt = 0.01 s, 2.88 M samples, summary only) measured
# side by side with bench_mechanics' BM_Mechanics8hSummary/2/0 (the same compute on 2 threads,
# the default block size) — interleaved A B A B … so that the load of a shared machine affects
# both alike; prints the median of each and their ratio (process / benchmark).
#
#   scripts/startup_timing.sh PATH/TO/lpg-cli PATH/TO/bench_mechanics [ROUNDS]
#
# ROUNDS (default 15): runs of each. The process figure is the wall time of one `lpg-cli run …
# -q` from fork to exit; the benchmark figure is the real time per iteration of one
# bench_mechanics run (a repetition of ≥ 0.3 s). LPG_DATA_DIR defaults to the share/lpg next to
# lpg-cli's bin/ (the build tree's layout). Not part of ctest (a timing, not a test).
set -euo pipefail

if [[ $# -lt 2 || $# -gt 3 ]]; then
    echo "usage: $0 LPG_CLI BENCH_MECHANICS [ROUNDS]" >&2
    exit 2
fi
cli=$1
bench=$2
rounds=${3:-15}
for exe in "$cli" "$bench"; do
    if [[ ! -x $exe ]]; then
        echo "$0: $exe is not an executable" >&2
        exit 2
    fi
done
if [[ -z ${LPG_DATA_DIR:-} ]]; then
    LPG_DATA_DIR=$(cd "$(dirname "$cli")/.." && pwd)/share/lpg
    export LPG_DATA_DIR
fi

# The shift as `lpg-cli run` gets it: the bundled example with 927 cycles (bench/benchplans.h
# shiftPlan(8): ceil(8 h / 31.101 s) = 927; the example's Δt is 0.01 s).
run_cli() { "$cli" run material_handler_cycle --repeat 927 -q >/dev/null; }

# Wall time of the command in ms (bash's EPOCHREALTIME: µs resolution).
wall_ms() {
    local t0=$EPOCHREALTIME
    "$@"
    local t1=$EPOCHREALTIME
    awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f\n", (b - a) * 1000 }'
}

# Real time per iteration (ms) of one benchmark run, from its CSV report.
bench_ms() {
    "$bench" --benchmark_filter='^BM_Mechanics8hSummary/2/0$' --benchmark_repetitions=1 \
        --benchmark_min_time=0.3 --benchmark_format=csv 2>/dev/null |
        awk -F, '/^"BM_Mechanics8hSummary\/2\/0"/ {
            f = $3; u = $5; gsub(/"/, "", u)
            if (u == "ns") f /= 1e6; else if (u == "us") f /= 1e3; else if (u == "s") f *= 1e3
            printf "%.3f\n", f }'
}

median() { sort -g | awk '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; printf "%.1f", m }'; }

run_cli || {
    echo "$0: '$cli run material_handler_cycle --repeat 927 -q' failed" >&2
    exit 1
}
[[ -n $(bench_ms) ]] || {
    echo "$0: $bench did not report BM_Mechanics8hSummary/2/0" >&2
    exit 1
}

cli_times=()
bench_times=()
for ((i = 1; i <= rounds; ++i)); do
    cli_times+=("$(wall_ms run_cli)")
    bench_times+=("$(bench_ms)")
    printf 'round %2d: lpg-cli %8.1f ms   bench %8.1f ms\n' "$i" "${cli_times[-1]}" "${bench_times[-1]}"
done

cli_median=$(printf '%s\n' "${cli_times[@]}" | median)
bench_median=$(printf '%s\n' "${bench_times[@]}" | median)
echo "lpg-cli run (process wall, median of $rounds):        $cli_median ms"
echo "BM_Mechanics8hSummary/2/0 (real time, median of $rounds): $bench_median ms"
awk -v a="$cli_median" -v b="$bench_median" 'BEGIN { printf "ratio process / benchmark: %.2f\n", a / b }'
