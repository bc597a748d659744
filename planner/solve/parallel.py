"""Independent solves on the machine's cores: forked workers that already hold the built NLP.

A worker forked after this process built a problem's NLP inherits it (the problem caches
of planner.problems), so it starts solving at once instead of building for ~1.6 s; each
solve's answer depends only on its own initial guess, so the plans are the same, bit for
bit, whatever the number of workers (tests/test_parallel.py). The calls are handed over
by index into a list the fork copies, so closures need no pickling; only the answers
(Plans) come back pickled. Workers die with this process (planner.platform.lifeline).

How many: $PLAN_LIFT_WORKERS, else this process plus one per core the machine leaves idle
(cores minus the 1-minute load average, which counts this process): parallel only where
it is free. Measured on the default problem's 3 starts (2 cores): a fork pool's round
trip costs ~0.1 s, and with the machine busy (load 7) two workers took 4.1 s against
3.4 s sequentially, because the "free" core was not free; on an idle core the second
worker takes a third of the starts. 1 inside a worker of any planner pool (a sweep's
subjects already fill the cores, and a worker does not fork again).
"""
from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor

from ..platform.lifeline import die_with_parent, direct_children

WORKERS_ENV = "PLAN_LIFT_WORKERS"
_in_worker = False
_calls: list = []
# The background workers forked here and not yet waited for (start_in_background).
_ahead: list = []


def worker_count() -> int:
    """Processes a group of independent solves may use (this one included)."""
    if _in_worker:
        return 1
    value = os.environ.get(WORKERS_ENV, "").strip()
    if value:
        try:
            return max(1, int(value))
        except ValueError:
            return 1
    cores = os.cpu_count() or 1
    # A background worker still running takes a core the load average may not show yet:
    # forked a moment ago (a plan's figures, drawn while its grip curve solves) it adds
    # almost nothing to the 1-minute average, so the curve took that core too (3 processes
    # on 2 cores).
    idle = int(cores - os.getloadavg()[0]) - sum(ahead.running() for ahead in _ahead)
    return max(1, min(cores, 1 + idle))


def mark_worker(parent_pid: int) -> None:
    """Initializer of a planner pool's worker: die with the parent, fork no pool of its own."""
    global _in_worker
    _in_worker = True
    die_with_parent(parent_pid)


def run_all(calls: list, workers: int | None = None) -> list:
    """The results of `calls` (callables without arguments), in their order, on up to
    `workers` processes: this one and forked workers, the calls dealt round-robin (call i
    to process i mod workers; this process takes the first). An exception of a call is
    raised here, as it would be sequentially. Fork only after the shared work (the NLP's
    build) is done."""
    workers = min(worker_count() if workers is None else workers, len(calls))
    if workers <= 1:
        return [call() for call in calls]
    global _calls
    _calls = list(calls)
    try:
        with ProcessPoolExecutor(max_workers=workers - 1, mp_context=direct_children(),
                                 initializer=mark_worker, initargs=(os.getpid(),)) as pool:
            shares = {k: pool.submit(_run_share, k, workers) for k in range(1, workers)}
            results = dict(zip(range(0, len(calls), workers), _own_share(workers)))
            for k, future in shares.items():
                results.update(zip(range(k, len(calls), workers), future.result()))
        return [results[i] for i in range(len(calls))]
    finally:
        _calls = []


def _own_share(workers: int) -> list:
    """This process's share; meanwhile it forks no pool of its own (the cores are taken)."""
    global _in_worker
    was, _in_worker = _in_worker, True
    try:
        return _run_share(0, workers)
    finally:
        _in_worker = was


def _run_share(k: int, workers: int) -> list:
    return [_calls[i]() for i in range(k, len(_calls), workers)]


_background: list = []


def start_in_background(calls: list):
    """A Background running [call() for call in calls] in one forked worker while this
    process goes on with other work (a plan's figures while its grip curve solves), or
    None when no core is idle (worker_count() is 1), there is nothing to run, or workers
    are not forked here: then the caller runs the calls itself, later. The calls are
    handed over as run_all's are (the fork copies them); fork only after the shared work
    is done."""
    context = direct_children()
    if not calls or worker_count() <= 1 or context.get_start_method() != "fork":
        return None
    return Background(context, calls)


class Background:
    """One forked worker computing a list of calls; result() waits for its answers. The
    worker is daemonic: if this process ends first (an error while the curves solved), it
    is ended with it, not waited for."""

    def __init__(self, context, calls: list):
        global _background
        self._receive, send = context.Pipe(duplex=False)
        _background = list(calls)
        try:
            self._process = context.Process(target=_run_background, daemon=True,
                                            args=(send, os.getpid()), name="plan-lift ahead")
            self._process.start()                 # the fork copies the calls
        finally:
            _background = []
        send.close()
        self._answer = None
        _ahead.append(self)

    def running(self) -> bool:
        return self._process.is_alive()

    def result(self) -> list:
        """The calls' results, in order; a call's exception is raised here."""
        if self._answer is None:
            try:
                self._answer = self._receive.recv()
            except EOFError:
                self._answer = (False, RuntimeError(
                    f"a background worker died (exit code {self._process.exitcode})"))
            self._process.join()
            _ahead.remove(self)
        ok, value = self._answer
        if not ok:
            raise value
        return value


def _run_background(send, parent_pid: int) -> None:
    mark_worker(parent_pid)
    try:
        answer = (True, [call() for call in _background])
    except Exception as error:      # raised in the parent, as it would be sequentially
        answer = (False, error)
    try:
        send.send(answer)
    except Exception as error:      # an answer that does not pickle
        send.send((False, RuntimeError(f"a background worker's answer: {error!r}")))
