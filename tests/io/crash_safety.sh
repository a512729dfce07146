#!/usr/bin/env bash
# Saves are atomic: a topmod-cli writing a large mesh over an existing file, killed with
# kill -9 at 200 moments spread over its measured write time, always leaves either the
# old file or the new one, whole (at least half of the kills must land mid-write: the
# temporary file is then still there). A file-size limit (ulimit -f, SIGXFSZ ignored so
# the write fails instead of killing the process) gives a clear error and the old file.
#   crash_safety.sh TOPMOD_CLI [TRIALS]
set -euo pipefail
cli="$1"
trials="${2:-200}"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT

"$cli" --primitive cube -o "$dir/old.obj"
"$cli" --primitive cube --op catmull-clark:levels=7 -o "$dir/big.dlfl" 2>/dev/null
"$cli" "$dir/big.dlfl" -o "$dir/new.obj" 2>/dev/null

now() { date +%s%N; }
seconds() { awk -v ns="$1" 'BEGIN { printf "%.6f", ns / 1e9 }'; }
# A sleep without a fork (read's timeout on a pipe nothing writes to), so that polling and
# the kill's delay are not held up by starting processes.
exec {pause_fd}<> <(:)
pause() { read -r -t "$1" -u "$pause_fd" _ || true; }
# Waits until the child has opened its temporary file (the write has begun) or ended.
wait_for_write() {
  while kill -0 "$1" 2>/dev/null && ! compgen -G "$dir/target.obj.tmp-*" >/dev/null; do pause 0.0005; done
}

# The write's duration: from the temporary file's appearance to its rename over the old
# name. Timed on this machine now, so the kills spread over it whatever the load.
cp "$dir/old.obj" "$dir/target.obj"
"$cli" "$dir/big.dlfl" -o "$dir/target.obj" 2>/dev/null &
child=$!
wait_for_write "$child"
t0=$(now)
while compgen -G "$dir/target.obj.tmp-*" >/dev/null; do pause 0.0005; done
write_ns=$(($(now) - t0))
wait "$child"
echo "crash_safety: the write takes $(seconds "$write_ns") s here"

mid=0 old=0 new=0
for ((i = 0; i < trials; i++)); do
  cp "$dir/old.obj" "$dir/target.obj"
  # Over the first 70% of the write, spread evenly (the write's duration varies from run to
  # run; the kills past its end would not test anything).
  at=$((write_ns * 7 / 10 * i / trials))
  at_s="$(seconds "$at")"
  "$cli" "$dir/big.dlfl" -o "$dir/target.obj" 2>/dev/null &
  child=$!
  wait_for_write "$child"
  pause "$at_s"
  kill -9 "$child" 2>/dev/null || true
  wait "$child" 2>/dev/null || true
  if compgen -G "$dir/target.obj.tmp-*" >/dev/null; then
    mid=$((mid + 1))
    rm -f "$dir"/target.obj.tmp-*
  fi
  if cmp -s "$dir/target.obj" "$dir/old.obj"; then
    old=$((old + 1))
  elif cmp -s "$dir/target.obj" "$dir/new.obj"; then
    new=$((new + 1))
  else
    echo "crash_safety: trial $i (kill $at_s s into the write): target.obj is neither the old file nor the new one" >&2
    exit 1
  fi
done
echo "crash_safety: $trials kills: $old left the old file, $new the new one, $mid landed mid-write"
if ((mid * 2 < trials)); then
  echo "crash_safety: only $mid of $trials kills landed mid-write (need half)" >&2
  exit 1
fi

# A file-size limit: a clear error, exit 2, the old file intact.
cp "$dir/old.obj" "$dir/target.obj"
set +e
msg="$( (ulimit -f 256; trap '' XFSZ; exec "$cli" "$dir/big.dlfl" -o "$dir/target.obj") 2>&1)"
rc=$?
set -e
echo "crash_safety: under ulimit -f: exit $rc: $msg"
[ "$rc" -eq 2 ] || { echo "crash_safety: expected exit 2" >&2; exit 1; }
case "$msg" in
  *"topmod-cli: error:"*"target.obj"*"File too large"*) ;;
  *) echo "crash_safety: the message does not say the file is too large" >&2; exit 1 ;;
esac
cmp -s "$dir/target.obj" "$dir/old.obj" || { echo "crash_safety: the old file was not kept" >&2; exit 1; }
if compgen -G "$dir/target.obj.tmp-*" >/dev/null; then
  echo "crash_safety: a temporary file was left behind" >&2
  exit 1
fi
echo "crash_safety: passed"
