#!/usr/bin/env bash
# Builds the libFuzzer targets (clang + libclang-rt-14-dev) and runs each for SECONDS.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET…]   (default: 600 s, fuzz_plan and fuzz_listing)
# New crashing inputs land in fuzz/artifacts/; copy them to fuzz/regression/<corpus>/ so CTest
# replays them from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_plan fuzz_listing)
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ -n "${missing:-}" ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -q && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q "${missing[@]}"
fi
bash scripts/deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "${targets[@]}"
export LPG_DATA_DIR="$PWD/build/fuzz/share/lpg"
mkdir -p fuzz/artifacts fuzz/work
for t in "${targets[@]}"; do
  corpus=${t#fuzz_}
  mkdir -p "fuzz/work/$corpus"
  echo "== $t for ${seconds} s"
  build/fuzz/bin/$t -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="fuzz/artifacts/$t-" -print_final_stats=1 \
    "fuzz/work/$corpus" "fuzz/corpus/$corpus" "fuzz/regression/$corpus" > "fuzz/work/$t.log" 2>&1 || true
  grep -E "DONE|^stat::|ERROR|SUMMARY|Test unit written" "fuzz/work/$t.log" | tail -n 12
done
