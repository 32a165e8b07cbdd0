"""A real-time section of a Python thread: SCHED_FIFO, CPU affinity, no timer slack, no garbage-collector pauses,
CPUs kept awake.

A 1 kHz loop on a shared machine loses its deadlines to the OS scheduler giving the core to another
process for a time slice (several ms), to timer slack (a sleeping thread is woken up to 50 us late
by default), and to a full garbage collection (tens of ms). Inside the section the calling thread
runs under the real-time FIFO policy at ``priority`` and on ``cpus`` where the OS permits it
(SCHED_FIFO needs root or CAP_SYS_NICE; a refusal is logged and the loop runs without), its timer
slack is 1 ns, and the collector is frozen (``gc.freeze``) and off; reference counting still frees
what the loop allocates. With ``keep_awake`` the loop's CPUs (its ``cpus``, or all it may use) never
halt while it sleeps between deadlines: a SCHED_IDLE spinner per CPU (``vafts_awake_start`` of
c/rtlink.c: any other thread preempts it) and PM QoS ``/dev/cpu_dma_latency`` held at 0 (no deep C-state),
because waking a halted CPU, above all a virtual one, costs up to milliseconds; the price is those CPUs'
idle time. :attr:`RealtimeSection.granted` says what was obtained, for summaries.
"""

from __future__ import annotations

import ctypes
import gc
import logging
import os
import struct
import threading
from collections.abc import Sequence
from typing import Any

from vafts_cosim.errors import ConfigError
from vafts_cosim.hil import compiled

log = logging.getLogger(__name__)

_PR_SET_TIMERSLACK, _PR_GET_TIMERSLACK = 29, 30  # linux/prctl.h
_CPU_DMA_LATENCY = "/dev/cpu_dma_latency"  # PM QoS: the latency [us] the CPUs must wake within, while held open
_gc_lock = threading.Lock()
_gc_holders = 0  # sections inside which the collector is off (the collector is per process, sections per thread)
_gc_was_enabled = False


def _prctl(option: int, value: int) -> int:
    """``prctl(option, value)``, -1 where there is none (not Linux)."""
    try:
        return int(ctypes.CDLL(None, use_errno=True).prctl(option, ctypes.c_ulong(value), 0, 0, 0))
    except (OSError, AttributeError):
        return -1


class RealtimeSection:
    """Enter with :meth:`enter` (or ``with``), leave with :meth:`exit`; priority 0, ``cpus`` None: left alone."""

    def __init__(self, priority: int, cpus: Sequence[int] | None, what: str, keep_awake: bool = False) -> None:
        """``what``: the config node of ``priority``, ``cpus`` and ``keep_awake`` (``link``, ``device``), named in
        errors and logs."""
        if not 0 <= priority <= 99:
            raise ConfigError(f"{what}.priority: a SCHED_FIFO priority must be in 0..99, got {priority}")
        available = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else []
        try:
            self.cpus = None if cpus is None else sorted({int(c) for c in cpus})
        except (TypeError, ValueError):
            raise ConfigError(f"{what}.cpus: need a list of CPU numbers or null, got {cpus!r}") from None
        if self.cpus is not None and (not self.cpus or not set(self.cpus) <= set(available)):
            raise ConfigError(f"{what}.cpus: {self.cpus} are not all available; this process may use {available}")
        self.priority, self.what, self.keep_awake, self._available = priority, what, bool(keep_awake), available
        self._awake: int | None = None  # the spinners' handle
        self._dma: int | None = None  # /dev/cpu_dma_latency, open
        self._saved_policy: tuple[int, os.sched_param] | None = None
        self._saved_cpus: set[int] | None = None
        self._saved_slack = -1
        self._gc = False
        #: what :meth:`enter` obtained: SCHED_FIFO priority (None: refused or not asked), CPUs, GC state
        self.granted: dict[str, Any] = {}

    def enter(self) -> None:
        """Freeze and stop the collector, pin to the CPUs, raise the scheduling policy, drop timer slack."""
        global _gc_holders, _gc_was_enabled
        if self._gc:
            return
        with _gc_lock:
            if _gc_holders == 0:
                _gc_was_enabled = gc.isenabled()
                gc.collect()
                gc.freeze()
                gc.disable()
            _gc_holders += 1
        self._gc = True
        # before the loop's own affinity and SCHED_FIFO: the spinners start at SCHED_OTHER from this thread
        awake = self._hold_awake() if self.keep_awake else None
        if self.cpus is not None:
            try:
                self._saved_cpus = os.sched_getaffinity(0)
                os.sched_setaffinity(0, self.cpus)
            except OSError as exc:
                self._saved_cpus = None
                log.warning("%s: CPU affinity %s refused (%s): the loop may migrate", self.what, self.cpus, exc)
        fifo = None
        if self.priority and hasattr(os, "sched_setscheduler"):
            saved = (os.sched_getscheduler(0), os.sched_getparam(0))
            try:
                os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(self.priority))
                self._saved_policy, fifo = saved, self.priority
            except OSError:
                log.warning("%s: SCHED_FIFO %d refused (needs CAP_SYS_NICE)", self.what, self.priority)
        self._saved_slack = _prctl(_PR_GET_TIMERSLACK, 0)
        if self._saved_slack > 0:
            _prctl(_PR_SET_TIMERSLACK, 1)
        self.granted = {
            "sched_fifo": fifo,
            "cpus": sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None,
            # 0: a SCHED_FIFO thread, which the kernel gives no timer slack; None: no prctl (not Linux)
            "timer_slack_ns": 1 if self._saved_slack > 0 else (0 if self._saved_slack == 0 else None),
            "gc": "frozen",
            "keep_awake": awake,
            "cpu_dma_latency_us": 0 if self._dma is not None else None,
        }
        log.info("%s: real-time section %s", self.what, self.granted)

    def _hold_awake(self) -> list[int] | None:
        """Start the spinners and hold the PM QoS latency at 0; the CPUs kept awake (None: refused, logged)."""
        held = self.cpus if self.cpus is not None else self._available
        try:
            self._dma = os.open(_CPU_DMA_LATENCY, os.O_WRONLY)  # the request lasts while the file is open
            os.write(self._dma, struct.pack("=i", 0))
        except OSError as exc:
            if self._dma is not None:
                os.close(self._dma)
            self._dma = None
            log.info("%s: %s not held (%s): the CPUs' idle states are the kernel's", self.what, _CPU_DMA_LATENCY, exc)
        self._awake = compiled.library().vafts_awake_start((ctypes.c_int32 * len(held))(*held), len(held))
        if not self._awake:
            reason = os.strerror(ctypes.get_errno())
            log.warning(
                "%s: keep-awake on CPUs %s refused (%s): a sleeping loop wakes a halted CPU", self.what, held, reason
            )
            return None
        return held

    def exit(self) -> None:
        """Restore the scheduling policy, affinity, timer slack and the collector (safe to call again)."""
        global _gc_holders
        if self._saved_policy is not None:
            os.sched_setscheduler(0, *self._saved_policy)
            self._saved_policy = None
        if self._saved_cpus is not None:
            os.sched_setaffinity(0, self._saved_cpus)
            self._saved_cpus = None
        if self._awake:
            compiled.library().vafts_awake_stop(self._awake)
            self._awake = None
        if self._dma is not None:
            os.close(self._dma)
            self._dma = None
        if self._saved_slack > 0:
            _prctl(_PR_SET_TIMERSLACK, self._saved_slack)
            self._saved_slack = -1
        if self._gc:
            self._gc = False
            with _gc_lock:
                _gc_holders -= 1
                if _gc_holders == 0:
                    gc.unfreeze()
                    if _gc_was_enabled:
                        gc.enable()

    def __enter__(self) -> RealtimeSection:
        self.enter()
        return self

    def __exit__(self, *exc: object) -> None:
        self.exit()
