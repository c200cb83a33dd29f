#!/usr/bin/env bash
# Builds LPG and starts it on the bundled example plan (the README's run command).
# Extra arguments are passed on to the program.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
exec build/default/bin/lpg-cli run material_handler_cycle "$@"
