#!/usr/bin/env bash
# Builds flightsim and runs every test: the release build, then the AddressSanitizer +
# UndefinedBehaviorSanitizer build, then the ThreadSanitizer build of the FDM tests.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '[flightsim test] %s\n' "$*"; }

bash scripts/install-deps.sh

jobs=$(nproc)
for preset in release asan tsan; do
  say "configuring preset '$preset'"
  cmake --preset "$preset" >/dev/null
  say "building preset '$preset' with $jobs jobs"
  cmake --build --preset "$preset" -j "$jobs"
  say "running the tests of preset '$preset'"
  ctest --preset "$preset"
done
say "all presets passed"
