#!/usr/bin/env bash
# The fleet on the command line (issue 14): a route over --max-length writes the plan with
# "feasible": false and exits 3 with one line naming the robot and the excess; a fleet of one
# closed robot at the depot (--fleet) writes today's plan byte for byte. Usage: run_fleet_cli.sh
# POLYMTSP SOURCE_DIR
set -u
BIN="$1"; SRC="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }
ROOM="$SRC/tests/bad_inputs/fleet_room.txt"

"$BIN" solve "$ROOM" -k 1 --no-time -q --out "$tmp/plain.json" || bad "plain solve exit $?"
"$BIN" solve "$ROOM" --fleet "$SRC/tests/fixtures/fleet_one_at_depot.json" --no-time -q --out "$tmp/fleet.json" ||
  bad "fleet solve exit $?"
cmp -s "$tmp/plain.json" "$tmp/fleet.json" || bad "a fleet of one closed robot at the depot changes plan.json"

# The plain tour is longer than the provable bound 2 x the farthest goal: a limit between the
# two is not refused up front, and the (limit-blind until issue 14's solvers land) tour exceeds it.
L=$(python3 -c "import json; print(json.load(open('$tmp/plain.json'))['max_length'])")
LIMIT=$(python3 -c "print($L * 0.95)")
"$BIN" solve "$ROOM" -k 1 --max-length "$LIMIT" --no-time -q --out "$tmp/over.json" --png "$tmp/over.png" 2>"$tmp/err"
rc=$?
if [[ $rc -eq 3 ]]; then
  [[ $(wc -l <"$tmp/err") -eq 1 ]] || bad "exit 3 printed more than one line: $(cat "$tmp/err")"
  grep -Eq '^polymtsp: error: robot 1 route [0-9.]+ units exceeds its max_length [0-9.]+ units by [0-9.]+ units$' "$tmp/err" ||
    bad "exit 3 line: $(cat "$tmp/err")"
  python3 -c "import json,sys; j=json.load(open('$tmp/over.json')); sys.exit(0 if j['feasible'] is False and j['format_version']==3 else 1)" ||
    bad "infeasible plan does not say feasible: false"
  [[ -s "$tmp/over.png" ]] || bad "infeasible plan: no picture"
elif [[ $rc -eq 0 ]]; then
  # A limit-aware solver may find a feasible tour: then it must be within the limit.
  python3 -c "import json,sys; j=json.load(open('$tmp/over.json')); sys.exit(0 if j['feasible'] and j['max_length'] <= $LIMIT * (1 + 1e-9) else 1)" ||
    bad "exit 0 but the plan is over its limit"
else
  bad "over-limit solve exit $rc: $(cat "$tmp/err")"
fi
# A route within the limit's tolerance (1e-9 relative) is within it for solve and for every
# reader of its plan: one open route of 8 + 8 sqrt(2) = 19.31370849898476 units under a limit
# 6e-14 below that (solve said feasible, view refused the plan as over its limit).
printf '[BORDER]\n0 0\n10 0\n10 10\n0 10\n\n[CITIES]\n9 1\n1 9\n' >"$tmp/sq.txt"
"$BIN" solve "$tmp/sq.txt" -k 1 --starts 1,1 --ends open --max-length 19.3137084989847 --no-time -q --out "$tmp/edge.json" ||
  bad "route within the limit's tolerance: solve exit $?"
python3 -c "import json,sys; j=json.load(open('$tmp/edge.json')); sys.exit(0 if j['feasible'] is True and j['max_length'] > 19.3137084989847 else 1)" ||
  bad "route within the limit's tolerance: not a feasible plan with the route over the limit's digits"
"$BIN" view "$tmp/edge.json" --out "$tmp/edge.html" 2>"$tmp/err" || bad "view refuses a plan solve wrote: $(cat "$tmp/err")"
"$BIN" export "$tmp/edge.json" --waypoints "$tmp/edge.csv" 2>"$tmp/err" || bad "export refuses a plan solve wrote: $(cat "$tmp/err")"
# The up-front refusal of unreachable goals follows the same rule: each goal 8 units from the
# start, a limit 1e-13 below that, two open robots: a plan within the tolerance, not a refusal.
"$BIN" solve "$tmp/sq.txt" --starts "1,1;1,1" --ends open --max-length 7.9999999999999 --no-time -q --out "$tmp/edge2.json" 2>"$tmp/err" ||
  bad "goals within the limit's tolerance refused: $(cat "$tmp/err")"
echo "fleet CLI checks done"
exit $fail
