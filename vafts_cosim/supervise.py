"""Crash isolation: a run's simulation in a child process, so that native code that crashes ends that run only.

The child (``os.fork``) runs the simulation, writes ``run.mcap`` (its chunks flushed block by block) and
``summary.json``, and hands the summary back through a pipe. Where it is lives in a :class:`Trail`, memory
shared with the parent: the phase and component that Python is in (instantiating an FMU, stepping), the
block and FMI call the compiled core is in (``engines/c/core.c`` writes them before each FMI call), and the
steps done. When the child dies by a signal, the parent writes ``summary.json`` with status ``crashed``
and one line naming the signal, the component and the FMI function. Signals to the parent go on to the
child (in a process group of its own, so a terminal's Ctrl-C reaches it once), which dies with the parent.
"""

from __future__ import annotations

import contextlib
import ctypes
import faulthandler
import json
import mmap
import os
import shutil
import signal
import struct
import sys
from collections.abc import Callable, Iterator
from typing import Any

from vafts_cosim.interrupts import handling, note_signal, received

#: bytes of the trail: block, call (written by C), steps, length of the JSON text, the text
_HEAD = struct.Struct("=iiqi")
_SIZE = 1 << 14
#: the FMI function of each call code of the compiled core (core.c CALL_*), by FMI major version
CALLS = {
    "2": ("fmi2SetReal", "fmi2GetReal/fmi2GetInteger/fmi2GetBoolean", "fmi2DoStep"),
    "3": ("fmi3SetFloat64", "fmi3GetFloat64/fmi3GetInt32/fmi3GetBoolean", "fmi3DoStep"),
}
_PR_SET_PDEATHSIG = 1
_STOPS = {signal.SIGINT, signal.SIGTERM}


class Trail:
    """Where the child is, in memory the parent reads after the child died (an anonymous shared mapping)."""

    def __init__(self) -> None:
        self.memory = mmap.mmap(-1, _SIZE)
        self.memory[: _HEAD.size] = _HEAD.pack(-1, -1, 0, 0)
        self._core = (ctypes.c_int * 2).from_buffer(self.memory)
        self.notes: dict[str, Any] = {"phase": "starting", "tmp": []}

    @property
    def core_pointer(self) -> ctypes.Array:
        """The two ints the compiled core writes before each FMI call: block index, call code."""
        return self._core

    def note(self, **items: Any) -> None:
        """Record ``items`` (``phase``, ``component``, ``function``, ``blocks``) for the parent; a component that
        Python calls is where the run is now, not the compiled core's last call."""
        if items.get("component"):
            self._core[0] = -1
        self.notes.update(items)
        text = json.dumps(self.notes).encode()[: _SIZE - _HEAD.size]
        self.memory[_HEAD.size : _HEAD.size + len(text)] = text
        struct.pack_into("=i", self.memory, 16, len(text))

    def steps(self, done: int) -> None:
        struct.pack_into("=q", self.memory, 8, done)

    def read(self) -> tuple[int, int, int, dict[str, Any]]:
        """Block, call, steps and notes as the child left them."""
        block, call, steps, n = _HEAD.unpack_from(self.memory, 0)
        try:
            notes = json.loads(self.memory[_HEAD.size : _HEAD.size + n]) if n else {}
        except ValueError:  # cut at the trail's size, or written when the child died
            notes = {}
        return block, call, steps, notes


#: the trail of the run this process is the child of, or None (not supervised)
TRAIL: Trail | None = None


def note(**items: Any) -> None:
    """Record where the run is, when it is supervised (else nothing)."""
    if TRAIL is not None:
        TRAIL.note(**items)


def note_tmp(path: str) -> None:
    """A temporary directory the child made, removed by the parent if the child dies before it does."""
    if TRAIL is not None:
        TRAIL.note(tmp=[*TRAIL.notes["tmp"], path])


def steps_done(done: int) -> None:
    """The steps the run has completed (between blocks), when it is supervised."""
    if TRAIL is not None:
        TRAIL.steps(done)


def running(cfg: Any, engine: Any) -> None:
    """Note the run's blocks (name, kind, FMI major version) before its executor starts them."""
    if TRAIL is None:
        return
    blocks = [
        [b.name, b.kind, (b.model_description.fmiVersion[:1] if b.model_description else "")]
        for b in engine.graph.blocks
    ]
    TRAIL.note(phase="running", executor=f"engine={cfg.engine.name.name}", blocks=blocks)


def where(block: int, call: int, notes: dict[str, Any]) -> str:
    """``component wall (fmi2DoStep)``: what the child was in when it died, as far as the trail knows."""
    blocks = notes.get("blocks") or []
    if 0 <= block < len(blocks):
        name, kind, version = blocks[block]
        calls = CALLS.get(str(version))
        function = f", {calls[call]}" if kind == "fmu" and calls is not None and 0 <= call < len(calls) else ""
        return f"in component {name} ({kind}{function})"
    if notes.get("component"):
        function = f", {notes['function']}" if notes.get("function") else ""
        return f"in component {notes['component']} ({notes.get('phase', '')}{function})"
    return f"while {notes.get('phase', 'starting')} ({notes.get('executor', 'before the engine started')})"


def _die_with_parent() -> None:
    """The child gets SIGKILL when its parent dies (Linux): a killed run leaves no orphan."""
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)


def _child(body: Callable[[], dict[str, Any]], trail: Trail, write: int) -> None:
    """The child: run ``body``, send its summary to the parent, exit (never returns)."""
    global TRAIL
    code = 0
    try:
        os.setpgid(0, 0)
        _die_with_parent()
        faulthandler.disable()  # a launcher's (joblib's) dump of the crash would be a traceback; the parent says it
        TRAIL = trail
        summary = body()
        with os.fdopen(write, "w") as pipe:
            json.dump(summary, pipe)
    except BaseException:
        code = 70
    finally:
        with contextlib.suppress(Exception):
            sys.stdout.flush()
            sys.stderr.flush()
        os._exit(code)


@contextlib.contextmanager
def _forwarding(pid: int) -> Iterator[None]:
    """SIGINT and SIGTERM to this process go to the child ``pid`` (which decides how to stop)."""

    def forward(signum: int, frame: object) -> None:
        if not note_signal(signum):
            return
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signum)

    with handling(forward):
        yield


def supervised(
    body: Callable[[], dict[str, Any]], crashed: Callable[[str, int, str], dict[str, Any]]
) -> dict[str, Any]:
    """``body()`` (a run, returning its summary) in a child process; if the child dies without a summary,
    ``crashed(message, steps, status)``: the parent's summary of it, ``crashed`` (or ``interrupted`` when the
    stop this process passed on killed the child before it could take it)."""
    trail = Trail()
    read, write = os.pipe()
    sys.stdout.flush()
    sys.stderr.flush()
    held = signal.pthread_sigmask(signal.SIG_BLOCK, _STOPS)  # until each side has its handlers
    pid = os.fork()
    if pid == 0:
        os.close(read)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        signal.pthread_sigmask(signal.SIG_SETMASK, held)
        _child(body, trail, write)
    os.close(write)
    with _forwarding(pid):
        signal.pthread_sigmask(signal.SIG_SETMASK, held)
        with os.fdopen(read) as pipe:
            text = pipe.read()
        _, status = os.waitpid(pid, 0)
    if text:
        return json.loads(text)
    block, call, steps, notes = trail.read()
    for tmp in notes.get("tmp", []):
        shutil.rmtree(tmp, ignore_errors=True)
    sig = os.WTERMSIG(status) if os.WIFSIGNALED(status) else None
    if sig in _STOPS and received:  # the stop this process passed on reached the child before its handlers
        return crashed("interrupted before the run started", steps, "interrupted")
    if sig is not None:
        what = f"{signal.Signals(sig).name} ({signal.strsignal(sig)})"
    else:
        what = f"its process exited with code {os.waitstatus_to_exitcode(status)} and no summary"
    return crashed(f"{what} {where(block, call, notes)}; {steps} steps completed before", steps, "crashed")
