#!/usr/bin/env bash
# A crash during a long preview loses no saved work: after an edit is autosaved
# (TOPMOD_AUTOSAVE_SECONDS=1), Catmull-Clark levels=9 previews (6.3M faces, a progress bar,
# the event loop running through its progress calls); the modeler is killed with SIGSEGV
# while it runs. A restart offers the autosaved work back with its exact counts (not the
# half-made preview), and Restore brings it.
# usage: autosave_segv.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
export TOPMOD_AUTOSAVE_SECONDS=1 TOPMOD_PROGRESS_DELAY=0
start_app cube.dlfl
key c
wait_log "^applied catmull-clark V=26 E=48 F=24" 1
wait_log "^autosaved .* V=26 E=48 F=24" 1
recovery=$(grep "^autosaved" "$log" | tail -1 | awk '{print $2}')

# 24 faces, 9 levels: 6,291,456 faces, a second or more of work with progress calls.
key F3
dlg=$(wait_window "^Tool by name")
type_in "$dlg" "catmull-clark levels=9"
key_in "$dlg" Return
wait_gone "$dlg"
wait_log "^progress shown" 1
grep -q "^preview catmull-clark V=6291458 " "$log" && fail "the preview ended before the crash; the test needs a longer one"
kill -SEGV "$app_pid"
wait "$app_pid" 2>/dev/null || true
app_pid=""
[ -f "$recovery" ] || fail "the recovery file went with the crashed process"
[ "$(cli_counts "$recovery")" = "26 48 24 valid" ] || fail "the recovery file reads back as $(cli_counts "$recovery")"
[ "$(counts cube.dlfl)" = "8 12 6" ] || fail "cube.dlfl changed without a save"

unset TOPMOD_AUTOSAVE_SECONDS
start_app
wait_log "^recovery offered $recovery" 1
ask=$(wait_window "^Restore unsaved work")
key_in "$ask" Return  # Restore
wait_gone "$ask"
wait_log "^restored V=26 E=48 F=24 file=cube.dlfl" 1
echo "PASS: killed by SIGSEGV during a 6.3M-face preview; the recovery file read back 26/48/24 and was restored"
