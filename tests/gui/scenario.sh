#!/usr/bin/env bash
# The real modeler under Xvfb, driven by xdotool: start on a cube, click a face, extrude
# it with the keyboard shortcut, undo, redo, insert an edge between two picked corners,
# save; then read the saved file and check its counts, and check a screenshot for a
# drawn mesh. Exit 77 (skipped) only when Xvfb, xdotool or ImageMagick is missing.
#
# usage: scenario.sh TOPMOD TOPMOD_CLI
set -euo pipefail
TOPMOD=$(realpath "$1")
CLI=$(realpath "$2")
for tool in Xvfb xdotool import convert; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIP: $tool is not installed"
    exit 77
  fi
done

work=$(mktemp -d /tmp/topmod-gui-test.XXXXXX)
xvfb_pid=""
app_pid=""
cleanup() {
  [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null || true
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  echo "---- application log"
  cat "$work/app.log" || true
  exit 1
}

# Xvfb picks a free display itself and writes its number to fd 3 once it accepts
# connections (-displayfd), so scripts run in parallel never share or steal one;
# -noreset: no server reset (refusing connections meanwhile) when a client leaves.
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
display=""
for _ in $(seq 200); do
  if [ -s "$work/display" ] && grep -q "^[0-9][0-9]*$" "$work/display" &&
     DISPLAY=":$(cat "$work/display")" xdotool getdisplaygeometry >/dev/null 2>&1; then
    display=":$(cat "$work/display")"
    break
  fi
  kill -0 "$xvfb_pid" 2>/dev/null || break
  sleep 0.1
done
[ -n "$display" ] || fail "could not start Xvfb on any display"
export DISPLAY=$display
export HOME="$work/home"  # fresh preferences, no recovery file from another run
mkdir -p "$HOME"

cd "$work"
"$CLI" --primitive cube -o cube.dlfl
has_extrude=0
ops=$("$CLI" --list-ops)
if grep -q "^  extrude-cubical" <<<"$ops"; then has_extrude=1; fi

TOPMOD_TRACE=1 "$TOPMOD" -geometry 1000x700+0+0 cube.dlfl >"$work/app.log" 2>&1 &
app_pid=$!
wid=""
for _ in $(seq 100); do
  wid=$(xdotool search --onlyvisible --name "^TopMod" 2>/dev/null | head -1 || true)
  [ -n "$wid" ] && grep -q "^viewport" "$work/app.log" && break
  sleep 0.1
done
[ -n "$wid" ] || fail "the window did not appear"
grep -q "^viewport" "$work/app.log" || fail "the viewport did not draw"
read -r _ vx vy vw vh _ < <(grep "^viewport" "$work/app.log" | head -1)

# Waits until the log has N lines matching PATTERN.
wait_log() {
  local pattern=$1 count=$2
  for _ in $(seq 100); do
    [ "$(grep -c -- "$pattern" "$work/app.log" || true)" -ge "$count" ] && return 0
    sleep 0.1
  done
  fail "expected $count log line(s) matching '$pattern'"
}
click() { xdotool mousemove --window "$wid" "$1" "$2" click 1; sleep 0.2; }
# Keys go through XTEST to the window under the pointer (no window manager runs).
key() { xdotool mousemove --window "$wid" "$cx" "$cy" key "$@"; sleep 0.3; }

# The front orthographic view of the cube framed in the viewport: the front face is a
# square centred in it, half a side = (vh / 2) / (1.05 sqrt 3) = 0.275 vh when the
# viewport is wider than tall. Picks at 0.2 vh from the centre land inside the face,
# nearest to its corners.
cx=$((vx + vw / 2))
cy=$((vy + vh / 2))
s=$((vh / 5))
key 1
wait_log "^view 0" 1

click "$cx" "$cy"
wait_log "^pick face=4 .*selected=1" 1

if [ "$has_extrude" = 1 ]; then
  key e
  wait_log "^applied extrude-cubical V=12 E=20 F=10" 1
  after_first="V=12 E=20 F=10"
  expect_v=12 expect_e=21 expect_f=11
else
  # Without extrusions registered, the first edit is an edge across the front face.
  key i
  click $((cx - s)) $((cy - s))
  click $((cx + s)) $((cy + s))
  wait_log "^applied insert-edge V=8 E=13 F=7" 1
  after_first="V=8 E=13 F=7"
  expect_v=8 expect_e=14 expect_f=6
fi

key ctrl+z
wait_log "^undo" 1
key ctrl+shift+z
wait_log "^redo" 1

# An edge between two picked corners: on the extruded cap (top-left to bottom-right),
# or, without extrusion, top-right to bottom-left across the two triangles (a handle).
key i
if [ "$has_extrude" = 1 ]; then
  click $((cx - s)) $((cy - s))
  click $((cx + s)) $((cy + s))
else
  click $((cx + s)) $((cy - s))
  click $((cx - s)) $((cy + s))
fi
wait_log "^applied insert-edge V=$expect_v E=$expect_e F=$expect_f" 1

key ctrl+s
wait_log "^saved " 1

# A screenshot: the mesh is drawn (the centre is lit face colour, unlike the
# background), and the viewport holds more than the background and one colour.
import -window root "$work/shot.png"
eval "$(xdotool getwindowgeometry --shell "$wid")"  # X, Y: the window on the screen
# A pixel inside the face, clear of the inserted edge.
px=$((X + cx + s / 2)) py=$((Y + cy - s / 4))
rgb=$(convert "$work/shot.png" -crop "1x1+$px+$py" -format "%[fx:int(255*r)] %[fx:int(255*g)] %[fx:int(255*b)]" info:)
read -r r g b <<<"$rgb"
bg_r=51  # the default background is (0.20, 0.21, 0.24)
[ "$r" -gt $((bg_r + 60)) ] || fail "the pixel at $px,$py ($r,$g,$b) is not a lit face"
colours=$(convert "$work/shot.png" -crop "${vw}x${vh}+$((X + vx))+$((Y + vy))" -format "%k" info:)
[ "$colours" -ge 3 ] || fail "the viewport has only $colours colours"

key ctrl+q
for _ in $(seq 50); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$app_pid" 2>/dev/null; then fail "the application did not quit"; fi
app_pid=""

# The saved file, counted from its sections: one v line per vertex, e per edge, f per face.
nv=$(grep -c "^v " cube.dlfl || true)
ne=$(grep -c "^e " cube.dlfl || true)
nf=$(grep -c "^f " cube.dlfl || true)
[ "$nv $ne $nf" = "$expect_v $expect_e $expect_f" ] || fail "saved file has V/E/F $nv/$ne/$nf, expected $expect_v/$expect_e/$expect_f"
# And the command-line tool reads it back as a valid mesh.
"$CLI" cube.dlfl --stats | grep -q '"valid": true' || fail "the saved file does not read back as a valid mesh"
echo "PASS: after the first edit $after_first; saved $nv/$ne/$nf"
