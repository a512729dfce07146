#!/usr/bin/env bash
# Save As with a typed path: the path field takes exactly what is typed (no completion
# rewriting it), Enter saves, the file exists with the mesh's counts; the title names it.
# usage: save_as.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
start_app cube.dlfl
# An edit first (Catmull-Clark of the whole cube: 26/48/24), so the saved file differs
# from the one opened.
key c
wait_log "^applied catmull-clark V=26 E=48 F=24" 1

# A directory that exists, and a file name that shares its first letters with another
# file there (what a completing chooser would fill in).
mkdir -p "$work/out dir/sub"
touch "$work/out dir/sub/xylophone.obj"
target="$work/out dir/sub/x.obj"
key ctrl+shift+s
dlg=$(wait_window "^Save As")
type_in "$dlg" "$target"
key_in "$dlg" Return
wait_log "^saved $target" 1
[ -f "$target" ] || fail "$target does not exist"
[ "$(cli_counts "$target")" = "26 48 24 valid" ] || fail "$target has $(cli_counts "$target"), expected 26 48 24 valid"
[ ! -s "$work/out dir/sub/xylophone.obj" ] || fail "the other file was written to"

# Saving over an existing file asks first: Cancel keeps the file as it was.
key c
wait_log "^applied catmull-clark V=98 E=192 F=96" 1
key ctrl+shift+s
dlg=$(wait_window "^Save As")
type_in "$dlg" "$work/out dir/sub/xylophone.obj"
key_in "$dlg" Return
ask=$(wait_window "^Replace")
# fl_choice's buttons: Esc is the first (Cancel).
key_in "$ask" Escape
wait_gone "$ask"
[ ! -s "$work/out dir/sub/xylophone.obj" ] || fail "the existing file was replaced after Cancel"
# Ctrl+S now saves to the file Save As named (x.obj): the second edit lands there.
key ctrl+s
wait_log "^saved $target" 2
[ "$(cli_counts "$target")" = "98 192 96 valid" ] || fail "$target has $(cli_counts "$target") after Ctrl+S, expected 98 192 96 valid"
quit_app
echo "PASS: Save As wrote $target (26/48/24), Ctrl+S then 98/192/96; an existing file is kept on Cancel"
