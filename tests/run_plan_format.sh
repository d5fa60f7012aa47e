#!/usr/bin/env bash
# Plan format and waypoints (issue 13 items 4 and 5): solve writes plans of several solvers,
# Euclidean and map problems, k = 1 and k = n, with waypoint files; export writes the same
# waypoints from the plan file; check_plan_format.py validates every plan against the JSON Schema
# and reads the waypoint files with Python's csv, yaml and json. render refuses another map's
# plan (tests/bad_inputs/EXPECTED) but draws it with --force, and draws a version-1 plan.
set -u
BIN="$1"; SRC="$2"  # SRC: the source tree
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }
WH="$SRC/data/warehouse.txt"              # map, 41 cities
THREE="$SRC/tests/bad_inputs/three_cities.txt"  # map, 3 cities
SQUARE="$SRC/tests/fixtures/square_simple.txt"  # map with a hole, scale 0.5
TINY="$SRC/tests/fixtures/tiny_instance.txt"    # Euclidean instance, depot + 3 cities

# NAME PROBLEM ARGS...: plan NAME.json and its waypoints NAME.csv (from solve), NAME.yaml and
# NAME.geojson (from export); export's CSV must equal solve's byte for byte.
plan() {
  local name="$1" problem="$2"; shift 2
  "$BIN" solve "$problem" --no-time -q --out "$tmp/$name.json" --waypoints "$tmp/$name.csv" "$@" || { bad "$name: solve exit $?"; return; }
  for ext in yaml geojson; do
    "$BIN" export "$tmp/$name.json" --waypoints "$tmp/$name.$ext" || bad "$name: export .$ext exit $?"
  done
  "$BIN" export "$tmp/$name.json" --waypoints "$tmp/again.csv" || bad "$name: export .csv exit $?"
  cmp -s "$tmp/again.csv" "$tmp/$name.csv" || bad "$name: export's CSV differs from solve's"
  rm -f "$tmp/again.csv"
}
plan wh_somcc_k1 "$WH" -k 1 --solver som-cc
plan wh_somcc_k3 "$WH" -k 3 --solver som-cc
plan wh_hgs_k3 "$WH" -k 3 --iterations 100
plan wh_somnm_k2 "$WH" -k 2 --solver som-nm
plan wh_genius_k41 "$WH" -k 41 --solver genius-fast
plan wh_hybrid_k2_radius "$WH" -k 2 --solver som-cc+genius --robot-radius 0.2
plan three_k3 "$THREE" -k 3
plan square_k2_scaled "$SQUARE" -k 2 --scale 2 --depot 2,2
plan tiny_k1 "$TINY" -k 1
plan tiny_k3_genius "$TINY" -k 3 --solver genius-quality
plan tiny_center_k2 "$TINY" -k 2 --depot center
plan wh_fleet "$WH" --fleet "$SRC/data/fleet_example.json" --iterations 100
plan wh_fleet_unnamed "$WH" -k 2 --starts "1,1;29,1" --ends open --iterations 100
# solve --waypoints .yaml / .geojson directly equals export's.
"$BIN" solve "$WH" -k 3 --solver som-cc --no-time -q --waypoints "$tmp/direct.yaml" || bad "solve --waypoints .yaml exit $?"
cmp -s "$tmp/direct.yaml" "$tmp/wh_somcc_k3.yaml" || bad "solve's nav2 YAML differs from export's"
"$BIN" solve "$WH" -k 3 --solver som-cc --no-time -q --waypoints "$tmp/direct.GeoJSON" || bad "solve --waypoints .GeoJSON exit $?"
cmp -s "$tmp/direct.GeoJSON" "$tmp/wh_somcc_k3.geojson" || bad "solve's GeoJSON differs from export's"
rm -f "$tmp/direct.yaml" "$tmp/direct.GeoJSON"

# The recorded map hash is the file's SHA-256 (sha256sum from coreutils as the reference).
want=$(sha256sum "$WH" | cut -d' ' -f1)
grep -q "\"map_sha256\": \"$want\"" "$tmp/wh_somcc_k1.json" || bad "map_sha256 is not sha256sum's $want"
grep -q '"map_file": "warehouse.txt"' "$tmp/wh_somcc_k1.json" || bad "map_file is not warehouse.txt"
# render: the plan's own map draws; another map is refused (message in EXPECTED) unless --force;
# a version-1 plan (no hash) draws over any map.
"$BIN" render "$WH" --plan "$tmp/wh_somcc_k3.json" --svg "$tmp/pic.svg" || bad "render of the plan's own map: exit $?"
"$BIN" render "$THREE" --plan "$tmp/wh_somcc_k3.json" --svg "$tmp/pic.svg" 2>/dev/null && bad "render accepted another map's plan"
"$BIN" render "$THREE" --plan "$tmp/wh_somcc_k3.json" --svg "$tmp/pic.svg" --force || bad "render --force: exit $?"
V1="$SRC/tests/bad_inputs/plan_v1_three_cities.json"
msg=$("$BIN" render "$WH" --plan "$V1" --svg "$tmp/pic.svg" 2>&1) || bad "render of a version-1 plan: exit $?"
[[ "$msg" == "polymtsp: warning: $V1 records no map SHA-256 (format version 1), so it is not checked against $WH" ]] ||
  bad "render of a version-1 plan does not say it is unchecked: '$msg'"
rm -f "$tmp/pic.svg"

python3 "$SRC/tests/check_plan_format.py" "$SRC/schema/plan.schema.json" "$tmp" "$V1" || fail=1
exit $fail
