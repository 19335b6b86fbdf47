#!/usr/bin/env bash
# The README's run command: start contimod on a private DDS domain (loopback profile), ask it a few
# questions with `contimo` (ik, fk, under load, constrained, a workspace job, planned trajectories), run the pick-and-place scheduler against it,
# ask it once over HTTP through contimo-gateway, then stop both with SIGTERM and check that they exit 0.
# Usage: deploy/run-demo.sh [BUILD_DIR]   (default ./build)
set -euo pipefail
build=${1:-./build}
here=$(cd "$(dirname "$0")" && pwd)
contimod=$build/service/contimod
contimo=$build/clients/contimo/contimo
pnp=$build/clients/pick_and_place/contimo-pick-and-place
gateway=$build/clients/gateway/contimo-gateway
jobs=$here/../clients/pick_and_place/jobs.example.json
for exe in "$contimod" "$contimo" "$pnp"; do
  [[ -x $exe ]] || { echo "run-demo: $exe not found (build with CONTIMO_BUILD_SERVICE=ON first)" >&2; exit 2; }
done
domain=${CONTIMO_DEMO_DOMAIN:-$(( 100 + $$ % 100 ))}
export CONTIMO_PROFILE=${CONTIMO_PROFILE:-$here/profiles/loopback.xml}
log=$(mktemp -t contimod-demo.XXXXXX.log)

"$contimod" --domain "$domain" --log-level info >"$log" 2>&1 &
daemon=$!
cleanup() { if kill -0 "$daemon" 2>/dev/null; then kill -KILL "$daemon" 2>/dev/null || true; fi; }
trap cleanup EXIT

echo "== contimod (pid $daemon) on DDS domain $domain, profile $CONTIMO_PROFILE =="
ok=0
for _ in $(seq 1 20); do  # bounded: at most ~20 x 1 s
  if "$contimo" ping --domain "$domain" --timeout 1 >/dev/null 2>&1; then ok=1; break; fi
  kill -0 "$daemon" 2>/dev/null || break
done
if [[ $ok != 1 ]]; then echo "run-demo: contimod did not answer" >&2; cat "$log" >&2; exit 1; fi
"$contimo" ping --domain "$domain"

run() { echo "\$ contimo $*"; "$contimo" --domain "$domain" --timeout 5 "$@"; echo; }
run ik --robot cdr --position 0.075,0,-0.175
run fk --robot cdr --actuation 0.3452424983441996,0.32161708600025807,0.32161708600025807
run ik --robot planar --pose 0.05,0,0.17453292519943295 --json
run fk --robot planar --actuation 0.010146341178140603,0.004283924006576045,0.0013318983756904939
# The same target with a 1 kg payload on the platform: the load-aware (Cosserat rod) model, and how far it sags.
run ik --robot cdr --position 0.075,0,-0.175 --model kinetostatic --load 0,0,-9.81
# Beyond the CDR's reach: the nearest feasible pose from the daemon's Ipopt worker processes (exit 1: not ok).
run ik --robot cdr --position 0.4,0,-0.175 --constrained always || true
# A workspace job with progress on stderr (contimo-ipopt-worker is found beside contimod or in the build tree).
run workspace --robot planar --resolution 0.004
run plan --robot cdr --pick-and-place -0.1,0,-0.225:0.1,0.05,-0.225 --lift 0.04 --v-max 0.4 --a-max 4
# A short move planned under the 1 kg payload: every sample's actuation holds the loaded platform on the path.
run plan --robot cdr --line 0.05,0,-0.2:0.08,0.02,-0.19 --model kinetostatic --load 0,0,-9.81
# The scheduler plans every job through the daemon (4 in flight); one example job is out of reach, refused.
echo "\$ contimo-pick-and-place --jobs clients/pick_and_place/jobs.example.json"
"$pnp" --domain "$domain" --timeout 5 --jobs "$jobs"
echo
sleep 1  # the status topic is published every second: let it count the plans
run status

# The HTTP gateway, briefly: the same ik as JSON over HTTP (bash's /dev/tcp: no HTTP client needed), its
# readiness and a few of its Prometheus metrics, then SIGTERM (exit 0).
if [[ -x $gateway ]]; then
  "$gateway" --domain "$domain" --listen 127.0.0.1:0 >"$log.gateway" 2>&1 &
  gw=$!
  port=
  for _ in $(seq 1 50); do  # bounded: at most ~5 s
    port=$(sed -n 's/.*"event":"listening".*"port":\([0-9]*\).*/\1/p' "$log.gateway" | head -1)
    [[ -n $port ]] && break
    sleep 0.1
  done
  http() {  # METHOD PATH [BODY]: the response body (HTTP/1.0, so the server closes when done)
    local body=${3:-}
    exec 3<>"/dev/tcp/127.0.0.1/$port"
    printf '%s %s HTTP/1.0\r\nHost: localhost\r\nContent-Type: application/json\r\nContent-Length: %d\r\n\r\n%s' \
      "$1" "$2" "${#body}" "$body" >&3
    sed '1,/^\r$/d' <&3
    exec 3<&-
  }
  if [[ -n $port ]]; then
    echo "== contimo-gateway (pid $gw) on http://127.0.0.1:$port/ =="
    for _ in $(seq 1 30); do http GET /readyz | grep -q ready && break; sleep 0.1; done
    echo "\$ curl http://127.0.0.1:$port/v1/ik -d '{\"robot\": \"cdr\", \"position\": [0.075, 0, -0.175]}'"
    http POST /v1/ik '{"robot": "cdr", "position": [0.075, 0, -0.175]}'
    echo "\$ curl http://127.0.0.1:$port/metrics | grep ..."
    http GET /metrics | grep -E '^contimo_(gateway_http_requests_total|daemon_queue_depth|daemon_warm_cache_entries)' || true
  fi
  kill -TERM "$gw"
  gw_status=0
  wait "$gw" || gw_status=$?
  echo "== contimo-gateway exited with status $gw_status =="
  rm -f "$log.gateway"
  [[ $gw_status == 0 ]] || exit "$gw_status"
  echo
fi

kill -TERM "$daemon"
status=0
wait "$daemon" || status=$?
echo "== contimod exited with status $status =="
sed -n '1,3p;$p' "$log"
rm -f "$log"
exit "$status"
