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
# The bar shows at the first progress report (TOPMOD_PROGRESS_DELAY=0), so that the
# cancel lands while the levels run whatever the speed of the machine: the operator
# looks at events between levels, and the last level alone can be quicker than a poll.
# run_long N WHAT: opens the long tool, then repeats WHAT every 30 ms until the log has
# N cancels (or the preview completed, or 10 s passed).
run_long() {
  local n=$1 what=$2
  key F3
  local dlg
  dlg=$(wait_window "^Tool by name")
  type_in "$dlg" "catmull-clark levels=8"
  xdotool mousemove --window "$dlg" 20 10 key Return
  for _ in $(seq 330); do
    [ "$(grep -c "^cancelled catmull-clark" "$log" || true)" -ge "$n" ] && break
    grep -q "^preview catmull-clark" "$log" && break
    if [ "$what" = esc ]; then
      xdotool mousemove --window "$wid" "$cx" "$cy" key Escape
    else
      # The Cancel button in the status bar (the window is 1000 x 700; the button
      # spans x 920..995, y 676..698); while it is hidden, the click lands on the
      # status bar and does nothing.
      xdotool mousemove --window "$wid" 957 687 click 1
    fi
    sleep 0.03
  done
  wait_log "^cancelled catmull-clark" "$n" 60
  wait_log "^progress shown" "$n" 5
}

export TOPMOD_PROGRESS_DELAY=0
start_app torus.dlfl
run_long 1 esc
key Escape  # closes the tool (or, if an Esc above already did, clears the selection)
run_long 2 button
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
