#!/usr/bin/env bash
# Builds the release benchmarks and the flightsim runner in their own build folder, runs the
# Google Benchmark suite with repetitions and prints the medians, then measures the peak RSS of a
# headless run and (with --callgrind) the instruction count per RK4 step. See docs/performance.md.
#
#   scripts/bench.sh [--callgrind] [extra Google Benchmark flags, e.g. --benchmark_filter=Rk4]
#
# BUILD_DIR (default build/bench) and REPS (default 9) can be set in the environment.
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '[flightsim bench] %s\n' "$*"; }

callgrind=0
args=()
for a in "$@"; do
  if [ "$a" = "--callgrind" ]; then callgrind=1; else args+=("$a"); fi
done
build=${BUILD_DIR:-build/bench}
reps=${REPS:-9}
scenario=data/scenarios/nasa/atmos_03.xml

say "configuring $build (Release, tests off) and building flightsim_bench and flightsim"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFLIGHTSIM_BUILD_TESTS=OFF \
      -DFLIGHTSIM_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target flightsim_bench flightsim

say "$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(nproc) cores, $(date -u +%Y-%m-%d)"
say "running the benchmarks: $reps repetitions, medians (Time = wall, CPU = process CPU time)"
"$build/bench/flightsim_bench" --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
  "${args[@]}" | grep -E '^(Benchmark|-+$)|_median '

if [ -x /usr/bin/time ]; then
  rss=$(/usr/bin/time -f '%M' "$build/app/flightsim" run "$scenario" --out /tmp/flightsim-bench.csv 2>&1 >/dev/null | tail -1)
  say "peak RSS of 'flightsim run $scenario --out ...': $rss KiB (goal: under 65536 KiB = 64 MiB)"
  rm -f /tmp/flightsim-bench.csv
fi

if [ -x /usr/bin/time ]; then
  hour=bench/scenarios/c172_hour.xml
  say "the one-hour C172 flight ($hour, 10 Hz CSV): wall time, real-time factor, CPU time, peak RSS"
  /usr/bin/time -f 'cpu %U s user, peak RSS %M KiB' "$build/app/flightsim" run "$hour" --out /tmp/flightsim-hour.csv \
    2>&1 | grep -E '^(wall time|cpu )' | sed 's/^/[flightsim bench]   /'
  rm -f /tmp/flightsim-hour.csv
fi

if [ "$callgrind" = 1 ]; then
  out=$(mktemp /tmp/flightsim-callgrind.XXXXXX)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$build/app/flightsim" run "$scenario" >/dev/null 2>&1
  steps=$("$build/app/flightsim" run "$scenario" | awk '/^simulated/ {print $5}')
  callgrind_annotate --inclusive=yes "$out" 2>/dev/null | tr -d , |
    awk -v steps="$steps" '
      /:fdm::Simulation::step\(/          {printf "  %-28s %8.0f instructions per RK4 step\n", "Simulation::step", $1 / steps}
      /:fdm::flight_conditions\(/         {printf "  %-28s %8.0f instructions per step (all calls)\n", "flight_conditions", $1 / steps}
      /:fdm::rigid_body_derivative\(/     {printf "  %-28s %8.0f instructions per step (all calls)\n", "rigid_body_derivative", $1 / steps}
      /:fdm::Ellipsoid::to_geodetic\(/    {printf "  %-28s %8.0f instructions per step (all calls)\n", "Ellipsoid::to_geodetic", $1 / steps}
      /:fdm::Atmosphere::at_geometric\(/  {printf "  %-28s %8.0f instructions per step (all calls)\n", "Atmosphere::at_geometric", $1 / steps}'
  say "callgrind ($steps steps; the per-step figures include the output samples every 10 steps): $out"
fi
