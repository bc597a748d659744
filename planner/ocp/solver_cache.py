"""Compiled NLPs kept between runs: the one module of planner/ that touches files.

Building the exact-Hessian NLP of a problem shape takes ~1.5 s per process, and CasADi's
own serialisation does not help (measured: the Model B solver serialises to 128 MB and
loads in 1.2 s). Instead `compile_problem` generates C code for the NLP's functions,
compiles it once with the system's C compiler into the cache folder, and later runs load
the shared library in milliseconds.

`load_or_build` is what a problem calls: the compiled library when there is a sound one,
else the NLP built in-process, and then (by default) a compile of it started in the
background (`compile_in_background`): a forked child at low priority that dies with
plan-lift (planner.platform.lifeline), so the plan never waits for it; a later run loads
what it wrote. Safety, because several plan-lift processes share one cache:
* one lock per key (`fcntl.flock` on plan_nlp_<key>.lock): two processes never compile
  the same NLP at once; the one that does not get the lock simply does not compile;
* a library is written in a temporary folder and renamed into place (`os.replace`), its
  SHA-256 beside it: a half-written, truncated or foreign file is never loaded (a
  truncated shared library can crash the process that maps it), it is ignored and
  compiled again; temporary folders of a compile that was killed are removed by the next
  compile of that key, under its lock;
* no C compiler, or one that fails: the in-process NLP, silently (the plan is the same);
* $PLAN_LIFT_COMPILE=0 (or off, no, false) turns background compiling off; O0 or O1 picks
  its optimisation level; 1 (or on, yes, true) turns it on at the problem's default level.
  A problem may make it opt-in (`load_or_build(..., opt_in=True)`: the muscle NLP, whose
  compile takes a 2 GB cc1 minutes and almost never finishes within a plan): then only
  a $PLAN_LIFT_COMPILE that turns it on or names a level starts it.

The key covers everything that shapes the NLP: the source of the modules that write it,
CasADi's version, the model topology and the problem settings. Folder: $PLAN_LIFT_CACHE,
else ~/.cache/plan-lift.
"""
from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import inspect
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import casadi as ca

from ..platform.lifeline import child_dies_with_parent, die_with_parent, direct_children

CACHE_ENV = "PLAN_LIFT_CACHE"
COMPILE_ENV = "PLAN_LIFT_COMPILE"
COMPILE_OFF = ("0", "off", "no", "false")
COMPILE_ON = ("1", "on", "yes", "true")
NLP_FUNCTIONS = ("nlp_f", "nlp_g", "nlp_grad_f", "nlp_jac_g", "nlp_hess_l", "nlp_grad")
COST_FUNCTION = "cost_terms"
# Measured on the Model B NLP (N = 100): -O0 compiles in ~70 s and evaluates the Hessian
# as fast as CasADi's virtual machine (4.1 ms); -O1 takes ~5.5 min and is 3x faster
# (1.3 ms). The compile happens once per problem shape and machine.
OPTIMIZE_LEVELS = (0, 1)
DEFAULT_OPTIMIZE = 1
# The background compile's level when $PLAN_LIFT_COMPILE does not name one: -O1, the one
# that makes the functions faster; it runs at low priority (BACKGROUND_NICE) beside the plan.
BACKGROUND_OPTIMIZE = 1
BACKGROUND_NICE = 10


class CacheError(RuntimeError):
    pass


def cache_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get(CACHE_ENV) or pathlib.Path.home() / ".cache" / "plan-lift")


def compiler() -> str | None:
    return shutil.which(os.environ.get("CC", "cc")) or shutil.which("gcc")


def problem_key(shape: tuple, builders=()) -> str:
    """Key of one NLP: CasADi's version, the problem shape, and the source of the code that
    writes the NLP: the modules defining `builders` (the terms' expression builders) and
    the collocation problem, transcription and dynamics they are written on. The code
    that only reports a solution is not in it: rewording a warning keeps every NLP."""
    digest = hashlib.sha256()
    digest.update(ca.__version__.encode())
    for name, source in key_sources(builders):
        digest.update(name.encode())
        digest.update(source.encode())
    digest.update(repr(shape).encode())
    return digest.hexdigest()[:24]


def key_sources(builders=()) -> list:
    """(name, source) of the code in the key of an NLP written by `builders`: each
    builder's module, or the builder itself when its module is not importable (a script)."""
    from ..model import dynamics
    from . import problem, term, transcription
    sources = {m.__name__: inspect.getsource(m) for m in (dynamics, problem, term, transcription)}
    for builder in builders:
        module = inspect.getmodule(builder)
        if module is not None and module.__name__ in sys.modules:
            sources[module.__name__] = inspect.getsource(module)
        else:
            sources[f"{builder.__module__}.{builder.__qualname__}"] = inspect.getsource(builder)
    return sorted(sources.items())


def library_path(key: str, optimize: int) -> pathlib.Path:
    return cache_dir() / f"plan_nlp_{key}_O{optimize}.so"


def digest_path(library: pathlib.Path) -> pathlib.Path:
    return library.with_name(library.name + ".sha256")


def lock_path(key: str) -> pathlib.Path:
    return cache_dir() / f"plan_nlp_{key}.lock"


def _temporary_prefix(key: str) -> str:
    return f"plan_nlp_{key}_tmp"


def _sha256(path: pathlib.Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def is_sound(library: pathlib.Path) -> bool:
    """Whether `library` is whole and ours: its SHA-256 matches the one written beside it
    when it was compiled. Checked before it is mapped into the process."""
    try:
        return digest_path(library).read_text().strip() == _sha256(library)
    except OSError:
        return False


def compiled_library(key: str) -> pathlib.Path | None:
    """The most optimised sound library compiled for this key, if any."""
    for level in sorted(OPTIMIZE_LEVELS, reverse=True):
        path = library_path(key, level)
        if path.exists() and is_sound(path):
            return path
    return None


def load(key: str, options: dict):
    """(solver, cost function) from the compiled library, or None if there is no sound one
    (then a compile replaces a damaged file)."""
    path = compiled_library(key)
    if path is None:
        return None
    try:
        return (ca.nlpsol("plan", "ipopt", str(path), options),
                ca.external(COST_FUNCTION, str(path)))
    except RuntimeError:
        return None            # whole but not loadable (e.g. another CasADi's): build instead


def load_or_build(key: str, ocp, default_level: int = BACKGROUND_OPTIMIZE,
                  opt_in: bool = False):
    """Give `ocp` (an OptimalControlProblem) its NLP: the compiled one of `key` when the
    cache holds a sound library, else built in-process, and then compiled in the
    background for later runs (unless $PLAN_LIFT_COMPILE turns it off; with `opt_in`,
    only when $PLAN_LIFT_COMPILE turns it on) at `default_level` unless
    $PLAN_LIFT_COMPILE names one. Returns the background compile's process, if one was
    started."""
    start = time.perf_counter()
    loaded = load(key, ocp.ipopt_options)
    if loaded:
        ocp.use_compiled(*loaded, load_s=time.perf_counter() - start)
        return None
    ocp.build()
    level = background_level(default_level, opt_in)
    if level is None:
        return None
    return compile_in_background(key, *ocp.built_functions(), optimize=level)


def background_level(default: int = BACKGROUND_OPTIMIZE, opt_in: bool = False) -> int | None:
    """The background compile's optimisation level ($PLAN_LIFT_COMPILE's O0 or O1, else
    `default`), or None when it is turned off (or, with `opt_in`, not turned on)."""
    value = os.environ.get(COMPILE_ENV, "").strip().lower()
    if value in COMPILE_OFF:
        return None
    if value in ("o0", "o1"):
        return int(value[1])
    if opt_in and value not in COMPILE_ON:
        return None
    return default


def compile_in_background(key: str, solver, cost_function, optimize: int | None = None):
    """Start compiling this NLP in a child process and return it (a multiprocessing
    Process; join it to wait), or None when there is nothing to do: compiling is turned
    off, there is no C compiler, or the cache already holds a sound library. The child is
    forked (it has the built functions without pickling them), lowers its priority, dies
    with this process, and gives up quietly when another process holds the key's lock or
    anything fails: this process keeps its in-process NLP either way. `optimize` None:
    background_level() (None too when $PLAN_LIFT_COMPILE turns compiling off)."""
    level = background_level() if optimize is None else optimize
    if level is None or compiler() is None or library_path(key, level).exists() and \
            is_sound(library_path(key, level)):
        return None
    child = direct_children().Process(target=_compile_child, daemon=True,
                                      args=(key, solver, cost_function, level, os.getpid()),
                                      name=f"plan-lift compile {key}")
    try:
        child.start()
    except AssertionError:         # in a daemonic worker (Dask's), which may not fork one
        return None
    return child


def _compile_child(key, solver, cost_function, optimize, parent_pid) -> None:
    die_with_parent(parent_pid)
    # SIGTERM, not die_with_parent's SIGKILL, when plan-lift dies: its handler unwinds
    # compile_problem, whose clean-up ends the compiler's whole process group (a killed
    # `cc` driver leaves its cc1 compiling for minutes, re-parented to init: seen on
    # this machine, 4 orphaned cc1 of ended plan runs, issue 15).
    signal.signal(signal.SIGTERM, _exit_on_term)
    child_dies_with_parent()
    os.nice(BACKGROUND_NICE)       # the plan in the foreground comes first
    try:
        compile_problem(key, solver, cost_function, optimize, wait=False)
    except (CacheError, OSError, RuntimeError):
        pass                       # no library: later runs build in-process, as this one did


def _exit_on_term(signum, frame):
    raise SystemExit(1)


def _run_compiler(argv: list, cwd: str) -> tuple:
    """(exit code, stderr) of the C compiler, run in a process group of its own that is
    killed whole if this process is interrupted or ended (SIGTERM, Ctrl-C): the `cc`
    driver passes no signal on to the cc1 it runs. The driver also gets SIGTERM when
    this thread dies (a compile of minutes must not outlive a killed plan-lift)."""
    child = subprocess.Popen(argv, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, start_new_session=True,
                             preexec_fn=child_dies_with_parent)
    try:
        _, stderr = child.communicate()
    except BaseException:
        # Not yet reaped, so the group's id is still the driver's pid.
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(child.pid, signal.SIGKILL)
        child.wait()
        raise
    return child.returncode, stderr


@contextlib.contextmanager
def key_lock(key: str, wait: bool):
    """Hold the key's compile lock: yields True when held, False when another process
    holds it and `wait` is False. The kernel drops a flock when its holder dies, so a
    killed compile never leaves the key locked."""
    path = lock_path(key)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | (0 if wait else fcntl.LOCK_NB))
        except OSError as error:
            if error.errno not in (errno.EAGAIN, errno.EACCES, errno.EWOULDBLOCK):
                raise
            yield False
            return
        try:
            yield True
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def is_compiling(key: str) -> bool:
    """Whether some process holds the key's compile lock now."""
    with key_lock(key, wait=False) as held:
        return not held


def compile_problem(key: str, solver, cost_function,
                    optimize: int = DEFAULT_OPTIMIZE, wait: bool = True) -> pathlib.Path | None:
    """Generate and compile the NLP's functions under the key's lock; the library and its
    digest appear atomically. With `wait` False, returns None at once when another
    process is compiling this key; with `wait`, waits for it (and then finds its library).
    """
    cc = compiler()
    if cc is None:
        raise CacheError("no C compiler found (set CC or install gcc); plan-lift keeps "
                         "building the NLP in each run instead")
    target = library_path(key, optimize)
    with key_lock(key, wait) as held:
        if not held:
            return None
        if target.exists() and is_sound(target):
            return target                      # compiled by another process meanwhile
        _remove_leftovers(key)
        with tempfile.TemporaryDirectory(dir=target.parent, prefix=_temporary_prefix(key)) as work:
            generator = ca.CodeGenerator("plan_nlp.c")
            generator.add(solver.oracle())      # 'nlp': nlpsol loads the rest by its name
            for name in NLP_FUNCTIONS:
                generator.add(solver.get_function(name))
            generator.add(cost_function)
            generator.generate(work + os.sep)
            built = pathlib.Path(work) / target.name
            code, stderr = _run_compiler([cc, f"-O{optimize}", "-shared", "-fPIC",
                                          "plan_nlp.c", "-o", built.name], work)
            if code != 0:
                raise CacheError(f"the C compiler failed: {stderr.strip()[:500]}")
            # The digest first: a library without its digest is never loaded, and one
            # with a stale digest (an older compile's) fails the check until replaced.
            digest = pathlib.Path(work) / digest_path(target).name
            digest.write_text(_sha256(built) + "\n")
            os.replace(digest, digest_path(target))
            os.replace(built, target)
    return target


def _remove_leftovers(key: str) -> None:
    """Temporary folders of this key's killed compiles (called under the key's lock, so
    none of them is in use) and a damaged library, so that only whole files remain."""
    for stale in cache_dir().glob(_temporary_prefix(key) + "*"):
        shutil.rmtree(stale, ignore_errors=True)
    for level in OPTIMIZE_LEVELS:
        path = library_path(key, level)
        if path.exists() and not is_sound(path):
            path.unlink(missing_ok=True)
            digest_path(path).unlink(missing_ok=True)


def clear() -> int:
    """Remove every compiled NLP (and its digest) and what killed compiles left behind;
    returns how many NLPs. Lock files stay, and so does the work of a running compile."""
    folder = cache_dir()
    removed = 0
    for path in folder.glob("plan_nlp_*.so") if folder.exists() else ():
        path.unlink()
        digest_path(path).unlink(missing_ok=True)
        removed += 1
    for lock in folder.glob("plan_nlp_*.lock") if folder.exists() else ():
        key = lock.name[len("plan_nlp_"):-len(".lock")]
        with key_lock(key, wait=False) as held:
            if held:
                _remove_leftovers(key)
    return removed
