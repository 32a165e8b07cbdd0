"""The fuzz harness (fuzz/run.py, `make fuzz`): a short run on every FMU (FMI 2.0 and 3.0) finds nothing,
and planted bugs are found.

The short runs are a fixed number of seeded sequences (the same calls on every machine, 4 to 8 s of
CPU each); `make fuzz FUZZ_SECONDS=...` runs longer. The harness is run as a user runs it: the
script in a subprocess, from another working directory.
"""

from __future__ import annotations

import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

#: processes, real time or a long simulation: the slow tier (make test-all)
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
RUN = ROOT / "fuzz" / "run.py"
#: sequences per FMU in make test: the plant steps RK4 in most calls, the others are cheap
SEQUENCES = {"plant": 360, "controller": 1350, "wall": 2100}


def fuzz(cwd: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(RUN), *args], cwd=cwd, capture_output=True, text=True, timeout=900)


@pytest.mark.parametrize("key", list(SEQUENCES))
@pytest.mark.parametrize("api", ["fmi2", "fmi3"])
def test_short_fuzz_run_finds_nothing(
    fmus: dict[str, Path], fmus3: dict[str, Path], api: str, key: str, tmp_path: Path
) -> None:
    fmu = (fmus if api == "fmi2" else fmus3)[key]
    proc = fuzz(tmp_path, "--sequences", str(SEQUENCES[key]), str(fmu))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    m = re.search(rf"{api} \S+: (\d+) sequences \(seeds 1\.\.(\d+)\), (\d+) calls, 0 findings", proc.stdout)
    assert m and int(m[1]) == SEQUENCES[key] and int(m[3]) > 100 * SEQUENCES[key], proc.stdout


def sabotaged(fmu: Path, out: Path, old: str, new: str, source: str = "vafts_core.c") -> Path:
    """A copy of ``fmu`` with ``old`` replaced by ``new`` in sources/``source`` (the harness builds from sources)."""
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == f"sources/{source}":
                text = data.decode()
                assert old in text, f"the planted bug needs {old!r} in {source}"
                data = text.replace(old, new).encode()
            dst.writestr(item, data)
    return out


def test_a_planted_crash_is_found_and_its_seed_reproduces_it(fmus: dict[str, Path], tmp_path: Path) -> None:
    """Without the NULL check of get/set the harness crashes under ASan/UBSan, and prints a seed that replays it."""
    check = "if (nvr > 0 && (!vr || !values))"
    fmu = sabotaged(fmus["wall"], tmp_path / "VaftsWall.fmu", check, "if (0)")
    proc = fuzz(tmp_path, "--seconds", "60", str(fmu))
    assert proc.returncode == 1
    found = re.search(r"FINDING \[crash\] fmi2 VaftsWall seed=(\d+) call=(\d+) \((fmi2[GS]et\w+)\(", proc.stdout)
    assert found and re.search(rf"1 x crash {found[3]}: runtime error: .* null pointer", proc.stdout), proc.stdout
    replay = re.search(r"replay the first: (\S+) --seed (\d+) --sequences 1 --trace", proc.stdout)
    assert replay and replay[2] == found[1], proc.stdout
    again = subprocess.run([replay[1], "--seed", found[1], "--sequences", "1"], capture_output=True, text=True)
    assert again.returncode != 0
    assert f"FINDING [crash] fmi2 VaftsWall seed={found[1]} call={found[2]} ({found[3]}(" in again.stderr
    assert "null pointer" in again.stderr


def test_an_unlogged_discard_is_found(fmus: dict[str, Path], tmp_path: Path) -> None:
    """The oracle side: a discard that says nothing is a finding, with no crash needed."""
    log = 'log_message(inst, VAFTS_DISCARD, "logStatusDiscard", function, format, ap);'
    fmu = sabotaged(fmus["plant"], tmp_path / "VaftsOmniPlant.fmu", log, "(void)function;")
    proc = fuzz(tmp_path, "--sequences", "300", str(fmu))
    assert proc.returncode == 1
    unlogged = r"FINDING \[unlogged\] fmi2 VaftsOmniPlant seed=\d+ call=\d+ .* returned Discard without logging"
    assert re.search(unlogged, proc.stdout), proc.stdout


def test_fmi3_harness_finds_an_unchecked_n_values(fmus3: dict[str, Path], tmp_path: Path) -> None:
    """The FMI 3.0 side: nValues that does not match the scalars must be refused; accepting it is a finding."""
    fmu = sabotaged(
        fmus3["wall"], tmp_path / "VaftsWall.fmu", "if (nValues == nvr) return 1;", "return 1;", "vafts_fmi3.c"
    )
    proc = fuzz(tmp_path, "--sequences", "300", str(fmu))
    assert proc.returncode == 1
    assert re.search(
        r"FINDING \[status\] fmi3 VaftsWall .*fmi3(Get|Set)(Float64|Int32).*returned OK, expected Error", proc.stdout
    )
