#!/usr/bin/env bash
# Builds LPG with warnings as errors and runs the whole test suite (the README's test command),
# then builds the core, lpg-cli and their tests with AddressSanitizer + UndefinedBehaviorSanitizer
# and runs those tests again (the GUI tests run once, in the first build).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --workflow --preset ci
cmake --workflow --preset asan
