#!/usr/bin/env python3
"""Self-crossings of a plan's tours (issue 16: SOM tours cross themselves).

Usage: count_crossings.py PLAN.json [PLAN.json ...]
Prints, per plan, the number of proper crossings between two non-adjacent segments of one tour's
path (plan.json tours[].path, map units), per tour and in total; touching or collinear overlaps
(geodesic paths sharing an obstacle corner) are not crossings. O(s^2) per tour of s segments.
"""
import json
import sys


def orient(a, b, c):
    v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (v > 0) - (v < 0)


def crossings(path):
    segs = [(path[i], path[i + 1]) for i in range(len(path) - 1)]
    closed = len(path) > 2 and path[0] == path[-1]
    count = 0
    for i, (a, b) in enumerate(segs):
        for j in range(i + 2, len(segs)):
            if closed and i == 0 and j == len(segs) - 1:
                continue  # the closing segment meets the first one at the start
            c, d = segs[j]
            if orient(a, b, c) * orient(a, b, d) < 0 and orient(c, d, a) * orient(c, d, b) < 0:
                count += 1
    return count


def main(paths):
    if not paths:
        sys.exit(__doc__.strip().splitlines()[2])
    for p in paths:
        with open(p, encoding="utf-8") as f:
            plan = json.load(f)
        per_tour = [crossings(t["path"]) for t in plan["tours"]]
        print(f"{p}: {sum(per_tour)} self-crossings (per tour {per_tour}), L = {plan['max_length']:.4f}")


if __name__ == "__main__":
    main(sys.argv[1:])
