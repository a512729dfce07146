#!/usr/bin/env bash
# Autosave and recovery: with a one-second autosave interval (TOPMOD_AUTOSAVE_SECONDS),
# an edit is written to the recovery file, which reads back with the edited counts; after
# kill -9 a restart offers the work back, Restore brings the edited mesh, and Ctrl+S
# saves it (to the file it came from) with those counts.
# usage: autosave.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
export TOPMOD_AUTOSAVE_SECONDS=1
start_app cube.dlfl
# Nothing is autosaved while the document is clean.
sleep 1.5
grep -q "^autosaved" "$log" && fail "a clean document was autosaved"
key c
wait_log "^applied catmull-clark V=26 E=48 F=24" 1
wait_log "^autosaved .* V=26 E=48 F=24" 1
recovery=$(grep "^autosaved" "$log" | tail -1 | awk '{print $2}')
case "$recovery" in "$HOME"/*) ;; *) fail "the recovery file $recovery is not under HOME" ;; esac
wait_file "$recovery"
[ "$(cli_counts "$recovery")" = "26 48 24 valid" ] || fail "the recovery file reads back as $(cli_counts "$recovery")"

kill -9 "$app_pid"
wait "$app_pid" 2>/dev/null || true
app_pid=""
[ -f "$recovery" ] || fail "the recovery file went with the killed process"
[ "$(counts cube.dlfl)" = "8 12 6" ] || fail "cube.dlfl changed without a save"

unset TOPMOD_AUTOSAVE_SECONDS
start_app
wait_log "^recovery offered $recovery" 1
ask=$(wait_window "^Restore unsaved work")
key_in "$ask" Return  # the default button: Restore
wait_gone "$ask"
wait_log "^restored V=26 E=48 F=24 file=cube.dlfl" 1
key ctrl+s
wait_log "^saved cube.dlfl" 1
[ "$(counts cube.dlfl)" = "26 48 24" ] || fail "the restored mesh saved as $(counts cube.dlfl), expected 26 48 24"
[ ! -e "$recovery" ] || fail "the recovery file is still there after the save"
quit_app
echo "PASS: autosaved 26/48/24 to $recovery; restored after kill -9 and saved 26/48/24"
