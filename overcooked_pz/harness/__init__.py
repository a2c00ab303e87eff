"""Experiment harness: YAML sweeps of teams x layouts x seeds x clocks, run serially, on a process
pool or on Ray, into a resumable JSON Lines results file, with reports and replays.

| Module | What |
|---|---|
| :mod:`~overcooked_pz.harness.config` | ``load_config(path) -> SweepConfig`` (validated, frozen) |
| :mod:`~overcooked_pz.harness.runner` | ``run_episode(EpisodeSpec) -> record`` |
| :mod:`~overcooked_pz.harness.keys` | an episode's key: identity plus settings hashes (resume) |
| :mod:`~overcooked_pz.harness.results` | ``ResultsFile``: append + fsync, resume, torn-line repair |
| :mod:`~overcooked_pz.harness.executors` | ``run_sweep(config, executor=..., workers=...)`` |
| :mod:`~overcooked_pz.harness.report` | ``write_report(records, out_dir)``: table, CSV, plots |
| :mod:`~overcooked_pz.harness.replay` | ``load_trajectory`` and ``write_replay`` (GIF / PNG strip) |
"""

from overcooked_pz.harness.config import PartnerSpec, SweepConfig, TeamSpec, load_config, parse_config
from overcooked_pz.harness.executors import SweepSummary, run_sweep
from overcooked_pz.harness.results import ResultsFile, load_records
from overcooked_pz.harness.runner import EpisodeSpec, episodes, run_episode

__all__ = [
    "EpisodeSpec",
    "PartnerSpec",
    "ResultsFile",
    "SweepConfig",
    "SweepSummary",
    "TeamSpec",
    "episodes",
    "load_config",
    "load_records",
    "parse_config",
    "run_episode",
    "run_sweep",
]
