# Sourced by the window's measuring scripts (window-bench.sh, window-memory.sh): checks that the
# program is built, makes the output folder and a temporary home (settings and recordings go
# there, so a saved window layout does not change what is measured), and starts an X server of
# our own at 1280x720 (not xvfb-run, so that its CPU time can be read from /proc). Sets `exe`,
# `home`, `display` and `xvfb`; both go away when the script exits.
#   window_session NAME BUILD_DIR OUT_DIR
window_session() {
  exe="$2/app/flightsim"
  [ -x "$exe" ] || { echo "$1: $exe not built (cmake --build $2 --target flightsim)" >&2; exit 1; }
  mkdir -p "$3"
  home=$(mktemp -d "/tmp/$1-home.XXXXXX")
  trap 'rm -rf "$home"; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null || true' EXIT
  display=:$((100 + RANDOM % 400))
  Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
}
