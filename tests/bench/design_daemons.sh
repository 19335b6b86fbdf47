#!/usr/bin/env bash
# Benchmark of the design study as daemon jobs (README.md, "Design studies"; not a test, not in CTest): one
# study (default: the CDR paper's 41 x 41 alpha-L grid at 10 mm) three ways on this machine, one after another,
# each given the same 2 cores:
#   local  contimo --local design --threads 2                    (in this process)
#   one    one contimod --job-threads 2, contimo design          (one daemon job)
#   two    two contimod --job-threads 1 each, contimo design     (one slice each, merged by the CLI)
# Reports each wall time (/usr/bin/time around the CLI, so the daemon path includes its discovery and the
# status period the CLI waits to see every daemon), one/local and two/local, and whether all three gave the
# same designs (they must: the script fails otherwise).
#
#   tests/bench/design_daemons.sh [--build DIR] [--sweep S ... (replaces the default two)] [--resolution R]
#
# As root the daemons and clients run inside a network namespace of their own (its loopback only); otherwise on
# the loopback profile's domain $CONTIMO_BENCH_DOMAIN (default 7).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$here/../../build
sweeps=() resolution=0.01
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --sweep) sweeps+=(--sweep "$2"); shift 2 ;;
    --resolution) resolution=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set /p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "design_daemons.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ ${#sweeps[@]} -gt 0 ] || sweeps=(--sweep alpha=45:85:1 --sweep L=0.040:0.080:0.001)
contimod=$build/service/contimod
cli=$build/clients/contimo/contimo
for p in "$contimod" "$cli"; do [ -x "$p" ] || { echo "design_daemons.sh: $p not built" >&2; exit 2; }; done
# shellcheck source=bench_env.sh
source "$here/bench_env.sh" cmdesign
study=(--robot cdr design "${sweeps[@]}" --resolution "$resolution" --json)

start_daemon() {  # id, job threads, unaddressed
  "${run[@]}" "$contimod" --domain "$domain" --instance-id "$1" --job-threads "$2" --unaddressed "$3" --stats-s 0 \
    --log-level warn >>"$work/daemon-$1.log" 2>&1 &
  pids+=($!)
}
stop_daemons() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  wait "${pids[@]}" 2>/dev/null || true
  pids=()
}
timed() {  # name, command...: the wall time into $work/name.s, the JSON into $work/name.json
  local name=$1; shift
  /usr/bin/time -f %e -o "$work/$name.s" "$@" >"$work/$name.json" 2>"$work/$name.err" ||
    { echo "design_daemons.sh: the $name run failed:" >&2; cat "$work/$name.err" >&2; exit 1; }
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
timed local "${run[@]}" "$cli" --local "${study[@]}" --threads 2
start_daemon one 2 yes
timed one "${run[@]}" "$cli" --domain "$domain" --timeout 30 "${study[@]}"
stop_daemons
start_daemon da 1 yes
start_daemon db 1 no
timed two "${run[@]}" "$cli" --domain "$domain" --timeout 30 "${study[@]}"
stop_daemons
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"

python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
res = {n: json.load(open(f"{w}/{n}.json")) for n in ("local", "one", "two")}
wall = {n: float(open(f"{w}/{n}.s").read().split()[-1]) for n in res}
same = res["local"]["designs"] == res["one"]["designs"] == res["two"]["designs"]
print(f"designs: {len(res['local']['designs'])}, optimum {res['local']['optimum']}")
for n in ("local", "one", "two"):
    slices = ", ".join(f"{s['instance']}: {s['designs']}" for s in res[n].get("slices", []))
    print(f"{n:5s} wall {wall[n]:7.1f} s" + (f"  (slices {slices})" if slices else ""))
print(f"one/local {wall['one'] / wall['local']:.3f}   two/local {wall['two'] / wall['local']:.3f}")
print("same designs in all three:", same)
sys.exit(0 if same else 1)
PY
