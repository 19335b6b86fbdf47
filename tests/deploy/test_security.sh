#!/usr/bin/env bash
# DDS Security on loopback: contimod with the secure profile and a test PKI, then clients with a valid
# certificate, a certificate of another CA, an expired certificate and none, and an observer.
#   test_security.sh CONTIMOD CONTIMO SECURE_PROBE WORKDIR [GATEWAY]
# Expected: the valid client gets replies; the others get no reply (client-side timeout) or cannot even
# create their participant; the daemon keeps serving; the observer reads status but cannot write requests.
# With GATEWAY (contimo-gateway): a gateway with its own motion-client identity serves HTTP ik and the
# daemon's metrics; one without an identity sees no daemon (503).
set -uo pipefail
contimod=$1 contimo=$2 probe=$3 work=$4 gateway=${5:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
source "$root/tests/support/checks.sh" security

if ! command -v openssl >/dev/null; then
  sudo=(); [[ $(id -u) -eq 0 ]] || sudo=(sudo)
  say "installing openssl (needed to make the test PKI)"
  "${sudo[@]}" apt-get update -q >/dev/null && "${sudo[@]}" apt-get install -y -q openssl >/dev/null ||
    { echo "[security] FAIL: openssl missing and cannot be installed" >&2; exit 1; }
fi

rm -rf "$work" && mkdir -p "$work"
pki=$work/pki
"$root/deploy/security/make-test-pki.sh" "$pki" >/dev/null || { echo "[security] FAIL: make-test-pki.sh" >&2; exit 1; }
# 120..159: inside the core e2e tests' range, whose tests are all RUN_SERIAL, so none of this run's unsecured
# daemons can be on it now; the feature tests' 160..229 could be (an unsecured daemon would answer the clients
# this test expects to be refused).
domain=$(( 120 + $$ % 40 ))
log=$work/contimod.log
daemon=
gateway_pid=
cleanup() {
  local p
  for p in $gateway_pid $daemon; do kill -0 "$p" 2>/dev/null && kill -KILL "$p" 2>/dev/null; done
}
trap cleanup EXIT

# 1. The library has the builtin plugins: a participant with the secure profile can be created at all.
if "$probe" --profile "$pki/client/profile.xml" --domain "$domain" --check participant >"$work/probe.out" 2>&1; then
  say "secure participant created (Fast DDS built with security)"
else
  cat "$work/probe.out"
  echo "[security] FAIL: no participant with the builtin security plugins" >&2
  exit 1
fi

# 2. The daemon with its own identity (role service).
"$contimod" --domain "$domain" --profile "$pki/contimod/profile.xml" --stats-s 0 >"$log" 2>&1 &
daemon=$!
for _ in $(seq 1 100); do  # bounded: at most ~10 s for start-up
  grep -q "contimod ready" "$log" && break
  kill -0 "$daemon" 2>/dev/null || break
  sleep 0.1
done
grep -q "contimod ready" "$log" || { cat "$log"; echo "[security] FAIL: secure contimod did not start" >&2; exit 1; }
say "contimod (pid $daemon) serving domain $domain with DDS Security"

as() {  # PROFILE TIMEOUT ARGS...: contimo as one identity; output in $work/out
  local profile=$1 timeout=$2; shift 2
  "$contimo" --profile "$profile" --domain "$domain" --timeout "$timeout" "$@" >"$work/out" 2>&1
}
client=$pki/client/profile.xml
ok=0
for _ in $(seq 1 10); do  # bounded: authentication handshakes take a moment after start-up
  if as "$client" 2 ping; then ok=1; break; fi
done
[[ $ok == 1 ]] && say "valid motion-client: ping answered" || { cat "$work/out"; fail "valid motion-client: no ping reply"; }

serving() {  # WHEN: the valid client still gets a correct ik and fk answer
  if as "$client" 5 ik --robot cdr --position 0.075,0,-0.175 --json && grep -q '"status":"ok"' "$work/out" &&
     as "$client" 5 fk --robot planar --actuation 0.010146341178140603,0.004283924006576045,0.0013318983756904939 --json &&
     grep -q '"status":"ok"' "$work/out"; then
    say "valid motion-client $1: ik and fk answered"
  else
    cat "$work/out"; fail "valid motion-client $1: no correct ik/fk reply"
  fi
  kill -0 "$daemon" 2>/dev/null || fail "contimod died ($1)"
}
serving "at first"

refused() {  # NAME PROFILE: no reply at all within a 3 s client-side timeout
  local name=$1 profile=$2 rc=0
  as "$profile" 3 ik --robot cdr --position 0.075,0,-0.175 || rc=$?
  if [[ $rc == 0 ]]; then
    cat "$work/out"; fail "$name got a reply"
  else
    say "$name: refused (exit $rc: $(tr '\n' ' ' <"$work/out" | cut -c1-160))"
  fi
  serving "after $name"
}
refused "no certificate (plain loopback profile)" "$root/deploy/profiles/loopback.xml"
refused "certificate of another CA" "$pki/other-ca/client/profile.xml"
refused "expired certificate" "$pki/expired/profile.xml"

# 3. The observer: status yes, request writer no, so no motion either.
observer=$pki/observer/profile.xml
if "$probe" --profile "$observer" --domain "$domain" --check status --timeout 10 >"$work/probe.out" 2>&1; then
  say "observer: $(grep '^status' "$work/probe.out")"
else
  cat "$work/probe.out"; fail "observer cannot read the status topic"
fi
if "$probe" --profile "$observer" --domain "$domain" --check request-writer >"$work/probe.out" 2>&1; then
  cat "$work/probe.out"; fail "observer may create a request writer"
else
  say "observer: $(grep '^request writer' "$work/probe.out" || tail -1 "$work/probe.out")"
fi
# The same probe with the motion-client identity must be allowed, or the refusal above proves nothing.
"$probe" --profile "$client" --domain "$domain" --check request-writer >"$work/probe.out" 2>&1 ||
  { cat "$work/probe.out"; fail "motion-client may not create a request writer"; }
refused "observer asking for a motion" "$observer"

# 4. Replies are private by signature: a motion-client may read only reply topics named after its own identity
#    (the daemon's access control checks a remote reader against the same signed permissions).
mallory=$pki/mallory/profile.xml
"$probe" --profile "$client" --domain "$domain" --check reply-reader --client-id client-1 >"$work/probe.out" 2>&1 &&
  say "client: $(tail -1 "$work/probe.out")" || { cat "$work/probe.out"; fail "client may not read its own reply topic"; }
if "$probe" --profile "$mallory" --domain "$domain" --check reply-reader --client-id client-1 >"$work/probe.out" 2>&1; then
  cat "$work/probe.out"; fail "mallory may read client's reply topic"
else
  say "mallory: $(grep "^reply reader" "$work/probe.out")"
fi
as "$mallory" 5 ping && say "mallory: its own ping answered (client id mallory-...)" ||
  { cat "$work/out"; fail "mallory (a valid motion-client) got no answer on its own topic"; }
serving "beside mallory"

# 5. contimo-gateway under DDS Security: its own motion-client identity (a name of its own, so its replies are
#    private to it too). Its HTTP answers come from the secure daemon; without an identity it sees none.
start_gateway() {  # PROFILE: starts it on a free port; sets gateway_pid and port
  "$gateway" --domain "$domain" --profile "$1" --listen 127.0.0.1:0 >"$work/gateway.out" 2>"$work/gateway.err" &
  gateway_pid=$! port=
  for _ in $(seq 1 100); do  # bounded: ~10 s
    port=$(listening_port <"$work/gateway.out")
    [[ -n $port ]] && break
    kill -0 "$gateway_pid" 2>/dev/null || break
    sleep 0.1
  done
}
http() { curl -s -m 5 -o "$work/http.out" -w '%{http_code}' "$@"; }
stop_gateway() {  # NAME: SIGTERM, exit status 0
  local rc=0
  kill -TERM "$gateway_pid"; wait "$gateway_pid" || rc=$?
  gateway_pid=
  [[ $rc == 0 ]] && say "$1: stopped with exit 0" || fail "$1: exit status $rc on SIGTERM"
}
if [[ -n $gateway ]]; then
  "$root/deploy/security/make-test-pki.sh" "$pki" gateway:motion-client >/dev/null || fail "make-test-pki.sh gateway"
  start_gateway "$pki/gateway/profile.xml"
  if [[ -z $port ]]; then
    cat "$work/gateway.out" "$work/gateway.err"; fail "secure gateway did not start"
  else
    code=
    for _ in $(seq 1 50); do  # bounded: ~10 s for the handshakes and the first status sample
      code=$(http "http://127.0.0.1:$port/readyz")
      [[ $code == 200 ]] && break
      sleep 0.2
    done
    if [[ $code == 200 ]] && [[ $(http -H 'Content-Type: application/json' \
          -d '{"robot": "cdr", "position": [0.075, 0, -0.175]}' "http://127.0.0.1:$port/v1/ik") == 200 ]] &&
       grep -q '"status":"ok"' "$work/http.out"; then
      say "gateway (motion-client identity): ready, HTTP ik answered by the secure daemon"
    else
      cat "$work/http.out" "$work/gateway.err"; fail "gateway with its identity: readyz $code, no ik answer"
    fi
    if [[ $(http "http://127.0.0.1:$port/metrics") == 200 ]] && grep -q '^contimo_daemon_up{instance=".*"} 1' "$work/http.out"; then
      say "gateway: /metrics has the secure daemon's status"
    else
      fail "gateway: /metrics without the daemon"
    fi
    stop_gateway "gateway (motion-client identity)"
  fi
  start_gateway "$root/deploy/profiles/loopback.xml"
  if [[ -z $port ]]; then
    cat "$work/gateway.out" "$work/gateway.err"; fail "gateway without an identity did not start"
  else
    sleep 3  # longer than the daemon's status period (1 s): a sample would have come by now
    code=$(http -H 'Content-Type: application/json' -d '{"robot": "cdr", "position": [0.075, 0, -0.175]}' \
             "http://127.0.0.1:$port/v1/ik")
    if [[ $code == 503 ]] && [[ $(http "http://127.0.0.1:$port/readyz") == 503 ]]; then
      say "gateway without an identity: 503, the secure daemon is invisible to it ($(cut -c1-100 "$work/http.out"))"
    else
      cat "$work/http.out"; fail "gateway without an identity got HTTP $code"
    fi
    stop_gateway "gateway without an identity"
  fi
  serving "beside the gateways"
fi

# 6. Clean stop.
kill -TERM "$daemon"
rc=0
wait "$daemon" || rc=$?
daemon=
[[ $rc == 0 ]] && say "contimod stopped with exit 0" || { tail -5 "$log"; fail "contimod exit status $rc"; }

# 7. Security cannot be lost behind the secure profile's name: an environment default profile without security
#    (FASTRTPS_DEFAULT_PROFILES_FILE) does not replace the one given with --profile.
FASTRTPS_DEFAULT_PROFILES_FILE=$root/deploy/profiles/loopback.xml \
  "$contimod" --domain "$domain" --profile "$pki/contimod/profile.xml" --stats-s 0 >"$log" 2>&1 &
daemon=$!
for _ in $(seq 1 100); do
  grep -q "contimod ready" "$log" && break
  kill -0 "$daemon" 2>/dev/null || break
  sleep 0.1
done
if grep -q "DDS Security on" "$log"; then
  say "with FASTRTPS_DEFAULT_PROFILES_FILE=loopback.xml: $(grep -o 'profile=[^ ]*' "$log" | head -1) ... DDS Security on"
else
  cat "$log"; fail "the log does not say DDS Security is on"
fi
refused "no certificate, daemon beside an unsecured environment profile" "$root/deploy/profiles/loopback.xml"
kill -TERM "$daemon"; wait "$daemon" 2>/dev/null; daemon=

# 8. --require-security with a profile that has no security: the daemon refuses to start.
rc=0
timeout 20 "$contimod" --domain "$domain" --require-security --stats-s 0 >"$log" 2>&1 || rc=$?
if [[ $rc != 0 ]] && grep -q "refusing to run unsecured" "$log"; then
  say "--require-security with the plain profile: refused to start (exit $rc)"
else
  cat "$log"; fail "--require-security did not refuse an unsecured profile (exit $rc)"
fi

if (( failures == 0 )); then
  rm -rf "$pki"  # keys of a test CA: do not leave them lying around
else
  say "daemon log: $log"
fi
finish
