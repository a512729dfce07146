#!/usr/bin/env bash
# Preferences persist: set the undo limit to 2, autosave to 7 minutes, the largest result
# to 1000 faces and the Blender camera bindings in Edit > Preferences (Ctrl+,), quit,
# restart with the same HOME: the values are back (the trace of what was loaded), the undo
# limit acts (of three edits only two can be undone, so the saved mesh is the first
# edit's), and so does the size guard (a fourth Catmull-Clark level is refused).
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
# The largest result at 150,160 120x25.
xdotool mousemove --window "$dlg" 220 172 click 1
sleep 0.3
xdotool key ctrl+a BackSpace End BackSpace BackSpace BackSpace BackSpace BackSpace BackSpace BackSpace BackSpace BackSpace type "1000"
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
wait_log "^preferences camera_preset=1 undo_limit=2 autosave_minutes=7 shade_mode=[0-9] max_faces=1000$" 1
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
key c
wait_log "^applied catmull-clark V=98 E=192 F=96" 2
key c
wait_log "^applied catmull-clark V=386 E=768 F=384" 2
key c
wait_log "^tool message error: catmull-clark: the result would have about 1,536 faces, more than the limit of 1,000" 1
[ "$(grep -c "^applied catmull-clark" "$log")" = 5 ] || fail "the refused level was applied"
# (The edits since the save are left unsaved: the cleanup ends the modeler.)
echo "PASS: undo limit 2, autosave 7 min, largest result 1000 faces and the Blender camera came back after a restart; two of three edits undone; the 1,536-face level refused"
