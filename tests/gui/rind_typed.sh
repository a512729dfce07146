#!/usr/bin/env bash
# rind-scaling by clicking one face, with values typed into the panel's number fields:
# one click punches one tunnel (not every face of its degree); a typed scale is the
# preview's; typing a digit or Ctrl+A in a field fires no viewport shortcut (no view
# change, the pick stays); a long refusal is shown whole in the panel's message area
# (wrapped onto a second line) and goes once the value is right; Apply commits what was
# shown, and the saved file is what topmod-cli makes of the same arguments.
# usage: rind_typed.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

"$CLI" --primitive cube -o cube.dlfl
start_app cube.dlfl
key 1
wait_log "^view 0" 1
key F3
dlg=$(wait_window "^Tool by name")
type_in "$dlg" "rind-scaling"
key_in "$dlg" Return
wait_gone "$dlg"
wait_log "^preview rind-scaling V=16 E=24 F=12" 1  # no face picked yet: a rind without tunnels

click "$cx" "$cy"
wait_log "^pick face=4 " 1
wait_log "^tool message 1 tunnel(s), genus 0" 1
wait_log "^preview rind-scaling V=16 E=28 F=14" 1

# The panel's fields (window coordinates): the first row's number box at x 730..810,
# y 115..137 (Scale); rows are 44 pixels apart (Faces, then Same degree as).
px=$((vx + vw + 50))
field_y() { echo $((vy + 70 + 20 + 11 + 44 * $1)); }
views=$(grep -c "^view" "$log")
type_field() {
  xdotool mousemove --window "$wid" "$px" "$(field_y "$1")" click 1
  sleep 0.3
  xdotool key ctrl+a
  sleep 0.2
  xdotool key BackSpace type --delay 40 "$2"
  sleep 0.8
}
previews=$(grep -c "^preview rind-scaling V=16 E=28 F=14" "$log")
type_field 0 "0.35"
wait_log "^preview rind-scaling V=16 E=28 F=14" $((previews + 1))
[ "$(grep -c "^view" "$log")" = "$views" ] || fail "typing in a field switched the view"
grep -q "^tool message.*leaves the mesh unchanged" "$log" || fail "the intermediate value 0 was not previewed"
# A face number that does not exist: refused in words, whole.
type_field 2 "99"
wait_log "^tool message error: Same degree as: 99 is not valid: there is no face 99 (the mesh has 6 faces)" 1
import -window root "$work/shot.png"
eval "$(xdotool getwindowgeometry --shell "$wid")"
# The message area: x from the panel's left + 5, 270 wide, from y 538 (window), lines of
# about 14 pixels. Dark red text on both of its first two lines: the message wrapped.
red_pixels() {
  convert "$work/shot.png" -crop "260x14+$((X + vx + vw + 8))+$((Y + $1))" +repage txt:- |
    awk -F'[(),]' 'NR > 1 && $3 + 0 > 90 && $4 + 0 < 60 && $5 + 0 < 60 { n++ } END { print n + 0 }'
}
line1=$(red_pixels $((vy + vh - 136 + 2)))
line2=$(red_pixels $((vy + vh - 136 + 16)))
[ "$line1" -gt 20 ] && [ "$line2" -gt 20 ] || fail "the refusal is not shown on two lines of the message area ($line1, $line2 red pixels)"
# The right value clears it.
cleared=$(grep -c "^tool message 1 tunnel(s), genus 0" "$log")
type_field 2 ""
wait_log "^tool message 1 tunnel(s), genus 0" $((cleared + 1))
sleep 0.5  # let the field's last change settle before Apply
key Return
wait_log "^applied rind-scaling V=16 E=28 F=14" 1
key ctrl+s
wait_log "^saved cube.dlfl" 1
quit_app
"$CLI" --primitive cube --op "rind-scaling:faces=4,scale=0.35" -o expected.dlfl
cmp -s <(grep -v "^#" cube.dlfl) <(grep -v "^#" expected.dlfl) || fail "the saved mesh is not what topmod-cli makes of faces=4,scale=0.35"
echo "PASS: one clicked face, one tunnel; typed scale 0.35 previewed and applied (the CLI's mesh); no shortcut fired while typing; the long refusal shown whole and cleared"
