#!/usr/bin/env bash
# Vertex dragging: in vertex mode and the front view, click a corner of the cube's front
# face to select its vertex, drag it right and up; the saved file has the same counts and
# exactly one vertex moved, in the view plane: x and y grew, z is unchanged.
# usage: vertex_drag.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
cp cube.dlfl before.dlfl
start_app cube.dlfl
key 1
wait_log "^view 0" 1
key ctrl+3
# The front face is a square centred in the viewport, half a side 0.275 vh (see
# scenario.sh); 0.2 vh from the centre towards its top-left corner picks that vertex.
s=$((vh / 5))
px=$((cx - s)) py=$((cy - s))
click "$px" "$py"
wait_log "^pick face=.* selected=1" 1
# Press on the selected vertex, move in steps (FLTK sees FL_DRAG events), release.
xdotool mousemove --window "$wid" "$px" "$py" mousedown 1
sleep 0.2
for step in 1 2 3 4 5 6; do
  xdotool mousemove --window "$wid" $((px + 10 * step)) $((py - 7 * step))
  sleep 0.1
done
xdotool mouseup 1
wait_log "^moved 1 vertices" 1
key ctrl+s
wait_log "^saved cube.dlfl" 1
quit_app

[ "$(counts cube.dlfl)" = "8 12 6" ] || fail "the counts changed: $(counts cube.dlfl)"
"$CLI" cube.dlfl --stats | grep -q '"valid": true' || fail "the saved file is not a valid mesh"
# Compare the vertex lines one by one.
paste -d' ' <(grep "^v " before.dlfl) <(grep "^v " cube.dlfl) | awk '
  { dx = $6 - $2; dy = $7 - $3; dz = $8 - $4
    if (dx * dx + dy * dy + dz * dz > 1e-18) { moved++; mx = dx; my = dy; mz = dz; line = NR } }
  END {
    if (moved != 1) { print "moved " moved + 0 " vertices"; exit 1 }
    if (!(mx > 1e-3 && my > 1e-3)) { print "vertex " line " moved by " mx " " my ", not right and up"; exit 1 }
    if (mz > 1e-9 || mz < -1e-9) { print "vertex " line " left the view plane (dz " mz ")"; exit 1 }
    printf "vertex %d moved by (%.4g, %.4g, %.2g)\n", line - 1, mx, my, mz }' >"$work/moved.txt" \
  || fail "$(cat "$work/moved.txt")"
echo "PASS: $(cat "$work/moved.txt"); counts 8/12/6"
