"""Tests of the polymtsp Python module (run from CTest: python_module).

Environment (set by tests/CMakeLists.txt): PYTHONPATH holds <build>/python, POLYMTSP_CLI is the
polymtsp executable, POLYMTSP_SOURCE_DIR the checkout (data/, tests/fixtures/).
"""

import json
import math
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import polymtsp

SOURCE = os.environ["POLYMTSP_SOURCE_DIR"]
CLI = os.environ["POLYMTSP_CLI"]
WAREHOUSE = os.path.join(SOURCE, "data", "warehouse.txt")
TWO_ROOMS = os.path.join(SOURCE, "tests", "fixtures", "two_rooms.txt")

# A 10 x 10 room with a 4 x 4 obstacle in the middle and goals around it.
BORDER = [(0, 0), (10, 0), (10, 10), (0, 10)]
HOLE = [(3, 3), (7, 3), (7, 7), (3, 7)]
GOALS = [(1, 1), (9, 1), (9, 9), (1, 9), (5, 1), (5, 9), (1, 5), (9, 5)]


def cli(*args, **kw):
    return subprocess.run([CLI, *args], check=True, capture_output=True, text=True, **kw)


def test_same_plan_as_cli(tmp_path):
    out = tmp_path / "plan.json"
    # The default solver (hgs) with a short deterministic budget: the same parameters both ways.
    cli("solve", WAREHOUSE, "--robots", "3", "--seed", "7", "--iterations", "100", "--no-time", "--quiet", "--out", str(out))
    p = polymtsp.plan(polymtsp.Problem.from_file(WAREHOUSE), robots=3, seed=7, params={"iterations": 100})
    assert p.to_json() == out.read_text()
    doc = json.loads(out.read_text())
    assert [t.cities for t in p.tours] == [t["cities"] for t in doc["tours"]]
    assert p.max_length == doc["max_length"] and p.total_length == doc["total_length"]
    assert p.lower_bound == doc["lower_bound"] and p.status == doc["status"]


def test_fleet_plan_equals_the_cli_fleet_plan(tmp_path):
    fleet_file = os.path.join(SOURCE, "data", "fleet_example.json")
    out = tmp_path / "plan.json"
    cli("solve", WAREHOUSE, "--fleet", fleet_file, "--solver", "genius-fast", "--no-time", "--quiet", "--out", str(out))
    with open(fleet_file) as f:
        fleet = json.load(f)
    pr = polymtsp.Problem.from_file(WAREHOUSE, fleet=fleet)
    p = polymtsp.plan(pr, solver="genius-fast")
    assert p.to_json() == out.read_text()
    doc = json.loads(out.read_text())
    assert p.max_time == doc["max_time"] and p.feasible == doc["feasible"] == True
    speeds = [r["speed"] for r in fleet["robots"]]
    for t, v, r in zip(p.tours, speeds, fleet["robots"]):
        assert math.isclose(t.time, t.length / v, rel_tol=1e-12)
        assert tuple(t.path[0]) == tuple(r["start"])  # each route leaves from its robot's start
    assert p.max_time == max(t.time for t in p.tours)
    with pytest.raises(ValueError, match=r"^fleet: robots\[0\]\.speed must be a positive finite number, got -1"):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{"speed": -1}]})


def test_plan_visits_every_city_once_on_closed_paths():
    pr = polymtsp.Problem.from_file(WAREHOUSE, robot_radius=0.3)
    p = polymtsp.plan(pr, robots=3, solver="genius-fast", seed=2)
    n = len(pr.cities)
    visited = sorted(c for t in p.tours for c in t.cities)
    assert visited == list(range(n))
    depot = np.array(pr.depot)
    for t in p.tours:
        assert t.path.dtype == np.float64 and t.path.ndim == 2 and t.path.shape[1] == 2
        assert np.array_equal(t.path[0], depot) and np.array_equal(t.path[-1], depot)
        # The path is at least as long as its straight segments, and its length (world units, scale 1) matches them.
        seg = np.sum(np.hypot(*np.diff(t.path, axis=0).T))
        assert math.isclose(seg, t.length, rel_tol=1e-9)
    assert p.max_length == max(t.length for t in p.tours)
    assert math.isclose(p.total_length, sum(t.length for t in p.tours), rel_tol=1e-12)
    assert p.lower_bound <= p.max_length and p.valid and p.robots == 3 and p.solver == "genius-fast"
    assert pr.robot_radius == 0.3


def test_numpy_and_lists_give_the_same_problem():
    a = polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS)
    b = polymtsp.Problem.from_polygon(np.array(BORDER, dtype=float), [np.array(HOLE, dtype=np.int32)], np.array(GOALS))
    assert np.array_equal(a.cities, np.array(GOALS, dtype=float))
    da, db = polymtsp.distances(a), polymtsp.distances(b)
    assert da.shape == (8, 8) and np.array_equal(da, db)
    assert polymtsp.plan(a, 2, seed=3).to_json() == polymtsp.plan(b, 2, seed=3).to_json()


def test_distances_go_around_the_obstacle():
    d = polymtsp.distances(polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS))
    assert np.allclose(d, d.T) and np.all(np.diag(d) == 0)
    # (5, 1) -> (5, 9): the straight line crosses the obstacle; the shortest path bends over a corner:
    # (5,1) -> (3,3) -> (3,7) -> (5,9) or its mirror.
    around = 2 * math.hypot(2, 2) + 4
    assert math.isclose(d[4, 5], around, rel_tol=1e-12)
    # (1, 1) -> (9, 1): along the free bottom corridor, straight.
    assert math.isclose(d[0, 1], 8, rel_tol=1e-12)


def test_distances_match_cli_and_euclidean():
    out = cli("distances", WAREHOUSE, "--csv").stdout
    cli_d = np.array([[float(v) for v in line.split(",")] for line in out.strip().splitlines()])
    assert np.array_equal(polymtsp.distances(polymtsp.Problem.from_file(WAREHOUSE)), cli_d)
    pts = np.random.default_rng(5).uniform(0, 100, (12, 2))
    d = polymtsp.distances(polymtsp.Problem.from_points(pts, scale=2.0))
    brute = 2.0 * np.hypot(pts[:, None, 0] - pts[None, :, 0], pts[:, None, 1] - pts[None, :, 1])
    assert np.allclose(d, brute, rtol=1e-12, atol=0)


def test_sense_matches_cli(tmp_path):
    out = tmp_path / "sensed.txt"
    cli("sense", TWO_ROOMS, "--range", "2", "--out", str(out))
    mine = polymtsp.sense(TWO_ROOMS, range=2)
    assert mine.ndim == 2 and mine.shape[1] == 2 and len(mine) > 0
    assert np.array_equal(mine, polymtsp.Problem.from_file(str(out)).cities)


def test_solvers_list_parameters():
    s = {x["name"]: x for x in polymtsp.solvers()}
    assert {"som-cc", "som-nm", "genius-fast", "genius-quality"} <= set(s)
    assert "epochs" in [p["key"] for p in s["som-cc"]["params"]]
    p = polymtsp.plan(polymtsp.Problem.from_points(GOALS), 2, solver="som-cc", params={"epochs": 5})
    assert p.params["epochs"] == 5 and p.iterations <= 5


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda pr: polymtsp.plan(pr, 0), "robots must be >= 1, got 0"),
        (lambda pr: polymtsp.plan(pr, 9), "robots 9 exceeds the number of cities (8)"),
        (lambda pr: polymtsp.plan(pr, 2, time_limit=-1.0), "time_limit must be a positive number of seconds, got -1"),
        (lambda pr: polymtsp.plan(pr, 2, solver="nope"), "unknown solver 'nope'"),
        (lambda pr: polymtsp.plan(pr, 2, params={"p": 3}), "parameter 'p' does not apply to solver hgs"),
        (lambda pr: polymtsp.plan(pr, 2, params=[1]), "params must be a dict of solver parameters"),
    ],
)
def test_bad_requests_raise_value_error(call, message):
    pr = polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS)
    with pytest.raises(ValueError) as e:
        call(pr)
    assert message in str(e.value)


def test_bad_problems_raise_value_error(tmp_path):
    with pytest.raises(ValueError, match=r"^cities\[1\] at \(5, 5\) is outside the free space$"):
        polymtsp.Problem.from_polygon(BORDER, [HOLE], [(1, 1), (5, 5)])
    with pytest.raises(ValueError, match=r"^border must be an \(N, 2\) array of \(x, y\) pairs, got shape \(4, 3\)$"):
        polymtsp.Problem.from_polygon(np.zeros((4, 3)), [], GOALS)
    with pytest.raises(ValueError, match="^cities must be a sequence of"):
        polymtsp.Problem.from_points([("a", "b")])
    with pytest.raises(ValueError, match="^robot_radius must be a finite number >= 0"):
        polymtsp.Problem.from_file(WAREHOUSE, robot_radius=-1)
    missing = str(tmp_path / "missing.txt")
    with pytest.raises(ValueError, match=missing):
        polymtsp.Problem.from_file(missing)
    with pytest.raises(ValueError, match="^range must be a positive number"):
        polymtsp.sense(TWO_ROOMS, range=0)
    # A NaN or infinite depot corrupted memory in plan() (instance) or while building (map).
    depot_msg = r"^depot \(nan, 1\) has a non-finite or huge coordinate \(limit 1e\+15 map units\)$"
    with pytest.raises(ValueError, match=depot_msg):
        polymtsp.Problem.from_points(GOALS, depot=(float("nan"), 1))
    with pytest.raises(ValueError, match=depot_msg):
        polymtsp.Problem.from_polygon(BORDER, [], GOALS, depot=(float("nan"), 1))
    with pytest.raises(ValueError, match=r"^depot \(inf, 1\) has a non-finite or huge coordinate"):
        polymtsp.Problem.from_points(GOALS, depot=(float("inf"), 1))
    # A str holding NUL would name a shorter, other file.
    with pytest.raises(ValueError, match="^path contains a NUL byte, which no file name can$"):
        polymtsp.Problem.from_file(WAREHOUSE + "\0junk")
    with pytest.raises(ValueError, match="^map contains a NUL byte, which no file name can$"):
        polymtsp.sense(TWO_ROOMS + "\0", range=2)
    with pytest.raises(TypeError, match=r"^plan\(\): problem must be a polymtsp.Problem, got None$"):
        polymtsp.plan(None, 2)
    # Values JSON cannot carry name their argument (they raised the JSON library's RuntimeError).
    with pytest.raises(ValueError, match="^fleet cannot be written as JSON: Out of range float values"):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{"speed": float("nan")}]})
    with pytest.raises(ValueError, match="^fleet holds a number beyond a double's range"):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{"speed": 10**400}]})
    with pytest.raises(ValueError, match="^fleet cannot be written as JSON: Object of type set"):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{"name": {1, 2}}]})
    with pytest.raises(ValueError, match='^fleet key "1" appears twice in one object$'):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{}], 1: 2, "1": 3})
    deep = []
    for _ in range(100000):
        deep = [deep]
    with pytest.raises(ValueError, match="^fleet cannot be written as JSON: maximum recursion depth"):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{"speed": deep}]})
    nested = []
    for _ in range(100):
        nested = [nested]
    with pytest.raises(ValueError, match="^fleet nests arrays and objects more than 64 levels deep$"):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{"speed": nested}]})
    # A message cuts a long value before a character, never inside one (it raised an empty
    # ValueError: the text was not UTF-8).
    with pytest.raises(ValueError, match=r'^fleet: robots\[0\]\.speed must be a positive finite number, got "é+\.\.\.$'):
        polymtsp.Problem.from_file(WAREHOUSE, fleet={"robots": [{"speed": "é" * 30}]})


def test_solvers_choose_the_field_layout():
    # On a small map the fields are exact whatever the solvers (the 'paths' layout starts above 1 GiB
    # of exact fields); the declared solvers are checked now and the problem plans with any solver.
    pr = polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS, solvers=["hgs", ("som-cc", {"epochs": 10})])
    assert pr.field_layout == "exact"
    assert polymtsp.Problem.from_points(GOALS).field_layout is None
    want = polymtsp.plan(polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS), 2, solver="som-cc", seed=3)
    assert polymtsp.plan(pr, 2, solver="som-cc", seed=3).to_json() == want.to_json()
    bad = [
        ("hgs", r"^solvers must be a list of solver names or \(name, params\) pairs$"),
        (["nope"], r"^solvers\[0\]: unknown solver 'nope' \(available: "),
        (["hgs", ("hgs", {"iterations": -1})], r"^solvers\[1\]: solver parameter iterations must be an integer in \[0, "),
        ([3], r"^solvers\[0\] must be a solver name or a \(name, params dict\) pair$"),
        ([("hgs",)], r"^solvers\[0\] must be a solver name or a \(name, params dict\) pair$"),
    ]
    for solvers, message in bad:
        with pytest.raises(ValueError, match=message):
            polymtsp.Problem.from_file(WAREHOUSE, solvers=solvers)
    # exact_field_limit=0 gives the small map the layouts of maps above 1 GiB of exact fields.
    assert polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS, exact_field_limit=0).field_layout == "compact"
    lean = polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS, solvers=["genius-fast"], exact_field_limit=0)
    assert lean.field_layout == "paths"
    full = polymtsp.Problem.from_polygon(BORDER, [HOLE], GOALS)
    assert polymtsp.plan(lean, 2, solver="genius-fast").max_length == polymtsp.plan(full, 2, solver="genius-fast").max_length
    with pytest.raises(ValueError, match=r"^solver som-cc asks node queries, but the problem was built without them "):
        polymtsp.plan(lean, 2, solver="som-cc")
    with pytest.raises(ValueError, match=r"^exact_field_limit must be a number of bytes >= 0, got -1$"):
        polymtsp.Problem.from_file(WAREHOUSE, exact_field_limit=-1)


def _long_problem():
    # 400 random goals and GENIUS with a huge tabu budget: minutes of work without a limit.
    pts = np.random.default_rng(11).uniform(0, 1000, (400, 2))
    return polymtsp.Problem.from_points(pts)


def test_ctrl_c_interrupts_a_long_solve():
    pr = _long_problem()
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    t0 = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # The time limit only bounds a failing test; the interrupt must come far sooner.
        polymtsp.plan(pr, 4, solver="genius-quality", params={"tmax": 1000000}, time_limit=20)
    elapsed = time.monotonic() - t0
    timer.join()
    assert elapsed < 5, f"interrupt took {elapsed:.1f} s"


def test_the_gil_is_released_while_solving():
    pr = _long_problem()
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    th = threading.Thread(target=tick)
    th.start()
    p = polymtsp.plan(pr, 4, solver="genius-quality", params={"tmax": 1000000}, time_limit=1.0)
    stop.set()
    th.join()
    assert p.status == "time_limit" and p.valid
    assert len(ticks) > 30  # a thread holding the GIL for the whole second would leave one tick
