"""The built wheel, installed outside the checkout, gives working console scripts from any directory.

Cost (about 20 s on 2 cores): the wheel is built from a copy of the checkout without build isolation
(the pinned setuptools of the dev extra, offline), installed ``--no-deps`` into a fresh venv without
pip, and that venv sees this venv's site-packages through a ``.pth`` file (appended after its own, so
the wheel's ``vafts_cosim`` wins over the editable one). What this does not check: that the wheel's
dependency list installs (constraints.txt and ``make install`` do that); it checks that every
declared requirement is met by the environment the scripts run in.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from vafts_cosim import __version__
from vafts_cosim.paths import SOURCE_ROOT

#: processes, real time or a long simulation: the slow tier (make test-all)
pytestmark = pytest.mark.slow

#: what the sdist of a fresh clone holds that the build reads
BUILD_INPUTS = ("pyproject.toml", "setup.py", "README.md", "vafts_cosim", "hydra_plugins", "conf", "docs")


def _run(cmd: list[str], cwd: Path, env: dict[str, str], timeout: float = 300) -> subprocess.CompletedProcess[str]:
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{cmd} exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}"
    return proc


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str], Path]:
    """(venv bin directory, environment, wheel) of the wheel installed into a fresh venv."""
    assert SOURCE_ROOT is not None, "the tests run from the checkout"
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    src.mkdir()
    for name in BUILD_INPUTS:
        if (SOURCE_ROOT / name).is_dir():
            shutil.copytree(SOURCE_ROOT / name, src / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(SOURCE_ROOT / name, src / name)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VAFTS_BUILD_DIR", "VIRTUAL_ENV")}
    env["XDG_CACHE_HOME"] = str(tmp / "cache")
    pip = [sys.executable, "-m", "pip", "--disable-pip-version-check"]
    build = _run([*pip, "wheel", "--no-deps", "--no-build-isolation", "-w", str(tmp / "dist"), str(src)], tmp, env)
    (tmp / "build.log").write_text(build.stdout + build.stderr)
    (wheel,) = (tmp / "dist").glob("vafts_cosim-*.whl")
    venv = tmp / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)], tmp, env)
    python = venv / "bin" / "python"
    _run([*pip, "--python", str(python), "install", "--no-deps", "-q", str(wheel)], tmp, env)
    purelib = _run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], tmp, env)
    Path(purelib.stdout.strip(), "base_venv.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env['PATH']}"
    return venv / "bin", env, wheel


def test_wheel_ships_the_configs_and_docs(installed):
    _, _, wheel = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    conf = {p.relative_to(SOURCE_ROOT).as_posix() for p in (SOURCE_ROOT / "conf").rglob("*.yaml")}
    assert {f"vafts_cosim/{c}" for c in conf} <= names
    assert "vafts_cosim/docs/model.md" in names and "vafts_cosim/fmu/c/vafts_fmi2.c" in names
    assert "vafts_cosim/docs/foxglove-layout.json" in names  # the live view's layout (docs/master.md)
    assert "hydra_plugins/vafts_ray_launcher/ray_launcher.py" in names  # hydra/launcher=ray
    c_sources = {p.relative_to(SOURCE_ROOT).as_posix() for p in (SOURCE_ROOT / "vafts_cosim").rglob("*.[ch]")}
    assert c_sources <= names


@pytest.mark.slow
def test_wheel_builds_without_packaging_warnings(installed):
    """setup.py's derived package list holds every folder that ships files (conf/'s groups, the C folders)."""
    _, _, wheel = installed
    log = (wheel.parent.parent / "build.log").read_text()
    assert "Building wheel" in log and not re.search(r"\w+Warning: ", log), log


def test_installed_package_is_the_wheel_and_its_requirements_are_met(installed, tmp_path):
    bin_dir, env, _ = installed
    code = (
        "import importlib.metadata as m, json, vafts_cosim, vafts_cosim.paths as p; "
        "from packaging.requirements import Requirement; "
        "reqs = [Requirement(r) for r in m.requires('vafts-cosim') if 'extra ==' not in r]; "
        "print(json.dumps({'file': vafts_cosim.__file__, 'source': str(p.SOURCE_ROOT), 'conf': str(p.CONF_DIR), "
        "'unmet': [str(r) for r in reqs if m.version(r.name) not in r.specifier]}))"
    )
    info = json.loads(_run([str(bin_dir / "python"), "-c", code], tmp_path, env).stdout)
    assert info["file"].startswith(str(bin_dir.parent)) and info["source"] == "None"
    assert info["conf"].startswith(str(bin_dir.parent)) and info["unmet"] == []


def test_wheel_runs_both_engines_and_reports_from_another_directory(installed, tmp_path):
    bin_dir, env, _ = installed
    cache = Path(env["XDG_CACHE_HOME"]) / "vafts-cosim" / __version__
    for engine in ("native", "master"):
        proc = _run(
            [str(bin_dir / "vafts-sim"), f"engine={engine}", "sim.duration=0.1", f"hydra.run.dir=runs/{engine}"],
            tmp_path,
            env,
        )
        line = proc.stdout.splitlines()[-1]
        assert line.startswith("[ok] paper_q055 aftsmc none ") and f"engine={engine}: 5000 steps" in line
        summary = json.loads((tmp_path / "runs" / engine / "summary.json").read_text())
        assert summary["status"] == "ok" and summary["log_messages"] > 0
    # the FMUs of graph=paper (${project:}/fmus) were built on first use into the user cache
    assert sorted(p.name for p in (cache / "fmus").glob("*.fmu")) == [
        "VaftsController.fmu",
        "VaftsOmniPlant.fmu",
        "VaftsWall.fmu",
    ]
    assert (cache / "build" / "codegen").is_dir()
    proc = _run([str(bin_dir / "vafts-report"), "runs", "--out", "report"], tmp_path, env)
    assert "analysed 2 run(s)" in proc.stdout
    report = (tmp_path / "report" / "REPORT.md").read_text()
    assert "| 1 | (49): M33 = -0.5 k4 sin(q2 - q3)" in report  # the deviations table of the shipped docs/model.md
    assert not (tmp_path / "fmus").exists() and not (tmp_path / "build").exists()


def test_wheel_runs_the_fmi3_plant_built_on_first_use_from_another_directory(installed, tmp_path):
    """Reading the graph builds nothing; instantiating the FMI 3.0 plant builds our FMI 3.0 FMUs into the cache."""
    bin_dir, env, _ = installed
    env = {**env, "XDG_CACHE_HOME": str(tmp_path / "cache")}
    fmi3 = tmp_path / "cache" / "vafts-cosim" / __version__ / "fmus" / "fmi3"
    cfg = _run(
        [
            str(bin_dir / "vafts-sim"),
            "engine=master",
            "graph.components.plant.path=${project:}/fmus/fmi3/VaftsOmniPlant.fmu",
            "--cfg",
            "job",
        ],
        tmp_path,
        env,
    )
    assert "VaftsOmniPlant.fmu" in cfg.stdout and not fmi3.exists()
    proc = _run(
        [
            str(bin_dir / "vafts-sim"),
            "engine=master",
            "graph.components.plant.path=${project:}/fmus/fmi3/VaftsOmniPlant.fmu",
            "sim.duration=0.02",
            "hydra.run.dir=run",
        ],
        tmp_path,
        env,
    )
    assert proc.stdout.splitlines()[-1].startswith("[ok] ")
    assert (fmi3 / "VaftsOmniPlant.fmu").is_file()
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["status"] == "ok"


def test_wheel_builds_fmus_anywhere_and_composes_the_device_config(installed, tmp_path):
    bin_dir, env, _ = installed
    proc = _run([str(bin_dir / "vafts-build-fmus"), "--out", "mine"], tmp_path, env)
    assert proc.stdout.count(" mine/Vafts") == 3
    assert {p.name for p in (tmp_path / "mine").glob("*.fmu")} == {
        "VaftsController.fmu",
        "VaftsOmniPlant.fmu",
        "VaftsWall.fmu",
    }
    cache = Path(env["XDG_CACHE_HOME"]) / "vafts-cosim" / __version__
    proc = _run([str(bin_dir / "vafts-device"), "--cfg", "job", "--resolve"], tmp_path, env)
    assert f"fmu: {cache}/fmus/VaftsOmniPlant.fmu" in proc.stdout
