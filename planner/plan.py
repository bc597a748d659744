"""The answer for one lifter: trajectory, torques, bar path, grip, efforts, diagnostics.

Every reported number is recomputed from the solution with Pinocchio's numeric
algorithms, not read back from the NLP, so a plan also checks the solver.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# A path whose hand strays more than this from the straight start-end line (horizontal
# distance at equal height) is called a J-curve.
J_CURVE_THRESHOLD_CM = 2.0
# Largest interval defect (rad, rad/s), re-evaluated with Pinocchio, that a plan may
# have and still count as a solution of the dynamics.
COLLOCATION_TOLERANCE = 1e-6
# Largest gap (rad, rad/s) between a knot and the dynamics integrated from the previous
# knot under the interpolated torque (fine RK4) is the transcription's own local error:
# ~1e-6 for Hermite-Simpson at N = 100 (up to 2e-4 for Model A3's light, fast hand) and
# ~1e-3 for trapezoidal. Beyond the scheme's tolerance (`Transcription.resimulation_
# tolerance`) the plan does not represent the arm's dynamics and is marked failed.
RESIMULATION_SUBSTEPS = 10


@dataclass
class Plan:
    subject: dict
    model: str
    inertia: str
    settings: dict
    joints: tuple                 # names, study order; all per-joint arrays use it
    weights: dict
    time_s: np.ndarray
    q_rad: np.ndarray             # (N+1, n)
    v_rad_s: np.ndarray
    tau_Nm: np.ndarray
    hand_path_m: np.ndarray       # (N+1, 3)
    effort_Nms: dict
    peak_torque_Nm: dict
    yaw_start_deg: float | None
    yaw_end_deg: float | None
    grip_width_cm: float
    grip_width_pct: float
    path_deviation_cm: float
    path_shape: str
    path_bows_towards: str        # 'head' | 'feet': the side of the line the path strays to
    collocation_errors: np.ndarray   # (N,) max |defect| per interval
    resimulation_errors: np.ndarray  # (N,) max |gap| per interval, RK4 from each knot
    resimulation_tolerance: float
    objective: float
    cost_terms: dict
    solver: dict
    skeleton_m: np.ndarray = None        # (N+1, points, 3): shoulder, elbow, ..., hand
    urdf_text: str = ""
    violations: list = field(default_factory=list)  # (constraint, time s, amount, unit)
    warnings: list = field(default_factory=list)   # make the plan fail
    bound_flags: list = field(default_factory=list)  # free decisions on a bound (not a failure)
    strength: dict = None         # torque vs joint strength, the sticking region
    flare: dict = None            # elbow flare per knot and at start / max / sticking
    grip_curve: dict = None       # effort against a fixed grip (planner.curves)
    flare_curve: dict = None      # effort against a fixed start flare (Model C)
    bar: dict = None              # two-arm models: hand positions and forces on the bar

    @property
    def max_collocation_error(self) -> float:
        return float(np.max(self.collocation_errors))

    @property
    def max_resimulation_error(self) -> float:
        return float(np.max(self.resimulation_errors))

    @property
    def status(self) -> str:
        return "solved" if self.solver.get("success") and not self.warnings else "failed"

    def to_dict(self) -> dict:
        return {
            "status": self.status,
            "subject": self.subject,
            "model": self.model,
            "inertia": self.inertia,
            "settings": self.settings,
            "joints": list(self.joints),
            "weights": self.weights,
            "time_s": _round(self.time_s),
            "q_rad": _round(self.q_rad),
            "v_rad_s": _round(self.v_rad_s),
            "tau_Nm": _round(self.tau_Nm),
            "hand_path_m": _round(self.hand_path_m),
            "effort_Nms": self.effort_Nms,
            "peak_torque_Nm": self.peak_torque_Nm,
            "yaw_start_deg": self.yaw_start_deg,
            "yaw_end_deg": self.yaw_end_deg,
            "grip_width_cm": self.grip_width_cm,
            "grip_width_pct": self.grip_width_pct,
            "path_deviation_cm": self.path_deviation_cm,
            "path_shape": self.path_shape,
            "path_shape_threshold_cm": J_CURVE_THRESHOLD_CM,
            "path_bows_towards": self.path_bows_towards,
            "max_collocation_error": self.max_collocation_error,
            "collocation_tolerance": COLLOCATION_TOLERANCE,
            "collocation_errors": _round(self.collocation_errors),
            "max_resimulation_error": self.max_resimulation_error,
            "resimulation_errors": _round(self.resimulation_errors),
            "resimulation_tolerance": self.resimulation_tolerance,
            "violations": [{"constraint": name, "time_s": t, "amount": amount, "unit": unit}
                           for name, t, amount, unit in self.violations],
            "objective": self.objective,
            "cost_terms": self.cost_terms,
            "solver": self.solver,
            "warnings": list(self.warnings),
            "bound_flags": list(self.bound_flags),
            "strength": self.strength,
            "flare": self.flare,
            "grip_curve": self.grip_curve,
            "flare_curve": self.flare_curve,
            "bar": self.bar,
        }

    @classmethod
    def from_dict(cls, d: dict) -> "Plan":
        """A plan read back from its plan.json (for viewing and comparing)."""
        arrays = ("time_s", "q_rad", "v_rad_s", "tau_Nm", "hand_path_m", "collocation_errors",
                  "resimulation_errors")
        simple = ("subject", "model", "inertia", "settings", "weights", "effort_Nms",
                  "peak_torque_Nm", "yaw_start_deg", "yaw_end_deg", "grip_width_cm",
                  "grip_width_pct", "path_deviation_cm", "path_shape", "path_bows_towards",
                  "objective", "cost_terms", "solver", "warnings", "bound_flags")
        values = {k: np.asarray(d[k], float) for k in arrays}
        values.update({k: d[k] for k in simple})
        values.update({k: d.get(k) for k in ("strength", "flare", "grip_curve", "flare_curve", "bar")})
        values["violations"] = [(v["constraint"], v["time_s"], v["amount"], v["unit"])
                                for v in d.get("violations", [])]
        return cls(joints=tuple(d["joints"]), resimulation_tolerance=d["resimulation_tolerance"],
                   **values)

    def trajectory_header(self) -> list:
        cols = ["time_s"]
        for prefix, unit in (("q", "rad"), ("v", "rad_s"), ("tau", "Nm")):
            cols += [f"{prefix}_{joint}_{unit}" for joint in self.joints]
        return cols + ["hand_x_m", "hand_y_m", "hand_z_m"]

    def trajectory_rows(self) -> np.ndarray:
        return np.column_stack([self.time_s, self.q_rad, self.v_rad_s, self.tau_Nm,
                                self.hand_path_m])


def _round(values, digits=12):
    """JSON-friendly lists; rounding keeps files small and stable across runs."""
    return np.round(np.asarray(values, dtype=float), digits).tolist()


# --- the reported quantities --------------------------------------------------------

def efforts(tau: np.ndarray, dt: float, joints) -> dict:
    """Absolute torque effort per joint: sum over all knots of |tau| dt (N m s)."""
    return {joint: float(np.sum(np.abs(tau[:, j])) * dt) for j, joint in enumerate(joints)}


def peak_torques(tau: np.ndarray, joints) -> dict:
    return {joint: float(np.max(np.abs(tau[:, j]))) for j, joint in enumerate(joints)}


def grip_width(hand_y_m: float, biacromial_m: float) -> tuple[float, float]:
    """(cm, % of biacromial) of the grip whose modelled hand (the -y arm) is at lateral
    position `hand_y_m`: biacromial + 2 x the offset outside the shoulder, which is
    negative for a close grip (hands inside the shoulders, y > 0)."""
    width = biacromial_m - 2.0 * hand_y_m
    return 100.0 * width, 100.0 * width / biacromial_m


def _offsets_from_line(hand_path: np.ndarray) -> np.ndarray:
    """Horizontal (x, y) offset of each hand point from the straight start-end line,
    compared at equal height, so a path that first drifts towards the head and then
    rises (a J-curve) shows its drift."""
    start, end = hand_path[0], hand_path[-1]
    rise = end[2] - start[2]
    if abs(rise) < 1e-9:
        s = np.linspace(0.0, 1.0, len(hand_path))
    else:
        s = np.clip((hand_path[:, 2] - start[2]) / rise, 0.0, 1.0)
    line = start + s[:, None] * (end - start)
    return (hand_path - line)[:, :2]


def resample(series, knots: int) -> np.ndarray:
    """A (knots', n) series on evenly spaced knots, linearly interpolated onto `knots`
    evenly spaced knots over the same time span (unchanged when knots' == knots)."""
    series = np.asarray(series, float)
    if len(series) == knots:
        return series
    old, new = np.linspace(0.0, 1.0, len(series)), np.linspace(0.0, 1.0, knots)
    return np.column_stack([np.interp(new, old, column) for column in series.T])


def path_deviation(hand_path: np.ndarray) -> float:
    """Largest horizontal distance (m) of the path from the straight start-end line."""
    return float(np.max(np.linalg.norm(_offsets_from_line(hand_path), axis=1)))


def path_bows_towards(hand_path: np.ndarray) -> str:
    """'head' if, where it strays most, the path is on the head side (-x) of the line
    (the bar travels towards the shoulders before it rises), else 'feet'."""
    offsets = _offsets_from_line(hand_path)
    worst = np.argmax(np.linalg.norm(offsets, axis=1))
    return "head" if offsets[worst, 0] < 0 else "feet"


def path_shape(deviation_m: float) -> str:
    return "J-curve" if 100.0 * deviation_m > J_CURVE_THRESHOLD_CM else "straight"


def collocation_errors(arm, transcription, x: np.ndarray, u: np.ndarray, dt: float,
                       extra_torque=None) -> np.ndarray:
    """Max |defect| of each interval, re-evaluated with Pinocchio's numeric ABA.
    `extra_torque(q, k, s)` adds the torques of external forces at fraction s of interval
    k (s = 0, 1/2, 1 are the knots and the midpoint)."""
    nq = arm.nq
    errors = []
    for k in range(len(x) - 1):
        # The control carries its place in the interval (0 or 1; the transcription's
        # midpoint control averages it to 1/2), so external forces can be looked up.
        def f(state, control, k=k):
            q, v, tau = state[:nq], state[nq:], control[:-1]
            if extra_torque is not None:
                tau = tau + extra_torque(q, k, control[-1])
            return np.concatenate([v, arm.forward_dynamics(q, v, tau)])

        u0, u1 = np.append(u[k], 0.0), np.append(u[k + 1], 1.0)
        errors.append(np.max(np.abs(transcription.defect(f, x[k], x[k + 1], u0, u1, dt))))
    return np.array(errors)


def resimulation_errors(arm, x: np.ndarray, u: np.ndarray, dt: float,
                        substeps: int = RESIMULATION_SUBSTEPS, extra_torque=None) -> np.ndarray:
    """Restart at each knot, integrate the dynamics (Pinocchio ABA, RK4) to the next under
    the linearly interpolated torque the transcription assumes, and return each interval's
    largest gap. (The whole lift cannot be integrated open loop: the arm is an unstable
    pendulum.) `extra_torque(q, k, s)` adds joint torques of external forces (the hands'
    wrenches of two-arm models) at fraction s of interval k."""
    nq = arm.nq

    def rate(state, k, s):
        tau = u[k] + (u[k + 1] - u[k]) * s
        if extra_torque is not None:
            tau = tau + extra_torque(state[:nq], k, s)
        return np.concatenate([state[nq:], arm.forward_dynamics(state[:nq], state[nq:], tau)])

    h = 1.0 / substeps
    gaps = []
    for k in range(len(x) - 1):
        state = x[k].copy()
        for i in range(substeps):
            s = i * h
            k1 = rate(state, k, s)
            k2 = rate(state + 0.5 * h * dt * k1, k, s + 0.5 * h)
            k3 = rate(state + 0.5 * h * dt * k2, k, s + 0.5 * h)
            k4 = rate(state + h * dt * k3, k, s + h)
            state = state + h * dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        gaps.append(np.max(np.abs(state - x[k + 1])))
    return np.array(gaps)


def strength_report(tau: np.ndarray, capacity: np.ndarray, joints, time_s: np.ndarray,
                    bar_height_m: np.ndarray, bound: str) -> dict:
    """Torque as % of each joint's strength, where in the lift each peaks, and the
    sticking region: the knot where the most loaded joint is closest to its strength."""
    pct = 100.0 * np.abs(tau) / capacity
    peak = np.argmax(pct, axis=0)
    worst = int(np.argmax(pct[peak, range(len(joints))]))
    k = int(peak[worst])
    return {"torque_bound": bound,
            "capacity_Nm": dict(zip(joints, map(float, capacity))),
            "peak_pct_capacity": {j: float(pct[peak[i], i]) for i, j in enumerate(joints)},
            "peak_time_s": {j: float(time_s[peak[i]]) for i, j in enumerate(joints)},
            "sticking": {"joint": joints[worst], "time_s": float(time_s[k]),
                         "lift_pct": float(100.0 * time_s[k] / time_s[-1]),
                         "bar_height_cm": float(100.0 * (bar_height_m[k] - bar_height_m[0])),
                         "pct_capacity": float(pct[k, worst]), "knot": k}}


# Elbow flare is defined only while the upper arm is within this angle of the bench
# plane; pointing at the ceiling it has no direction seen from above.
FLARE_MAX_ELEVATION_DEG = 60.0
TUCKED_BELOW_DEG = 45.0
FLARE_DEFINITION = ("angle between the upper arm and the torso's long axis (towards the "
                    "feet) seen from above, in the bench plane: 0 deg = elbow at the side, "
                    "90 deg = straight out sideways; 'tucked' below 45 deg; undefined (null) "
                    "while the upper arm is more than 60 deg out of the bench plane")


def flare_deg(upper_arm: np.ndarray, lateral_sign: float = -1.0) -> np.ndarray:
    """Elbow flare (deg) per row of upper-arm direction vectors in the torso frame, NaN
    where undefined; `lateral_sign` is the side's outward y (-1 for the right arm)."""
    d = np.asarray(upper_arm, float)
    length = np.linalg.norm(d, axis=1)
    flat = np.hypot(d[:, 0], d[:, 1])
    flare = np.degrees(np.arctan2(lateral_sign * d[:, 1], d[:, 0]))
    defined = flat >= np.cos(np.radians(FLARE_MAX_ELEVATION_DEG)) * length
    return np.where(defined, flare, np.nan)


def flare_report(flare: np.ndarray, sticking_knot: int) -> dict:
    defined = flare[~np.isnan(flare)]
    at = flare[sticking_knot]
    return {"definition": FLARE_DEFINITION,
            "flare_deg": [None if np.isnan(f) else round(float(f), 6) for f in flare],
            "start_deg": float(flare[0]),
            "max_deg": float(defined.max()) if defined.size else None,
            "at_sticking_deg": None if np.isnan(at) else float(at),
            "tucked_at_start": bool(flare[0] < TUCKED_BELOW_DEG)}


def flare_sections(flare) -> dict:
    """side -> flare report: '' for a one-arm plan, 'right'/'left' for two arms."""
    if not flare:
        return {}
    return {"": flare} if "flare_deg" in flare else dict(flare)


def describe_violation(name: str, time_s: float, amount: float, unit: str) -> str:
    """'hand on bar at t=0.84 s, 3.1 cm' (lengths shown in cm)."""
    if unit == "m":
        return f"{name} at t={time_s:.2f} s, {100 * amount:.2g} cm"
    return f"{name} at t={time_s:.2f} s, {amount:.2g} {unit}".rstrip()
