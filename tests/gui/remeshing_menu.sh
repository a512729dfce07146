#!/usr/bin/env bash
# The Remeshing menu by its labels: a click on the menu bar opens it, Right walks the
# titles to Remeshing, a click on its first submenu (Subdivision) opens it, a click on its
# first item picks Catmull-Clark. The trace names the path of labels picked; the default
# cube becomes 26/48/24 (each quad four). Then Tool by Name (F3) by a label typed in
# mixed case, and File > New > Create Torus (the one torus entry) with its panel.
# usage: remeshing_menu.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

visible_windows() { xdotool search --onlyvisible --name "" 2>/dev/null | sort || true; }

# new_popup KNOWN_FILE MIN_X: a menu opened since KNOWN_FILE was listed, right of MIN_X, as
# "X Y W H" in screen coordinates; waits for it. A menu of two items or more is taller
# than 40 pixels (the highlighted title on the bar is a window too, of one row).
new_popup() {
  local w
  for _ in $(seq 50); do
    for w in $(visible_windows | comm -13 "$1" -); do
      eval "$(xdotool getwindowgeometry --shell "$w")"
      if [ "$HEIGHT" -gt 40 ] && [ "$X" -gt "$2" ]; then
        echo "$X $Y $WIDTH $HEIGHT"
        return 0
      fi
    done
    sleep 0.1
  done
  fail "no menu opened right of x=$2"
}

# click_first_item X Y W H: a click in the middle of a menu's first row (rows are taller
# than 16 pixels in every FLTK scheme).
click_first_item() { xdotool mousemove "$(($1 + $3 / 2))" "$(($2 + 10))" click 1; sleep 0.3; }
click_last_item() { xdotool mousemove "$(($1 + $3 / 2))" "$(($2 + $4 - 10))" click 1; sleep 0.3; }

start_app
visible_windows >before.txt
# A click on the first title (File) opens the menu bar; Right walks the titles in the
# order they are built: File, Edit, Display, Selection, Tools, Remeshing.
click 12 12
xdotool key Right Right Right Right Right
sleep 0.3
read -r mx my mw mh < <(new_popup before.txt 0)
visible_windows >remeshing.txt
click_first_item "$mx" "$my" "$mw" "$mh"
read -r sx sy sw sh < <(new_popup remeshing.txt "$mx")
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

# File > New lists each primitive once, the torus last, by create-torus's label; picked, it
# opens its panel with create-torus's parameters (the default 8 x 8 quads).
visible_windows >before_file.txt
click 12 12
read -r fx fy fw fh < <(new_popup before_file.txt -1)
visible_windows >file.txt
click_first_item "$fx" "$fy" "$fw" "$fh"
read -r px py pw ph < <(new_popup file.txt "$fx")
click_last_item "$px" "$py" "$pw" "$ph"
wait_log "^menu File/New/Create Torus$" 1
wait_log "^preview create-torus V=64 E=128 F=64$" 1
key Return
wait_log "^applied create-torus V=64 E=128 F=64$" 1
echo "PASS: Remeshing > Subdivision > Catmull-Clark picked by clicks; Linear Vertex Insertion by its label in F3; File > New > Create Torus"
