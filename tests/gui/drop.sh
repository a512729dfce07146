#!/usr/bin/env bash
# Drag and drop of a file: a real XDND drop (tests/gui/xdnd_drop.c, as a file manager
# sends it) of a percent-encoded file:// URI whose path has spaces, onto the viewport:
# the window opens that file (its title names it, the counts are the file's). A second
# drop of two URIs opens the first. A dropped http:// URI opens nothing.
# usage: drop.sh TOPMOD TOPMOD_CLI XDND_DROP
source "$(dirname "$0")/lib.sh"
DROP=$(realpath "$3")
gui_setup "$1" "$2"

mkdir -p "$work/my meshes"
"$CLI" --primitive torus -o "$work/my meshes/a torus.dlfl"
"$CLI" --primitive cube -o "$work/my meshes/100% cube.dlfl"
"$CLI" --primitive cube -o start.dlfl
start_app start.dlfl
eval "$(xdotool getwindowgeometry --shell "$wid")"  # X, Y: the window on the screen
rx=$((X + cx)) ry=$((Y + cy))

# drop TEXT: drops TEXT on the viewport; a window that has only just appeared may not
# answer XDND yet, so a refused drop is tried again (for up to about 20 s).
drop() {
  local rc=0
  for _ in $(seq 10); do
    "$DROP" "$wid" "$rx" "$ry" "$1" 2>>"$work/drop.log" && return 0 || rc=$?
    [ "$rc" = 1 ] || break  # refused: try again; anything else is final
  done
  sed 's/^/xdnd_drop: /' "$work/drop.log" | sort | uniq -c >&2
  return 1
}

uri_dir="file://$(sed 's/ /%20/g' <<<"$work")/my%20meshes"
drop "$uri_dir/a%20torus.dlfl"$'\r\n' || fail "the drop was not accepted"
wait_log "^opened $work/my meshes/a torus.dlfl V=64 E=128 F=64" 1
title=$(xdotool getwindowname "$wid")
[ "$title" = "TopMod - $work/my meshes/a torus.dlfl" ] || fail "the title is '$title'"

# Two files at once (%25 is the percent sign): the first is opened.
drop "$uri_dir/100%25%20cube.dlfl"$'\r\n'"$uri_dir/a%20torus.dlfl"$'\r\n' || fail "the second drop was not accepted"
wait_log "^opened $work/my meshes/100% cube.dlfl V=8 E=12 F=6" 1
wait_log "^drop 2 path" 1

# Not a local file: nothing opens, the cube stays.
drop "http://example.org/x.obj"$'\r\n' || true
wait_log "^drop 0 path" 1
[ "$(grep -c "^opened" "$log")" = 3 ] || fail "something else was opened"  # start.dlfl and the two drops
title=$(xdotool getwindowname "$wid")
[ "$title" = "TopMod - $work/my meshes/100% cube.dlfl" ] || fail "the title is '$title' after a non-file drop"
quit_app
echo "PASS: XDND drops opened 'a torus.dlfl' (64/128/64) and the first of two files; an http URI opened nothing"
