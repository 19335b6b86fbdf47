#!/usr/bin/env bash
# Benchmark of several contimod instances as one service (README.md, "Benchmarks"; not a test, not in CTest):
#
#   scaling  throughput of solver-bound calls (kinetostatic ik, 1 kg payload; or --mix) against one daemon and
#            against two, each daemon pinned to its own core (taskset: core 0 and 1) with --workers 1; the client
#            is contimo-load --spread round-robin, 4 clients, unpinned. Reports two/one, each daemon's CPU share
#            of its core, and how many cores the rest of the machine took meanwhile (on a 2-core machine the
#            load tool and any other job share the daemons' cores, which caps two/one below 2).
#   spread   the spreading layer's cost: one daemon, one closed-loop client of cheap calls (ik, so the transport
#            and the client library dominate), p50 with --spread round-robin (instance learnt from the status
#            topic, a request writer in its partition) against --spread unaddressed (the default partition, the
#            path of clients before addressing). Reports (spread - unaddressed) / unaddressed of p50.
# Runs alternate (one, two, one, two, ...) and the medians are reported, so a burst of other load on a shared
# machine hits both sides alike.
#
#   tests/bench/multi_instance.sh [--build DIR] [--rounds N] [--requests N] [--clients N] [--mix MIX]
#                                 [--no-warm-start] [--spread-only] [--json]
# --mix is contimo-load's for the scaling runs (default kinetostatic=1; constrained=1: Ipopt, each daemon with
# one worker process, pinned with it); --no-warm-start goes to those runs too.
#
# As root everything runs inside a network namespace of its own (its loopback only: no other participant on the
# machine can meet these); otherwise on the loopback profile's domain $CONTIMO_BENCH_DOMAIN (default 7).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$here/../../build
rounds=5 requests=4000 clients=4 json=0 mix=kinetostatic=1 load_extra=() scaling=1
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --requests) requests=$2; shift 2 ;;
    --clients) clients=$2; shift 2 ;;
    --mix) mix=$2; shift 2 ;;
    --no-warm-start) load_extra+=(--no-warm-start); shift ;;
    --spread-only) scaling=0; shift ;;
    --json) json=1; shift ;;
    -h|--help) sed -n '2,/^set /p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "multi_instance.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
contimod=$build/service/contimod
load=$build/clients/load/contimo-load
for p in "$contimod" "$load"; do [ -x "$p" ] || { echo "multi_instance.sh: $p not built" >&2; exit 2; }; done
cores=$(nproc)
[ "$cores" -ge 2 ] || { echo "multi_instance.sh: needs 2 cores (one per daemon), this machine has $cores" >&2; exit 2; }
# shellcheck source=bench_env.sh
source "$here/bench_env.sh" cmbench

# Daemon `id` pinned to core `core`, one solver worker; `a` also takes unaddressed requests.
start_daemon() {
  local id=$1 core=$2 unaddressed=no
  [ "$id" = a ] && unaddressed=yes
  "${run[@]}" taskset -c "$core" "$contimod" --domain "$domain" --instance-id "bench-$id" --workers 1 --ipopt-workers 1 \
    --unaddressed $unaddressed --stats-s 0 --log-level warn >>"$work/daemon-$id.log" 2>&1 &
  pids+=($!)
  eval "pid_$id=$!"
}
stop_daemon() {
  local p
  p=$(eval echo "\$pid_$1")
  kill -TERM "$p" && wait "$p" || true
}
# contimo-load with a time bound; prints its --json report.
load_json() {
  timeout 120 "${run[@]}" "$load" --domain "$domain" --json --warmup 50 --duration 60 "$@"
}
# CPU seconds a daemon and its worker processes (Ipopt) have used: user + system, /proc/PID/stat fields 14, 15.
cpu_s() {
  local p kids
  kids=$(cat /proc/"$1"/task/*/children 2>/dev/null || true)
  for p in "$1" $kids; do cat "/proc/$p/stat" 2>/dev/null || true; done |
    awk -v hz="$(getconf CLK_TCK)" '{ sub(/^.*\) /, ""); t += $12 + $13 } END { print t / hz }'
}
# CPU seconds of this script's finished children (contimo-load runs): /proc/$$/stat cutime + cstime.
finished_children_s() { awk -v hz="$(getconf CLK_TCK)" '{ sub(/^.*\) /, ""); print ($14 + $15) / hz }' "/proc/$$/stat"; }
# CPU seconds the whole machine has been busy (every core; /proc/stat: all but idle and iowait).
machine_busy_s() { awk -v hz="$(getconf CLK_TCK)" '/^cpu / { print ($2 + $3 + $4 + $7 + $8 + $9) / hz }' /proc/stat; }
now_s() { date +%s.%N; }
# Share of one core process `pid` used since `cpu0` at `t0`, in %.
busy() { python3 -c "print(100.0 * ($(cpu_s "$1") - $2) / ($(now_s) - $3))"; }
field() { python3 -c "import json,sys; r=json.load(sys.stdin); print($1)"; }
median() { printf '%s\n' "$@" | sort -g | awk '{v[NR]=$1} END {print (NR % 2) ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2}'; }

one=() two=() ratio=() p50_spread=() p50_plain=() cost=() busy_one=() busy_two=() others=()
start_daemon a 0
for r in $(seq "$rounds"); do
  # scaling: one instance (b stopped), then two
  if [ "$scaling" = 1 ]; then
    # (the daemons' CPU share covers the whole contimo-load run, discovery and warm-up included: a lower bound)
    c0=$(cpu_s "$pid_a") t0=$(now_s)
    j=$(load_json --spread round-robin --instances 1 --clients "$clients" --mix "$mix" "${load_extra[@]}" --requests "$requests")
    busy_one+=("$(busy "$pid_a" "$c0" "$t0")")
    one+=("$(field 'r["per_s"]' <<<"$j")")
    start_daemon b 1
    sleep 0.5
    c0=$(cpu_s "$pid_a") c1=$(cpu_s "$pid_b") m0=$(machine_busy_s) self0=$(finished_children_s) t0=$(now_s)
    j=$(load_json --spread round-robin --instances 2 --clients "$clients" --mix "$mix" "${load_extra[@]}" --requests "$requests")
    busy_two+=("$(python3 -c "print(($(busy "$pid_a" "$c0" "$t0") + $(busy "$pid_b" "$c1" "$t0")) / 2)")")
    # What the rest of the machine took meanwhile, in cores: all busy time less the daemons' and contimo-load's.
    others+=("$(python3 -c "print((($(machine_busy_s) - $m0) - ($(finished_children_s) - $self0) - ($(cpu_s "$pid_a") - $c0) - ($(cpu_s "$pid_b") - $c1)) / ($(now_s) - $t0))")")
    two+=("$(field 'r["per_s"]' <<<"$j")")
    [ "$(field 'len(r["instances"])' <<<"$j")" = 2 ] || { echo "multi_instance.sh: two instances did not both answer: $j" >&2; exit 1; }
    stop_daemon b
    ratio+=("$(python3 -c "print(${two[-1]} / ${one[-1]})")")
  else
    one+=(0) two+=(0) ratio+=(0) busy_one+=(0) busy_two+=(0) others+=(0)
  fi
  # spreading cost: one daemon, one client, cheap calls
  # (which side runs first alternates by round: a run right after the heavy one above is not always the same side)
  ik_p50() { load_json "$@" --clients 1 --mix ik=1 --requests 4000 | field 'r["operations"]["ik"]["p50_us"]'; }
  if [ $((r % 2)) = 1 ]; then
    p50_plain+=("$(ik_p50 --spread unaddressed)")
    p50_spread+=("$(ik_p50 --spread round-robin --instances 1)")
  else
    p50_spread+=("$(ik_p50 --spread round-robin --instances 1)")
    p50_plain+=("$(ik_p50 --spread unaddressed)")
  fi
  cost+=("$(python3 -c "print(100.0 * (${p50_spread[-1]} - ${p50_plain[-1]}) / ${p50_plain[-1]})")")
  [ "$json" = 1 ] || printf 'round %d: %s %.0f/s one (daemon %.0f %% of its core), %.0f/s two (each %.0f %%; other processes %.2f cores): %.2fx; ik p50 %.0f us unaddressed, %.0f us spread (%+.1f %%)\n' \
    "$r" "$mix" "${one[-1]}" "${busy_one[-1]}" "${two[-1]}" "${busy_two[-1]}" "${others[-1]}" "${ratio[-1]}" "${p50_plain[-1]}" \
    "${p50_spread[-1]}" "${cost[-1]}"
done
load_avg=$(cut -d' ' -f1-3 /proc/loadavg)
if [ "$json" = 1 ]; then
  printf '{"rounds":%d,"requests":%d,"clients":%d,"one_per_s":%s,"two_per_s":%s,"ratio":%s,"daemon_busy_percent_one":%s,"daemon_busy_percent_two":%s,"other_cores_two":%s,"ik_p50_unaddressed_us":%s,"ik_p50_spread_us":%s,"spread_cost_percent":%s,"load_average":"%s"}\n' \
    "$rounds" "$requests" "$clients" "$(median "${one[@]}")" "$(median "${two[@]}")" "$(median "${ratio[@]}")" \
    "$(median "${busy_one[@]}")" "$(median "${busy_two[@]}")" "$(median "${others[@]}")" \
    "$(median "${p50_plain[@]}")" "$(median "${p50_spread[@]}")" "$(median "${cost[@]}")" "$load_avg"
else
  [ "$scaling" = 0 ] || printf 'median of %d rounds: two instances %.2fx one (target >= 1.8; other processes took %.2f of the %d cores)\n' \
    "$rounds" "$(median "${ratio[@]}")" "$(median "${others[@]}")" "$cores"
  printf 'median of %d rounds: spreading costs %+.1f %% of p50 (target <= 5 %%; median p50 %.0f us unaddressed, %.0f us spread); load average %s\n' \
    "$rounds" "$(median "${cost[@]}")" "$(median "${p50_plain[@]}")" "$(median "${p50_spread[@]}")" "$load_avg"
fi
