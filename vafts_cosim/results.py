"""What the many-run experiments write and the analysis reads: result table names and sample classes."""

from pathlib import Path

#: the results table an experiment writes into its run directory, one row per sample
TABLE = "fixed_time.csv"
#: the classes of a sample, in the order the report lists them
CLASSES = ("model_invalid", "step_unstable", "settled", "not_settled_by_horizon")
#: the result table of ``experiment=sweep``, one row per lane
SWEEP_TABLE = "sweep.csv"
#: the sub-directory of a sweep's run directory that holds its recorded lanes, one run directory per lane position
LANES_DIR = "lanes"


def is_lane(directory: Path) -> bool:
    """Whether ``directory`` is a recorded lane of an ``experiment=sweep`` run (``<sweep>/lanes/<i>``)."""
    return directory.parent.name == LANES_DIR and (directory.parent.parent / SWEEP_TABLE).is_file()
