"""polymtsp: closed routes for a team of robots in a map with obstacles, so that the longest
route is as short as possible (min-max multi-robot TSP; Faigl's SOM, GENIUS and more).

    import polymtsp
    problem = polymtsp.Problem.from_file("data/warehouse.txt", robot_radius=0.3)
    plan = polymtsp.plan(problem, robots=3, solver="hgs", seed=1)
    plan.max_length, [t.cities for t in plan.tours], plan.tours[0].path  # (N, 2) numpy array

Lengths are world units (map units x scale), coordinates map units, as in plan.json. Bad input
raises ValueError with the library's one-line message. The work is done by the C++ library
(polymtsp._core); this package only re-exports it.
"""

from ._core import Plan, Problem, Tour, __version__, distances, plan, sense, solvers

__all__ = ["Plan", "Problem", "Tour", "distances", "plan", "sense", "solvers", "__version__"]
