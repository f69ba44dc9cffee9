"""The native module of hdi (Rust, PyO3). Its public names are re-exported by ``hdi``;
the functions taking arrays and returning JSON text are wrapped there."""

from __future__ import annotations

import os
import pathlib
from typing import Any, ClassVar, Dict, Iterator, List, Mapping, Optional, Tuple, Union, final

import numpy as np
import numpy.typing as npt

__all__ = [
    "__version__",
    "Params",
    "StudyRun",
    "baseline",
    "calibrated",
    "fitted",
    "no_tip",
    "set_args",
    "simulate",
    "rust_wall_time",
    "surface",
    "study",
    "read_runs",
]

__version__: str

_Value = Union[float, int, bool, str, "os.PathLike[str]", List[Any], Dict[str, Any], None]

@final
class Params:
    """Every parameter of one run, in SI units (m, s, kg, N, Pa, J/m², rad), by the
    dotted keys of the command line: ``p["surface.rms"] = 1.5e-9``,
    ``p["slider.pads[0].x"]``, ``p["solver.policy"] = "adaptive"``.

    ``Params()`` is the paper's baseline (model.md §10); ``Params(mapping, **kwargs)``
    the baseline with those keys set. A value is converted to the TOML text that
    ``hdi simulate --set KEY=VALUE`` reads (floats in shortest round-trip form: the
    bits are kept) and checked by the command line's own reader: a bad value raises
    ``hdi.ConfigError`` (a ``ValueError``), an unknown key ``hdi.UnknownKeyError``
    (also a ``KeyError``), each with the command line's one-line message. ``None``
    unsets an optional key (whose value is then derived, e.g.
    ``slider.inertia_pitch``). Equal sets compare equal; a set pickles.
    """

    def __new__(cls, mapping: Optional[Mapping[str, _Value]] = None, /, **kwargs: _Value) -> Params: ...
    @staticmethod
    def from_toml(path: Union[str, os.PathLike[str]], base: Optional[Params] = None) -> Params:
        """Reads a config file as ``hdi simulate --config`` does: its keys over
        ``base`` (the baseline by default). Errors name the file and line."""
    def __getitem__(self, key: str, /) -> Any:
        """The value of ``key`` in SI units: float, int, bool or str; a list of
        ``{"x": ..., "y": ...}`` [m] for ``slider.pads``; ``None`` for an optional key
        left unset."""
    def __setitem__(self, key: str, value: _Value, /) -> None:
        """Sets ``key`` to ``value`` (SI units); ``None`` unsets an optional key."""
    def set(self, mapping: Optional[Mapping[str, _Value]] = None, /, **kwargs: _Value) -> None:
        """Sets several keys at once, checked as a whole: on an error nothing changes
        (give keys that only fit together, such as ``solver.duration`` and
        ``solver.settle_time``, together)."""
    def replace(self, mapping: Optional[Mapping[str, _Value]] = None, /, **kwargs: _Value) -> Params:
        """A copy with those keys set."""
    @staticmethod
    def keys() -> List[str]:
        """Every dotted key, in the order of ``hdi params``."""
    @staticmethod
    def describe(key: str) -> str:
        """The comment of ``key`` in ``hdi params``: symbol, unit, baseline, range."""
    def to_dict(self) -> Dict[str, Any]:
        """Every key and its value (``None`` for an unset optional key), flat, in the
        order of ``hdi params``: ``Params(p.to_dict()) == p``."""
    def to_toml(self) -> str:
        """The commented TOML config of ``hdi params``, which reads back to the same
        bits (``Params.from_toml``, ``hdi simulate --config``)."""
    def changes(self) -> Dict[str, Any]:
        """The keys whose values differ from the baseline's."""
    def copy(self) -> Params: ...
    def __copy__(self) -> Params: ...
    def __deepcopy__(self, memo: Any) -> Params: ...
    def __contains__(self, key: str, /) -> bool: ...
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[str]: ...
    def __eq__(self, value: object, /) -> bool: ...
    __hash__: ClassVar[None]  # type: ignore[assignment]
    def __setstate__(self, state: str) -> None: ...

@final
class StudyRun:
    """What a call of ``hdi.study`` did."""

    design_runs: int
    shard_runs: int
    skipped: int
    ran: int
    ok: int
    failed: int
    written: List[pathlib.Path]
    notes: List[str]

def baseline() -> Params:
    """The paper's baseline parameters (model.md §10)."""

def calibrated() -> Params:
    """The calibration of docs/reproduction.md (``--preset calibrated``): a 0.1 mg
    slider, contact damping ratio 0.05, friction 0.1."""

def fitted() -> Params:
    """The calibration found by search (``--preset fitted``; docs/reproduction.md): a
    0.0841 mg slider 1.10 mm long with its pads moved, contact damping ratio 0.0184 of
    a fixed 0.386 mg, friction 0.366, a 35.2 N/m suspension."""

def no_tip() -> Params:
    """The best of the calibration search that cannot tip (``--preset no-tip``;
    docs/reproduction.md): a 0.152 mg slider 1.11 mm long with its pads moved, contact
    damping ratio 0.0184 of a fixed 0.188 mg, friction 0.068, a 12.5 N/m suspension."""

def set_args(mapping: Optional[Mapping[str, _Value]]) -> List[str]:
    """The ``KEY=VALUE`` arguments of ``--set`` for a mapping of dotted keys."""

def simulate(
    params: Params,
    heights: Optional[npt.NDArray[Union[np.float64, np.float32]]] = None,
    dx: Optional[float] = None,
    dy: Optional[float] = None,
) -> Tuple[str, Dict[str, npt.NDArray[np.float64]], Dict[str, np.ndarray]]:
    """One run: the text of summary.json, the trajectory's columns, the regime
    changes (use ``hdi.simulate``)."""

def rust_wall_time(params: Params) -> float:
    """The wall time [s] of the work of ``hdi.simulate`` done in Rust alone."""

def surface(params: Params) -> Tuple[npt.NDArray[np.float64], str]:
    """The disk grid [m], shape (n_y, n_x), and the text of surface_stats.json (use
    ``hdi.surface``)."""

def study(
    config: str,
    out: str,
    preset: str = "baseline",
    sets: List[str] = ...,
    shard: Optional[str] = None,
    threads: Optional[int] = None,
    retry_failed: bool = False,
) -> StudyRun:
    """Runs a study config into a folder (use ``hdi.study``)."""

def read_runs(path: str) -> Dict[str, Any]:
    """The columns of a runs.csv (use ``hdi.read_study``)."""
