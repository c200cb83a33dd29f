#!/usr/bin/env bash
# Builds LPG and starts the desktop application on the bundled example plan (the README's run
# command). Arguments are passed on to lpg: a plan file or an example id instead of the default.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ] && [ -z "${QT_QPA_PLATFORM:-}" ]; then
  echo "note: no display found; run under 'xvfb-run -a bash scripts/run.sh' on a headless machine" >&2
fi
if [ $# -eq 0 ]; then
  set -- material_handler_cycle
fi
exec build/default/bin/lpg "$@"
