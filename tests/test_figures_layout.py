"""Figures that read: the collision figure's legend covers no data line and nothing leaves the figure; a
multirun of the paper's runs gets the paper's figures (vafts-report as a user runs it)."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pytest
from cli_support import script
from master_support import cli
from matplotlib.figure import Figure
from matplotlib.transforms import Bbox

from vafts_cosim.analysis.figures import STYLE, collision_velocity_figure
from vafts_cosim.analysis.metrics import analyse
from vafts_cosim.analysis.report import PAPER_FIGURES
from vafts_cosim.analysis.runs import load_runs


@pytest.fixture(scope="module")
def collision_sweep(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The collision with VAC and with constant admittance (a 1.2 s sweep over the outer loop, h = 4e-5 s)."""
    tmp = tmp_path_factory.mktemp("collision")
    args = ("scenario=collision", "sim.duration=1.2", "sim.step=4e-5", "log.every=25")
    proc = cli("-m", *args, "outer_loop=vac,fixed_admittance", f"hydra.sweep.dir={tmp / 'sweep'}", cwd=tmp)
    assert proc.returncode == 0, proc.stderr
    return tmp / "sweep"


def _overlaps_line(box: Bbox, fig: Figure) -> list[str]:
    """The labels of the data lines of ``fig`` with a vertex (in display coordinates) inside ``box``."""
    hits = []
    for ax in fig.axes:
        for line in ax.get_lines():
            xy = line.get_transform().transform(np.column_stack(line.get_data()).astype(float))
            inside = (xy[:, 0] > box.x0) & (xy[:, 0] < box.x1) & (xy[:, 1] > box.y0) & (xy[:, 1] < box.y1)
            if inside.any():
                hits.append(line.get_label())
    return hits


@pytest.mark.slow
def test_the_collision_legend_covers_no_line_and_nothing_leaves_the_figure(collision_sweep):
    runs, _ = load_runs(collision_sweep)
    with plt.rc_context(STYLE):
        fig = collision_velocity_figure([analyse(r) for r in runs])
        assert fig is not None
        renderer = fig.canvas.get_renderer()
        fig.canvas.draw()
        (legend,) = [*fig.legends, *(ax.get_legend() for ax in fig.axes if ax.get_legend() is not None)]
        box = legend.get_window_extent(renderer)
        assert _overlaps_line(box, fig) == []
        for ax in fig.axes:  # the legend is clear of the axes and their labels
            assert not box.overlaps(ax.get_tightbbox(renderer))
        inside = fig.bbox
        for artist in [legend, *fig.axes]:
            b = artist.get_tightbbox(renderer)
            assert inside.x0 <= b.x0 and b.x1 <= inside.x1 and inside.y0 <= b.y0 and b.y1 <= inside.y1, artist
        # entries say what differs between the lines, the shared step goes into the title
        texts = [t.get_text() for t in legend.get_texts()]
        assert [t.split(" (")[0] for t in texts] == ["constant admittance", "VAC"], texts
        assert fig.axes[0].get_title().endswith("h = 40 µs")
        plt.close(fig)


@pytest.mark.slow
def test_vafts_report_on_the_readmes_multirun_makes_the_paper_figures(tmp_path):
    """README's `-m controller=aftsmc,smc scenario=paper_q050,paper_q055,paper_q065`, shortened to 0.2 s."""
    sweep = tmp_path / "sweep"
    args = ("-m", "controller=aftsmc,smc", "scenario=paper_q050,paper_q055,paper_q065", "sim.duration=0.2")
    proc = cli(*args, f"hydra.sweep.dir={sweep}", cwd=tmp_path, timeout=300)
    assert proc.returncode == 0, proc.stderr
    done = script("vafts-report", str(sweep), "--out", str(tmp_path / "report"), cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    report = (tmp_path / "report" / "REPORT.md").read_text()
    simulated = [(label, kind, law, q3) for label, kind, law, q3, emulated in PAPER_FIGURES if not emulated]
    for label, kind, law, q3 in simulated:  # Figs. 8-15
        stem = f"paper_q{round(q3 * 100):03d}_{law}_{kind}"
        assert f"| {label} | " in report and f"`{stem}`" in report, label
        assert (tmp_path / "report" / "figures" / f"{stem}.png").stat().st_size > 0
