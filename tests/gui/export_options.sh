#!/usr/bin/env bash
# Export goes through the options dialog after its path: picked by keys (Alt+letter),
# remembered for the next export in the session; an OBJ of a mesh with materials gets its
# .mtl and the image beside it.
# usage: export_options.sh TOPMOD TOPMOD_CLI
source "$(dirname "$0")/lib.sh"
gui_setup "$@"

# A cube in two materials, one coloured by an image.
mkdir -p "$work/in" "$work/out"
cat >"$work/in/painted.obj" <<'OBJ'
mtllib painted.mtl
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
usemtl wood
f 1 4 3 2
f 5 6 7 8
usemtl paint
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
OBJ
printf 'newmtl wood\nKd 1 1 1\nmap_Kd grain.png\nnewmtl paint\nKd 0.25 0.5 0.75\n' >"$work/in/painted.mtl"
"$CLI" --primitive cube -o "$work/in/dummy.obj"  # (any bytes would do for the image;
cp "$work/in/dummy.obj" "$work/in/grain.png"      #  the copy is checked byte for byte)
start_app "$work/in/painted.obj"

export_as() {  # export_as PATH KEYS...: Export, the path, then the options dialog's keys and Enter
  local target=$1 dlg
  shift
  key ctrl+e
  dlg=$(wait_window "^Export \(")
  type_in "$dlg" "$target"
  key_in "$dlg" Return
  wait_gone "$dlg"
  dlg=$(wait_window "^Export options")
  for k in "$@"; do key_in "$dlg" "$k"; done
  key_in "$dlg" Return
  wait_gone "$dlg"
}

# OBJ without normals: no vn; the library and the image beside it.
export_as "$work/out/a.obj" alt+n
wait_log "^exported $work/out/a.obj normals=none crease=30 up=z ascii=0 warnings=0" 1
grep -q "^vn " "$work/out/a.obj" && fail "a.obj has normals after 'None'"
head -1 "$work/out/a.obj" | grep -qx "mtllib a.mtl" || fail "a.obj does not start with 'mtllib a.mtl'"
grep -qx "map_Kd grain.png" "$work/out/a.mtl" || fail "a.mtl lacks 'map_Kd grain.png'"
grep -qx "Kd 0.25 0.5 0.75" "$work/out/a.mtl" || fail "a.mtl lacks paint's colour"
cmp -s "$work/in/grain.png" "$work/out/grain.png" || fail "the image was not copied beside a.obj"
[ "$(grep -c '^usemtl ' "$work/out/a.obj")" = 2 ] || fail "a.obj should name its two materials"

# STL: the normals choice is remembered (None shows in the trace); Y up and ASCII picked.
export_as "$work/out/b.stl" alt+y alt+a
wait_log "^exported $work/out/b.stl normals=none crease=30 up=y ascii=1 warnings=0" 1
head -c 5 "$work/out/b.stl" | grep -qx "solid" || fail "b.stl is not ASCII STL"
# Y up: the file keeps the mesh's coordinates, so the top face (y = 1) has normal 0 1 0.
grep -q "facet normal 0 1 0" "$work/out/b.stl" || fail "b.stl has no facet with normal 0 1 0 (Y up)"

# OBJ with creased normals: a cube's six faces, one normal each (all its edges are 90 degrees).
export_as "$work/out/c.obj" alt+r
wait_log "^exported $work/out/c.obj normals=crease crease=30 up=y ascii=1 warnings=0" 1
[ "$(grep -c '^vn ' "$work/out/c.obj")" = 6 ] || fail "c.obj should have 6 normals, has $(grep -c '^vn ' "$work/out/c.obj")"

# Cancel in the options dialog exports nothing.
key ctrl+e
dlg=$(wait_window "^Export \(")
type_in "$dlg" "$work/out/d.obj"
key_in "$dlg" Return
wait_gone "$dlg"
dlg=$(wait_window "^Export options")
key_in "$dlg" Escape
wait_gone "$dlg"
sleep 0.5
[ -e "$work/out/d.obj" ] && fail "Cancel in the options dialog still exported d.obj"
quit_app
echo "PASS: Export's options dialog by keys: no normals, remembered, Y-up ASCII STL, creased normals; .mtl and image written"
