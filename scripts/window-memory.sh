#!/usr/bin/env bash
# The window's memory over a long flight (issue 7, docs/performance.md): the whole window at
# 1280x720 under an X server of its own, flying bench/scenarios/window_hour.xml (the C172 hands
# off in cruise, across the airfield's terrain and beyond) for MINUTES, its resident set sampled
# every 30 s. Prints the samples and the growth: a least-squares line through the samples from
# the fifth minute on (the first minutes fill the caches, the plots' minute and the recorder's
# buffers), in MiB per hour, and the peak.
#
#   scripts/window-memory.sh [MINUTES]      (default 60; the window's --benchmark allows up to 60)
#
# BUILD_DIR (default build/release) selects the build; OUT (default /tmp/window-memory) receives
# the samples (rss.csv) and the window's last screenshot. Settings and the recording go to a
# temporary home.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build/release}
out=${OUT:-/tmp/window-memory}
minutes=${1:-60}
source scripts/window-session.sh
window_session window-memory "$build" "$out"

printf '%s, %s cores, load %s, %s, %s min\n' "$(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //')" "$(nproc)" \
  "$(cut -d' ' -f1-3 /proc/loadavg)" "$(date -u '+%Y-%m-%d %H:%M UTC')" "$minutes"
DISPLAY=$display XDG_CONFIG_HOME=$home/config XDG_DATA_HOME=$home/data \
  "$exe" window --scenario bench/scenarios/window_hour.xml --size 1280x720 \
  --benchmark $((minutes * 60)) --screenshot "$out/last.png" >"$out/window.log" 2>&1 &
pid=$!
echo "t_s,rss_kib,hwm_kib" >"$out/rss.csv"
start=$(date +%s)
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  hwm=$(awk '/^VmHWM/ {print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] && echo "$(($(date +%s) - start)),$rss,$hwm" >>"$out/rss.csv"
  sleep 30
done
wait "$pid" || { echo "window-memory: the window failed:" >&2; cat "$out/window.log" >&2; exit 1; }
grep -E 'frames|dropped|cpu ' "$out/window.log" || true
awk -F, 'NR > 1 { printf "%6d s  %7.1f MiB\n", $1, $2 / 1024 }' "$out/rss.csv"
awk -F, 'NR > 1 {
    if ($3 > peak) peak = $3
    if ($1 >= 300) { n++; sx += $1; sy += $2; sxx += $1 * $1; sxy += $1 * $2; last = $2; if (!first) first = $2 }
  }
  END {
    if (n < 2) { printf "too few samples after 5 min (%d)\n", n; exit }
    slope = (n * sxy - sx * sy) / (n * sxx - sx * sx)   # KiB per second
    printf "peak RSS %.1f MiB; from 5 min on: %.1f -> %.1f MiB, trend %+.2f MiB/h (%d samples)\n",
           peak / 1024, first / 1024, last / 1024, slope * 3600 / 1024, n
  }' "$out/rss.csv"
