#!/usr/bin/env bash
# Bench input edge cases:
#  1. Every bench refusal of tests/bad_inputs/EXPECTED happens before --out exists: each bench
#     case is rerun with its --out {out}/bench replaced by a fresh folder, which must not be created; so do
#     refusals that need the problem loaded (bad depots).
#  2. File names that are not UTF-8 (suite file, its folder, --out): the runs are recorded as
#     valid JSON lines, the bytes replaced by U+FFFD, and bench-report reads every line.
set -u
BIN="$1"; BAD="$2"; DATA=$(cd "$3" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. No --out folder for refused suites or flags.
n=0
while IFS='|' read -r file cmd _; do
  [[ "$cmd" == bench\ * ]] || continue
  n=$((n + 1))
  out="$tmp/never$n"
  # shellcheck disable=SC2086
  timeout 10 "$BIN" ${cmd//\{out\}\/bench/$out} "$BAD/$file" >/dev/null 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "$file ($cmd): exit $rc, expected 2"
  [ ! -e "$out" ] || fail "$file ($cmd): refused, but created --out"
done < "$BAD/EXPECTED"
[ "$n" -gt 10 ] || fail "only $n bench cases in EXPECTED"
# Problems that only loading can refuse (a depot outside W, a depot city past the last) are loaded
# before --out is created too.
for depot in '"range": 5, "depot": "-100,-100"' '"depot": "city:999"'; do
  cat > "$tmp/depot.json" <<EOF
{"problems": [{"name": "w", "map": "$DATA/warehouse.txt", $depot}], "solvers": ["som-cc"]}
EOF
  timeout 20 "$BIN" bench "$tmp/depot.json" --out "$tmp/never_depot" >/dev/null 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] && grep -q "^polymtsp: error: problem 'w': " "$tmp/err" || fail "depot $depot: exit $rc, $(cat "$tmp/err")"
  [ ! -e "$tmp/never_depot" ] || fail "depot $depot: refused, but created --out"
done

# 2. Non-UTF-8 names.
dir="$tmp/d$(printf '\376')"
mkdir "$dir"
cp "$DATA/random40.txt" "$dir/r40.txt"
suite="$dir/s$(printf '\377').json"
cat > "$suite" <<EOF
{"trials": 2, "k": [2], "problems": [{"name": "r40", "instance": "r40.txt"}], "solvers": ["som-cc", "genius-fast"]}
EOF
out="$tmp/o$(printf '\375')"
"$BIN" bench "$suite" --out "$out" -j 1 >/dev/null 2>"$tmp/err" || fail "bench with non-UTF-8 file names: $(cat "$tmp/err")"
lines=$(wc -l < "$out/runs.jsonl")
[ "$lines" -eq 4 ] || fail "$lines runs recorded, expected 4"
rep=$(printf '\357\277\275')  # U+FFFD in UTF-8
[ "$(grep -c "\"suite\":\"s$rep\"" "$out/runs.jsonl")" -eq 4 ] || fail "suite name not recorded with U+FFFD"
[ "$(grep -c "\"problem_file\":\"[^\"]*/d$rep/r40.txt\"" "$out/runs.jsonl")" -eq 4 ] || fail "problem file not recorded with U+FFFD"
"$BIN" bench-report "$out" --out "$tmp/rep" --no-pictures 2>"$tmp/err" | grep -q '^4 runs (0 invalid)' || fail "bench-report: $(cat "$tmp/err")"
grep -q '0 malformed lines skipped' "$tmp/rep/REPORT.md" || fail "bench-report skipped lines"
echo "bench inputs ok: $n refusals leave no --out; non-UTF-8 names recorded"
