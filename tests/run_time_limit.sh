#!/usr/bin/env bash
# Issue 11 item 13: a 100 000-city Euclidean instance with --time-limit 2 must end soon after the
# limit (measured on the 2-core VM: 2.8 s in all, reading included, with --out) with a complete,
# validated plan (solve validates before writing). Generous slack: a loaded machine must not fail.
# Usage: run_time_limit.sh POLYMTSP
set -euo pipefail
bin="$1"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
python3 - "$dir/e100k.txt" <<'PY'
import random, sys
r = random.Random(3)
with open(sys.argv[1], "w") as f:
    f.write("e100k EUC_2D 3\n")
    for i in range(1, 100001):
        f.write(f"{i} {r.uniform(0, 10000):.3f} {r.uniform(0, 10000):.3f}\n")
PY
start=$(date +%s.%N)
"$bin" solve "$dir/e100k.txt" --robots 3 --solver som-cc --time-limit 2 --out "$dir/plan.json" --quiet
end=$(date +%s.%N)
elapsed=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')
echo "elapsed ${elapsed} s"
grep -q '"status": *"time_limit"' "$dir/plan.json" || { echo "FAIL: plan status is not time_limit"; exit 1; }
if awk -v e="$elapsed" 'BEGIN { exit !(e > 12) }'; then echo "FAIL: ${elapsed} s for --time-limit 2"; exit 1; fi
echo ok
