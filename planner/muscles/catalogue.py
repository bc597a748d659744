"""The muscle data files, read into frozen objects (SI units, the source's body frames).

`planner/muscles/data/mobl_arms.yaml` holds the muscles (MoBL-ARMS 4.1, after Holzbaur
et al. 2005) and the shoulder girdle's fixed pose; `degroote2016.yaml` the constants of
the force curves. Nothing here maps frames or scales to a subject (planner.muscles.frames).
"""
from __future__ import annotations

import functools
import pathlib
from dataclasses import dataclass

import numpy as np
import yaml

DATA_DIR = pathlib.Path(__file__).resolve().parent / "data"
SOURCE_BODIES = ("thorax", "clavicle", "scapula", "humerus", "ulna", "radius")


class MuscleDataError(ValueError):
    pass


@dataclass(frozen=True)
class PathPoint:
    body: str                 # one of SOURCE_BODIES
    point_m: tuple            # (x, y, z) in that body's frame, m
    source: str               # the source's point name, e.g. 'DELT1-P1'


@dataclass(frozen=True)
class MuscleData:
    key: str                  # the source's name, e.g. 'DELT1'
    name: str
    max_isometric_force_N: float
    optimal_fiber_length_m: float
    tendon_slack_length_m: float
    pennation_angle_rad: float           # at optimal fibre length
    max_contraction_velocity_lopt_per_s: float
    path: tuple                          # of PathPoint, in the source's order


@dataclass(frozen=True)
class Girdle:
    """The source's joint offsets and axes, its scapulohumeral rhythm (each girdle angle
    per radian of shoulder elevation, rotation by rotation) and the forearm's fixed angle."""
    sternoclavicular_in_thorax_m: np.ndarray
    sternoclavicular_axes: np.ndarray    # 3 x 3, rows = rotation1..3 axes
    sternoclavicular_rhythm_rad_per_rad: np.ndarray      # rotation1, 2 (3 is fixed at 0)
    acromioclavicular_in_clavicle_m: np.ndarray
    acromioclavicular_axes: np.ndarray
    acromioclavicular_rhythm_rad_per_rad: np.ndarray     # rotation1, 2, 3
    reference_elevation_rad: float       # the source's default shoulder_elv
    humerus_long_axis: np.ndarray
    glenohumeral_in_scapula_m: np.ndarray
    elbow_in_humerus_m: np.ndarray
    elbow_axis: np.ndarray
    radius_in_ulna_m: np.ndarray
    pronation_axis: np.ndarray
    pronation_rad: float
    wrist_in_radius_m: np.ndarray
    humerus_mass_kg: float

    def sternoclavicular_angles_rad(self, elevation_rad: float) -> np.ndarray:
        return np.append(self.sternoclavicular_rhythm_rad_per_rad * elevation_rad, 0.0)

    def acromioclavicular_angles_rad(self, elevation_rad: float) -> np.ndarray:
        return self.acromioclavicular_rhythm_rad_per_rad * elevation_rad


@dataclass(frozen=True)
class MuscleSet:
    muscles: tuple            # of MuscleData
    girdle: Girdle
    source: dict

    @property
    def names(self) -> tuple:
        return tuple(m.key for m in self.muscles)

    def __getitem__(self, key: str) -> MuscleData:
        for m in self.muscles:
            if m.key == key:
                return m
        raise KeyError(key)


def _vector(data, key) -> np.ndarray:
    value = np.asarray(data[key], dtype=float)
    if value.shape != (3,):
        raise MuscleDataError(f"girdle.{key}: expected 3 numbers, got shape {value.shape}")
    return value


def _rhythm(data, name, n) -> np.ndarray:
    """Slopes (rad per rad of elevation) of the source's two-point couplers through (0, 0)."""
    key = name.replace("_rad_per_rad", "")
    splines = data.get(key)
    if not isinstance(splines, list) or len(splines) != n:
        raise MuscleDataError(f"girdle.{key}: expected {n} couplers")
    out = []
    for spline in splines:
        x, y = (np.asarray(spline.get(k, ()), dtype=float) for k in ("x", "y"))
        if x.shape != (2,) or y.shape != (2,) or x[0] != 0 or y[0] != 0 or x[1] <= 0:
            raise MuscleDataError(f"girdle.{key}: {spline.get('coordinate')}: expected a "
                                  "two-point spline from (0, 0) to a positive x")
        out.append(y[1] / x[1])
    return np.asarray(out)


def _girdle(data) -> Girdle:
    fields = {}
    for name, kind in Girdle.__annotations__.items():
        if name.endswith("_rhythm_rad_per_rad"):
            fields[name] = _rhythm(data, name, 2 if name.startswith("sterno") else 3)
        elif kind == "float":
            fields[name] = float(data[name])
        elif name.endswith("_axes"):
            axes = np.asarray(data[name], dtype=float)
            if axes.shape != (3, 3):
                raise MuscleDataError(f"girdle.{name}: expected 3 axes of 3 numbers")
            fields[name] = axes
        else:
            fields[name] = _vector(data, name)
    return Girdle(**fields)


def _muscle(key, data) -> MuscleData:
    path = tuple(PathPoint(p["body"], tuple(float(x) for x in p["point_m"]), p["source"])
                 for p in data["path"])
    for p in path:
        if p.body not in SOURCE_BODIES:
            raise MuscleDataError(f"muscle {key}: point {p.source} on unknown body {p.body!r}")
    if len(path) < 2:
        raise MuscleDataError(f"muscle {key}: a path needs at least two points")
    numbers = {k: float(data[k]) for k in ("max_isometric_force_N", "optimal_fiber_length_m",
                                           "tendon_slack_length_m", "pennation_angle_rad",
                                           "max_contraction_velocity_lopt_per_s")}
    if min(numbers["max_isometric_force_N"], numbers["optimal_fiber_length_m"],
           numbers["tendon_slack_length_m"], numbers["max_contraction_velocity_lopt_per_s"]) <= 0:
        raise MuscleDataError(f"muscle {key}: forces, lengths and velocity must be positive")
    return MuscleData(key, str(data["name"]), path=path, **numbers)


@functools.lru_cache(maxsize=None)
def load_muscles(filename: str = "mobl_arms.yaml", names: tuple | None = None) -> MuscleSet:
    """The muscles of a data file (all of them, or those `names` in that order)."""
    data = yaml.safe_load((DATA_DIR / filename).read_text())
    muscles = {key: _muscle(key, value) for key, value in data["muscles"].items()}
    chosen = tuple(muscles) if names is None else tuple(names)
    missing = [n for n in chosen if n not in muscles]
    if missing:
        raise MuscleDataError(f"{filename} has no muscle named {', '.join(missing)}")
    return MuscleSet(tuple(muscles[n] for n in chosen), _girdle(data["girdle"]),
                     dict(data["source"]))


@functools.lru_cache(maxsize=None)
def load_curve_constants(filename: str = "degroote2016.yaml") -> dict:
    """The DeGroote et al. 2016 curve constants (plain floats and tuples)."""
    data = yaml.safe_load((DATA_DIR / filename).read_text())
    out = {}
    for section, values in data.items():
        out[section] = {k: (tuple(float(x) for x in v) if isinstance(v, list) else float(v))
                        for k, v in values.items()}
    return out
