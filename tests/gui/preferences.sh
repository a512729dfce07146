#!/usr/bin/env bash
# Preferences persist: set the undo limit to 2, autosave to 7 minutes and the Blender
# camera bindings in Edit > Preferences (Ctrl+,), quit, restart with the same HOME: the
# values are back (the trace of what was loaded), and the undo limit acts: of three
# edits only two can be undone, so the saved mesh is the first edit's.
# usage: preferences.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
start_app cube.dlfl
wait_log "^preferences camera_preset=0 undo_limit=128 autosave_minutes=3" 1

key ctrl+comma
dlg=$(wait_window "^Preferences")
# The dialog's fields (dialog coordinates): camera choice at 150,15 190x25, autosave at
# 150,50 80x25, undo steps at 150,85 80x25.
xdotool mousemove --window "$dlg" 220 62 click 1
sleep 0.3
xdotool key End BackSpace BackSpace BackSpace BackSpace type "7"
sleep 0.2
xdotool mousemove --window "$dlg" 220 97 click 1
sleep 0.3
xdotool key End BackSpace BackSpace BackSpace BackSpace BackSpace type "2"
sleep 0.2
# The camera choice: a click opens its menu, Down moves to the second entry, Return picks it.
xdotool mousemove --window "$dlg" 240 27 click 1
sleep 0.5
xdotool key Down Return
sleep 0.5
key_in "$dlg" Return  # OK
wait_gone "$dlg"
quit_app
prefs_file="$HOME/.fltk/topmod/topmod.prefs"
[ -f "$prefs_file" ] || fail "no preferences file at $prefs_file"

start_app cube.dlfl
wait_log "^preferences camera_preset=1 undo_limit=2 autosave_minutes=7" 1
key c
wait_log "^applied catmull-clark V=26 E=48 F=24" 1
key c
wait_log "^applied catmull-clark V=98 E=192 F=96" 1
key c
wait_log "^applied catmull-clark V=386 E=768 F=384" 1
key ctrl+z
key ctrl+z
key ctrl+z
wait_log "^undo" 3
[ "$(grep -c "^undo catmull-clark" "$log")" = 2 ] || fail "expected two undone steps, the log has: $(grep "^undo" "$log" | tr '\n' '|')"
key ctrl+s
wait_log "^saved cube.dlfl" 1
[ "$(counts cube.dlfl)" = "26 48 24" ] || fail "saved $(counts cube.dlfl), expected the first edit's 26 48 24"
quit_app
echo "PASS: undo limit 2, autosave 7 min and the Blender camera came back after a restart; two of three edits undone"
