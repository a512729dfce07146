#!/usr/bin/env bash
# delete-edge applies on the click, as in the original: `d`, then a click near an edge of
# the cube's front face deletes it (its two faces merge: 8 11 5), the tool stays open for
# the next click (8 10 4).
# usage: delete_edge_click.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
start_app cube.dlfl
key 1
wait_log "^view 0" 1
key d
# The front face is a square centred in the viewport, half a side 0.275 vh (scenario.sh):
# just inside its top edge, then just inside its bottom edge.
click "$cx" $((cy - vh / 4))
wait_log "^applied delete-edge V=8 E=11 F=5" 1
click "$cx" $((cy + vh / 4))
wait_log "^applied delete-edge V=8 E=10 F=4" 1
echo "PASS: delete-edge deleted each clicked edge at once (8 11 5, then 8 10 4)"
