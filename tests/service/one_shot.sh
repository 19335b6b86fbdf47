#!/usr/bin/env bash
# One-shot clients (CTest service.OneShotClients): what a script or a health check pays for asking once.
#
# Checks, against a real contimod on a private domain:
#   - contimo needs no Ipopt, MUMPS or Ceres library at start (they are in libcontimo-local-solvers.so, loaded
#     only by --local constrained IK and calibration: clients/contimo/local_solvers.hpp);
#   - a one-shot ik answers exactly what --local answers (the JSON, less the solve time);
#   - contimo-load one-shot: 20 sequential processes and 5 rounds of 6 started at once, every one exits 0 with
#     its answer (the figures are printed, not judged: speed is the benchmark's business, README).
#   - the daemon exits 0 on SIGTERM.
#
#   tests/service/one_shot.sh CONTIMOD CONTIMO CONTIMO_LOAD
set -u
contimod=${1:?usage: one_shot.sh CONTIMOD CONTIMO CONTIMO_LOAD}
contimo=${2:?usage}
load=${3:?usage}
work=$(mktemp -d)
dpid=""
cleanup() {
  if [ -n "$dpid" ]; then kill -KILL "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail=0
failed() { echo "FAIL: $*"; fail=1; }

needed=$(readelf -d "$contimo" | grep NEEDED)
echo "$needed" | sed 's/^/  /'
if grep -qiE "ipopt|mumps|ceres|glog|metis|gfortran" <<<"$needed"; then failed "contimo needs a solver library at start"; fi

# 230..232 with the loss test (both RUN_SERIAL), clear of the other service tests' 10..229.
domain=$((230 + $$ % 3))
"$contimod" --domain "$domain" --ipopt-workers 0 --stats-s 0 --log-level warn >"$work/daemon.log" 2>&1 &
dpid=$!
timeout 30 "$contimo" --domain "$domain" --timeout 20 ping >/dev/null || failed "the daemon did not answer within 20 s"

ik=(ik --robot cdr --position 0.075,0,-0.175 --json)
strip() { sed -E 's/"solve_time_us":[0-9.e+-]+//'; }
remote=$(timeout 30 "$contimo" --domain "$domain" "${ik[@]}" | strip)
local_=$("$contimo" --local "${ik[@]}" | strip)
[ -n "$remote" ] && [ "$remote" = "$local_" ] || failed "one-shot ik differs from --local: '$remote' vs '$local_'"

timeout 150 "$load" --domain "$domain" --duration 120 one-shot --runs 20 --rounds 5 --parallel 6 \
  ik --robot cdr --position 0.075,0,-0.175 >"$work/one-shot.txt" 2>&1
rc=$?
sed 's/^/  /' "$work/one-shot.txt"
[ $rc -eq 0 ] || failed "contimo-load one-shot exit $rc (a run failed or hung)"
grep -q "^x6 at once *30 runs" "$work/one-shot.txt" || failed "not all 5 rounds of 6 ran"

kill -TERM "$dpid"
wait "$dpid"
rc=$?
dpid=""
[ $rc -eq 0 ] || failed "contimod exit $rc on SIGTERM: $(tail -3 "$work/daemon.log")"
[ $fail -eq 0 ] && echo "one-shot clients: all passed"
exit $fail
