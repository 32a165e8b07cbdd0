"""What a run tells a person: its outcome on the terminal and in its log file, and its progress.

An outcome line (a run's status, an error) is printed as it always was and also goes to the logger
``vafts_cosim.outcome``, which conf/hydra/job_logging/vafts.yaml sends to the run's ``app.log`` only, so a
run's (or a multirun job's) log ends with how it ended. On a terminal progress is tqdm's bar; redirected to a
file it is one plain line every ``log.progress_every`` seconds, and no library writes colour codes there.
"""

from __future__ import annotations

import functools
import json
import logging
import math
import os
import sys
import threading
import time
from collections import Counter
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

from vafts_cosim.errors import OUTCOME
from vafts_cosim.results import is_lane

if TYPE_CHECKING:
    from tqdm import tqdm


def say(line: str, *, failed: bool = False, stderr: bool = False, record: bool = True) -> None:
    """Print an outcome line (to stderr if ``stderr``) and, if ``record``, log it (an error if ``failed``).

    ``record=False`` under ``log.reproducible``: the line's wall-clock figures stay out of the run's files.
    """
    print(line, file=sys.stderr if stderr else sys.stdout, flush=True)
    if record:
        OUTCOME.log(logging.ERROR if failed else logging.INFO, line)


def plain_when_redirected(stream: TextIO = sys.stderr) -> None:
    """No ANSI colour codes into a file: ``NO_COLOR`` (colorlog's, Optuna's logs) when ``stream`` is no terminal.

    A user's ``FORCE_COLOR`` or ``NO_COLOR`` is left as it is; the setting reaches the sweep's worker processes.
    """
    if not stream.isatty() and "FORCE_COLOR" not in os.environ:
        os.environ.setdefault("NO_COLOR", "1")


class LineProgress:
    """tqdm's ``update``/``n``/context interface as one line per ``every`` seconds, for a stream that is a file."""

    def __init__(self, total: int, unit: str, desc: str, delay: float, every: float, file: TextIO) -> None:
        self.total, self.unit, self.desc, self.every, self.file = total, unit, desc, every, file
        self.n = 0
        self.start = time.monotonic()
        self.next = self.start + max(delay, every)

    def update(self, n: int = 1) -> None:
        """Count ``n`` more; print a line when the next one is due."""
        self.n += n
        now = time.monotonic()
        if now >= self.next and self.n < self.total:
            self.next = now + self.every
            pct = 100.0 * self.n / self.total if self.total else 0.0
            line = f"{self.desc}: {self.n}/{self.total} {self.unit}s ({pct:.0f} %) after {now - self.start:.0f} s"
            print(line, file=self.file, flush=True)

    def __enter__(self) -> LineProgress:
        return self

    def __exit__(self, *exc: object) -> None:
        return None


def progress(
    total: int, unit: str, desc: str, *, delay: float, every: float, disable: bool, file: TextIO | None = None
) -> tqdm | LineProgress:
    """tqdm's bar on a terminal after ``delay`` s; in a file one line every ``every`` s; nothing if ``disable``."""
    file = sys.stderr if file is None else file
    if disable:
        return LineProgress(total, unit, desc, math.inf, math.inf, file)  # never due
    if file.isatty():
        return terminal_bar()(total=total, unit=unit, unit_scale=True, delay=delay, leave=False, file=file, desc=desc)
    return LineProgress(total, unit, desc, delay, every, file)


@functools.cache
def terminal_bar() -> type[tqdm]:
    """tqdm, imported for a bar only (a run redirected or quiet never loads it), with a thread lock: one process
    writes the bar, and tqdm's default lock, a multiprocessing semaphore registered with a launcher's resource
    tracker, would leak when a supervised run's child ends with ``os._exit`` (vafts_cosim.supervise)."""
    from tqdm import tqdm

    tqdm.set_lock(threading.RLock())
    return tqdm


def tally(summaries: list[dict[str, Any]]) -> str:
    """``6 runs: 5 ok, 1 failed (1 diverged)``: how a sweep's jobs ended, from their summaries."""
    statuses = Counter(str(s.get("status")) for s in summaries)
    ok = statuses.pop("ok", 0)
    failed = ", ".join(f"{n} {status}" for status, n in sorted(statuses.items()))
    text = f"{len(summaries)} runs: {ok} ok, {sum(statuses.values())} failed" + (f" ({failed})" if failed else "")
    worst = [s["objective"] for s in summaries if s.get("objective") is not None]
    if worst:  # experiment=worst_case: what the search found
        text += f"; longest settling time {max(worst):.4g} s"
    return text


class SweepTally(Callback):
    """Hydra callback (conf/config.yaml): a multirun ends with one line telling how its jobs ended."""

    def __init__(self) -> None:
        self.start = 0.0

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        self.start = time.time()

    def on_multirun_end(self, config: DictConfig, **kwargs: Any) -> None:
        sweep = Path(str(config.hydra.sweep.dir))
        # a job's own summaries, not those of an experiment=sweep job's recorded lanes
        found = [p for p in sweep.rglob("summary.json") if p.stat().st_mtime >= self.start and not is_lane(p.parent)]
        summaries = [json.loads(p.read_text()) for p in sorted(found)]
        # printed only: the parent's file handler, if any, is the last job's app.log
        say(f"vafts-sim: sweep done, {tally(summaries)} -> {sweep}", record=False)
