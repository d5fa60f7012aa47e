#!/usr/bin/env bash
# The same problem, k and --seed give byte-identical plan.json (with --no-time: time_s is null);
# another seed gives a different plan; --out - writes the same bytes to stdout; the written plan renders.
set -eu
BIN="$1"; MAP="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for solver in som-cc som-nm hgs; do
  budget=()
  [ "$solver" = hgs ] && budget=(--iterations 50)  # the default solver; a short deterministic budget
  "$BIN" solve "$MAP" -k 3 --seed 7 --solver $solver "${budget[@]}" --no-time --threads 1 --out "$tmp/a.json" -q
  "$BIN" solve "$MAP" -k 3 --seed 7 --solver $solver "${budget[@]}" --no-time --threads 2 --out "$tmp/b.json" -q
  "$BIN" solve "$MAP" -k 3 --seed 8 --solver $solver "${budget[@]}" --no-time --out "$tmp/c.json" -q
  "$BIN" solve "$MAP" -k 3 --seed 7 --solver $solver "${budget[@]}" --no-time --out - > "$tmp/d.json"
  cmp "$tmp/a.json" "$tmp/b.json" || { echo "FAIL: $solver plan differs between identical runs"; exit 1; }
  cmp "$tmp/a.json" "$tmp/d.json" || { echo "FAIL: $solver plan on standard output (--out -) differs from the file"; exit 1; }
  if cmp -s "$tmp/a.json" "$tmp/c.json"; then echo "FAIL: $solver seed has no effect"; exit 1; fi
  "$BIN" render "$MAP" --plan "$tmp/a.json" --png "$tmp/a.png"
  [ -s "$tmp/a.png" ] || { echo "FAIL: no picture"; exit 1; }
done
echo "determinism ok"
