#!/usr/bin/env bash
# The exit statuses every program shares (README, "Exit statuses"; solver/include/contimo/exit_status.hpp),
# --version on each, and the domain from the environment (contimo/environment.hpp; flags win). Status 4 is checked
# against a domain where no daemon runs; the environment against a daemon started here.
#   exit_statuses.sh VERSION CONTIMO CONTIMOD CONTIMO_LOAD CONTIMO_PICK_AND_PLACE CONTIMO_IPOPT_WORKER [CONTIMO_GATEWAY]
set -uo pipefail
version=$1 contimo=$2 contimod=$3 load=$4 pnp=$5 worker=$6 gateway=${7:-}
programs=("$contimo" "$contimod" "$load" "$pnp" "$worker")
[ -n "$gateway" ] && programs+=("$gateway")
failures=0
unset CONTIMO_DOMAIN ROS_DOMAIN_ID
# A domain where no daemon runs: 1..9, on which no test starts one (tests/service/support/daemon.hpp,
# empty_domain()); and one for the daemon this script starts: 160..229, chosen by pid as the feature tests do.
empty=$((1 + $$ % 9))
domain=$((160 + $$ % 70))
# expect STATUS COMMAND...: runs it (output to the log only) and compares its exit status.
expect() {
  local want=$1
  shift
  "$@" >/tmp/contimo-exit-$$.out 2>&1
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: exit $got, expected $want: $*"
    sed 's/^/    /' /tmp/contimo-exit-$$.out | head -5
    failures=$((failures + 1))
  fi
}
trap 'rm -f /tmp/contimo-exit-$$.out' EXIT

for p in "${programs[@]}"; do
  name=$(basename "$p")
  out=$("$p" --version 2>&1)
  [ "$out" = "$name $version" ] || { echo "FAIL: '$name --version' printed '$out'"; failures=$((failures + 1)); }
  expect 0 "$p" --version
  expect 2 "$p" --no-such-flag
done
for p in "$contimo" "$contimod" "$load" "$pnp" $gateway; do expect 0 "$p" --help; done

# 0 and 1: solver statuses.
expect 0 "$contimo" --local ik --robot cdr --position 0.075,0,-0.175
expect 1 "$contimo" --local ik --robot cdr --position 1,0,0
# 2: usage, CLI11's and the program's own.
expect 2 "$contimo" ik --robot cdr --position 0.075,0,-0.175 --no-such-flag
expect 2 "$contimo" --local ik --robot cdr --position 1,2
expect 2 "$contimo" --local ik --robot cdr
expect 2 "$contimo" --domain 999 ping
expect 2 "$contimod" --workers -1
# 3: robot names and files.
expect 3 "$contimo" --local ik --robot nosuch --position 0,0,0
expect 3 "$contimo" --local ik --robot-file /nonexistent/robot.json --position 0,0,0
expect 3 "$contimod" --robot-dir /nonexistent --domain "$domain" --log-level off
expect 3 "$worker" --robot-dir /nonexistent </dev/null
[ -n "$gateway" ] && expect 2 "$gateway" --listen nocolon
# 4: no daemon on this domain.
expect 4 "$contimo" --domain "$empty" --timeout 0.3 ping
expect 4 "$contimo" --domain "$empty" --timeout 0.3 status
expect 4 "$contimo" --domain "$empty" --timeout 0.3 ik --robot cdr --position 0.075,0,-0.175
expect 4 "$contimo" --domain "$empty" --timeout 0.3 plan --robot cdr --line 0,0,-0.2:0.05,0,-0.2
expect 4 "$pnp" --domain "$empty" --timeout 0.3

# The domain from the environment: CONTIMO_DOMAIN, else ROS_DOMAIN_ID; --domain wins over both.
other=$empty
CONTIMO_DOMAIN=$domain "$contimod" --log-level warn --stats-s 0 >/dev/null 2>&1 &
daemon=$!
expect 0 env ROS_DOMAIN_ID="$domain" "$contimo" --timeout 10 ping
expect 0 env CONTIMO_DOMAIN="$domain" ROS_DOMAIN_ID="$other" "$contimo" --timeout 10 ping
expect 0 env CONTIMO_DOMAIN="$other" "$contimo" --domain "$domain" --timeout 10 ping
expect 0 env CONTIMO_DOMAIN="$domain" "$pnp" --timeout 10
expect 4 env CONTIMO_DOMAIN="$other" "$contimo" --timeout 0.3 ping
expect 2 env CONTIMO_DOMAIN=999 "$contimo" ping
kill -TERM "$daemon"
wait "$daemon" || { echo "FAIL: contimod exited $? after SIGTERM"; failures=$((failures + 1)); }

if [ "$failures" -ne 0 ]; then
  echo "$failures exit status checks failed"
  exit 1
fi
echo "all exit status checks passed"
