#!/usr/bin/env bash
# import-grid and the map_server hook from the command line (issue 13 items 1-3): a tiny grid
# from bad_inputs/, then, when the shared data is there, both ROS maps: import (.txt, .wkt,
# --png), info (text and JSON grid fields), and sense + solve end to end on the small one.
set -eu
BIN="$1"; BAD="$2"; DATA="$3"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$BIN" import-grid "$BAD/grid_small.yaml" --out "$tmp/small.wkt" --png "$tmp/small.png" >"$tmp/log"
grep -q '^POLYGON ((' "$tmp/small.wkt" || fail "no WKT polygon"
[[ -s "$tmp/small.png" ]] || fail "no picture"
"$BIN" info "$tmp/small.wkt" | grep -q '^holes      0$' || fail "the written WKT does not read back"
"$BIN" info "$BAD/grid_small.yaml" --json | grep -q '"grid":{' || fail "info --json has no grid fields"
# --out -: the MAP_POINTS text on standard output (the report goes to stderr), as --out X.txt writes it.
"$BIN" import-grid "$BAD/grid_small.yaml" --out "$tmp/small.txt" >/dev/null || fail "import-grid --out small.txt"
"$BIN" import-grid "$BAD/grid_small.yaml" --out - >"$tmp/stdout.txt" 2>"$tmp/log" || fail "import-grid --out -: $(cat "$tmp/log")"
cmp -s "$tmp/small.txt" "$tmp/stdout.txt" || fail "import-grid --out - differs from --out small.txt"
# -q: the same files, nothing printed (import-grid and sense, as solve).
"$BIN" import-grid "$BAD/grid_small.yaml" --out "$tmp/quiet.txt" -q >"$tmp/log" 2>&1 || fail "import-grid -q"
[[ ! -s "$tmp/log" ]] || fail "import-grid -q printed: $(cat "$tmp/log")"
cmp -s "$tmp/small.txt" "$tmp/quiet.txt" || fail "import-grid -q wrote another polygon"
"$BIN" sense "$tmp/small.txt" --range 5 --out "$tmp/sensed.txt" -q >"$tmp/log" 2>&1 || fail "sense -q: $(cat "$tmp/log")"
[[ ! -s "$tmp/log" && -s "$tmp/sensed.txt" ]] || fail "sense -q printed or wrote nothing: $(cat "$tmp/log")"

ROS="$DATA/ros-maps"
if [[ ! -f "$ROS/depot.yaml" ]]; then echo "SKIPPED: shared data absent ($ROS)"; exit 0; fi
for m in depot tb3_sandbox; do
  "$BIN" import-grid "$ROS/$m.yaml" --out "$tmp/$m.txt" --png "$tmp/$m.png" >/dev/null
  a=$("$BIN" info "$ROS/$m.yaml" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["area"])')
  b=$("$BIN" info "$tmp/$m.txt" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["area"])')
  python3 -c "import sys; sys.exit(abs($a - $b) > 1e-9 * $a)" || fail "$m: written polygon area $b differs from $a"
  "$BIN" info "$ROS/$m.yaml" | grep -q '^polygon    free area' || fail "$m: info has no polygon line"
done
"$BIN" sense "$ROS/tb3_sandbox.yaml" --range 1 --out "$tmp/tb3_1.txt" >/dev/null
"$BIN" solve "$tmp/tb3_1.txt" --robots 3 --out "$tmp/plan.json" --png "$tmp/plan.png" --quiet
[[ -s "$tmp/plan.json" && -s "$tmp/plan.png" ]] || fail "solve wrote no plan"
# Metres survive sensing: the sensed problem says UNITS=m and its plan world_unit "m".
grep -qx 'UNITS=m' "$tmp/tb3_1.txt" || fail "sense lost the ROS map's unit"
python3 -c 'import json,sys; sys.exit(json.load(open(sys.argv[1]))["world_unit"] != "m")' "$tmp/plan.json" ||
  fail "plan of a sensed ROS map does not say world_unit m"
echo "grid CLI checks passed"
