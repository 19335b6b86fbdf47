#!/usr/bin/env bash
# Packet loss and delay without netem (CTest labels loss and netns: service.loss.PacketLossAndDelay).
#
# What it measures: whether every request to contimod over the UDP-only loopback profile ends in its correct
# reply within its deadline or in a clear timeout, when datagrams are lost and delayed in both directions:
#   loss20         20 % of datagrams dropped
#   loss5-delay50  5 % dropped, every datagram 50 ms late (netem's "delay 50ms loss 5%")
#   loss5-reorder  5 % dropped, 5 % of datagrams 50 ms late (the others overtake them: reordering)
# In each, contimo-load (2 clients, a bounded count of ik and ping, 5 s per call) and contimo_check_client
# (fk then ik of both robots, every reply compared with the in-process solver) run against a daemon; all three
# processes carry the shim. Checks: nothing ends other than ok or timeout, no reply misrouted or wrong, every
# request of the bounded count issued, and none timed out (Fast DDS's reliable QoS repairs the losses: the
# request and reply writers heartbeat every 100 ms, service/wire/qos.cpp); the shim dropped (and where asked,
# delayed) datagrams in every process, so a shim that did nothing fails; the daemon exits 0 within 2 s of SIGTERM.
#
# Why userspace: this kernel has no netem qdisc (no sch_netem module), so netns_loss.sh, which applies netem in a
# network namespace, skips here. contimo_loss_shim (tests/support/loss_shim.cpp) is an LD_PRELOAD library that
# drops and delays the processes' own UDP datagrams to 127.0.0.0/8 at the sendmsg/sendto calls Fast DDS makes.
# It differs from netem in where it acts (the sender, before the kernel; the loopback device itself is lossless)
# and in that the delay runs on a background thread per process; for a protocol above UDP the effect is the same:
# datagrams that never arrive, or arrive late and out of order.
#
#   tests/service/loss_shim.sh CONTIMOD CONTIMO_LOAD CHECK_CLIENT SHIM PROFILE
#
# Exit 0 when every case passed, 1 otherwise. 27-36 s in all (four runs, `ctest -L loss`, shared 2-core VM).
set -u
contimod=${1:?usage: loss_shim.sh CONTIMOD CONTIMO_LOAD CHECK_CLIENT SHIM PROFILE}
load=${2:?usage}
check=${3:?usage}
shim=${4:?usage}
profile=${5:?usage}
work=$(mktemp -d)
dpid=""

cleanup() {
  if [ -n "$dpid" ]; then kill -KILL "$dpid" 2>/dev/null; wait "$dpid" 2>/dev/null; fi
  rm -rf "$work"
}
trap cleanup EXIT

for f in "$contimod" "$load" "$check" "$shim" "$profile"; do
  [ -e "$f" ] || { echo "FAIL: $f does not exist"; exit 1; }
done
# A private domain: 230..232 are clear of the other service tests' 10..229 (another build folder's run may share
# the machine).
domain=$((230 + $$ % 3))
# Under ASan the preloaded shim comes before the sanitizer runtime in the library list, which ASan refuses by
# default; the shim has no instrumentation of its own (tests/support/CMakeLists.txt).
export ASAN_OPTIONS="${ASAN_OPTIONS:-new_delete_type_mismatch=0}:verify_asan_link_order=0"

fail=0
failed() { echo "FAIL [$name]: $*"; fail=1; }

# The shim's exit line of PROGRAM in FILE, and one counter of it.
shim_line() { grep -E "^contimo-loss\[[0-9]+ $2\]:" "$1" | tail -1; }
counter() { sed -nE "s/.*[ (]$1 ([0-9]+).*/\1/p" <<<"$2"; }

# Requires PROGRAM's exit line in FILE with dropped > 0 (and delayed > 0, all sent, when delay was asked for).
expect_shim() {
  local file=$1 program=$2 delayed=$3 line
  line=$(shim_line "$file" "$program")
  if [ -z "$line" ]; then failed "no shim report from $program (was the shim loaded?)"; return; fi
  echo "  $line"
  [ "$(counter dropped "$line")" -gt 0 ] || failed "$program: the shim dropped nothing"
  if [ "$delayed" = 1 ]; then
    [ "$(counter delayed "$line")" -gt 0 ] || failed "$program: the shim delayed nothing"
    [ "$(counter failed "$line")" = 0 ] || failed "$program: delayed copies failed to send"
  fi
  [ "$(counter overflow "$line")" = 0 ] || failed "$program: the shim's delay queue overflowed"
}

# One case: name, loss, delay fraction, delay [ms], requests for contimo-load, calls of the check client.
run_case() {
  name=$1
  local loss=$2 frac=$3 delay_ms=$4 requests=$5 checks=$6
  local delayed=0
  [ "$frac" != 0 ] && delayed=1
  echo "[$name] loss $loss, delayed fraction $frac by $delay_ms ms; domain $domain"
  local -a shim_env=(env "LD_PRELOAD=$shim" "CONTIMO_LOSS=$loss" "CONTIMO_LOSS_SEED=11"
                     "CONTIMO_DELAY_FRACTION=$frac" "CONTIMO_DELAY_MS=$delay_ms")
  "${shim_env[@]}" "$contimod" --domain "$domain" --profile "$profile" --stats-s 0 --log-level warn \
    >"$work/daemon-$name.log" 2>&1 &
  dpid=$!
  local t0 rc out="$work/load-$name.txt" chk="$work/check-$name.txt"
  t0=$(date +%s%N)
  # Bounded: --requests in all, --duration at most, and timeout(1) past that (a hang fails, it does not block CI).
  timeout 60 "${shim_env[@]}" "$load" --domain "$domain" --profile "$profile" --clients 2 --requests "$requests" \
    --warmup 0 --duration 25 --timeout-ms 5000 --mix ik=4,ping=1 >"$out" 2>"$work/load-$name.err"
  rc=$?
  [ $rc -eq 124 ] && failed "contimo-load hung (killed after 60 s)"
  timeout 60 "${shim_env[@]}" "$check" --domain "$domain" --profile "$profile" --count "$checks" --timeout-ms 5000 \
    >"$chk" 2>"$work/check-$name.err"
  rc=$?
  [ $rc -eq 124 ] && failed "check client hung (killed after 60 s)"
  echo "  clients took $(( ($(date +%s%N) - t0) / 1000000 )) ms"
  kill -0 "$dpid" 2>/dev/null || failed "the daemon died: $(tail -3 "$work/daemon-$name.log")"

  # contimo-load's table: one row per operation, its statuses from the 10th column on ("ok=N timeout=M ...");
  # then "lost N, misrouted M, late L".
  sed 's/^/  /' "$out"
  local statuses ok timeouts total misrouted
  statuses=$(awk '$1 == "ik" || $1 == "ping" {for (i = 10; i <= NF; i++) print $i}' "$out")
  [ -n "$statuses" ] || failed "no result table from contimo-load: $(tail -3 "$work/load-$name.err")"
  if grep -vqE '^(ok|timeout)=[0-9]+$' <<<"$statuses"; then
    failed "calls ended other than ok or timeout: $(tr '\n' ' ' <<<"$statuses")"
  fi
  ok=$(awk -F= '$1 == "ok" {n += $2} END {print n + 0}' <<<"$statuses")
  timeouts=$(awk -F= '$1 == "timeout" {n += $2} END {print n + 0}' <<<"$statuses")
  total=$((ok + timeouts))
  misrouted=$(sed -nE 's/.*misrouted ([0-9]+).*/\1/p' "$out")
  echo "  contimo-load: $total of $requests requests ended: ok $ok, timeout $timeouts, misrouted ${misrouted:-?}"
  [ "$total" -eq "$requests" ] || failed "contimo-load issued $total of $requests requests (its 25 s ran out?)"
  [ "$timeouts" -eq 0 ] || failed "$timeouts requests timed out (reliable QoS should have repaired every loss)"
  [ "${misrouted:-x}" = 0 ] || failed "misrouted ${misrouted:-?}"

  # check_client: "correct N, timeout M, wrong W, lost L, misrouted X, max round trip T us".
  sed 's/^/  /' "$chk"
  grep -qE 'timeout 0, wrong 0, lost 0, misrouted 0' "$chk" ||
    failed "check client: $(cat "$chk") $(tail -3 "$work/check-$name.err")"
  [ "$(sed -nE 's/.*correct ([0-9]+).*/\1/p' "$chk")" -gt 0 ] 2>/dev/null || failed "check client: nothing correct"

  local t1 ms waited=0
  t0=$(date +%s%N)
  kill -TERM "$dpid"
  while kill -0 "$dpid" 2>/dev/null && [ $waited -lt 500 ]; do sleep 0.01; waited=$((waited + 1)); done
  if kill -0 "$dpid" 2>/dev/null; then
    failed "the daemon did not exit within 5 s of SIGTERM"
    kill -KILL "$dpid"
  fi
  wait "$dpid"; rc=$?
  t1=$(date +%s%N)
  dpid=""
  ms=$(( (t1 - t0) / 1000000 ))
  echo "  SIGTERM: exit $rc after ${ms} ms"
  [ $rc -eq 0 ] || failed "daemon exit status $rc"
  [ $ms -lt 2000 ] || failed "exit took ${ms} ms (promise: 2 s)"

  # The shim's own counts: it must have disturbed every process's traffic, or the case tested nothing.
  expect_shim "$work/daemon-$name.log" contimod $delayed
  expect_shim "$work/load-$name.err" contimo-load $delayed
  expect_shim "$work/check-$name.err" contimo_check_client $delayed
}

run_case loss20 0.20 0 0 200 8
run_case loss5-delay50 0.05 1 50 60 3
run_case loss5-reorder 0.05 0.05 50 300 10
[ $fail -eq 0 ] && echo "PASS: every request answered correctly in time under loss and delay"
exit $fail
