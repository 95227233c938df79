#!/usr/bin/env bash
# The application tests' Xvfb fixture (CTest FIXTURES_SETUP / FIXTURES_CLEANUP):
#   xvfb_fixture.sh start --state-dir DIR   start one Xvfb (1920x1080x24) on a free display
#   xvfb_fixture.sh stop  --state-dir DIR   stop the Xvfb that `start` recorded in DIR
# `start` leaves DIR/display (":N") and DIR/xvfb.pid for the tests to read.
#
# Why 1920x1080: gfxrecon-replay 0.9.18 waits forever for a window manager when a trace's
# window is as wide or as tall as the screen (the Sascha Willems traces are 1280x720).
# Robustness for CI (fresh clone, root, no stdin): displays with a lock file or socket
# of anyone else's are skipped rather than cleaned up; readiness comes from Xvfb's own
# SIGUSR1 report, not from client tools that may not be installed; Xvfb runs in its own
# session with no inherited terminal or pipes, so CTest does not wait on it.
set -euo pipefail

POM_LOG_TAG="xvfb_fixture"
# shellcheck source=apps_common.sh
source "$(dirname "${BASH_SOURCE[0]}")/apps_common.sh"

readonly FIRST_DISPLAY="${POM_XVFB_FIRST_DISPLAY:-100}"
readonly DISPLAY_TRIES=100
readonly READY_TIMEOUT_S=20
readonly SCREEN="1920x1080x24"

usage() { die "usage: $0 start|stop --state-dir DIR"; }

{ [ $# -eq 3 ] && [ "$2" = "--state-dir" ]; } || usage
readonly ACTION="$1"
readonly STATE_DIR="$3"

is_our_xvfb() {  # PID: true when PID is alive and is an Xvfb process
  local pid="$1"
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "Xvfb" ]
}

stop_recorded_xvfb() {
  [ -f "$STATE_DIR/xvfb.pid" ] || return 0
  local pid display
  pid="$(cat "$STATE_DIR/xvfb.pid")"
  display="$(cat "$STATE_DIR/display" 2>/dev/null || true)"
  if is_our_xvfb "$pid"; then
    kill -TERM "$pid" 2>/dev/null || true
    local waited=0
    while is_our_xvfb "$pid" && [ "$waited" -lt 50 ]; do
      sleep 0.2
      waited=$((waited + 1))
    done
    if is_our_xvfb "$pid"; then
      log "Xvfb $pid ignored SIGTERM; killing it"
      kill -KILL "$pid" 2>/dev/null || true
      sleep 0.5
    fi
    log "stopped Xvfb $pid on $display"
  else
    log "recorded Xvfb $pid on $display is not running; nothing to stop"
  fi
  # A killed server leaves its lock and socket behind; remove them only if they are ours.
  local number="${display#:}"
  if [ -n "$number" ] && [ -f "/tmp/.X$number-lock" ] && [ "$(tr -d ' \n' <"/tmp/.X$number-lock")" = "$pid" ]; then
    rm -f "/tmp/.X$number-lock" "/tmp/.X11-unix/X$number"
  fi
  rm -f "$STATE_DIR/xvfb.pid" "$STATE_DIR/display"
}

display_in_use() {  # N: any trace of another server on :N (live or stale) rules it out
  local number="$1"
  [ -e "/tmp/.X$number-lock" ] || [ -e "/tmp/.X11-unix/X$number" ]
}

# try_display N: starts Xvfb on :N; returns 0 once it reports ready, 1 if it fails.
# Readiness: an X server that starts with SIGUSR1 ignored sends SIGUSR1 to its parent
# once it accepts connections (what xinit relies on). -displayfd would also report
# readiness, but then Xvfb writes no /tmp/.X<N>-lock, and other servers rely on that.
try_display() {
  local number="$1" log_file="$STATE_DIR/xvfb.log"
  XVFB_READY=0
  trap 'XVFB_READY=1' USR1
  # The subshell execs setsid, which execs Xvfb: Xvfb's parent is this script.
  (
    trap '' USR1
    exec setsid Xvfb ":$number" -screen 0 "$SCREEN" -nolisten tcp -noreset </dev/null >"$log_file" 2>&1
  ) &
  local pid=$!
  local waited=0 limit=$((READY_TIMEOUT_S * 10))
  while [ "$XVFB_READY" -eq 0 ] && [ "$waited" -lt "$limit" ] && kill -0 "$pid" 2>/dev/null; do
    sleep 0.1
    waited=$((waited + 1))
  done
  trap - USR1
  if [ "$XVFB_READY" -eq 1 ]; then
    # The server's lock file names its pid; prefer it in case setsid had to fork.
    local lock_pid
    lock_pid="$(tr -d ' \n' <"/tmp/.X$number-lock" 2>/dev/null || true)"
    if is_our_xvfb "$lock_pid"; then pid="$lock_pid"; fi
    is_our_xvfb "$pid" || { log "Xvfb on :$number reported ready but is gone"; return 1; }
    echo ":$number" >"$STATE_DIR/display"
    echo "$pid" >"$STATE_DIR/xvfb.pid"
    return 0
  fi
  if ! kill -0 "$pid" 2>/dev/null; then
    log "Xvfb on :$number exited before becoming ready; last log lines:"
    tail -n 3 "$log_file" | sed 's/^/    /' || true
    return 1
  fi
  log "Xvfb on :$number not ready after ${READY_TIMEOUT_S}s; stopping it"
  kill -KILL "$pid" 2>/dev/null || true
  return 1
}

start() {
  require_command Xvfb "Debian package xvfb"
  require_command setsid "Debian package util-linux"
  mkdir -p "$STATE_DIR" || die "cannot create state directory $STATE_DIR"
  # A previous ctest run that was interrupted may have left its Xvfb running.
  stop_recorded_xvfb
  local number="$FIRST_DISPLAY" last=$((FIRST_DISPLAY + DISPLAY_TRIES - 1))
  while [ "$number" -le "$last" ]; do
    if display_in_use "$number"; then
      number=$((number + 1))
      continue
    fi
    if try_display "$number"; then
      log "Xvfb $(cat "$STATE_DIR/xvfb.pid") ready on :$number ($SCREEN)"
      return 0
    fi
    number=$((number + 1))  # lost a race for :N, or it failed there; try the next one
  done
  die "could not start Xvfb on any display :$FIRST_DISPLAY..:$last (see $STATE_DIR/xvfb.log)"
}

case "$ACTION" in
  start) start ;;
  stop) stop_recorded_xvfb ;;
  *) usage ;;
esac
