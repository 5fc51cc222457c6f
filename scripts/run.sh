#!/usr/bin/env bash
# Builds flightsim (release) and runs it. Until the desktop window exists this runs the
# headless demo flight and prints its summary; extra arguments are passed to flightsim.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '[flightsim] %s\n' "$*"; }

bash scripts/install-deps.sh
say "configuring and building the release preset"
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target flightsim
if [ $# -eq 0 ]; then
  say "running the headless demo flight: build/release/app/flightsim demo"
  exec build/release/app/flightsim demo
else
  exec build/release/app/flightsim "$@"
fi
