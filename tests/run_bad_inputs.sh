#!/usr/bin/env bash
# Runs every case of tests/bad_inputs/EXPECTED: the command must exit with status 2 within 10 s,
# print exactly the expected one-line message on stderr and leave no output file behind: every
# output goes into a scratch folder that must stay empty (no file, no temporary, no report
# folder). solve, render, view and bench-report get their --out/--png there; the other commands
# name it as {out}.
# {dir} in the command is the bad_inputs folder (e.g. render --plan {dir}/plan.json); {out}, in the
# command and the message, is the scratch folder (sense --range 0 --out {out}/locations.txt). Leading
# NAME=VALUE words of the command are set in its environment (POLYMTSP_MEMORY_LIMIT_MB=1 solve).
set -u
BIN="$1"; DIR="$2"
fail=0; n=0
ABSDIR=$(cd "$DIR" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
while IFS='|' read -r file cmd expected; do
  [[ -z "$file" || "$file" == \#* ]] && continue
  n=$((n+1))
  path="$DIR/$file"
  want="${expected//\{file\}/$path}"
  want="${want//\{dir\}/$ABSDIR}"
  cmd="${cmd//\{dir\}/$ABSDIR}"
  cmd="${cmd//\{out\}/$tmp/outputs}"
  want="${want//\{out\}/$tmp/outputs}"
  envs=()
  while [[ "$cmd" =~ ^([A-Z_][A-Z0-9_]*=[^ ]*)\ (.*)$ ]]; do
    envs+=("${BASH_REMATCH[1]}")
    cmd="${BASH_REMATCH[2]}"
  done
  extra=()
  case "$cmd" in
    solve*) extra=(--out "$tmp/outputs/plan.json" --png "$tmp/outputs/plan.png") ;;
    render*) extra=(--png "$tmp/outputs/plan.png") ;;
    view*) extra=(--out "$tmp/outputs/plan.html") ;;
    bench-report*) extra=(--out "$tmp/outputs/report") ;;
  esac
  mkdir -p "$tmp/outputs"
  # shellcheck disable=SC2086
  timeout 10 env "${envs[@]}" "$BIN" $cmd "$path" "${extra[@]}" >"$tmp/out" 2>"$tmp/err"
  rc=$?
  got=$(cat "$tmp/err")
  if [[ $rc -ne 2 ]]; then echo "FAIL $file: exit code $rc (bad input must give 2)"; fail=1; continue; fi
  if [[ "$got" != "$want" ]]; then printf 'FAIL %s:\n  want: %s\n  got:  %s\n' "$file" "$want" "$got"; fail=1; fi
  left=$(ls -A "$tmp/outputs")
  if [[ -n "$left" ]]; then echo "FAIL $file: partial output written: $left"; fail=1; rm -rf "${tmp:?}/outputs"; fi
done < "$DIR/EXPECTED"
# Empty arguments, which EXPECTED's space-separated commands cannot spell ("--out $UNSET"): refused
# before anything runs, naming the option.
# (Run from the scratch folder, so that a file written to the working directory shows too.)
ABSBIN=$(cd "$(dirname "$BIN")" && pwd)/$(basename "$BIN")
for opt in --out --png --fleet --speeds --depot; do
  n=$((n+1))
  mkdir -p "$tmp/outputs"
  (cd "$tmp/outputs" && timeout 10 "$ABSBIN" solve "$ABSDIR/three_cities.txt" -k 1 "$opt" "" >"$tmp/out" 2>"$tmp/err")
  rc=$?
  got=$(cat "$tmp/err")
  want="polymtsp: error: $opt: empty value"
  if [[ $rc -ne 2 || "$got" != "$want" ]]; then printf 'FAIL empty %s: exit %s\n  want: %s\n  got:  %s\n' "$opt" "$rc" "$want" "$got"; fail=1; fi
  left=$(ls -A "$tmp/outputs")
  if [[ -n "$left" ]]; then echo "FAIL empty $opt: output written: $left"; fail=1; rm -rf "${tmp:?}/outputs"; fi
done
echo "$n bad-input cases checked"
exit $fail
