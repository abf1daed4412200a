"""dualarm: cooperative dual-arm force/position control (the adaptive
RBF-network controller of the paper, eq. 19) over the project's Rust core.

- ``Scenario``: the reference, from TOML text or a file, ``.set(key, value)``
  with the command line's dotted paths and messages, ``.to_toml()``.
- ``run(scenario) -> Run``: one simulation (``.summary``, ``.timeseries``,
  ``.to_pandas()``, ``.write(dir)``, ``.report(dir)``); the GIL is released while it runs.
- ``compare(vary, ...)``, ``sweep(grid=..., random=..., ...)``, ``report(dir)``:
  the command line's comparisons, sweeps (resumable, progress to a callback
  or tqdm) and reports, the same folders.
- ``Model(scenario)``: the arms' dynamics and kinematics, the object.
- ``Sim(scenario)``: the plant stepped one control period at a time under a
  held τ, for a controller of your own; ``.result()`` is a Run.
- ``Controller(scenario)``: the scenario's controller stepped at the control
  rate (``controller.rate``), as ``dualarm run`` runs it.
- ``export_mjcf(scenario)``: the scenario as a MuJoCo model.

Errors in a scenario raise ``ScenarioError`` (a ``ValueError``) with the
command line's message.
"""

from ._dualarm import (  # noqa: F401
    Controller,
    Model,
    Run,
    Scenario,
    ScenarioError,
    Sim,
    SimulationError,
    columns,
    compare,
    export_mjcf,
    report,
    run,
    sweep,
)

__all__ = [
    "Controller",
    "Model",
    "Run",
    "Scenario",
    "ScenarioError",
    "Sim",
    "SimulationError",
    "columns",
    "compare",
    "export_mjcf",
    "report",
    "run",
    "sweep",
]
