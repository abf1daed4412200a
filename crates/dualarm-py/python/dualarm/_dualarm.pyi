"""Type stubs of the extension module dualarm._dualarm (see docs/python.md)."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Vector = Union[Sequence[float], npt.NDArray[np.float64]]
_Path = Union[str, os.PathLike]
_Value = Union[bool, int, float, str, Sequence[Any], Dict[str, Any], np.ndarray]

class ScenarioError(ValueError):
    """A scenario key, value or file was refused; the message is the command line's."""

class SimulationError(RuntimeError):
    """A simulation failed numerically (an arm out of reach, a singular Jacobian)."""

class Scenario:
    """A scenario: every parameter of one experiment (``Scenario()`` is the reference)."""

    def __init__(self) -> None: ...
    @staticmethod
    def reference() -> "Scenario": ...
    @staticmethod
    def from_toml(text: str, name: Optional[str] = None) -> "Scenario": ...
    @staticmethod
    def from_file(path: _Path) -> "Scenario": ...
    def set(self, key: str, value: _Value) -> "Scenario":
        """Changes one key by its dotted path, as ``--set KEY=VALUE``; returns self."""
    def copy(self) -> "Scenario": ...
    def to_toml(self) -> str: ...
    def check(self) -> None:
        """Raises ScenarioError if the scenario would not run (``dualarm check``)."""
    @property
    def name(self) -> str: ...
    def __eq__(self, other: object) -> bool: ...

class Run:
    """The result of a simulation (``run`` or ``Sim.result``)."""

    @property
    def summary(self) -> Dict[str, Any]:
        """The keys and values of ``summary.json``."""
    @property
    def timeseries(self) -> Dict[str, npt.NDArray[np.float64]]:
        """One float64 array per column of ``timeseries.csv``."""
    @property
    def status(self) -> str: ...
    @property
    def error(self) -> Optional[str]: ...
    @property
    def scenario(self) -> Scenario: ...
    def to_pandas(self) -> Any:
        """The time series as a pandas.DataFrame (ImportError without pandas)."""
    def table(self) -> str:
        """The summary table ``dualarm run`` prints (its figures beside the paper's; on the pads also friction, slip and holding)."""
    def report(self, dir: _Path, window: Optional[Tuple[float, float]] = None) -> "os.PathLike[str]":
        """Writes the run folder with its figures and report.html; returns report.html's path."""
    def write(self, dir: _Path) -> "os.PathLike[str]":
        """Writes the run folder (scenario.toml, timeseries.csv, summary.json); returns its path."""
    @staticmethod
    def from_columns(scenario: Scenario, columns: Dict[str, _Vector], controller: str = "external") -> "Run":
        """A Run from time series computed elsewhere (columns of timeseries.csv; missing ones NaN, held 1)."""
    def __len__(self) -> int: ...

class Model:
    """The scenario's physical model (the plant's masses)."""

    def __init__(self, scenario: Scenario) -> None: ...
    def mass_matrix(self, q: _Vector) -> npt.NDArray[np.float64]:
        """Block-diagonal 6 × 6 H_1(q_1), H_2(q_2), kg m²."""
    def gravity_torque(self, q: _Vector) -> npt.NDArray[np.float64]: ...
    def tip_poses(self, q: _Vector) -> npt.NDArray[np.float64]: ...
    def contact_poses(self, z: _Vector) -> npt.NDArray[np.float64]: ...
    def joint_angles(self, z: _Vector) -> npt.NDArray[np.float64]: ...
    @property
    def object_mass(self) -> float: ...
    @property
    def object_inertia(self) -> float: ...
    @property
    def gravity(self) -> float: ...

class Sim:
    """The scenario's plant, stepped one control period at a time under a held τ."""

    def __init__(self, scenario: Scenario, controller: str = "python") -> None: ...
    def reset(self) -> Dict[str, Any]:
        """Back to the start; the observation there (t, q, qdot, z, zdot, wrench, held, z_d, zdot_d, zddot_d)."""
    def observe(self) -> Dict[str, Any]: ...
    def step(self, tau: _Vector) -> Dict[str, Any]:
        """Holds tau (6, N m) over one control period; the observation at its end."""
    def result(self) -> Run:
        """The run so far: k periods give k + 1 rows (each period's start, and t_now)."""
    @property
    def t_now(self) -> float: ...
    @property
    def period(self) -> float: ...
    @property
    def steps(self) -> int: ...
    @property
    def done(self) -> bool: ...

class Controller:
    """The scenario's controller (eq. 19 or a baseline), stepped at the control rate."""

    def __init__(self, scenario: Scenario) -> None: ...
    def step(
        self,
        t: float,
        q: _Vector,
        qdot: _Vector,
        z: _Vector,
        zdot: _Vector,
        out: Optional[npt.NDArray[np.float64]] = None,
    ) -> npt.NDArray[np.float64]:
        """τ (6, N m) for the measurement at t; the state then advances one period."""
    def reset(self) -> None: ...
    @property
    def period(self) -> float: ...
    state: npt.NDArray[np.float64]
    w_hat: npt.NDArray[np.float64]
    sigma0_hat: Optional[npt.NDArray[np.float64]]
    @property
    def w_hat_norm(self) -> float: ...
    @property
    def scenario(self) -> Scenario: ...

def run(scenario: Scenario) -> Run:
    """Simulates the scenario as ``dualarm run`` does (the GIL released meanwhile)."""

_Source = Union[None, _Path, Scenario]
_Sets = Optional[Sequence[Union[str, Tuple[str, _Value]]]]

def compare(
    vary: Union[str, Sequence[str]],
    *,
    scenario: _Source = None,
    sets: _Sets = None,
    out: Optional[_Path] = None,
    force: bool = False,
    plots: bool = True,
    window: Optional[Tuple[float, float]] = None,
) -> Dict[str, Any]:
    """Every combination of the varied values, as ``dualarm compare``; a dict with ``dir``, ``runs``, ``report``."""

def sweep(
    *,
    grid: Union[None, str, Sequence[str]] = None,
    random: Union[None, str, Sequence[str]] = None,
    samples: int = 1,
    seed: int = 0,
    scenario: _Source = None,
    sets: _Sets = None,
    out: Optional[_Path] = None,
    jobs: Optional[int] = None,
    shard: Optional[str] = None,
    plots: bool = True,
    progress: Any = None,
) -> Dict[str, Any]:
    """A sweep, as ``dualarm sweep`` (resumable; progress to a callable or tqdm); a dict with ``dir``, ``results``, ``rows``, ``failed``, ``report``."""

def report(dir: _Path, window: Optional[Tuple[float, float]] = None) -> "os.PathLike[str]":
    """The figures and report.html of a run, compare or sweep folder, as ``dualarm report DIR``; returns report.html's path."""

def export_mjcf(
    scenario: Scenario,
    *,
    timestep: Optional[float] = None,
    weld_timeconst: Optional[float] = None,
    weld_dampratio: Optional[float] = None,
    weld_solimp: Optional[Tuple[float, float, float, float, float]] = None,
    contact_timeconst: Optional[float] = None,
    noslip_iterations: Optional[int] = None,
    impratio: Optional[float] = None,
) -> str:
    """The scenario as MuJoCo MJCF text (``dualarm export mjcf``)."""

def columns() -> List[str]:
    """The columns of timeseries.csv, in order."""
