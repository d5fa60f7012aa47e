#!/usr/bin/env bash
# Gap of one solver run per instance of set S to the best-known value (issue 15 item 6).
# Usage: bench/hgs_gap.sh POLYMTSP TIME_LIMIT_S [SEED] [extra solve flags...]
# Prints "instance k L best-known gap%" per instance, then the mean and max gap.
set -euo pipefail
bin=$1 limit=$2 seed=${3:-1}
shift $(( $# < 3 ? $# : 3 ))
data=${POLYMTSP_DATA_DIR:-/work/shared/data}/mtsp
tail -n +2 "$data/best-known.csv" | while IFS=, read -r inst m best _; do
  out=$("$bin" solve "$data/${inst}_$m.txt" --robots "$m" --solver hgs --time-limit "$limit" --seed "$seed" \
        --iterations 2000000000 "$@" 2>&1 | head -1)
  L=$(sed -n 's/.*: L = \([0-9.]*\) .*/\1/p' <<<"$out")
  awk -v i="${inst}_$m" -v m="$m" -v L="$L" -v b="$best" 'BEGIN{printf "%-12s %3d %12.2f %12.2f %7.2f\n", i, m, L, b, 100*(L/b-1)}'
done | awk '{print; g+=$5; if ($5>mx) mx=$5; n++} END{printf "mean gap %.2f %%  max gap %.2f %%  over %d instances\n", g/n, mx, n}'
