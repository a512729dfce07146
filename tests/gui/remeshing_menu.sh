#!/usr/bin/env bash
# The Remeshing menu by its labels: a click on the menu bar opens it, Right walks the
# titles to Remeshing, the pointer on its first submenu (Subdivision) opens it, a click on
# its first item picks Catmull-Clark. The trace names the path of labels picked; the default
# cube becomes 26/48/24 (each quad four). Then Tool by Name (F3) by a label typed in
# mixed case, and File > New > Create Torus (the one torus entry) with its panel.
# usage: remeshing_menu.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

visible_windows() { xdotool search --onlyvisible --name "" 2>/dev/null | sort || true; }

# new_popup KNOWN_FILE MIN_X: the right-most menu opened since KNOWN_FILE was listed, right
# of MIN_X, as "X Y W H" in screen coordinates, once the same for two looks in a row (a
# menu closing as the next opens is not taken). A menu of two items or more is taller than
# 40 pixels (the highlighted title on the bar is a window too, of one row).
new_popup() {
  local w found last="" geometry
  for _ in $(seq 50); do
    found=""
    for w in $(visible_windows | comm -13 "$1" -); do
      geometry=$(xdotool getwindowgeometry --shell "$w" 2>/dev/null) || continue
      local X="" Y="" WIDTH="" HEIGHT="" SCREEN="" WINDOW=""
      eval "$geometry"
      [ -n "$HEIGHT" ] && [ "$HEIGHT" -gt 40 ] && [ "$X" -gt "$2" ] || continue
      if [ -z "$found" ] || [ "$X" -gt "${found%% *}" ]; then found="$X $Y $WIDTH $HEIGHT"; fi
    done
    if [ -n "$found" ] && [ "$found" = "$last" ]; then
      echo "$found"
      return 0
    fi
    last=$found
    sleep 0.2
  done
  echo "no menu opened right of x=$2"
  return 1
}

# popup VAR KNOWN_FILE MIN_X: new_popup into VAR, or the scenario fails.
popup() {
  local found
  found=$(new_popup "$2" "$3") || fail "$found"
  printf -v "$1" '%s' "$found"
}

# click_first_item X Y W H: a click in the middle of a menu's first row (rows are taller
# than 16 pixels in every FLTK scheme).
# The pointer rests on the row before the click, as a hand's would: FLTK opens a submenu
# on the motion and takes the click on the row it highlighted.
click_at() {
  xdotool mousemove "$1" "$2"
  sleep 0.3
  xdotool click 1
  sleep 0.3
}
click_first_item() { click_at "$(($1 + $3 / 2))" "$(($2 + 10))"; }
click_last_item() { click_at "$(($1 + $3 / 2))" "$(($2 + $4 - 10))"; }
# A submenu opens when the pointer rests on its row (a click there would close it again).
hover_first_item() {
  xdotool mousemove "$(($1 + $3 / 2))" "$(($2 + 10))"
  sleep 0.3
}

start_app
visible_windows >before.txt
# A click on the first title (File) opens the menu bar; Right walks the titles in the
# order they are built: File, Edit, Display, Selection, Tools, Remeshing.
click 12 12
popup file_menu before.txt -1
xdotool key Right Right Right Right Right
popup remeshing before.txt 0
read -r mx my mw mh <<<"$remeshing"
visible_windows >remeshing.txt
hover_first_item "$mx" "$my" "$mw" "$mh"
popup subdivision remeshing.txt "$mx"
read -r sx sy sw sh <<<"$subdivision"
click_first_item "$sx" "$sy" "$sw" "$sh"
wait_log "^menu Remeshing/Subdivision/Catmull-Clark$" 1
# Picked by the mouse, the tool opens with its preview; Return applies it.
wait_log "^preview catmull-clark V=26 E=48 F=24$" 1
key Return
wait_log "^applied catmull-clark V=26 E=48 F=24$" 1

# Tool by Name takes a label in any case, with parameters after it: the quad split of the
# 24 quads, 26 + 48 + 24 vertices and four quads each.
key F3
dlg=$(wait_window "^Tool by name")
type_in "$dlg" "linear VERTEX insertion levels=1"
key_in "$dlg" Return
wait_gone "$dlg"
wait_log "^preview linear-vertex-insertion V=98 E=192 F=96$" 1
key Escape
# Back to the cube as it opened (nothing unsaved: File > New asks nothing).
key ctrl+z
wait_log "^undo catmull-clark" 1

# File > New lists each primitive once, the torus last, by create-torus's label; picked, it
# opens its panel with create-torus's parameters (the default 8 x 8 quads).
visible_windows >before_file.txt
click 12 12
popup file before_file.txt -1
read -r fx fy fw fh <<<"$file"
visible_windows >file.txt
hover_first_item "$fx" "$fy" "$fw" "$fh"
popup new file.txt "$fx"
read -r px py pw ph <<<"$new"
click_last_item "$px" "$py" "$pw" "$ph"
wait_log "^menu File/New/Create Torus$" 1
wait_log "^preview create-torus V=64 E=128 F=64$" 1
key Return
wait_log "^applied create-torus V=64 E=128 F=64$" 1
# A new document: nothing to undo (the cube is not one step back).
key ctrl+z
wait_log "^undo $" 1
echo "PASS: Remeshing > Subdivision > Catmull-Clark picked by clicks; Linear Vertex Insertion by its label in F3; File > New > Create Torus"
