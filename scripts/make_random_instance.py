#!/usr/bin/env python3
"""Writes a Euclidean min-max mTSP instance of N uniform random points in a 10^4 x 10^4 square
(issue 15 item 6: n = 1000-6000 without published best-known values). Same N and SEED, same file.
Format of ../shared/data/mtsp: first line 'name EUC_2D m', then 'id x y'; city 1 is the depot.
Usage: make_random_instance.py OUT N [SEED=1] [M=5]"""
import random, sys

out, n = sys.argv[1], int(sys.argv[2])
seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
m = int(sys.argv[4]) if len(sys.argv) > 4 else 5
rng = random.Random(seed)
with open(out, "w") as f:
    f.write(f"rand{n}s{seed} EUC_2D {m}\n")
    for i in range(1, n + 1):
        f.write(f"{i}\t{rng.uniform(0, 1e4):.3f}\t{rng.uniform(0, 1e4):.3f}\n")
