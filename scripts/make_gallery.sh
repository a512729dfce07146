#!/usr/bin/env bash
# Renders the images of docs/gallery.md with the off-screen renderer:
#   scripts/make_gallery.sh [BUILD_DIR]   (default: build)
# Each image is one topmod-cli run: a primitive, some operators, --render.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
cli=$build/topmod-cli
out=$root/docs/gallery
mkdir -p "$out"
ops=$("$cli" --list-ops)
has() { grep -q "^  $1[: ]" <<<"$ops"; }

# name | topmod-cli arguments
shots=(
  "cube|--primitive cube"
  "insert-edge|--primitive cube --op insert-edge:f1=0,c1=0,f2=0,c2=2"
  "extrude-cubical|--primitive cube --op extrude-cubical:faces=4"
  "extrude-cubical-segments|--primitive cube --op extrude-cubical:faces=0;4,segments=3,scale=0.7,length=0.8"
  "catmull-clark|--primitive cube --op catmull-clark --op catmull-clark"
  "doo-sabin|--primitive cube --op doo-sabin --op doo-sabin"
  "dual|--primitive soccer-ball --op dual"
  "torus-wire|--primitive torus"
  "dodecahedron-frame|--primitive dodecahedron --op wireframe --op catmull-clark"
  "sierpinski|--primitive tetrahedron --op sierpinski:levels=3"
  "menger-sponge|--primitive cube --op menger-sponge:fractional=true,thickness=0.33 --op menger-sponge:fractional=true,thickness=0.33"
  "add-handle-hermite|--primitive cube --op add-handle-hermite:f1=0,c1=0,f2=5,c2=0 --op catmull-clark"
  "rind|--primitive soccer-ball --op rind-thickness:faces=0;5;10 --op catmull-clark"
  "columns|--primitive octahedron --op columns --op doo-sabin"
  "pentagonalization|--primitive cube --op catmull-clark --op pentagonalization"
  "tile-texture|--primitive cube --op catmull-clark:levels=2 --op tile-texture:n=2"
)
for shot in "${shots[@]}"; do
  name=${shot%%|*}
  args=${shot#*|}
  # Skip the shots whose operators are not registered in this build.
  skip=0
  for word in $args; do
    case $word in
      --op) ;;
      --primitive) ;;
      *) op=${word%%:*}; if [[ $prev == --op || $prev == --primitive ]] && ! has "$op"; then skip=1; fi ;;
    esac
    prev=$word
  done
  if [ $skip = 1 ]; then echo "skip $name (not registered)"; continue; fi
  mode=flat
  [[ $name == *wire* ]] && mode=wire
  # shellcheck disable=SC2086
  "$cli" $args --render "$out/$name.png" --view iso --size 480x360 --mode $mode
  echo "wrote docs/gallery/$name.png"
done
