#!/usr/bin/env bash
# Shards writing into one folder at the same time (docs/BENCH.md, the Slurm array pattern):
#  1. 4 shards started 0.2 s apart with --resume; shard 2 is frozen (SIGSTOP, so it holds its lock)
#     and a second writer of shard 2, a writer of another shard count and an unsharded resume are
#     refused with their exact messages; shard 2 is then killed, left with a torn last line, and
#     resumed while the others run; shard 4 is killed mid-run and resumed. Every run of the suite
#     must be recorded exactly once and no run file may end in a torn line.
#  2. An unsharded --resume of the finished folder runs nothing; bench-report warns about nothing,
#     then, after a line is deleted and another copied, about exactly one missing and one
#     duplicate run, with the counts in its messages.
#  3. Two unsharded runs without --resume started together into one new folder: one runs, the
#     other is refused; every run is recorded once. Shards then skip those runs; a suite with one
#     more trial runs only the new runs; a suite with another base_seed is refused.
set -u
BIN="$1"
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Runs of 0.1-0.2 s on a quiet machine (a shard of 9 runs lasts over 1 s): long enough to freeze and
# kill a shard mid-suite (with 120 cities a shard ended in 0.2 s, before it could be frozen), short
# enough for CI.
awk 'BEGIN { srand(11); print "r300 EUC_2D 3"; for (i = 1; i <= 300; i++) printf "%d %d %d\n", i, int(rand() * 1000), int(rand() * 1000) }' \
  > "$tmp/r300.txt"
cat > "$tmp/suite.json" <<EOF
{"name": "shards", "base_seed": 5, "trials": 6, "k": [2, 3],
 "problems": [{"name": "r300", "instance": "r300.txt"}],
 "solvers": ["som-cc", "genius-fast", "som-nm"]}
EOF
S="$tmp/suite.json"
"$BIN" bench "$S" --list | sed 's/  seed=.*//' | sort > "$tmp/all_keys"
total=$(wc -l < "$tmp/all_keys")
[ "$total" -eq 36 ] || fail "suite has $total runs, expected 36"

# Waits until FILE holds at least N complete lines (at most 60 s).
wait_lines() {
  for _ in $(seq 1200); do
    [ -f "$1" ] && [ "$(wc -l < "$1")" -ge "$2" ] && return 0
    sleep 0.05
  done
  fail "$1 never reached $2 lines"
}
# Every run of the suite exactly once in the folder's run files, none torn.
check_exactly_once() {
  local dir="$1"
  for f in "$dir"/runs*.jsonl; do
    [ ! -s "$f" ] || [ "$(tail -c 1 "$f" | od -An -c | tr -d ' ')" = '\n' ] || fail "$f ends in a torn line"
  done
  cat "$dir"/runs*.jsonl | grep -o '"key":"[^"]*"' | sed 's/"key":"//; s/"$//' | sort > "$tmp/got"
  dups=$(uniq -d "$tmp/got" | wc -l)
  [ "$dups" -eq 0 ] || fail "$dups runs recorded more than once in $dir: $(uniq -d "$tmp/got" | head -3 | tr '\n' ' ')"
  diff -q "$tmp/all_keys" "$tmp/got" >/dev/null || fail "$dir holds $(wc -l < "$tmp/got") runs, not the suite's $total: $(comm -3 "$tmp/all_keys" "$tmp/got" | head -3 | tr '\n' ' ')"
  [ "$(cat "$dir"/runs*.jsonl | grep -c '"valid":true')" -eq "$total" ] || fail "not every run in $dir is valid"
}
# Runs a bench command that must be refused: exit 2 and exactly the one stderr line $1 (a regex).
expect_refusal() {
  local want="$1"; shift
  "$BIN" bench "$@" >/dev/null 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "'bench $*' exited $rc, expected 2 (stderr: $(cat "$tmp/err"))"
  [ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -Eqx -- "$want" "$tmp/err" || fail "'bench $*' said: $(cat "$tmp/err"); wanted: $want"
}

# 1. Four concurrent shards.
D="$tmp/runs"
for i in 1 2 3 4; do
  "$BIN" bench "$S" --out "$D" --shard "$i/4" -j 1 --resume >"$tmp/out$i" 2>&1 &
  pids[$i]=$!
  sleep 0.2
done
wait_lines "$D/runs-2-of-4.jsonl" 1
kill -STOP "${pids[2]}"
# Frozen before its last run (it had 8 to go), or this machine is too slow for the test. SIGSTOP is
# delivered asynchronously: /proc may still say 'R' for a moment after kill returns (CI saw this),
# so wait up to 5 s for 'T'; a shard that already ended shows 'Z' or no /proc entry instead.
state=
for _ in $(seq 100); do
  state=$(awk '{print $3}' "/proc/${pids[2]}/stat" 2>/dev/null)
  [ "$state" = T ] || [ "$state" = Z ] || [ -z "$state" ] && break
  sleep 0.05
done
[ "$state" = T ] || [ "$state" = Z ] || [ -z "$state" ] || fail "shard 2/4 still not stopped 5 s after SIGSTOP (state '$state')"
[ "$state" = T ] || fail "shard 2/4 ended before it could be frozen (state '${state:-gone}')"
Dre=$(printf '%s' "$D" | sed 's/[][\.*^$+?(){}|]/\\&/g')
expect_refusal "polymtsp: error: $Dre/runs-2-of-4\.jsonl: another bench process is writing shard 2/4 into this folder; wait for it to end, then use --resume" \
  "$S" --out "$D" --shard 2/4 -j 1 --resume
expect_refusal "polymtsp: error: $Dre/runs-2-of-4\.jsonl: another bench process is writing shard 2/4 into this folder; wait for it to end, then use --resume" \
  "$S" --out "$D" --shard 2/4 -j 1
expect_refusal "polymtsp: error: $Dre/runs-[1-4]-of-4\.jsonl: being written by another bench process, whose runs overlap those of --shard 1/2; shards that run at the same time must all use the same N" \
  "$S" --out "$D" --shard 1/2 -j 1 --resume
expect_refusal "polymtsp: error: $Dre/runs-[1-4]-of-4\.jsonl: being written by another bench process, whose runs overlap those of --shard 1/1; shards that run at the same time must all use the same N" \
  "$S" --out "$D" -j 1 --resume
[ ! -e "$D/runs.jsonl" ] && [ ! -e "$D/runs-1-of-2.jsonl" ] || fail "a refused writer left a run file"
kill -KILL "${pids[2]}"; wait "${pids[2]}" 2>/dev/null
printf '{"key":"r300|som-cc|2|1","suite":"shards","pro' >> "$D/runs-2-of-4.jsonl"  # as if killed mid-write
"$BIN" bench "$S" --out "$D" --shard 2/4 -j 1 --resume >"$tmp/out2" 2>&1 &
pids[2]=$!
wait_lines "$D/runs-4-of-4.jsonl" 1
kill -KILL "${pids[4]}" 2>/dev/null; wait "${pids[4]}" 2>/dev/null
"$BIN" bench "$S" --out "$D" --shard 4/4 -j 1 --resume >"$tmp/out4" 2>&1 &
pids[4]=$!
for i in 1 2 3 4; do
  wait "${pids[$i]}" || fail "shard $i/4 exited $?: $(cat "$tmp/out$i")"
done
pids=()
check_exactly_once "$D"

# 2. Resume and report.
"$BIN" bench "$S" --out "$D" --resume 2>/dev/null | grep -q "^$total runs in this shard: 0 done now, $total already recorded" \
  || fail "unsharded resume of the finished folder ran something"
"$BIN" bench-report "$D" --out "$tmp/rep" --no-pictures >"$tmp/rep_out" 2>"$tmp/rep_err" || fail "bench-report failed: $(cat "$tmp/rep_err")"
[ ! -s "$tmp/rep_err" ] || fail "bench-report warned about a complete folder: $(cat "$tmp/rep_err")"
grep -q "^$total runs (0 invalid)" "$tmp/rep_out" || fail "bench-report counted: $(cat "$tmp/rep_out")"
gone=$(head -1 "$D/runs-3-of-4.jsonl" | grep -o '"key":"[^"]*"' | sed 's/"key":"//; s/"$//')
sed -i 1d "$D/runs-3-of-4.jsonl"
twice=$(head -1 "$D/runs-1-of-4.jsonl" | grep -o '"key":"[^"]*"' | sed 's/"key":"//; s/"$//')
head -1 "$D/runs-1-of-4.jsonl" >> "$D/runs-4-of-4.jsonl"
"$BIN" bench-report "$D" --out "$tmp/rep" --no-pictures >/dev/null 2>"$tmp/rep_err"
cat > "$tmp/want_err" <<EOF
polymtsp: warning: $((total - 1)) of the $total runs of the suite found, 1 missing (first: $gone); finish them with bench --resume
polymtsp: warning: 1 runs recorded more than once (first: $twice in $D/runs-1-of-4.jsonl and $D/runs-4-of-4.jsonl); each is counted once, from the first file it is found in
EOF
diff "$tmp/want_err" "$tmp/rep_err" >/dev/null || fail "bench-report warnings: $(cat "$tmp/rep_err"); wanted: $(cat "$tmp/want_err")"
"$BIN" bench "$S" --out "$D" --shard 3/4 --resume 2>/dev/null | grep -q ": 1 done now," || fail "resume did not redo the deleted run"

# 3. Two writers of the same (unsharded) suite, no --resume, started together.
E="$tmp/twice"
"$BIN" bench "$S" --out "$E" -j 1 >/dev/null 2>"$tmp/errA" & a=$!
"$BIN" bench "$S" --out "$E" -j 1 >/dev/null 2>"$tmp/errB" & b=$!
pids=("$a" "$b")
wait "$a"; ra=$?
wait "$b"; rb=$?
pids=()
[ $((ra + rb)) -eq 2 ] && [ $((ra * rb)) -eq 0 ] || fail "two writers of one shard exited $ra and $rb, expected one 0 and one 2"
refused=$([ "$ra" -eq 2 ] && cat "$tmp/errA" || cat "$tmp/errB")
Ere=$(printf '%s' "$E" | sed 's/[][\.*^$+?(){}|]/\\&/g')
printf '%s\n' "$refused" | grep -Eqx "polymtsp: error: ($Ere/runs\.jsonl: another bench process is writing shard 1/1 into this folder; wait for it to end, then use --resume|$Ere already holds [0-9]+ of the $total runs of shard 1/1: use --resume to continue, or another --out)" \
  || fail "the second writer said: $refused"
check_exactly_once "$E"
# Shards skip what an unsharded run recorded.
"$BIN" bench "$S" --out "$E" --shard 2/3 --resume 2>/dev/null | grep -q "^$((total / 3)) runs in this shard: 0 done now, $((total / 3)) already recorded" \
  || fail "a shard of the unsharded folder ran something"
# The suite may grow between resumes (one more trial: 6 new runs), not change a recorded cell.
sed 's/"trials": 6/"trials": 7/' "$S" > "$tmp/grown.json"
"$BIN" bench "$tmp/grown.json" --out "$E" -j 2 --resume 2>/dev/null | grep -q "^$((total + 6)) runs in this shard: 6 done now, $total already recorded" \
  || fail "resume with one more trial did not run just the new trial"
"$BIN" bench-report "$E" --out "$tmp/rep2" --no-pictures 2>"$tmp/rep_err" | grep -q "^$((total + 6)) runs (0 invalid)" && [ ! -s "$tmp/rep_err" ] \
  || fail "report of the grown folder: $(cat "$tmp/rep_err")"
sed 's/"base_seed": 5/"base_seed": 6/' "$S" > "$tmp/reseeded.json"
expect_refusal "polymtsp: error: $Ere/suite\.json: the folder records runs of r300\|genius-fast made with other settings \(problem, solver parameters, base_seed or time_limit differ in 'shards' from $(printf '%s' "$tmp/grown.json" | sed 's/[][\.*^$+?(){}|]/\\&/g')\): use another --out" \
  "$tmp/reseeded.json" --out "$E" -j 1 --resume
echo "bench shards ok: $total runs, 4 concurrent shards (2 killed and resumed), every run recorded once"
