"""Compiled code by default, safely (issue 15): a first use builds the NLP in-process and
compiles it in the background; later runs load it. One compile per key at a time, whole
files only, no compiler or compiling turned off: the in-process NLP, the same plan."""
import multiprocessing
import os
import signal
import subprocess
import sys
import time

import pytest

from planner.inputs.settings import PlanSettings
from planner.inputs.subject import study_subject
from planner.model.arm import ArmModel
from planner.ocp import solver_cache
from planner.ocp.problem import OptimalControlProblem
from planner.problems import bench_terms
from planner.problems.one_arm import bench_problem
from planner.solve.multistart import plan

# 4 intervals: compiles in ~4 s at -O0 (40 take ~40 s); too coarse for the re-simulation
# check, so these plans are "failed", but IPOPT converges and the objective is exact.
SMALL = PlanSettings(model="A", intervals=4, inertia="study", refine=False)
needs_cc = pytest.mark.skipif(solver_cache.compiler() is None, reason="no C compiler")


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv(solver_cache.CACHE_ENV, str(tmp_path / "cache"))
    monkeypatch.setenv(solver_cache.COMPILE_ENV, "O0")     # fast to compile
    bench_problem.cache_clear()
    yield tmp_path / "cache"
    for child in multiprocessing.active_children():
        child.terminate()
        child.join()
    bench_problem.cache_clear()


def small_problem():
    topology = ArmModel.build(study_subject(), "A", inertia="study").dynamics.topology
    return bench_problem(topology, True, SMALL.intervals, "hermite-simpson")


def wait_for_compiles(timeout_s=600):
    for child in multiprocessing.active_children():
        if child.name.startswith("plan-lift compile"):
            child.join(timeout_s)
            assert child.exitcode == 0


@needs_cc
def test_first_use_compiles_in_the_background_and_a_new_process_loads_it(cache):
    built = plan(study_subject(), SMALL)
    assert built.solver["nlp_compiled"] is False          # the plan did not wait
    wait_for_compiles()
    key = small_problem().key
    library = solver_cache.library_path(key, 0)
    assert library.exists() and solver_cache.is_sound(library)
    assert not list(cache.glob("*_tmp*")) and not solver_cache.is_compiling(key)
    bench_problem.cache_clear()                          # as a new process would
    loaded = plan(study_subject(), SMALL)
    assert loaded.solver["nlp_compiled"] is True
    assert loaded.objective == pytest.approx(built.objective, rel=1e-12)
    assert loaded.effort_Nms == pytest.approx(built.effort_Nms, rel=1e-9)


@needs_cc
def test_one_compile_per_key_at_a_time(cache):
    problem = small_problem()
    with solver_cache.key_lock(problem.key, wait=False) as held:     # "another process"
        assert held and solver_cache.is_compiling(problem.key)
        child = solver_cache.compile_in_background(problem.key,
                                                   *problem.ocp.built_functions())
        child.join(60)
        assert child.exitcode == 0          # it saw the lock and left without compiling
        assert solver_cache.compiled_library(problem.key) is None
        assert solver_cache.compile_problem(problem.key, *problem.ocp.built_functions(),
                                            optimize=0, wait=False) is None
    assert solver_cache.compile_problem(problem.key, *problem.ocp.built_functions(),
                                        optimize=0, wait=False).exists()


@needs_cc
@pytest.mark.parametrize("damage", [pytest.param("garbage", marks=pytest.mark.slow), "truncated",
                                    pytest.param("no digest", marks=pytest.mark.slow),
                                    "killed compile"])
def test_a_damaged_or_partial_library_is_ignored_and_compiled_again(cache, damage):
    problem = small_problem()
    functions = problem.ocp.built_functions()
    library = solver_cache.compile_problem(problem.key, *functions, optimize=0)
    whole = library.read_bytes()
    if damage == "garbage":
        library.write_bytes(b"not a shared library")
    elif damage == "truncated":
        library.write_bytes(whole[:len(whole) // 2])      # a half-copied file
    elif damage == "no digest":
        solver_cache.digest_path(library).unlink()
    else:                                                 # SIGKILL mid-compile
        library.unlink()
        (cache / f"plan_nlp_{problem.key}_tmpabc").mkdir()
        (cache / f"plan_nlp_{problem.key}_tmpabc" / library.name).write_bytes(whole[:100])
    assert solver_cache.load(problem.key, problem.ocp.ipopt_options) is None
    bench_problem.cache_clear()
    result = plan(study_subject(), SMALL)                 # never maps the damaged file
    assert result.solver["success"] and result.solver["nlp_compiled"] is False
    wait_for_compiles()
    assert solver_cache.is_sound(library) and not list(cache.glob("*_tmp*"))
    bench_problem.cache_clear()
    assert plan(study_subject(), SMALL).solver["nlp_compiled"] is True


def test_no_c_compiler_means_the_in_process_nlp(cache, monkeypatch, tmp_path):
    monkeypatch.setenv("CC", "/nonexistent")
    monkeypatch.setenv("PATH", str(tmp_path))             # no gcc, no cc
    assert solver_cache.compiler() is None
    result = plan(study_subject(), SMALL)
    assert result.solver["success"] and result.solver["nlp_compiled"] is False
    assert not [c for c in multiprocessing.active_children()
                if c.name.startswith("plan-lift compile")]
    assert not list(cache.glob("plan_nlp_*.so"))


@pytest.mark.parametrize("value", ["0", "off"])
def test_compiling_can_be_turned_off(cache, monkeypatch, value):
    monkeypatch.setenv(solver_cache.COMPILE_ENV, value)
    problem = small_problem()
    assert solver_cache.compile_in_background(problem.key,
                                              *problem.ocp.built_functions()) is None


@pytest.mark.parametrize("value, plain, opt_in", [
    (None, 1, None), ("", 1, None), ("0", None, None), ("off", None, None),
    ("1", 1, 1), ("on", 1, 1), ("O0", 0, 0), ("o1", 1, 1), ("unknown", 1, None)])
def test_an_opt_in_compile_starts_only_when_turned_on(monkeypatch, value, plain, opt_in):
    """The muscle NLP's compile is opt-in (2 GB cc1, minutes): unset, it does not start."""
    if value is None:
        monkeypatch.delenv(solver_cache.COMPILE_ENV, raising=False)
    else:
        monkeypatch.setenv(solver_cache.COMPILE_ENV, value)
    assert solver_cache.background_level(1) == plain
    assert solver_cache.background_level(1, opt_in=True) == opt_in


def test_an_opt_in_problem_builds_in_process_without_compiling(cache, monkeypatch):
    monkeypatch.delenv(solver_cache.COMPILE_ENV)
    dynamics = ArmModel.build(study_subject(), "A", inertia="study").dynamics
    ocp = OptimalControlProblem(dynamics, SMALL.intervals, "hermite-simpson")
    for term in bench_terms.one_arm_terms(ocp, True):
        ocp.add_term(term)
    assert solver_cache.load_or_build("optin", ocp, 0, opt_in=True) is None
    assert ocp.built_functions()[0] is not None and not ocp.compiled
    assert not [c for c in multiprocessing.active_children()
                if c.name.startswith("plan-lift compile")]


@needs_cc
def test_the_background_compile_dies_with_plan_lift(cache, tmp_path):
    """A plan-lift killed with SIGKILL takes its compile with it."""
    parent = _first_use(tmp_path)
    pids = [int(p) for p in parent.stdout.readline().split()]
    assert len(pids) == 1
    parent.send_signal(signal.SIGKILL)
    parent.wait()
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and _alive(pids[0]):
        time.sleep(0.2)
    assert not _alive(pids[0])


def _first_use(tmp_path) -> subprocess.Popen:
    """A process that builds a 40-interval Model A NLP (compiling it in the background at
    -O1, slow enough to be caught), prints its compile children's pids and waits."""
    script = tmp_path / "first_use.py"
    script.write_text(
        "import time\n"
        "from planner.problems.one_arm import bench_problem\n"
        "from planner.model.arm import ArmModel\n"
        "from planner.inputs.subject import study_subject\n"
        "import multiprocessing\n"
        "top = ArmModel.build(study_subject(), 'A', inertia='study').dynamics.topology\n"
        "bench_problem(top, True, 40, 'hermite-simpson')\n"
        "print(*[c.pid for c in multiprocessing.active_children()], flush=True)\n"
        "time.sleep(900)\n")
    env = {**os.environ, solver_cache.COMPILE_ENV: "O1"}
    return subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE,
                            text=True, env=env)


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as stat:
            return stat.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def _processes_in(folder) -> list:
    """Pids of live processes whose working directory is inside `folder` (the compiler
    runs in the compile's temporary folder in the cache)."""
    found, folder = [], str(folder)
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            cwd = os.readlink(f"/proc/{entry}/cwd")
        except OSError:
            continue
        if cwd.startswith(folder) and _alive(int(entry)):
            found.append(int(entry))
    return found


@needs_cc
@pytest.mark.slow
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_a_killed_plan_lift_leaves_no_compiler_running(cache, tmp_path):
    """Killed while the C compiler runs, plan-lift takes the compiler's cc1 with it too:
    the `cc` driver alone dies of its parent-death signal and its cc1 compiled on for
    minutes, re-parented to init (issue 15)."""
    parent = _first_use(tmp_path)
    try:
        assert parent.stdout.readline()          # built; its compile has started
        deadline = time.monotonic() + 600          # C generation first, then cc, cc1
        while time.monotonic() < deadline and len(_processes_in(cache)) < 2:
            time.sleep(0.2)
        assert len(_processes_in(cache)) >= 2, "the compiler never started"
    finally:
        parent.send_signal(signal.SIGKILL)
        parent.wait()
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and _processes_in(cache):
        time.sleep(0.2)
    assert not _processes_in(cache)
