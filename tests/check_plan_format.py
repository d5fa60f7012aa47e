#!/usr/bin/env python3
"""Checks plan.json files and their waypoint files with standard parsers (docs/PLAN_FORMAT.md).

usage: check_plan_format.py SCHEMA DIR [EXTRA_PLAN ...]

Every DIR/*.json plan (and every EXTRA_PLAN, e.g. a version-1 plan) must validate against the
JSON Schema SCHEMA (python3-jsonschema, draft 2020-12). For a version-2 plan DIR/NAME.json, the
waypoint files DIR/NAME.csv, DIR/NAME.yaml and DIR/NAME.geojson, when present, are read with
csv, yaml (PyYAML) and json and must match the plan: the same path points in the same order, the
tour's goals (coordinates, visiting order, input index) flagged where the plan flags them,
cumulative lengths in world units, and headings toward the next distinct point (nav2 YAML: unit
quaternions). Mutated copies of a plan must fail the schema, so the schema is not vacuous.
Prints one line per failure and exits 1 if any.
"""
import copy
import csv
import glob
import json
import math
import os
import sys

import jsonschema
import yaml

FAILURES = []


def fail(where, msg):
    FAILURES.append(f"{where}: {msg}")


def opt_int(text):
    return int(text) if text.strip() else None


def heading_ok(got, want, tol):
    d = (got - want + math.pi) % (2 * math.pi) - math.pi
    return abs(d) <= tol


def expected_headings(path):
    """Heading toward the next distinct point; the last (or a point with none after) keeps the one before."""
    out = []
    for i, p in enumerate(path):
        nxt = next((q for q in path[i + 1:] if q != p), None)
        if nxt is not None:
            out.append(math.atan2(nxt[1] - p[1], nxt[0] - p[0]))
        else:
            out.append(out[-1] if out else 0.0)
    return out


def is_open(plan, tour):
    """A fleet's open route (version 3, end null) ends at its last goal."""
    return plan.get("format_version", 1) >= 3 and tour.get("end") is None


def kinds_of(plan, tour):
    n, open_route = len(tour["path"]), is_open(plan, tour)
    return ["start" if i == 0 else "end" if i == n - 1 and not open_route else "goal" if g >= 0 else "via"
            for i, g in enumerate(tour["path_goal"])]


def check_plan_semantics(name, plan):
    """What the schema cannot say: goals parallel to cities, each flagged once, in order, at its point."""
    for t, tour in enumerate(plan["tours"]):
        where = f"{name} tours[{t}]"
        if len(tour["goals"]) != len(tour["cities"]):
            fail(where, "goals not parallel to cities")
        if len(tour["path_goal"]) != len(tour["path"]):
            fail(where, "path_goal not parallel to path")
        flagged = [(i, g) for i, g in enumerate(tour["path_goal"]) if g >= 0]
        if [g for _, g in flagged] != list(range(len(tour["cities"]))):
            fail(where, f"path_goal flags {[g for _, g in flagged]}, not each goal once in order")
        for i, g in flagged:
            if g < len(tour["goals"]) and tour["path"][i] != tour["goals"][g]:
                fail(where, f"path[{i}] {tour['path'][i]} is not goals[{g}] {tour['goals'][g]}")
        # Version 3 (a fleet): from the robot's start to its end, or to its last goal when open.
        v3 = plan.get("format_version", 1) >= 3
        start = tour["start"] if v3 else plan["depot"]
        if is_open(plan, tour):
            end = tour["goals"][-1] if tour["goals"] else start
        else:
            end = tour["end"] if v3 else plan["depot"]
        if tour["path"][0] != start or tour["path"][-1] != end:
            fail(where, f"path runs from {tour['path'][0]} to {tour['path'][-1]}, not from {start} to {end}")


def check_csv(name, plan, path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    want_header = ["robot", "seq", "x", "y", "yaw", "kind", "order", "city", "length"]
    with open(path, newline="") as f:
        header = next(csv.reader(f))
    if header != want_header:
        fail(path, f"header {header}")
        return
    scale = plan["scale"]
    for r, tour in enumerate(plan["tours"]):
        mine = [row for row in rows if int(row["robot"]) == r]
        where = f"{path} robot {r}"
        if [int(row["seq"]) for row in mine] != list(range(len(tour["path"]))):
            fail(where, "seq is not 0, 1, ... over the path")
            continue
        pts = [[float(row["x"]), float(row["y"])] for row in mine]
        if pts != tour["path"]:
            fail(where, "points differ from the plan's path")
        if [row["kind"] for row in mine] != kinds_of(plan, tour):
            fail(where, "kinds differ from the plan's path_goal")
        goals = [row for row in mine if row["kind"] == "goal"]
        if [[float(g["x"]), float(g["y"])] for g in goals] != tour["goals"]:
            fail(where, "goal coordinates/order differ from the plan's goals")
        if [opt_int(g["order"]) for g in goals] != list(range(len(tour["cities"]))) or \
                [opt_int(g["city"]) for g in goals] != tour["cities"]:
            fail(where, "goal order/city columns differ from the plan's cities")
        if any(row["order"] or row["city"] for row in mine if row["kind"] != "goal"):
            fail(where, "order/city set on a non-goal row")
        lengths = [float(row["length"]) for row in mine]
        steps = [0.0] + [math.dist(pts[i - 1], pts[i]) * scale for i in range(1, len(pts))]
        if lengths[0] != 0 or any(abs(lengths[i] - lengths[i - 1] - steps[i]) > 1e-9 * max(1, lengths[i])
                                  for i in range(1, len(pts))):
            fail(where, "cumulative lengths are not the path's (world units)")
        if abs(lengths[-1] - tour["length"]) > 1e-9 * max(1, tour["length"]):
            fail(where, f"final length {lengths[-1]} != tour length {tour['length']}")
        for i, (row, want) in enumerate(zip(mine, expected_headings(tour["path"]))):
            if not heading_ok(float(row["yaw"]), want, 1e-12):
                fail(where, f"seq {i}: yaw {row['yaw']} does not point to the next point ({want})")
    if len(rows) != sum(len(t["path"]) for t in plan["tours"]):
        fail(path, "rows for robots the plan does not have")


def check_nav2_yaml(name, plan, path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    if doc.get("frame_id") != "map" or doc.get("format") != "polymtsp-waypoints" or doc.get("format_version") != 1:
        fail(path, "missing format / format_version / frame_id map")
    robots = doc.get("robots", [])
    if len(robots) != len(plan["tours"]):
        fail(path, f"{len(robots)} robots, plan has {len(plan['tours'])}")
        return
    for r, (rob, tour) in enumerate(zip(robots, plan["tours"])):
        where = f"{path} robot {r}"
        poses = rob["poses"]
        if rob["robot"] != r or len(poses) != len(tour["path"]):
            fail(where, "robot id or pose count differs from the plan")
            continue
        for i, (ps, p, want) in enumerate(zip(poses, tour["path"], expected_headings(tour["path"]))):
            pos, q = ps["pose"]["position"], ps["pose"]["orientation"]
            if ps["header"]["frame_id"] != "map":
                fail(where, f"pose {i}: frame_id {ps['header']['frame_id']}")
            if [pos["x"], pos["y"]] != p or pos["z"] != 0:
                fail(where, f"pose {i}: position {pos} is not path point {p}")
            if not all(isinstance(v, float) for v in (pos["x"], pos["y"], pos["z"], q["x"], q["y"], q["z"], q["w"])):
                fail(where, f"pose {i}: a coordinate is not a YAML float")
            norm = math.sqrt(q["x"] ** 2 + q["y"] ** 2 + q["z"] ** 2 + q["w"] ** 2)
            if abs(norm - 1) > 1e-9 or q["x"] != 0 or q["y"] != 0:
                fail(where, f"pose {i}: orientation {q} is not a unit yaw quaternion (|q| = {norm})")
            if not heading_ok(2 * math.atan2(q["z"], q["w"]), want, 1e-9):
                fail(where, f"pose {i}: yaw does not point to the next pose")
        gi = rob["goal_indices"]
        if gi != [i for i, k in enumerate(kinds_of(plan, tour)) if k == "goal"]:
            fail(where, "goal_indices differ from the plan's path_goal")
        goal_pts = [[poses[i]["pose"]["position"]["x"], poses[i]["pose"]["position"]["y"]] for i in gi]
        if goal_pts != tour["goals"]:
            fail(where, "goal poses differ from the plan's goals (coordinates or order)")
        if abs(rob["length"] - tour["length"]) > 1e-9 * max(1, tour["length"]):
            fail(where, "length differs from the tour's")
        check_fleet_fields(where, plan, tour, rob)


def check_fleet_fields(where, plan, tour, fields):
    """A fleet's plan (version 3) gives each robot's name (when it has one), speed and time."""
    if plan.get("format_version", 1) >= 3:
        want = {"speed": tour["speed"], "time": tour["time"]}
        if isinstance(tour["robot"], str):
            want["name"] = tour["robot"]
        got = {k: fields[k] for k in ("name", "speed", "time") if k in fields}
        if got != want:
            fail(where, f"fleet fields {got}, the plan says {want}")
    elif any(k in fields for k in ("name", "speed", "time")):
        fail(where, "fleet fields in the waypoints of a plan without a fleet")


def check_geojson(name, plan, path):
    with open(path) as f:
        doc = json.load(f)
    if doc.get("type") != "FeatureCollection":
        fail(path, "not a FeatureCollection")
        return
    feats = doc["features"]
    lines = [f for f in feats if f["geometry"]["type"] == "LineString"]
    if [f["properties"]["robot"] for f in lines] != list(range(len(plan["tours"]))):
        fail(path, "not one LineString per robot, in order")
        return
    for r, tour in enumerate(plan["tours"]):
        where = f"{path} robot {r}"
        if lines[r]["geometry"]["coordinates"] != tour["path"]:
            fail(where, "LineString differs from the plan's path")
        goals = sorted((f for f in feats if f["geometry"]["type"] == "Point" and f["properties"]["kind"] == "goal"
                        and f["properties"]["robot"] == r), key=lambda f: f["properties"]["order"])
        if [f["properties"]["order"] for f in goals] != list(range(len(tour["cities"]))):
            fail(where, "goal orders are not 0..n-1 once each")
        if [f["geometry"]["coordinates"] for f in goals] != tour["goals"]:
            fail(where, "goal Points differ from the plan's goals")
        if [f["properties"]["input_index"] for f in goals] != tour["cities"]:
            fail(where, "goal input_index differs from the plan's cities")
        check_fleet_fields(where, plan, tour, lines[r]["properties"])
    depots = [f for f in feats if f["properties"].get("kind") == "depot"]
    if len(depots) != 1 or depots[0]["geometry"]["coordinates"] != plan["depot"]:
        fail(path, "not one depot Point at the plan's depot")


def schema_rejects(validator, name, plan):
    """Mutations the schema must refuse (so a pass means something)."""
    mutations = {
        "no goals": lambda p: p["tours"][0].pop("goals"),
        "no map_sha256": lambda p: p.pop("map_sha256"),
        "bad map_sha256": lambda p: p.__setitem__("map_sha256", "ABC"),
        "format_version 4": lambda p: p.__setitem__("format_version", 4),
        "path_goal -2": lambda p: p["tours"][0]["path_goal"].__setitem__(0, -2),
        "depot of 3 numbers": lambda p: p.__setitem__("depot", [1, 2, 3]),
    }
    for what, mutate in mutations.items():
        bad = copy.deepcopy(plan)
        mutate(bad)
        if validator.is_valid(bad):
            fail(name, f"the schema accepts a plan with {what}")


def main():
    schema_path, plan_dir, extra = sys.argv[1], sys.argv[2], sys.argv[3:]
    with open(schema_path) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    plans = sorted(glob.glob(os.path.join(plan_dir, "*.json"))) + extra
    if not plans:
        fail(plan_dir, "no plans to check")
    counts = {"csv": 0, "yaml": 0, "geojson": 0}
    for name in plans:
        with open(name) as f:
            plan = json.load(f)
        for err in validator.iter_errors(plan):
            fail(name, f"schema: {err.json_path}: {err.message}")
        if plan.get("format_version", 1) < 2:
            continue
        check_plan_semantics(name, plan)
        schema_rejects(validator, name, plan)
        stem = os.path.splitext(name)[0]
        for ext, check in (("csv", check_csv), ("yaml", check_nav2_yaml), ("geojson", check_geojson)):
            if os.path.exists(f"{stem}.{ext}"):
                counts[ext] += 1
                check(name, plan, f"{stem}.{ext}")
    for msg in FAILURES:
        print("FAIL", msg)
    print(f"{len(plans)} plans checked against the schema; waypoint files checked: {counts}")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
