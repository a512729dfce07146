#!/usr/bin/env bash
# The Debian package as a user gets it: cpack -G DEB, unpacked with dpkg-deb -x into a
# scratch folder, then both programs run from there (the modeler under Xvfb, opening a
# sample from the package), the desktop entry validated, the manual page naming every
# option of topmod-cli --help.
# usage: package.sh BUILD_DIR
source "$(dirname "$0")/../gui/lib.sh"
build=$(realpath "$1")
scratch=$(mktemp -d /tmp/topmod-package-test.XXXXXX)
trap 'rm -rf "$scratch"; gui_cleanup' EXIT
log="$scratch/cpack.log"

(cd "$build" && cpack -G DEB -B "$scratch/out" >"$log" 2>&1) || fail "cpack -G DEB failed"
deb=$(ls "$scratch"/out/topmod_*.deb 2>/dev/null | head -1)
[ -n "$deb" ] || fail "cpack made no .deb"
dpkg-deb -I "$deb" >"$scratch/info" || fail "dpkg-deb cannot read $deb"
grep -q "^ Package: topmod$" "$scratch/info" || fail "the package is not named topmod"
grep -q "^ Depends: .*libfltk1.3" "$scratch/info" || fail "the package does not depend on FLTK: $(cat "$scratch/info")"
root="$scratch/root"
dpkg-deb -x "$deb" "$root" || fail "dpkg-deb -x failed"

for f in usr/bin/topmod usr/bin/topmod-cli usr/share/applications/topmod.desktop \
         usr/share/icons/hicolor/128x128/apps/topmod.png usr/share/man/man1/topmod-cli.1.gz \
         usr/share/topmod/samples/cube.obj usr/share/topmod/samples/genus3hexa1.obj \
         usr/share/topmod/samples/README.md usr/share/doc/topmod/README.md; do
  [ -e "$root/$f" ] || fail "the package lacks /$f"
done

# The command-line program from the package, on a sample from the package.
cli="$root/usr/bin/topmod-cli"
"$cli" "$root/usr/share/topmod/samples/genus3hexa1.obj" --op catmull-clark --stats >"$scratch/stats.json" 2>"$log" ||
  fail "the packaged topmod-cli failed"
grep -q '"genus": 3' "$scratch/stats.json" || fail "the packaged topmod-cli lost the genus: $(cat "$scratch/stats.json")"

# The manual page names every option the program's --help lists.
man_text=$(gzip -dc "$root/usr/share/man/man1/topmod-cli.1.gz" | sed 's/\\-/-/g; s/\\f[BIRP]//g')
for opt in $("$cli" --help | grep -o -- '--[a-z][a-z-]*' | sort -u); do
  grep -q -- "$opt" <<<"$man_text" || fail "the manual page does not describe $opt"
done

command -v desktop-file-validate >/dev/null 2>&1 || fail "desktop-file-validate is missing: run scripts/setup.sh"
desktop-file-validate "$root/usr/share/applications/topmod.desktop" >"$log" 2>&1 ||
  fail "the desktop entry is not valid: $(cat "$log")"

# The modeler from the package, under Xvfb, opening a sample the package ships.
gui_setup "$root/usr/bin/topmod" "$cli"
trap 'gui_cleanup; rm -rf "$scratch"' EXIT
sample="$root/usr/share/topmod/samples/dodecahedron.obj"
start_app "$sample"
wait_log "^opened $sample V=20 E=30 F=12" 1
quit_app
echo "PASS: the package installs and both programs run from it"
