#!/usr/bin/env bash
# The systemd unit (deploy/systemd/contimod.service.in): `systemd-analyze verify` accepts it without a warning
# (and does catch a broken copy), it keeps its restart policy and hardening, and contimod speaks the readiness
# protocol Type=notify relies on: READY=1 on $NOTIFY_SOCKET once it serves, STOPPING=1 on SIGTERM.
#   tests/deploy/systemd.sh CONTIMOD WORK_DIR
# No systemd runs here as PID 1, so the unit itself is not started; a Python listener plays systemd's socket.
set -uo pipefail
contimod=$1
work=$2
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$src/tests/support/checks.sh" systemd
rm -rf "$work"
mkdir -p "$work"

# --- the unit --------------------------------------------------------------------------------------------------
# As installed, but naming this build's contimod (verify checks that ExecStart's program exists).
unit=$work/contimod.service
sed "s#@CONTIMO_BINDIR@/contimod#$contimod#" "$src/deploy/systemd/contimod.service.in" >"$unit"
grep -q '@[A-Z_]*@' "$unit" && fail "unsubstituted @VARIABLE@ left in the unit"
# --man=no: Documentation= names man:contimod(1), which is installed with the package, not here.
verify() { systemd-analyze verify --man=no "$1" 2>&1; }
out=$(verify "$unit"); code=$?
[[ $code == 0 && -z $out ]] && say "systemd-analyze verify: clean" || fail "systemd-analyze verify (exit $code): $out"
# The check can fail: an unknown option and a missing program are both reported.
sed -e 's/^Restart=on-failure/Restart=sometimes/' -e "s#^ExecStart=$contimod#ExecStart=$work/no-such-contimod#" \
    "$unit" >"$work/broken.service"
out=$(verify "$work/broken.service"); code=$?
grep -qi 'restart specifier' <<<"$out" && grep -q 'no-such-contimod' <<<"$out" ||
  fail "systemd-analyze verify did not report the broken copy (exit $code): $out"
for setting in Type=notify NotifyAccess=main Restart=on-failure DynamicUser=yes NoNewPrivileges=yes \
               ProtectSystem=strict ProtectHome=yes PrivateTmp=yes CapabilityBoundingSet= RestrictNamespaces=yes; do
  grep -qx "$setting" "$unit" || fail "the unit lacks $setting"
done
# What systemd makes of it: the security exposure score (lower is safer; 10 is none of the hardening).
exposure=$(systemd-analyze security --offline=true "$unit" 2>/dev/null | sed -n 's/.*Overall exposure level for .*: \([0-9.]*\).*/\1/p')
if [[ -n $exposure ]]; then
  say "systemd-analyze security: exposure $exposure"
  awk -v e="$exposure" 'BEGIN {exit !(e <= 3.0)}' || fail "exposure $exposure > 3.0: hardening lost"
fi

# --- the readiness protocol ----------------------------------------------------------------------------------
socket=$work/notify.sock
python3 - "$socket" >"$work/notify.log" 2>&1 <<'PY' &
import socket, sys
s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
s.bind(sys.argv[1])
s.settimeout(20)  # bounded: the daemon starts in well under a second
while True:
    message = s.recv(4096).decode()
    print(message, flush=True)
    if "STOPPING=1" in message:
        break
PY
listener=$!
for _ in $(seq 1 50); do [[ -S $socket ]] && break; sleep 0.1; done
[[ -S $socket ]] || fail "the listener did not bind $socket"
domain=$((160 + $$ % 70))
NOTIFY_SOCKET=$socket "$contimod" --domain "$domain" --log-level warn >"$work/contimod.out" 2>&1 &
daemon=$!
trap 'kill -KILL $daemon $listener 2>/dev/null' EXIT
ready=0
for _ in $(seq 1 100); do  # bounded: 10 s
  grep -qx 'READY=1' "$work/notify.log" && { ready=1; break; }
  kill -0 $daemon 2>/dev/null || break
  sleep 0.1
done
[[ $ready == 1 ]] && say "READY=1 received" || fail "no READY=1 from contimod: $(cat "$work/notify.log" "$work/contimod.out")"
# READY=1 comes after the ready line, when the service answers.
grep -q 'contimod ready' "$work/contimod.out" || fail "READY=1 before 'contimod ready'"
kill -TERM $daemon
wait $daemon; code=$?
wait $listener
[[ $code == 0 ]] || fail "contimod exit status $code after SIGTERM"
grep -qx 'STOPPING=1' "$work/notify.log" && say "STOPPING=1 received" || fail "no STOPPING=1: $(cat "$work/notify.log")"
# Without NOTIFY_SOCKET (not under systemd) nothing changes: the ready line, exit 0.
"$contimod" --domain "$domain" --log-level warn >"$work/plain.out" 2>&1 &
daemon=$!
for _ in $(seq 1 100); do grep -q 'contimod ready' "$work/plain.out" && break; sleep 0.1; done
grep -q 'contimod ready' "$work/plain.out" || fail "no ready line without NOTIFY_SOCKET"
kill -TERM $daemon
wait $daemon || fail "exit status $? without NOTIFY_SOCKET"

finish
