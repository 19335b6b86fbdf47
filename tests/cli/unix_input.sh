#!/usr/bin/env bash
# Unix manners beyond the exit statuses: "-" reads a motion spec (contimo plan --spec) or a job list
# (contimo-pick-and-place --jobs) from standard input with the same answer as the file; a progress bar is drawn
# on a terminal only (a script's stderr gets no \r bar); CONTIMO_PROFILE is read by the programs themselves and a
# --profile flag wins over it. In-process (--local) except contimod, which starts on a feature-test domain.
#   tests/cli/unix_input.sh CONTIMO CONTIMO_PICK_AND_PLACE CONTIMOD WORK_DIR
set -uo pipefail
contimo=$1
pnp=$2
contimod=$3
work=$4
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$src/tests/support/checks.sh" unix
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1

# --- "-": standard input ----------------------------------------------------------------------------------------
cat >spec.json <<'JSON'
{"v_max": 0.05, "a_max": 0.25,
 "segments": [{"line": {"from": [0, 0, -0.2], "to": [0.03, 0, -0.2]}, "dwell": 0.1}]}
JSON
"$contimo" --local plan --robot cdr --spec spec.json --json >from_file.json 2>&1 || fail "plan --spec FILE: $(head -3 from_file.json)"
"$contimo" --local plan --robot cdr --spec - --json <spec.json >from_stdin.json 2>&1 || fail "plan --spec -: $(head -3 from_stdin.json)"
grep -q '"status":"ok"' from_file.json || fail "plan --spec FILE is not ok: $(head -c 300 from_file.json)"
cmp -s from_file.json from_stdin.json && say "plan --spec - equals plan --spec FILE" || fail "plan --spec - differs from the file's answer"
echo '{"segments": [' | "$contimo" --local plan --robot cdr --spec - >bad.out 2>&1
code=$?
[[ $code != 0 ]] && grep -q 'standard input' bad.out && say "a bad spec on standard input: exit $code, named 'standard input'" ||
  fail "a bad spec on stdin: exit $code, message: $(cat bad.out)"

jobs=$src/clients/pick_and_place/jobs.example.json
"$pnp" --local --jobs "$jobs" --json >jobs_file.json 2>&1 || fail "pick-and-place --jobs FILE: $(head -3 jobs_file.json)"
"$pnp" --local --jobs - --json <"$jobs" >jobs_stdin.json 2>&1 || fail "pick-and-place --jobs -: $(head -3 jobs_stdin.json)"
untimed() { sed 's/"planning_ms":[0-9.e+-]*,//g' "$1"; }  # the planning time differs from run to run
[[ -s jobs_file.json ]] && grep -q '"status":"ok"' jobs_file.json && [[ $(untimed jobs_file.json) == "$(untimed jobs_stdin.json)" ]] && say "pick-and-place --jobs - equals --jobs FILE" ||
  fail "pick-and-place --jobs - differs from the file's answer"

# --- the progress bar: a terminal only ----------------------------------------------------------------------------
ws=(--local workspace --robot planar --resolution 0.004)
"$contimo" "${ws[@]}" >ws.out 2>ws.err || fail "workspace: $(cat ws.err)"
grep -q 'planar workspace' ws.out || fail "workspace printed no result: $(cat ws.out)"
if grep -q $'\r' ws.err; then fail "a progress bar on a stderr that is no terminal"; else say "no progress bar into a file"; fi
if command -v script >/dev/null; then
  # script(1) gives the program a pseudo-terminal: the bar must be drawn there.
  script -qec "$(printf '%q ' "$contimo" "${ws[@]}")" /dev/null >tty.out 2>&1 </dev/null
  grep -q $'\r\[#' tty.out && say "a progress bar on a terminal" || fail "no progress bar on a terminal: $(head -c 200 tty.out | od -c | head -3)"
fi

# --- CONTIMO_PROFILE: read by the program, the flag wins --------------------------------------------------------
sed 's#<name>contimo</name>#<name>contimo</name><contimoNoSuchElement>1</contimoNoSuchElement>#' \
    "$src/deploy/profiles/loopback.xml" >bad-profile.xml
domain=$((160 + $$ % 70))
CONTIMO_PROFILE=$work/bad-profile.xml timeout 20 "$contimod" --domain "$domain" --log-level off >/dev/null 2>&1
code=$?
[[ $code == 3 ]] && say "contimod reads CONTIMO_PROFILE (a bad one: exit 3)" || fail "contimod with a bad CONTIMO_PROFILE: exit $code, not 3"
CONTIMO_PROFILE=$work/bad-profile.xml timeout 20 "$contimo" --domain "$domain" --timeout 1 ping >ping.out 2>&1
code=$?
[[ $code == 3 ]] && say "contimo reads CONTIMO_PROFILE (exit 3)" || fail "contimo with a bad CONTIMO_PROFILE: exit $code, not 3: $(cat ping.out)"
CONTIMO_PROFILE=$work/bad-profile.xml "$contimod" --domain "$domain" --profile "$src/deploy/profiles/loopback.xml" \
  --log-level warn >daemon.out 2>&1 &
daemon=$!
for _ in $(seq 1 100); do grep -q 'contimod ready' daemon.out && break; kill -0 $daemon 2>/dev/null || break; sleep 0.1; done
grep -q 'contimod ready' daemon.out && say "--profile wins over CONTIMO_PROFILE" || fail "contimod --profile with a bad CONTIMO_PROFILE: $(cat daemon.out)"
kill -TERM $daemon 2>/dev/null
wait $daemon

finish
