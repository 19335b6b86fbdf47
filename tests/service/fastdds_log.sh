#!/usr/bin/env bash
# Fast DDS's own log messages go through contimod's logger: with --log-format json every line contimod writes,
# on stdout and stderr, is one JSON object, Fast DDS's XML parser errors included. A profile with an element
# Fast DDS does not know makes its parser log errors (and contimod exit 3); the loopback profile then starts
# cleanly with nothing from Fast DDS on stdout but the ready line.
#   tests/service/fastdds_log.sh CONTIMOD WORK_DIR
set -uo pipefail
contimod=$1
work=$2
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
source "$src/tests/support/checks.sh" fastdds-log
rm -rf "$work"
mkdir -p "$work"
sed 's#<name>contimo</name>#<name>contimo</name><contimoNoSuchElement>1</contimoNoSuchElement>#' \
    "$src/deploy/profiles/loopback.xml" >"$work/bad.xml"
grep -q contimoNoSuchElement "$work/bad.xml" || fail "could not make the bad profile"
domain=$((160 + $$ % 70))
timeout 20 "$contimod" --domain "$domain" --log-format json --profile "$work/bad.xml" >"$work/out" 2>"$work/err"
code=$?
[[ $code == 3 ]] || fail "exit status $code with a bad profile, not 3"
all_json() {  # FILE...: every line one JSON object
  python3 -c '
import json, sys
for name in sys.argv[1:]:
    for number, line in enumerate(open(name, encoding="utf-8", errors="replace"), 1):
        try:
            assert isinstance(json.loads(line), dict)
        except Exception:
            sys.exit(f"{name}:{number}: not a JSON object: {line!r}")
' "$@"
}
all_json "$work/out" "$work/err" || fail "not JSON only"
python3 -c '
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert any(l["level"] == "error" and "fastdds XMLPARSER" in l["msg"] and "contimoNoSuchElement" in l["msg"] for l in lines), lines
' "$work/err" || fail "no error record from Fast DDS's XML parser naming the element"
# Started cleanly: stdout holds the ready line only, stderr JSON records.
"$contimod" --domain "$domain" --log-format json >"$work/out2" 2>"$work/err2" &
daemon=$!
for _ in $(seq 1 100); do grep -q 'contimod ready' "$work/out2" && break; sleep 0.1; done
kill -TERM $daemon
wait $daemon || fail "exit status $? after SIGTERM"
[[ $(cat "$work/out2") == "contimod ready" ]] || fail "stdout is not the ready line only: $(head -3 "$work/out2")"
all_json "$work/err2" || fail "not JSON only after a clean start"
finish
