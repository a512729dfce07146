#!/usr/bin/env bash
# A student's first model, by clicking only: from a cube, three handles with
# add-handle-closest (two clicked faces each, Enter applies; genus 3), then Catmull-Clark
# with its levels set to 2 on the panel's slider: the preview is redrawn as the slider
# moves (the screenshot changes before Apply) and Apply commits what was shown; export
# to OBJ and read it back: genus 3, as many faces as the preview showed.
# usage: student.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
start_app cube.dlfl

# open_tool NAME: Tools > Tool by Name (F3) with NAME typed.
open_tool() {
  key F3
  local dlg
  dlg=$(wait_window "^Tool by name")
  type_in "$dlg" "$1"
  key_in "$dlg" Return
  wait_gone "$dlg"
}
# viewport PNG: a screenshot of the viewport only.
viewport() {
  import -window root "$work/screen.png"
  eval "$(xdotool getwindowgeometry --shell "$wid")"
  convert "$work/screen.png" -crop "${vw}x${vh}+$((X + vx))+$((Y + vy))" +repage "$1"
}
genus_of() { "$CLI" "$1" --stats | grep -o '"genus": [0-9]*' | grep -o '[0-9]*$'; }

open_tool add-handle-closest
# Handle 1: the front face (front view) to the right face (side view); the picks stay
# when the view changes.
key 1
click "$cx" "$cy"
wait_log "^pick face=4 " 1
key 3
click "$cx" "$cy"
wait_log "^preview add-handle-closest V=44 E=88 F=44" 1
key Return
wait_log "^applied add-handle-closest V=44 E=88 F=44" 1
# Handle 2: the top face (top view) to a face inside the first handle (front view).
key 7
click "$cx" "$cy"
key 1
click "$cx" "$cy"
wait_log "^preview add-handle-closest V=80 E=164 F=82" 1
key Return
wait_log "^applied add-handle-closest V=80 E=164 F=82" 1
# Handle 3: two faces of the first handle's wall, far apart in the front view.
click $((vx + vw / 2 - vh / 4)) $((cy + vh / 6))
click $((vx + vw / 2 - vh / 30)) $((cy + vh / 6))
wait_log "^preview add-handle-closest V=116 E=240 F=120" 1
key Return
wait_log "^applied add-handle-closest V=116 E=240 F=120" 1
key Escape

# Catmull-Clark: its levels slider (the first field of the panel: the slider right of
# the number box), clicked at its left end (1 level), then Right: 2 levels.
open_tool catmull-clark
wait_log "^preview catmull-clark V=.* F=480$" 1
viewport "$work/one.png"
slider_x=$((vx + vw + 10 + 86 + 8)) slider_y=$((vy + 70 + 20 + 11))
click "$slider_x" "$slider_y"
xdotool key Right
wait_log "^preview catmull-clark V=.* F=1920$" 1
sleep 0.5
viewport "$work/two.png"
changed=$(compare -metric AE "$work/one.png" "$work/two.png" null: 2>&1 || true)
[ "${changed%% *}" -gt 1000 ] || fail "the view did not change when the slider moved ($changed pixels)"
key Return
wait_log "^applied catmull-clark V=.* F=1920$" 1

key ctrl+e
dlg=$(wait_window "^Export \(")
type_in "$dlg" "$work/student.obj"
key_in "$dlg" Return
wait_gone "$dlg"
# The export options dialog: Enter takes what it shows (creased normals).
dlg=$(wait_window "^Export options")
key_in "$dlg" Return
wait_log "^exported $work/student.obj" 1
[ "$(genus_of "$work/student.obj")" = 3 ] || fail "the exported mesh has genus $(genus_of "$work/student.obj"), not 3"
faces=$(cli_counts "$work/student.obj" | cut -d' ' -f3)
[ "$faces" = 1920 ] || fail "the exported mesh has $faces faces, not the 1920 the preview showed"
echo "PASS: three handles by clicking (genus 3), Catmull-Clark at 2 levels from the slider (view redrawn: $changed pixels), exported 1920 faces of genus 3"
