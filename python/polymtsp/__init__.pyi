# Type stub of the polymtsp package (the C++ module polymtsp._core, re-exported).
from typing import Any, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Points = Union[Sequence[Sequence[float]], npt.ArrayLike]
_Depot = Union[None, str, int, Tuple[float, float], Sequence[float]]

__version__: str

class Problem:
    """A planning problem: free space (or none), cities in input order, the depot. Immutable."""

    @staticmethod
    def from_file(
        path: str,
        *,
        robot_radius: Optional[float] = None,
        scale: Optional[float] = None,
        depot: _Depot = None,
        cities: Optional[str] = None,
        threads: int = 0,
        fleet: Optional[dict[str, Any]] = None,
        solvers: Optional[Sequence[Union[str, Tuple[str, dict[str, Any]]]]] = None,
        exact_field_limit: Optional[float] = None,
    ) -> Problem: ...
    @staticmethod
    def from_polygon(
        border: _Points,
        holes: Sequence[_Points] = ...,
        cities: _Points = ...,
        *,
        robot_radius: Optional[float] = None,
        scale: Optional[float] = None,
        depot: _Depot = None,
        threads: int = 0,
        fleet: Optional[dict[str, Any]] = None,
        solvers: Optional[Sequence[Union[str, Tuple[str, dict[str, Any]]]]] = None,
        exact_field_limit: Optional[float] = None,
    ) -> Problem: ...
    @staticmethod
    def from_points(
        cities: _Points, *, scale: Optional[float] = None, depot: _Depot = None, fleet: Optional[dict[str, Any]] = None
    ) -> Problem: ...
    @property
    def name(self) -> str: ...
    @property
    def scale(self) -> float: ...
    @property
    def robot_radius(self) -> float: ...
    @property
    def has_map(self) -> bool: ...
    @property
    def cities(self) -> np.ndarray:
        """(n, 2) float64, map units, input order."""
    @property
    def depot(self) -> Tuple[float, float]: ...
    @property
    def depot_city(self) -> Optional[int]: ...
    @property
    def preprocessing_seconds(self) -> float: ...
    @property
    def field_layout(self) -> Optional[str]:
        """'exact', 'compact' or 'paths' (no vertex values); None for a Euclidean instance."""

class Tour:
    @property
    def cities(self) -> list[int]:
        """0-based input positions, visiting order, depot excluded."""
    @property
    def length(self) -> float:
        """World units."""
    @property
    def time(self) -> float:
        """length / the robot's speed, seconds."""
    @property
    def path(self) -> np.ndarray:
        """(N, 2) float64 closed polyline from the depot, map units."""

class Plan:
    @property
    def solver(self) -> str: ...
    @property
    def seed(self) -> int: ...
    @property
    def robots(self) -> int: ...
    @property
    def params(self) -> dict[str, Any]: ...
    @property
    def max_length(self) -> float: ...
    @property
    def max_time(self) -> float:
        """The objective: the longest route time, seconds (== max_length when every speed is 1)."""
    @property
    def feasible(self) -> bool:
        """False when a route exceeds its robot's max_length (the plan is still complete)."""
    @property
    def over_limit(self) -> str: ...
    @property
    def total_length(self) -> float: ...
    @property
    def cq(self) -> float: ...
    @property
    def lower_bound(self) -> float: ...
    @property
    def time_s(self) -> float: ...
    @property
    def iterations(self) -> int: ...
    @property
    def status(self) -> str:
        """'converged', 'iteration_limit' or 'time_limit'."""
    @property
    def valid(self) -> bool: ...
    @property
    def tours(self) -> list[Tour]: ...
    def to_json(self, with_time: bool = False) -> str: ...

def plan(
    problem: Problem,
    robots: int = 0,
    *,
    solver: str = "hgs",
    seed: int = 1,
    time_limit: Optional[float] = None,
    params: Optional[dict[str, Any]] = None,
) -> Plan: ...
def distances(problem: Problem) -> np.ndarray:
    """(n, n) float64, world units, input order."""
def sense(map: str, *, range: float, robot_radius: Optional[float] = None, seed: int = 1) -> np.ndarray:
    """(N, 2) float64 sensing locations, the file's coordinates."""
def solvers() -> list[dict[str, Any]]: ...
