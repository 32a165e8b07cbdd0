"""The console scripts of this environment, run as a user runs them: from a working directory of the test's own,
with the output captured as text."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

#: the folder of this environment's console scripts (vafts-sim, vafts-report, vafts-device, ...)
BIN = Path(sys.executable).parent


def script(
    name: str, *args: str, cwd: Path, env: dict[str, str] | None = None, timeout: float = 300
) -> subprocess.CompletedProcess[str]:
    """Console script ``name`` of this environment with ``args``, run in ``cwd`` (``env`` added to this one's)."""
    return subprocess.run(
        [str(BIN / name), *args],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env={**os.environ, **(env or {})},
    )
