"""Ctrl-C and SIGTERM: a run stops between blocks with its log whole; a sweep lets its jobs do so.

Raising KeyboardInterrupt inside a log write would lose the half-written block, so during a run a
signal only *requests* a stop, which the engine honours where every computed record is logged.
In a multirun, jobs in worker processes get the same Ctrl-C from the terminal; the parent holds its
first one for a grace period, and an interrupted job waits (as long) for its running siblings to
write their summaries before it stops the sweep, because the launcher then tears the workers down.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

Handler = Callable[[int, object], None]
#: the first SIGINT or SIGTERM this process got (a multirun parent exits with 128 + it), or None
received: list[int] = []


def note_signal(signum: int) -> bool:
    """Remember ``signum`` if it is this process's first stop signal; whether it is news: the first one, or
    another of the first one's kind (a stop request may reach a process twice, once of each kind: a terminal's
    Ctrl-C and the SIGTERM a multirun parent sends its runs, :func:`stop_runs`)."""
    if not received:
        received.append(signum)
    return signum == received[0]


def begin() -> None:
    """A new run: the stop signals this process got before are not its own (in process, run after run)."""
    received.clear()


def interrupt(signum: int, frame: object) -> None:
    """SIGTERM (or SIGINT) as Ctrl-C: raise KeyboardInterrupt where the program is."""
    if note_signal(signum):
        raise KeyboardInterrupt


class StopRequest:
    """A handler that asks a running engine to stop at its next block boundary; a second signal of the first
    one's kind stops at once (one of the other kind is the same request again, :func:`note_signal`)."""

    def __init__(self) -> None:
        self.requested: int | None = None

    def __call__(self, signum: int, frame: object) -> None:
        if not note_signal(signum):
            return
        if self.requested is not None:
            raise KeyboardInterrupt
        self.requested = signum

    def check(self) -> None:
        """Raise KeyboardInterrupt if a stop was requested (called between blocks)."""
        if self.requested is not None:
            raise KeyboardInterrupt


class SweepInterrupt:
    """A multirun parent's SIGINT handler: the first one waits ``grace`` s for the jobs, a second one stops at once."""

    def __init__(self, grace: float) -> None:
        self.grace = grace
        self.timer: threading.Timer | None = None

    @property
    def announced(self) -> bool:
        """Whether a signal came and its line was printed."""
        return self.timer is not None

    def __call__(self, signum: int, frame: object) -> None:
        if not note_signal(signum):
            return
        if self.timer is not None:
            raise KeyboardInterrupt
        stop_runs(os.getpid())
        print(
            f"vafts-sim: stopping the sweep; running jobs close their logs (at the latest in {self.grace:g} s, "
            "Ctrl-C again to stop at once)",
            file=sys.stderr,
            flush=True,
        )
        main = threading.main_thread().ident
        assert main is not None
        # a real SIGINT to the main thread, so that a blocking wait there ends too
        self.timer = threading.Timer(self.grace, signal.pthread_kill, (main, signal.SIGINT))
        self.timer.daemon = True
        self.timer.start()

    def cancel(self) -> None:
        if self.timer is not None:
            self.timer.cancel()


def descendants(pid: int) -> list[int]:
    """Every process below ``pid`` (Linux ``/proc``), parents before their children."""
    children: dict[int, list[int]] = {}
    for entry in os.scandir("/proc"):
        if entry.name.isdigit():
            with contextlib.suppress(OSError, ValueError, IndexError):
                stat = Path(entry.path, "stat").read_text()
                ppid = int(stat.rsplit(")", 1)[1].split()[1])
                children.setdefault(ppid, []).append(int(entry.name))
    out, todo = [], list(children.get(pid, []))
    while todo:
        p = todo.pop(0)
        out.append(p)
        todo += children.get(p, [])
    return out


def stop_runs(pid: int) -> None:
    """SIGTERM to every supervised run below ``pid`` (a process leading its own group: vafts_cosim.supervise),
    which ends it as ``interrupted`` at its next block, wherever a launcher put its job. Only the innermost group
    leaders get it: a launcher's worker that leads a group of its own (Ray's) would pass it on to its run, which
    would then take the second SIGTERM as a stop at once; one without a run below (an experiment's) takes it."""
    leaders = [p for p in descendants(pid) if _leads_group(p)]
    for p in leaders:
        if not any(_leads_group(q) for q in descendants(p)):
            with contextlib.suppress(OSError):
                os.kill(p, signal.SIGTERM)


def _leads_group(pid: int) -> bool:
    """Whether process ``pid`` leads its process group (False once it is gone)."""
    try:
        return os.getpgid(pid) == pid
    except OSError:
        return False


_DEFAULTS: dict[signal.Signals, object] = {signal.SIGINT: signal.default_int_handler, signal.SIGTERM: signal.SIG_DFL}


def _ours(sig: signal.Signals, handler: object) -> bool:
    """Whether ``handler`` is the default or one of this module's (else a launcher or caller owns ``sig``)."""
    return handler is _DEFAULTS[sig] or handler is interrupt or isinstance(handler, StopRequest | SweepInterrupt)


@contextlib.contextmanager
def handling(handler: Handler, signals: tuple[signal.Signals, ...] = (signal.SIGINT, signal.SIGTERM)) -> Iterator[None]:
    """``signals`` go to ``handler`` in this block, where nobody else (a launcher, a caller) handles them."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    taken = {sig: old for sig in signals if _ours(sig, old := signal.getsignal(sig))}
    for sig in taken:
        signal.signal(sig, handler)
    try:
        yield
    finally:
        for sig, old in taken.items():
            signal.signal(sig, old)  # type: ignore[arg-type]


@contextlib.contextmanager
def signals_kept() -> Iterator[None]:
    """The process's SIGINT and SIGTERM handlers as they were before the block: ray.init installs a SIGTERM handler
    that exits at once, which would take a stop request (an interrupted run closes its log) from the app."""
    saved = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, handler in saved.items():
            signal.signal(sig, handler)  # type: ignore[arg-type]


_HELD = {signal.SIGINT, signal.SIGTERM}


@contextlib.contextmanager
def native_thread(target: Callable[[], None], name: str, stop: Callable[[], None]) -> Iterator[threading.Thread]:
    """A thread of compiled code (a paced run, a servo loop) that never outlives this block.

    It starts with SIGINT and SIGTERM held back in the calling thread, so a signal cannot raise between
    its start and the block (it would leave the thread stepping components that the caller then frees),
    and it inherits that mask, so the signals go to the main thread. However the block ends, a second
    signal included, the thread is told to ``stop`` and joined.
    """
    thread = threading.Thread(target=target, name=name)
    try:
        held = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD)
        try:
            thread.start()
        finally:
            signal.pthread_sigmask(signal.SIG_SETMASK, held)
        yield thread
    finally:
        while True:
            try:
                stop()
                while thread.is_alive():
                    thread.join()
                break
            except KeyboardInterrupt:  # a further signal meanwhile: the thread still must not outlive the block
                continue


def wait_for_running_jobs(sweep_dir: Path, timeout: float) -> list[Path]:
    """Wait until every started job under ``sweep_dir`` (a ``.hydra`` folder) has its ``summary.json``.

    Returns the job directories still without one after ``timeout`` s (jobs the Ctrl-C did not reach).
    """
    end = time.monotonic() + timeout
    while True:
        running = [d.parent for d in sweep_dir.rglob(".hydra") if not (d.parent / "summary.json").exists()]
        if not running or time.monotonic() >= end:
            return running
        time.sleep(0.02)
