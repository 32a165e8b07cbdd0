"""Optuna asked in batches that fill the ensemble's lanes: the shared loop of the worst-case search and the gain tuner.

A batch of ``batch`` trials is asked at once, run by the caller as the lanes of one ensemble call, and told its
values in the order asked. TPE is multivariate with the constant liar (a batch asked at once spreads out);
CMA-ES starts from ``x0`` (default: the centre of the space).
"""

from __future__ import annotations

import logging
import warnings
from collections.abc import Callable, Mapping, Sequence
from typing import Any


def make_study(sampler: str, seed: int, direction: str, *, x0: Mapping[str, float] | None = None, startup: Any = None):
    """A seeded study of ``sampler`` (``tpe`` or ``cmaes``); ``startup``: TPE's random trials (None: Optuna's)."""
    logging.getLogger("alembic").setLevel(logging.WARNING)  # optuna's storage layer announces its plugins
    import optuna  # the search extra; only when a search runs

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    # TPE's multivariate and constant-liar options are chosen on purpose: Optuna's notice that they are
    # experimental is not something the user can act on
    warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
    if sampler == "cmaes":
        chosen = optuna.samplers.CmaEsSampler(
            x0=None if x0 is None else dict(x0), seed=seed, warn_independent_sampling=False
        )
    else:
        more = {} if startup is None else {"n_startup_trials": int(startup)}
        chosen = optuna.samplers.TPESampler(
            seed=seed, multivariate=True, constant_liar=True, warn_independent_sampling=False, **more
        )
    return optuna.create_study(direction=direction, sampler=chosen)


def run_batches(
    study: Any,
    space: Mapping[str, Any],
    trials: int,
    batch: int,
    run: Callable[[list[dict[str, float]]], Sequence[float]],
) -> None:
    """Ask ``trials`` points of ``space`` in batches of ``batch``; ``run(points)`` gives each point's value."""
    done = 0
    while done < trials:
        asked = [study.ask(dict(space)) for _ in range(min(batch, trials - done))]
        values = run([dict(t.params) for t in asked])
        for trial, value in zip(asked, values, strict=True):
            study.tell(trial, value)
        done += len(asked)
