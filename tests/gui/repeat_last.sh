#!/usr/bin/env bash
# Tools > Repeat Last (Shift+R): the last tool applied runs again with the values typed for
# it. Catmull-Clark from its shortcut, repeated; then with levels=2 from Tool by Name,
# repeated: two levels again (each level makes four quads of a quad).
# usage: repeat_last.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
start_app cube.dlfl
key c
wait_log "^applied catmull-clark V=26 E=48 F=24" 1
key shift+r
wait_log "^applied catmull-clark V=98 E=192 F=96" 1

key F3
dlg=$(wait_window "^Tool by name")
type_in "$dlg" "catmull-clark levels=2"
key_in "$dlg" Return
wait_gone "$dlg"
wait_log "^preview catmull-clark V=.* F=1536$" 1
key Return
wait_log "^applied catmull-clark V=.* F=1536$" 1
key shift+r
wait_log "^applied catmull-clark V=.* F=24576$" 1
echo "PASS: Repeat Last ran catmull-clark again, with its typed levels=2"
