"""What the closed-chain re-simulation of a two-arm plan costs (planner.report.closed_chain)
against the re-simulation it replaced (the hands' forces replayed in time), in the same
run: both checks on the same trajectory, median of REPEATS each, and their ratio.

The trajectory is the two-arm guess of loaded.yaml on Model C2 at a 140 % grip (100
intervals, the static hold's torques and forces): the checks' cost depends on the mesh
and the model, not on the plan.

    python benchmarks/bench_closed_chain.py [INTERVALS]
"""
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from cli.files import read_subject                            # noqa: E402
from planner.inputs.settings import PlanSettings              # noqa: E402
from planner.model.arm import ArmModel                        # noqa: E402
from planner.problems import two_arm                          # noqa: E402
from planner.report import checks                             # noqa: E402
from planner.report.closed_chain import ClosedChain           # noqa: E402

REPEATS = 3


def main(intervals: int) -> None:
    settings = PlanSettings(model="C2", grip=140.0, intervals=intervals)
    subject = read_subject(str(REPO / "examples" / "loaded.yaml"))
    arm = ArmModel.build(subject, settings.model, settings.inertia, settings.exercise)
    x, u, w = two_arm._guess(arm, settings)
    dt = settings.duration / intervals
    replay = lambda q, k, s: two_arm._contact_tau(arm, q, w[k] + (w[k + 1] - w[k]) * s)
    chain = ClosedChain(arm, subject.bar_load_kg)
    medians = {}
    for name, options in (("replayed forces (old)", {"extra_torque": replay}),
                          ("closed chain (new)", {"forward_dynamics": chain.accelerations})):
        times = []
        for _ in range(REPEATS):
            started = time.perf_counter()
            checks.resimulation_errors(arm, x, u, dt, **options)
            times.append(time.perf_counter() - started)
        medians[name] = statistics.median(times)
        print(f"{name}: median {medians[name]:.3f} s over {REPEATS} ({intervals} intervals)")
    old, new = medians.values()
    print(f"ratio new / old: {new / old:.2f}")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100)
