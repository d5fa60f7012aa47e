#!/usr/bin/env bash
# Growth of SOM-cc's time and memory with n on one map (issue 16 item 5): runs the
# cc_growth_cha02 rows of bench/bench_som (cha02, 2 108 vertices, n = 100 ... 5 000 random cities,
# k = 3, one thread) and writes OUT/growth.csv, OUT/growth.md (table) and OUT/growth.png (plot,
# log-log; needs gnuplot: scripts/setup.sh --docs). Times are CPU seconds of the process, which
# the load of other processes on a shared machine changes far less than wall time.
# Usage: scripts/growth.sh BUILD_DIR OUT_DIR [extra bench_som flags]
set -euo pipefail
build=$1 out=$2
shift 2
mkdir -p "$out"
"$build/bench/bench_som" --benchmark_filter='cc_growth' --benchmark_format=json "$@" >"$out/growth.json"
python3 - "$out" <<'PY'
import json, math, sys
out = sys.argv[1]
rows = []
for b in json.load(open(f"{out}/growth.json"))["benchmarks"]:
    n = int(b["name"].split("/")[2])
    rows.append((n, b["prep_cpu_s"], b["epochs_cpu_s"], b["prep_cpu_s"] + b["epochs_cpu_s"],
                 b["peak_rss_mb"], b["epochs"], b["L"]))
rows.sort()
with open(f"{out}/growth.csv", "w") as f:
    f.write("n,prep_cpu_s,epochs_cpu_s,total_cpu_s,peak_rss_mb,epochs,L\n")
    for r in rows:
        f.write("%d,%.3f,%.3f,%.3f,%.1f,%d,%.2f\n" % r)
with open(f"{out}/growth.md", "w") as f:
    f.write("| n | preprocessing CPU [s] | SOM epochs CPU [s] | total CPU [s] | peak RSS [MB] | epochs | L |\n")
    f.write("|---:|---:|---:|---:|---:|---:|---:|\n")
    for r in rows:
        f.write("| %d | %.3f | %.3f | %.3f | %.1f | %d | %.1f |\n" % r)
    # Local growth exponents: log(t2/t1) / log(n2/n1) between successive sizes.
    ex = ["%d->%d: time n^%.2f, memory n^%.2f" % (a[0], b[0], math.log(b[3] / a[3]) / math.log(b[0] / a[0]),
          math.log(b[4] / a[4]) / math.log(b[0] / a[0])) for a, b in zip(rows, rows[1:])]
    f.write("\nLocal exponents: " + "; ".join(ex) + "\n")
print(open(f"{out}/growth.md").read())
PY
if command -v gnuplot >/dev/null; then
  gnuplot <<GP
set terminal pngcairo size 900,520 font "sans,11"
set output "$out/growth.png"
set datafile separator ","
set key top left
set logscale xy
set grid
set xlabel "cities n (cha02, 2 108 vertices, k = 3)"
set ylabel "CPU seconds"
set y2label "peak RSS [MB]"
set y2tics
set logscale y2
set title "SOM-cc: growth of time and memory with n (one thread)"
plot "$out/growth.csv" every ::1 using 1:2 with linespoints lw 2 title "preprocessing CPU s", \
     "" every ::1 using 1:3 with linespoints lw 2 title "SOM epochs CPU s", \
     "" every ::1 using 1:5 axes x1y2 with linespoints lw 2 dt 2 title "peak RSS MB (right axis)"
GP
  echo "wrote $out/growth.png"
else
  echo "gnuplot not found: no plot (scripts/setup.sh --docs installs it)" >&2
fi
