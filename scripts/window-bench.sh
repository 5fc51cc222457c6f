#!/usr/bin/env bash
# The desktop window's frame rate under Xvfb at 1280x720 (issue 7, docs/performance.md): the
# whole window (OSG view, instrument panel, status bar) flown for S seconds after a 2 s warm-up in
# each case below, with the FDM thread's telemetry while it renders, the window process's CPU per
# frame and the X server's CPU (the window's pixels go through it).
#
#   scripts/window-bench.sh [SECONDS] [CASE...]     CASE: c172-chase c172-cockpit r44-chase r44-cockpit
#
# BUILD_DIR (default build/release) selects the build; FLIGHTSIM_RESOURCES, when set, the data and
# shaders (e.g. a `git archive HEAD data shaders` tree); OUT (default /tmp/window-bench) receives
# one screenshot per case. Settings and flights go to a temporary home, so a saved window layout
# does not change what is measured.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
out=${OUT:-/tmp/window-bench}
seconds=${1:-20}
shift || true
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(c172-chase c172-cockpit r44-chase r44-cockpit)
source scripts/window-session.sh
window_session window-bench "$build" "$out"
cpu_ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
hz=$(getconf CLK_TCK)

printf '%s, %s cores, load %s, %s\n' "$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')" "$(nproc)" \
  "$(cut -d' ' -f1-3 /proc/loadavg)" "$(date -u '+%Y-%m-%d %H:%M UTC')"
for c in "${cases[@]}"; do
  aircraft=${c%-*}
  view=${c#*-}
  x0=$(cpu_ticks "$xvfb")
  echo "== $c"
  DISPLAY=$display XDG_CONFIG_HOME=$home/config XDG_DATA_HOME=$home/data \
    "$exe" window --aircraft "$aircraft" --view "$view" --size 1280x720 \
    --benchmark "$seconds" --screenshot "$out/$c.png"
  x1=$(cpu_ticks "$xvfb")
  awk -v t="$((x1 - x0))" -v hz="$hz" -v s="$seconds" \
    'BEGIN { printf "xvfb       %.2f s of CPU over the run (%.0f %% of one core over %d s + warm-up)\n", t / hz, 100 * t / hz / (s + 2.5), s }'
done
