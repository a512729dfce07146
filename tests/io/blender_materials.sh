#!/usr/bin/env bash
# Materials and names between Blender and TopMod, both ways. Blender makes a two-object
# scene ("Cube": a cube subdivided once, 24 quads, UVs, material "Checker" coloured by an
# image; "Block": a cube, 6 quads, material "Plain" Kd 0.2 0.4 0.6) and exports OBJ;
# topmod-cli reads it and writes it back as it is, after catmull-clark and after
# doo-sabin; Blender imports each result. Blender 3.4's OBJ importer makes one object per
# `o` (it reads `g` only when asked to split by group), so the names are checked as objects.
# Blender writes no Kd for a material coloured by an image: TopMod keeps the MTL default,
# 0.8 grey, and writes it.
# usage: blender_materials.sh TOPMOD_CLI BLENDER
set -euo pipefail
cli=$1
blender=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
run_blender() { env -i PATH=/usr/bin:/bin HOME="$work" "$blender" -b --factory-startup --python "$here/blender_materials.py" -- "$@" 2>&1; }
report() { run_blender report "$1" | grep -E '^(OBJECT|MATERIAL) ' || true; }
expect_line() {  # expect_line REPORT LINE WHAT
  grep -qxF "$2" <<<"$1" || fail "$3: expected the line '$2' in:"$'\n'"$1"
}

mkdir -p "$work/blender" "$work/out"
run_blender make "$work/blender" >"$work/make.log" || { cat "$work/make.log"; fail "Blender could not make the scene"; }
[ -s "$work/blender/scene.obj" ] || fail "Blender wrote no scene.obj"

# Straight through: both objects, their faces, UVs, materials and the image.
"$cli" "$work/blender/scene.obj" -o "$work/out/copy.obj" 2>"$work/cli.err" || { cat "$work/cli.err"; fail "topmod-cli refused the scene"; }
[ -f "$work/out/copy.mtl" ] || fail "no copy.mtl beside copy.obj"
cmp -s "$work/blender/checker.png" "$work/out/checker.png" || fail "checker.png was not copied beside copy.obj"
r=$(report "$work/out/copy.obj")
expect_line "$r" "OBJECT Block faces 6 uv 1 Plain=6" "copy.obj"
expect_line "$r" "OBJECT Cube faces 24 uv 1 Checker=24" "copy.obj"
expect_line "$r" "MATERIAL Checker image checker.png loaded 1 kd 0.80 0.80 0.80" "copy.obj"
expect_line "$r" "MATERIAL Plain image - loaded 0 kd 0.20 0.40 0.60" "copy.obj"

# Catmull-Clark: each n-gon makes n quads (24*4 + 6*4 = 120), each in its parent's
# object and material.
"$cli" "$work/blender/scene.obj" --op catmull-clark -o "$work/out/cc.obj" 2>"$work/cli.err" || { cat "$work/cli.err"; fail "catmull-clark"; }
r=$(report "$work/out/cc.obj")
expect_line "$r" "OBJECT Block faces 24 uv 1 Plain=24" "cc.obj"
expect_line "$r" "OBJECT Cube faces 96 uv 1 Checker=96" "cc.obj"
expect_line "$r" "MATERIAL Checker image checker.png loaded 1 kd 0.80 0.80 0.80" "cc.obj"
expect_line "$r" "MATERIAL Plain image - loaded 0 kd 0.20 0.40 0.60" "cc.obj"

# Doo-Sabin: a face per face, per edge and per vertex: Cube 24 + 48 + 26, Block 6 + 12 + 8,
# 124 in all.
"$cli" "$work/blender/scene.obj" --op doo-sabin -o "$work/out/ds.obj" 2>"$work/cli.err" || { cat "$work/cli.err"; fail "doo-sabin"; }
r=$(report "$work/out/ds.obj")
# Faces made from an edge or a vertex take an adjacent face's object (docs/operators.md):
# within each object, as they do not meet.
expect_line "$r" "OBJECT Block faces 26 uv 1 Plain=26" "ds.obj"
expect_line "$r" "OBJECT Cube faces 98 uv 1 Checker=98" "ds.obj"
expect_line "$r" "MATERIAL Checker image checker.png loaded 1 kd 0.80 0.80 0.80" "ds.obj"
# Blender's glTF of the same scene read by TopMod: its materials keep their looks (the
# image of Checker's base colour texture, Plain's base colour), through catmull-clark
# (glTF holds triangles: 48 + 12, each making 3 quads) into an OBJ that Blender imports.
"$cli" "$work/blender/gltf/scene.gltf" --op catmull-clark -o "$work/out/fromgltf.obj" 2>"$work/cli.err" || { cat "$work/cli.err"; fail "scene.gltf"; }
r=$(report "$work/out/fromgltf.obj")
expect_line "$r" "OBJECT fromgltf faces 180 uv 1 Checker=144 Plain=36" "fromgltf.obj"
expect_line "$r" "MATERIAL Checker image checker.png loaded 1 kd 1.00 1.00 1.00" "fromgltf.obj"
expect_line "$r" "MATERIAL Plain image - loaded 0 kd 0.20 0.40 0.60" "fromgltf.obj"

# Every other export format, imported by Blender: triangles where the format holds only
# triangles (24 quads + 6 quads = 60), polygons in PLY (30). In glTF each material has its
# own look: Checker its image, Plain its colour.
mkdir -p "$work/formats"  # a folder of their own: the .gltf's image must be copied there
for ext in glb gltf stl ply; do
  "$cli" "$work/blender/scene.obj" -o "$work/formats/scene.$ext" 2>"$work/cli.err" || { cat "$work/cli.err"; fail "scene.$ext"; }
done
image_of_glb=checker  # a .glb embeds the image: Blender names it, it has no file
for ext in glb gltf; do
  r=$(report "$work/formats/scene.$ext")
  expect_line "$r" "OBJECT topmod faces 60 uv 1 Checker=48 Plain=12" "scene.$ext"
  image=$([ $ext = glb ] && echo $image_of_glb || echo checker.png)
  expect_line "$r" "MATERIAL Checker image $image loaded 1 kd 0.80 0.80 0.80" "scene.$ext"
  expect_line "$r" "MATERIAL Plain image - loaded 0 kd 0.20 0.40 0.60" "scene.$ext"
done
[ -f "$work/formats/checker.png" ] || fail "scene.gltf: the image was not copied beside it"
r=$(report "$work/formats/scene.stl")
expect_line "$r" "OBJECT scene faces 60 uv 0 -=60" "scene.stl"
r=$(report "$work/formats/scene.ply")
expect_line "$r" "OBJECT scene faces 30 uv 0 -=30" "scene.ply"
echo "PASS: Blender's two objects, materials and image through TopMod (as is, catmull-clark, doo-sabin; glb, gltf, stl, ply) and back"
