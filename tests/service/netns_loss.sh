#!/usr/bin/env bash
# Packet loss and delay (CTest label netns): contimod and contimo-load inside a network namespace of their own
# (loopback only, the default UDP-only profile), with netem on its lo: first "loss 20%", then "delay 50ms loss 5%".
# Checks: every request ends ok or in a clear timeout (lost), none misrouted, no other status, the load tool and the
# daemon do not crash or hang, the daemon exits 0 within 2 s of SIGTERM.
#
#   tests/service/netns_loss.sh CONTIMOD CONTIMO_LOAD PROFILE
#
# Where the kernel has no netem (as on the development VM), service.loss.PacketLossAndDelay (loss_shim.sh) runs the
# same cases with a userspace shim that drops and delays the processes' own datagrams.
#
# Needs root (or CAP_NET_ADMIN + CAP_SYS_ADMIN), iproute2 (ip, tc; deploy/setup.sh installs it) and the kernel's
# netem qdisc. Exit 77 (CTest SKIP_RETURN_CODE) when a namespace cannot be created or netem is not in the kernel
# (the check would then test nothing); any other failure exits 1.
set -u
contimod=${1:?usage: netns_loss.sh CONTIMOD CONTIMO_LOAD PROFILE}
load=${2:?usage: netns_loss.sh CONTIMOD CONTIMO_LOAD PROFILE}
profile=${3:?usage: netns_loss.sh CONTIMOD CONTIMO_LOAD PROFILE}
ns="contimo-loss-$$"
work=$(mktemp -d)
dpid=""

cleanup() {
  if [ -n "$dpid" ]; then kill -KILL "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi
  ip netns del "$ns" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

command -v ip >/dev/null && command -v tc >/dev/null || { echo "SKIP: needs iproute2 (ip, tc)"; exit 77; }
ip netns add "$ns" 2>"$work/err" || { echo "SKIP: cannot create a network namespace: $(cat "$work/err")"; exit 77; }
ip -n "$ns" link set lo up || { echo "FAIL: cannot bring lo up in $ns"; exit 1; }
if ! ip netns exec "$ns" tc qdisc add dev lo root netem loss 1% 2>"$work/err"; then
  echo "SKIP: this kernel has no netem qdisc (tc: $(cat "$work/err")): no loss can be applied"
  exit 77
fi

fail=0
# One run: netem arguments; a 5 s deadline per request (load --timeout-ms), 4 clients, bounded in count and time.
run_case() {
  local name=$1; shift
  ip netns exec "$ns" tc qdisc replace dev lo root netem "$@" || { echo "FAIL [$name]: tc netem $*"; return 1; }
  ip netns exec "$ns" "$contimod" --domain 7 --profile "$profile" --stats-s 0 --log-level warn >"$work/daemon-$name.log" 2>&1 &
  dpid=$!
  local t0 t1 rc out
  out="$work/load-$name.txt"
  # contimo-load may exit non-zero when requests are lost: allowed here, its table says what happened.
  timeout 90 ip netns exec "$ns" "$load" --domain 7 --profile "$profile" --clients 4 --requests 2000 --warmup 20 --duration 40 \
    --timeout-ms 5000 >"$out" 2>"$work/load-$name.err"
  rc=$?
  if [ $rc -eq 124 ]; then echo "FAIL [$name]: contimo-load hung (killed after 90 s)"; fail=1; fi
  if ! kill -0 "$dpid" 2>/dev/null; then echo "FAIL [$name]: the daemon died: $(tail -3 "$work/daemon-$name.log")"; fail=1; fi
  # The table: one row per operation, its statuses from the 10th column on ("ok=N timeout=M ..."); then
  # "lost N, misrouted M, late L". (Reading only the last column missed every status but one.)
  cat "$out"
  local statuses misrouted
  statuses=$(awk '$1 == "ik" || $1 == "ping" {for (i = 10; i <= NF; i++) print $i}' "$out")
  if [ -z "$statuses" ]; then echo "FAIL [$name]: no result table from contimo-load"; fail=1; fi
  if echo "$statuses" | grep -vqE '^(ok|timeout)=[0-9]+$'; then
    echo "FAIL [$name]: calls ended other than ok or timeout: $(echo "$statuses" | tr '\n' ' ')"; fail=1
  fi
  echo "$statuses" | grep -qE '^ok=[1-9]' || { echo "FAIL [$name]: nothing answered"; fail=1; }
  misrouted=$(sed -nE 's/.*misrouted ([0-9]+).*/\1/p' "$out")
  [ "${misrouted:-x}" = 0 ] || { echo "FAIL [$name]: misrouted ${misrouted:-?}"; fail=1; }
  t0=$(date +%s%N)
  kill -TERM "$dpid"
  local waited=0
  while kill -0 "$dpid" 2>/dev/null && [ $waited -lt 500 ]; do sleep 0.01; waited=$((waited + 1)); done
  if kill -0 "$dpid" 2>/dev/null; then
    echo "FAIL [$name]: the daemon did not exit within 5 s of SIGTERM"; fail=1
    kill -KILL "$dpid"
  fi
  wait "$dpid"; rc=$?
  t1=$(date +%s%N)
  dpid=""
  local ms=$(( (t1 - t0) / 1000000 ))
  echo "[$name] SIGTERM: exit $rc after ${ms} ms"
  [ $rc -eq 0 ] || { echo "FAIL [$name]: daemon exit status $rc"; fail=1; }
  [ $ms -lt 2000 ] || { echo "FAIL [$name]: exit took ${ms} ms (promise: 2 s)"; fail=1; }
}

run_case "loss20" loss 20%
run_case "delay50-loss5" delay 50ms loss 5%
exit $fail
