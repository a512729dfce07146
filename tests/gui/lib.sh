# Shared helpers of the Xvfb scenarios (sourced by each script; every script still
# starts its own X server, HOME and application, so each runs on its own).
#
# After `gui_setup "$@"`: TOPMOD, CLI, work (a fresh directory, the current one), HOME
# (inside it: fresh preferences and no recovery file), DISPLAY (a new Xvfb).
set -euo pipefail

gui_setup() {
  TOPMOD=$(realpath "$1")
  CLI=$(realpath "$2")
  for tool in Xvfb xdotool import convert; do
    if ! command -v "$tool" >/dev/null 2>&1; then
      echo "SKIP: $tool is not installed"
      exit 77
    fi
  done
  work=$(mktemp -d /tmp/topmod-gui-test.XXXXXX)
  xvfb_pid=""
  app_pid=""
  trap gui_cleanup EXIT
  # Xvfb picks a free display itself and writes its number to fd 3 once it accepts
  # connections (-displayfd), so scripts run in parallel never share or steal one;
  # -noreset: no server reset (refusing connections meanwhile) when a client leaves.
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$work/display" >"$work/xvfb.log" 2>&1 &
  xvfb_pid=$!
  display=""
  for _ in $(seq 200); do
    if [ -s "$work/display" ] && grep -q "^[0-9][0-9]*$" "$work/display" &&
       DISPLAY=":$(cat "$work/display")" xdotool getdisplaygeometry >/dev/null 2>&1; then
      display=":$(cat "$work/display")"
      break
    fi
    kill -0 "$xvfb_pid" 2>/dev/null || break
    sleep 0.1
  done
  [ -n "$display" ] || fail "could not start Xvfb on any display"
  export DISPLAY=$display
  export HOME="$work/home"
  mkdir -p "$HOME"
  cd "$work"
  log="$work/app.log"
}

gui_cleanup() {
  [ -n "${app_pid:-}" ] && kill -9 "$app_pid" 2>/dev/null || true
  [ -n "${xvfb_pid:-}" ] && kill "$xvfb_pid" 2>/dev/null || true
  [ -n "${work:-}" ] && rm -rf "$work"
}

fail() {
  echo "FAIL: $*"
  echo "---- application log"
  cat "${log:-/dev/null}" 2>/dev/null || true
  exit 1
}

# start_app ARGS...: starts the modeler (traced, into $log, appended) and waits for its
# window and first drawn frame; sets app_pid, wid, and the viewport vx vy vw vh.
start_app() {
  local before
  before=$(grep -c "^viewport" "$log" 2>/dev/null || true)
  before=${before:-0}
  TOPMOD_TRACE=1 "$TOPMOD" -geometry 1000x700+0+0 "$@" >>"$log" 2>&1 &
  app_pid=$!
  wid=""
  for _ in $(seq 300); do
    kill -0 "$app_pid" 2>/dev/null || fail "the application exited at start"
    wid=$(xdotool search --onlyvisible --name "^TopMod" 2>/dev/null | head -1 || true)
    [ -n "$wid" ] && [ "$(grep -c "^viewport" "$log" || true)" -gt "$before" ] && break
    sleep 0.1
  done
  [ -n "$wid" ] || fail "the window did not appear"
  read -r _ vx vy vw vh _ < <(grep "^viewport" "$log" | tail -1)
  [ -n "$vh" ] || fail "the viewport did not draw"
  cx=$((vx + vw / 2))
  cy=$((vy + vh / 2))
}

# wait_log PATTERN COUNT [SECONDS]: waits until the log has COUNT lines matching PATTERN.
wait_log() {
  local pattern=$1 count=$2 seconds=${3:-15}
  for _ in $(seq $((seconds * 10))); do
    [ "$(grep -c -- "$pattern" "$log" || true)" -ge "$count" ] && return 0
    sleep 0.1
  done
  fail "expected $count log line(s) matching '$pattern' within ${seconds}s"
}

# wait_window NAME: the id of a visible window whose title matches NAME (waits for it).
wait_window() {
  local id=""
  for _ in $(seq 150); do
    id=$(xdotool search --onlyvisible --name "$1" 2>/dev/null | head -1 || true)
    [ -n "$id" ] && { echo "$id"; return 0; }
    sleep 0.1
  done
  fail "no window named '$1' appeared"
}

# wait_gone WID: waits until a window is no longer visible.
wait_gone() {
  for _ in $(seq 150); do
    xdotool search --onlyvisible --name "." 2>/dev/null | grep -qx "$1" || return 0
    sleep 0.1
  done
  fail "window $1 did not close"
}

click() { xdotool mousemove --window "$wid" "$1" "$2" click 1; sleep 0.2; }
# Keys go through XTEST to the window under the pointer (no window manager runs).
key() { xdotool mousemove --window "$wid" "$cx" "$cy" key "$@"; sleep 0.3; }
# key_in WID KEYS...: keys with the pointer over another window (a dialog).
key_in() {
  local w=$1
  shift
  xdotool mousemove --window "$w" 20 10 key "$@"
  sleep 0.3
}
type_in() {
  xdotool mousemove --window "$1" 20 10 type --delay 20 "$2"
  sleep 0.3
}

# quit_app: Ctrl+Q and wait for the process to end.
quit_app() {
  key ctrl+q
  for _ in $(seq 100); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$app_pid" 2>/dev/null; then fail "the application did not quit"; fi
  wait "$app_pid" 2>/dev/null || true
  app_pid=""
}

# counts FILE: "V E F" of a .dlfl file (one v, e, f line per element).
counts() {
  echo "$(grep -c "^v " "$1" || true) $(grep -c "^e " "$1" || true) $(grep -c "^f " "$1" || true)"
}

# wait_file FILE: waits until FILE exists.
wait_file() {
  for _ in $(seq 150); do
    [ -s "$1" ] && return 0
    sleep 0.1
  done
  fail "$1 was not written"
}

# cli_counts FILE: "V E F valid" of any mesh file, as the command-line tool reads it.
cli_counts() {
  local s
  s=$("$CLI" "$1" --stats 2>&1) || { echo "unreadable"; return 0; }
  echo "$(grep -o '"vertices": [0-9]*' <<<"$s" | grep -o '[0-9]*$') $(grep -o '"edges": [0-9]*' <<<"$s" | grep -o '[0-9]*$') $(grep -o '"faces": [0-9]*' <<<"$s" | grep -o '[0-9]*$') $(grep -q '"valid": true' <<<"$s" && echo valid || echo invalid)"
}
