#!/usr/bin/env bash
# contimo calibration end to end, as a user runs it (--local: in this process; over the daemon:
# tests/service/test_e2e_calibration.cpp): generate -> calibrate -> evaluate -> the calibrated file
# works with ik; a malformed file is refused with file:line:column and nothing is written.
# Usage: cli_e2e.sh CONTIMO WORKDIR
set -euo pipefail
C=$1
dir=$2
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$C" calibrate-sample --robot planar --out m.csv --seed 5 --truth-out truth.json
"$C" --local calibrate --robot planar --measurements m.csv --out cal.json --plot cal.svg --json > cal_result.json
grep -q '"status":"ok"' cal_result.json || fail "calibrate did not succeed: $(cat cal_result.json)"
grep -q '"selected_function":' cal_result.json || fail "no selected function"
[ -s cal.json ] && [ -s cal.svg ] || fail "calibrate wrote no robot file or plot"
grep -q '"sha256": "'"$(sha256sum m.csv | cut -d' ' -f1)"'"' cal.json || fail "the record's digest is not the file's SHA-256"

# The calibrated file is a robot file: describe shows the record, ik and fk answer.
"$C" --local describe --robot-file cal.json | grep -q "calibrated .* from m.csv" || fail "describe shows no calibration"
"$C" --local ik --robot-file cal.json --pose 0.02,-0.01,0.05 --json | grep -q '"status":"ok"' || fail "ik on the calibrated file"

# With motors in the file, ik --json carries the eq. 10 estimate; without, it does not.
sed 's/"actuation": {/"actuation": {"motor": {"steps_per_revolution": 2048, "min_detectable_steps": [6, 8, 10]},/' cal.json > cal_motor.json
"$C" --local ik --robot-file cal_motor.json --pose 0.02,-0.01,0.05 --json | grep -q '"backlash_error":[0-9]' || fail "no backlash_error"
if "$C" --local ik --robot-file cal.json --pose 0.02,-0.01,0.05 --json | grep -q backlash_error; then fail "backlash_error without motors"; fi
"$C" --local backlash --robot-file cal_motor.json --out backlash.csv | grep -q "largest position error" || fail "backlash map"
[ -s backlash.svg ] || fail "no backlash heat map"

# Evaluate: poses commanded by the calibrated model are far more accurate than by the nominal one.
"$C" calibrate-sample --robot planar --kind poses --commanded-by cal.json --seed 5 --repeats 5 --out poses_cal.csv
"$C" calibrate-sample --robot planar --kind poses --seed 5 --repeats 5 --out poses_nom.csv
cal_rms=$("$C" --local evaluate --robot-file cal.json --measurements poses_cal.csv --json | sed 's/.*"accuracy":{[^}]*"position_rms":\([0-9.e-]*\).*/\1/')
nom_rms=$("$C" --local evaluate --robot planar --measurements poses_nom.csv --json | sed 's/.*"accuracy":{[^}]*"position_rms":\([0-9.e-]*\).*/\1/')
awk -v c="$cal_rms" -v n="$nom_rms" 'BEGIN { exit !(c < 0.0005 && n > 10 * c) }' || fail "accuracy: calibrated $cal_rms m, nominal $nom_rms m"

# Path accuracy against the planned circle.
cat > circle.json <<'SPEC'
{"linking": "continuous", "v_max": 0.05, "a_max": 0.25, "segments": [{"circle": {"centre": [0, 0], "radius": 0.05, "third": 0}}]}
SPEC
"$C" calibrate-sample --robot planar --kind path --commanded-by cal.json --plan circle.json --seed 5 --out path.csv
"$C" --local evaluate --robot-file cal.json --measurements path.csv --plan circle.json | grep -q "path accuracy" || fail "path evaluation"

# A malformed file is refused with file:line:column, exit status 3, and nothing is written.
printf 'split,dl1,dl2,dl3,m1x,m1y,m2x,m2y,m3x,m3y,x,y,phi\ntrain,0.001,oops,0,,,,,,,0,0,0\n' > bad.csv
set +e
"$C" --local calibrate --robot planar --measurements bad.csv --out bad.json 2> bad.err
rc=$?
set -e
[ "$rc" -eq 3 ] || fail "malformed file: exit status $rc"
grep -q "bad.csv:2:13: column 'dl2': 'oops' is not a number" bad.err || fail "message: $(cat bad.err)"
[ ! -e bad.json ] || fail "a robot file was written for a malformed measurement file"
echo "calibration CLI end to end: ok (test position RMS calibrated $cal_rms m, nominal $nom_rms m)"
