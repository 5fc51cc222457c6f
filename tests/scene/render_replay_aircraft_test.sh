#!/usr/bin/env bash
# `flightsim render --replay` draws the recording's aircraft (issue 9/6): an R44 recording is
# drawn as the R44, the picture of the scenario itself at that time, and not as the default
# aircraft (the C172) at the same state. The same flight recorded with its vehicle file in a
# folder without a visual.xml is drawn as the default, fixed-wing aircraft: that picture must
# differ. Usage: render_replay_aircraft_test.sh FLIGHTSIM DATA_DIR PNG_STATS [KEEP_DIR]
set -euo pipefail
flightsim=$1 data=$2 png_stats=$3
work=$(mktemp -d) && trap 'rm -rf "$work"' EXIT
view=(--time 0 --view chase --size 320x240)

# The R44 hovering over the scene's field (a live render flies over the scene's ground, so the
# scenario must start above it), and the same files in a tree whose aircraft folder has no
# visual.xml.
mkdir -p "$work/plain/aircraft/r44" "$work/plain/scene"
cp "$data/aircraft/r44/aircraft.xml" "$work/plain/aircraft/r44/"
cp "$data/scene/r44_hover.xml" "$work/plain/scene/"
"$flightsim" run "$data/scene/r44_hover.xml" --record "$work/r44.flrec" >/dev/null
(cd "$work" && "$flightsim" run plain/scene/r44_hover.xml --record plain.flrec >/dev/null)

"$flightsim" render --replay "$work/r44.flrec" "${view[@]}" -o "$work/replay.png"
"$flightsim" render "$data/scene/r44_hover.xml" --at-time 0 --view chase --size 320x240 -o "$work/live.png"
(cd "$work" && "$flightsim" render --replay plain.flrec "${view[@]}" -o plain.png)
"$png_stats" "$work/replay.png"
"$png_stats" "$work/plain.png"
"$png_stats" --same "$work/replay.png" "$work/live.png"
if "$png_stats" --same "$work/replay.png" "$work/plain.png" >/dev/null; then
  echo "the R44 replay is drawn as the default aircraft" >&2; exit 1
fi
if [ $# -ge 4 ]; then cp "$work"/*.png "$4"/; fi
