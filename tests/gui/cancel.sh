#!/usr/bin/env bash
# Progress and cancel: a long operation (eight levels of Catmull-Clark on a 64-face torus,
# 4M faces when it completes), opened with parameters through Tools > Tool by Name (F3),
# shows the progress bar; Esc cancels it, and so does the Cancel button on a second run.
# The preview never completes, the tool then runs on the unchanged torus, and the saved
# file has its counts.
# usage: cancel.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive torus -o torus.dlfl
[ "$(counts torus.dlfl)" = "64 128 64" ] || fail "the torus primitive is not 64/128/64"
start_app torus.dlfl

run_long() {
  key F3
  local dlg
  dlg=$(wait_window "^Tool by name")
  type_in "$dlg" "catmull-clark levels=8"
  key_in "$dlg" Return
  wait_gone "$dlg"
  wait_log "^progress shown" "$1" 30
}

# Esc while it runs.
run_long 1
xdotool mousemove --window "$wid" "$cx" "$cy" key Escape
wait_log "^cancelled catmull-clark" 1 60
key Escape  # closes the tool

# The Cancel button in the status bar (the window is 1000 x 700; the button spans
# x 920..995, y 676..698).
run_long 2
xdotool mousemove --window "$wid" 957 687 click 1
wait_log "^cancelled catmull-clark" 2 60
key Escape

grep -q "^preview catmull-clark" "$log" && fail "a cancelled preview completed"
grep -q "^applied" "$log" && fail "something was applied"
# The application still works, on the torus as it was: one level gives 256 faces.
key c
wait_log "^applied catmull-clark V=256 E=512 F=256" 1
key ctrl+s
wait_log "^saved torus.dlfl" 1
[ "$(counts torus.dlfl)" = "256 512 256" ] || fail "saved $(counts torus.dlfl), expected 256 512 256"
quit_app
echo "PASS: cancelled twice (Esc, Cancel button) with the progress bar shown; the torus stayed 64/128/64"
