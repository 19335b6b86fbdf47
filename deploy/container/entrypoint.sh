#!/bin/bash
# Container entrypoint: turns environment variables into contimod flags and execs contimod, so contimod is
# PID 1 and receives `podman/docker stop`'s SIGTERM itself (it blocks and sigwaits the signal, which works
# for PID 1 too). Also the health check and the status watcher of the compose file.
#
#   contimo-entrypoint [contimod] [FLAG...]   the daemon (flags given here win over the environment)
#   contimo-entrypoint health                 exit 0 when the daemon answers a ping within 1 s
#   contimo-entrypoint watch                  print the status topic (JSON) every CONTIMO_WATCH_S seconds
#   contimo-entrypoint PROGRAM [ARG...]       any other program of the image (contimo, contimo-load, ...)
#
# Environment: CONTIMO_DOMAIN (0), CONTIMO_LOG_FORMAT (text|json), CONTIMO_LOG_LEVEL (info),
# CONTIMO_CONFIG (TOML/INI file), CONTIMO_PROFILE and CONTIMO_ROBOT_DIR (read by the programs themselves),
# CONTIMO_HEALTH_PROFILE (profile of the health check's client; default CONTIMO_PROFILE), CONTIMO_WATCH_S (5).
set -euo pipefail

has_flag() {  # FLAG ARG...: is --flag or --flag=... among the arguments?
  local flag=$1; shift
  local a
  for a in "$@"; do [[ $a == "$flag" || $a == "$flag="* ]] && return 0; done
  return 1
}

cmd=${1:-contimod}
case "$cmd" in
  -*) cmd=contimod ;;          # only flags: they are contimod's
  *) shift || true ;;
esac

case "$cmd" in
  contimod)
    args=()
    has_flag --domain "$@" || args+=(--domain "${CONTIMO_DOMAIN:-0}")
    has_flag --log-format "$@" || args+=(--log-format "${CONTIMO_LOG_FORMAT:-text}")
    has_flag --log-level "$@" || args+=(--log-level "${CONTIMO_LOG_LEVEL:-info}")
    # contimod reads CONTIMO_PROFILE itself, but as a flag the start-up log line names the file in use.
    if [[ -n ${CONTIMO_PROFILE:-} ]] && ! has_flag --profile "$@"; then args+=(--profile "$CONTIMO_PROFILE"); fi
    if [[ -n ${CONTIMO_CONFIG:-} ]] && ! has_flag --config "$@"; then args+=(--config "$CONTIMO_CONFIG"); fi
    # Replicas (`--scale contimod=3`) share the host's name and may share a pid: each gets a random instance id
    # (its request partition) unless CONTIMO_INSTANCE_ID names one. CONTIMO_UNADDRESSED=no on every replica but
    # at most one, or a client that names no instance is answered by each.
    if ! has_flag --instance-id "$@"; then
      args+=(--instance-id "${CONTIMO_INSTANCE_ID:-$(hostname)-$(head -c 4 /dev/urandom | od -An -tx1 | tr -d ' \n')}")
    fi
    has_flag --unaddressed "$@" || args+=(--unaddressed "${CONTIMO_UNADDRESSED:-yes}")
    # One stream for the container's log: spdlog writes to stderr, Fast DDS to stdout.
    exec 2>&1
    exec contimod "${args[@]}" "$@"
    ;;
  health)
    profile=${CONTIMO_HEALTH_PROFILE:-${CONTIMO_PROFILE:-}}
    exec contimo ${profile:+--profile "$profile"} --domain "${CONTIMO_DOMAIN:-0}" --timeout 1 ping
    ;;
  watch)
    # Runs until stopped; the trap makes SIGTERM end it at once although bash is PID 1.
    trap 'exit 0' TERM INT
    while true; do
      contimo --domain "${CONTIMO_DOMAIN:-0}" --timeout 3 status --json || echo '{"status":"no contimod answered"}'
      sleep "${CONTIMO_WATCH_S:-5}" &
      wait $! || true
    done
    ;;
  *)
    exec "$cmd" "$@"
    ;;
esac
