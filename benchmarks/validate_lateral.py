"""`plan-lift validate --only lateral_bar_force --actuation torque`, with its three two-arm
(C2) max-loads solved in separate processes (they are independent; validate solves them one
after the other, 10-40 min each on the shared 2-core machine). Each `solve` is the call
validate makes (planner.solve.max_load.max_load on validate's own settings, refinement
on) and keeps its result; `table` runs validate() on the kept results and prints its table
as `plan-lift validate` does (or `--json`).

    python benchmarks/validate_lateral.py solve GRIP_PCT OUT.pkl
    python benchmarks/validate_lateral.py table OUT100.pkl OUT140.pkl OUT170.pkl [--json]
"""
import json
import pickle
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from cli.files import read_subject                                  # noqa: E402
from cli.validate import table                                      # noqa: E402
from planner.solve.max_load import max_load                         # noqa: E402
from planner.validate.conditions import ValidationSetup             # noqa: E402
from planner.validate.quantities import FLAT, LateralBarForce      # noqa: E402
from planner.validate.run import validate                           # noqa: E402

SUBJECT = REPO / "examples" / "loaded.yaml"        # validate's default subject


def _setup() -> ValidationSetup:
    return ValidationSetup(read_subject(SUBJECT), actuation="torque")


def solve(grip: float, out: str) -> None:
    settings = _setup().settings(FLAT, grip, LateralBarForce.MODEL)
    started = time.perf_counter()
    found = max_load(_setup().subject, settings, grip=grip)
    wall = time.perf_counter() - started
    p = found.plan
    print(f"C2 max-load at {grip:g} %: {found.max_load_kg:.3f} kg, {p.status}, "
          f"{p.solver.get('status')}, {p.solver.get('iterations')} iterations, "
          f"{len(p.time_s) - 1} intervals, re-simulation {p.max_resimulation_error:.3e}, "
          f"wall {wall:.1f} s; refinement {p.solver.get('refinement')}; warnings {p.warnings}")
    with open(out, "wb") as f:
        pickle.dump({"grip": grip, "result": found, "wall_s": wall}, f)


def show(paths: list, as_json: bool) -> None:
    kept = {}
    for path in paths:
        with open(path, "rb") as f:
            saved = pickle.load(f)
        kept[saved["grip"]] = saved

    def find_max_load(subject, settings, grip=None):
        return kept[grip]["result"]

    result = validate(_setup(), solve=None, find_max_load=find_max_load,
                      only=("lateral_bar_force",))
    for timing in result["plans"]:
        grip = next(g for g in kept if f"at {g:g} % grip" in timing["what"])
        timing["wall_s"] = kept[grip]["wall_s"]     # the solve's own, in its process
    print(json.dumps(result, indent=1, default=str) if as_json else table(result))


if __name__ == "__main__":
    if sys.argv[1] == "solve":
        solve(float(sys.argv[2]), sys.argv[3])
    else:
        show([a for a in sys.argv[2:] if not a.startswith("--")], "--json" in sys.argv)
