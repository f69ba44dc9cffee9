"""hdi: a tripad contact recording head over a random disk, for Python and NumPy.

The simulator of Matsuoka, Fukui & Kato (IEEE Trans. Magn.), as the hdi Rust crates
and the ``hdi`` command line compute it, bit for bit::

    import hdi
    p = hdi.baseline()                        # the paper's baseline, SI units
    p["solver.policy"] = "adaptive"           # the command line's dotted keys
    run = hdi.simulate(p)                     # the GIL is released while it runs
    print(run.summary["z1max"], run.trajectory["gap1_m"].max())   # [m]

- :class:`Params`: every parameter by its dotted key (``surface.rms``,
  ``slider.pads[0].x``), in SI units (m, s, kg, N, Pa, J/m², rad); ``hdi params`` and
  :meth:`Params.describe` say what each is.
- :func:`simulate`: one run; its summary is the ``summary.json`` of ``hdi simulate``
  as a dict, its trajectory the columns of ``trajectory.csv`` as NumPy arrays.
- :func:`surface`: the disk of a parameter set as a (n_y, n_x) array, as
  ``hdi surface`` writes it to ``surface.npy``, with the statistics of
  ``surface_stats.json``; ``simulate(params, surface=heights, dx=..., dy=...)`` runs
  over an array of your own.
- :func:`study` and :func:`read_study`: a study config run into a study folder as
  ``hdi study`` runs it (the two resume each other's folders), and its results.

Errors: :class:`ConfigError` (a ``ValueError``) for a bad key or value, with the
command line's one-line message; :class:`UnknownKeyError` (also a ``KeyError``) for a
key that does not exist; :class:`RunError` (a ``RuntimeError``) for a run that fails;
:class:`StudyError` for a study's other failures. Ctrl-C stops a run or a study on the
main thread with ``KeyboardInterrupt`` within a fraction of a second (a study's runs
cut short are not recorded: run it again to resume).
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Dict, Mapping, NamedTuple, Optional, Tuple, Union

import numpy as np

from ._errors import ConfigError, RunError, StudyError, UnknownKeyError
from . import _native
from ._native import Params, StudyRun, baseline, calibrated, fitted, no_tip

if TYPE_CHECKING:
    import numpy.typing as npt

    FloatArray = npt.NDArray[np.float64]

__version__: str = _native.__version__

#: The pad regimes in the order of their index in the trajectory's ``regime{i}``
#: columns and in :attr:`Run.regime_changes`: 0 flying, 1 diving, 2 contacting,
#: 3 jumping.
REGIMES: Tuple[str, str, str, str] = ("flying", "diving", "contacting", "jumping")

#: The eight factors of a study, in the order of the paper's x1…x8 (columns of
#: ``runs.csv``, SI): rms σ [m], velocity V [m/s], lambda_star λ* [-], damping_ratio
#: ζ [-], mass m [kg], load F [N], surface_energy γ [J/m²], thickness h [m].
FACTORS: Tuple[str, ...] = (
    "rms",
    "velocity",
    "lambda_star",
    "damping_ratio",
    "mass",
    "load",
    "surface_energy",
    "thickness",
)


#: The dotted key of each factor (the parameter a study's design sets).
FACTOR_KEYS: Dict[str, str] = {
    "rms": "surface.rms",
    "velocity": "disk.velocity",
    "lambda_star": "surface.lambda_star",
    "damping_ratio": "contact.damping_ratio",
    "mass": "slider.mass",
    "load": "suspension.load",
    "surface_energy": "lubricant.surface_energy",
    "thickness": "lubricant.thickness",
}


def _params_of_json(value: Dict[str, Any]) -> Params:
    p = Params()
    p.__setstate__(json.dumps(value))
    return p


class Run:
    """One finished run.

    Attributes
    ----------
    summary : dict
        The contents of ``summary.json``: ``z1max`` [m] (pad 1's largest gap after the
        settling time; negative: it never left the disk), ``z1max_time`` [s],
        ``max_contact_pressure`` [Pa], ``pads`` (per pad: gaps [m], pressure [Pa],
        regime fractions [-], transition counts), the work (``steps``,
        ``rhs_calls``, ``work``), ``samples``, ``wall_time`` [s], ``seed``, ``grid``
        [n_x, n_y], ``params`` (every parameter) and ``version``.
    trajectory : dict of str to numpy.ndarray
        The columns of ``trajectory.csv``, same names and SI units, each a 1-D float64
        array of one value per output sample (every ``solver.output_interval`` [s]):
        ``t_s``, ``z_m``, ``pitch_rad``, ``roll_rad``, then for pads 1–3 ``gap{i}_m``,
        ``disk{i}_m`` (the disk height under the pad), ``regime{i}`` (the index into
        :data:`REGIMES`), ``fz{i}_N`` and ``pc{i}_Pa``.
    regime_changes : dict of str to numpy.ndarray
        Every regime change of the run: ``t_s`` [s] (float64), ``pad`` (1–3),
        ``from`` and ``to`` (indices into :data:`REGIMES`) (int64).
    """

    __slots__ = ("summary", "trajectory", "regime_changes")

    def __init__(
        self,
        summary: Dict[str, Any],
        trajectory: Dict[str, FloatArray],
        regime_changes: Dict[str, np.ndarray],
    ) -> None:
        self.summary = summary
        self.trajectory = trajectory
        self.regime_changes = regime_changes

    @property
    def z1max(self) -> float:
        """Pad 1's largest gap after the settling time [m] (``summary["z1max"]``)."""
        return float(self.summary["z1max"])

    @property
    def params(self) -> Params:
        """The parameters the run ran with (``summary["params"]``; for a run over an
        array, with its ``surface.dx``, ``dy``, ``nx`` and ``ny``)."""
        return _params_of_json(self.summary["params"])

    def __repr__(self) -> str:
        s = self.summary
        return (
            f"hdi.Run(z1max={s['z1max']:.6g} m, max_contact_pressure="
            f"{s['max_contact_pressure']:.6g} Pa, samples={s['samples']}, "
            f"steps={s['steps']}, wall_time={s['wall_time']:.3g} s)"
        )


class Disk(NamedTuple):
    """A disk grid: ``heights, stats = hdi.surface(p)``.

    Attributes
    ----------
    heights : numpy.ndarray
        Heights s [m], float64 of shape (n_y, n_x): ``heights[j, i]`` is the node at
        X = i Δx, Y = j Δy, the surface periodic with n_x Δx and n_y Δy.
    stats : dict
        The contents of ``surface_stats.json``: ``grid`` (``nx``, ``ny``, ``dx`` [m],
        ``dy`` [m]), ``target`` and ``measured`` (rms [m], skewness, kurtosis,
        correlation lengths [m]), ``acf`` at a few lags, ``kind``, ``seed``, ``note``.
    """

    heights: FloatArray
    stats: Dict[str, Any]

    @property
    def dx(self) -> float:
        """Grid spacing Δx [m]."""
        return float(self.stats["grid"]["dx"])

    @property
    def dy(self) -> float:
        """Grid spacing Δy [m]."""
        return float(self.stats["grid"]["dy"])


def simulate(
    params: Union[Params, Mapping[str, Any]],
    surface: Union[Disk, "npt.ArrayLike", None] = None,
    *,
    dx: Optional[float] = None,
    dy: Optional[float] = None,
) -> Run:
    """Runs one simulation, as ``hdi simulate`` does, with the GIL released.

    Parameters
    ----------
    params : Params or mapping
        The parameters (a mapping of dotted keys is laid over the baseline).
    surface : array_like or Disk, optional
        A disk of your own instead of the one ``params`` describe: heights s [m] of
        shape (n_y, n_x), row j at Y = j·dy, column i at X = i·dx, periodic. A
        float64 or float32 array of any layout is copied once, in Rust (other dtypes
        are converted by NumPy first), and sampled by the interpolation of
        ``surface.interpolation`` (bicubic Catmull-Rom by default). A :class:`Disk` brings its own dx and dy.
    dx, dy : float, optional
        The grid spacings Δx, Δy [m] of ``surface``; by default ``surface.dx`` and
        ``surface.dy`` of ``params``.

    Returns
    -------
    Run
        The summary (``summary.json``), the trajectory (``trajectory.csv``) and the
        regime changes.

    Raises
    ------
    ConfigError
        Parameters or a surface the model refuses.
    RunError
        The run could not go on (chattering, a non-finite state).
    KeyboardInterrupt
        Ctrl-C (on the main thread), within a fraction of a second.
    """
    if not isinstance(params, Params):
        params = Params(params)
    if surface is None:
        if dx is not None or dy is not None:
            raise TypeError("dx and dy are the spacings of a surface= array")
        summary, trajectory, changes = _native.simulate(params)
    else:
        if isinstance(surface, Disk):
            dx = surface.dx if dx is None else dx
            dy = surface.dy if dy is None else dy
            surface = surface.heights
        # An array of float64 (any layout) or float32 goes to Rust as it is and is
        # copied once there; anything else is converted by NumPy first.
        heights = surface if isinstance(surface, np.ndarray) else np.asarray(surface)
        if heights.dtype not in (np.float64, np.float32):
            heights = np.asarray(heights, dtype=np.float64)
        if heights.ndim != 2:
            raise ConfigError(
                f"surface: expected a 2-D array of heights of shape (n_y, n_x), "
                f"got shape {heights.shape}"
            )
        summary, trajectory, changes = _native.simulate(params, heights, dx, dy)
    return Run(json.loads(summary), trajectory, changes)


def surface(params: Union[Params, Mapping[str, Any]]) -> Disk:
    """The disk of ``params`` as ``hdi surface`` writes it, with the GIL released.

    For a random or file surface this is the grid a run samples; for a sinusoidal or
    flat one (analytic in a run), its heights sampled at the nodes of a grid of the
    run's size, as ``stats["note"]`` says.

    Returns
    -------
    Disk
        ``heights`` [m], float64 of shape (n_y, n_x), bit for bit the ``surface.npy`` of
        ``hdi surface`` with the same parameters, and ``stats``, its
        ``surface_stats.json``.
    """
    if not isinstance(params, Params):
        params = Params(params)
    heights, stats = _native.surface(params)
    return Disk(heights, json.loads(stats))


@dataclass
class StudyResults:
    """What a study folder holds.

    Attributes
    ----------
    path : pathlib.Path
        The folder.
    runs : dict of str to numpy.ndarray
        The columns of ``runs.csv``, sorted by run index: ``index`` (int64), ``seed``
        (uint64), ``fingerprint``, ``status`` (``"ok"`` or ``"failed"``) and ``error``
        (str arrays), the eight :data:`FACTORS` [SI], the responses ``z1max`` [m],
        ``max_contact_pressure`` [Pa], ``contact_fraction`` [-], ``steps``,
        ``rhs_calls`` (NaN for a failed run) and ``wall_time`` [s] (float64).
    regression : dict or None
        ``regression.json`` (the paper's Table I: exponents, standard errors, R,
        bootstrap intervals), once every run of the design is in the folder.
    analysis : dict or None
        ``analysis.json``, for a design of several factors and at least 64 runs.
    manifest : dict or None
        ``study.json``: the study's identity (parameters, design, runs, responses).
    run : StudyRun or None
        What the call of :func:`study` that returned this did.
    """

    path: Path
    runs: Dict[str, np.ndarray]
    regression: Optional[Dict[str, Any]] = None
    analysis: Optional[Dict[str, Any]] = None
    manifest: Optional[Dict[str, Any]] = None
    run: Optional[StudyRun] = field(default=None, repr=False)

    def __len__(self) -> int:
        return len(self.runs["index"])

    @property
    def params(self) -> Params:
        """The parameters every run of the study starts from (``study.json``'s
        ``base``: the config's model tables, the preset and the sets)."""
        if self.manifest is None:
            raise StudyError(f"{self.path} holds no study.json")
        return _params_of_json(self.manifest["base"])

    def run_params(self, index: int) -> Params:
        """The full parameters of run ``index`` (its factors and its surface seed over
        :attr:`params`): ``hdi.simulate(results.run_params(k))`` is run ``k`` again,
        bit for bit, with its trajectory."""
        rows = np.flatnonzero(self.runs["index"] == index)
        if len(rows) == 0:
            raise KeyError(f"no run {index} in {self.path}/runs.csv")
        k = int(rows[0])
        changes: Dict[str, Any] = {key: float(self.runs[f][k]) for f, key in FACTOR_KEYS.items()}
        changes["surface.seed"] = int(self.runs["seed"][k])
        return self.params.replace(changes)


def _read_json(path: Path) -> Optional[Dict[str, Any]]:
    if not path.exists():
        return None
    with open(path, encoding="utf-8") as f:
        value: Dict[str, Any] = json.load(f)
        return value


def read_study(out: Union[str, "os.PathLike[str]"]) -> StudyResults:
    """Reads a study folder written by :func:`study`, ``hdi study`` or
    ``hdi study merge``.

    Raises
    ------
    ConfigError
        A ``runs.csv`` that does not parse.
    StudyError
        A folder without ``runs.csv``.
    """
    path = Path(out)
    if not (path / "runs.csv").is_file():
        raise StudyError(f"{path} holds no runs.csv: not a study folder")
    runs: Dict[str, Any] = _native.read_runs(os.fspath(path / "runs.csv"))
    for name in ("fingerprint", "status", "error"):
        runs[name] = np.array(runs[name], dtype=str)
    return StudyResults(
        path=path,
        runs=runs,
        regression=_read_json(path / "regression.json"),
        analysis=_read_json(path / "analysis.json"),
        manifest=_read_json(path / "study.json"),
    )


def study(
    config: Union[str, "os.PathLike[str]"],
    out: Union[str, "os.PathLike[str]"],
    *,
    shard: Union[str, Tuple[int, int], None] = None,
    threads: Optional[int] = None,
    preset: str = "baseline",
    sets: Optional[Mapping[str, Any]] = None,
    retry_failed: bool = False,
) -> StudyResults:
    """Runs a study config into the folder ``out`` as
    ``hdi study --config CONFIG --out OUT`` does, with the GIL released.

    The folder gets the command line's files: ``study.json`` and ``runs.csv``
    (appended run by run, so an interrupted study resumes where it stopped, from
    Python or from ``hdi study``), and once every run of the design is there
    ``regression.json``/``.md``, ``coefficients.svg``, the one-factor figures and, for
    large designs, ``analysis.*``.

    Parameters
    ----------
    config : path
        A study config: a ``[design]`` table (display units) and model tables (SI), as
        in ``studies/``.
    out : path
        The study folder (created if missing). A folder that holds a study of other
        parameters is refused.
    shard : "K/N", (K, N) or "slurm", optional
        Run only the runs with index % N == K (``--shard``).
    threads : int, optional
        Worker threads (default: ``SLURM_CPUS_PER_TASK`` when set, else one per core).
        Results do not depend on it.
    preset : "baseline", "calibrated", "fitted" or "no-tip"
        The parameter set every run starts from (``--preset``).
    sets : mapping, optional
        Model parameters by dotted key for every run (``--set KEY=VALUE``); not a
        factor the design varies.
    retry_failed : bool
        Run again the runs that failed before.

    Returns
    -------
    StudyResults
        The folder's results, with ``run``, what this call did.
    """
    if isinstance(shard, tuple):
        shard = f"{shard[0]}/{shard[1]}"
    args = _native.set_args(sets) if sets else []
    done = _native.study(
        os.fspath(config), os.fspath(out), preset, args, shard, threads, retry_failed
    )
    results = read_study(out)
    results.run = done
    return results


__all__ = [
    "FACTORS",
    "FACTOR_KEYS",
    "REGIMES",
    "ConfigError",
    "Disk",
    "Params",
    "Run",
    "RunError",
    "StudyError",
    "StudyResults",
    "StudyRun",
    "UnknownKeyError",
    "__version__",
    "baseline",
    "calibrated",
    "fitted",
    "no_tip",
    "read_study",
    "simulate",
    "study",
    "surface",
]
