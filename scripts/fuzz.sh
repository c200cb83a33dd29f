#!/usr/bin/env bash
# Builds the libFuzzer targets (clang + libclang-rt-14-dev) and runs each for SECONDS.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET…]
#        (default: 600 s, fuzz_plan, fuzz_listing, fuzz_fleet and fuzz_logreader)
# New crashing inputs land in fuzz/artifacts/ and the script exits 1; copy them to
# fuzz/regression/<corpus>/ so CTest (test_fuzz_<corpus>) replays them from then on.
# The test suite's fuzz smoke is test_fuzz_plan / test_fuzz_listing / test_fuzz_fleet /
# test_fuzz_logreader (no clang needed).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_plan fuzz_listing fuzz_fleet fuzz_logreader)
missing=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${missing[@]}"
fi
bash scripts/deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${targets[@]}"
export LPG_DATA_DIR="$PWD/build/fuzz/share/lpg"
failed=()
for t in "${targets[@]}"; do
  corpus=${t#fuzz_}
  # Every directory libFuzzer reads or writes (git keeps no empty one).
  mkdir -p fuzz/artifacts "fuzz/work/$corpus" "fuzz/corpus/$corpus" "fuzz/regression/$corpus"
  echo "== $t for ${seconds} s"
  status=0
  build/fuzz/bin/$t -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="fuzz/artifacts/$t-" -print_final_stats=1 \
    "fuzz/work/$corpus" "fuzz/corpus/$corpus" "fuzz/regression/$corpus" > "fuzz/work/$t.log" 2>&1 ||
    status=$?
  grep -E "DONE|^stat::|ERROR|SUMMARY|Test unit written" "fuzz/work/$t.log" | tail -n 12 || true
  if [ "$status" -ne 0 ]; then
    echo "!! $t exited with status $status; the end of fuzz/work/$t.log:"
    tail -n 20 "fuzz/work/$t.log"
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzzing failed: ${failed[*]}"
  exit 1
fi
