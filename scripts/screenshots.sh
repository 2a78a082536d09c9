#!/bin/sh
# Makes the user guide's screenshots from the current UI (docs/user-guide.md shows them):
#   scripts/screenshots.sh              every shot of the table below, into docs/screenshots/
#   scripts/screenshots.sh NAME...      only those shots
# Each shot is the app (build/app/wmr-nmpc; WMR_NMPC=... for another) alone on an Xvfb
# screen of its own size, at its QT_SCALE_FACTOR, with settings of its own (the first
# start's layout and no lesson progress, never the user's), started with its options and --screenshot, which writes
# the whole screen once the window has settled and quits. DISPLAY_NUMBER (default 91) is the
# first X display tried.
#
# A shot is one line of the table: NAME WIDTHxHEIGHT SCALE OPTIONS...
# To add one, add a line; OPTIONS are wmr-nmpc's own (wmr-nmpc --help). A run started with
# --run at --speed max has ended by 12 s on two loaded cores; presentation-1920x1080-2 is
# taken at real time, 7 s after the start, with the robots and their horizons under way.
# SHOTS_OUT=DIR writes the PNGs there instead (to look at them before they replace the
# guide's).
set -eu
cd "$(dirname "$0")/.."
app=${WMR_NMPC:-build/app/wmr-nmpc}
out=${SHOTS_OUT:-docs/screenshots}
shots='
main-window-start              1600x1000 1  --screenshot-delay 3
window-1600x1000               1600x1000 1  --speed max --run --screenshot-delay 12
compare-forward-90             1600x1000 1  --speed max --run --screenshot-delay 12
window-1280x800                1280x800  1  --speed max --run --screenshot-delay 12
compare-forward-90-1280x800    1280x800  1  --speed max --run --screenshot-delay 12
window-1024x768                1024x768  1  --speed max --run --screenshot-delay 12
presentation-1920x1080-2       1920x1080 2  --presentation --run --screenshot-delay 7
window-1920x1080-2             1920x1080 2  --speed max --run --screenshot-delay 12
help-viewer                    1600x1000 1  --help-page theory.md#stability-conditions-16-18--corestabilityconditions --screenshot-delay 4
lesson-step                    1600x1000 1  --lesson build/lessons/03-terminal-equality --lesson-step 1 --screenshot-delay 3
lesson-step-after-run          1600x1000 1  --lesson build/lessons/03-terminal-equality --lesson-step 1 --lesson-answer 1 --speed max --run --screenshot-delay 12
'
[ -x "$app" ] || { echo "screenshots.sh: no $app; build it first (scripts/build.sh)" >&2; exit 1; }
command -v Xvfb >/dev/null || { echo "screenshots.sh: Xvfb is needed (apt install xvfb)" >&2; exit 1; }
display=${DISPLAY_NUMBER:-91}
tmp=$(mktemp -d)
xvfb=
cleanup() { [ -z "$xvfb" ] || kill "$xvfb" 2>/dev/null || true; rm -rf "$tmp"; }
trap cleanup EXIT INT TERM

shoot() {  # NAME SIZE SCALE OPTIONS...
  name=$1 size=$2 scale=$3
  shift 3
  while [ -e "/tmp/.X$display-lock" ]; do display=$((display + 1)); done
  Xvfb ":$display" -screen 0 "${size}x24" -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  sleep 1
  rm -rf "$tmp/config" "$tmp/data"
  # shellcheck disable=SC2086 # the options are words of the table
  XDG_CONFIG_HOME="$tmp/config" XDG_DATA_HOME="$tmp/data" QT_SCALE_FACTOR="$scale" DISPLAY=":$display" \
    "$app" "$@" --screenshot "$out/$name.png" </dev/null
  kill "$xvfb" 2>/dev/null || true
  wait "$xvfb" 2>/dev/null || true
  xvfb=
  echo "$out/$name.png ($size at scale $scale)"
}

while read -r name size scale options; do
  [ -n "$name" ] || continue
  if [ $# -gt 0 ]; then
    wanted=no
    for n in "$@"; do [ "$n" = "$name" ] && wanted=yes; done
    [ $wanted = yes ] || continue
  fi
  # shellcheck disable=SC2086
  shoot "$name" "$size" "$scale" $options
done <<EOF
$shots
EOF
