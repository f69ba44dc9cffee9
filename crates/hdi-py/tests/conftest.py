"""Fixtures of the hdi package's tests: the command line to compare against, and a
short run.

The comparisons with the command line need the ``hdi`` binary of the same checkout:
``$HDI_BIN``, else ``target/release/hdi`` of the repository (or of
``$CARGO_TARGET_DIR``). Without it those tests are skipped, except in CI (``CI`` set),
where they fail.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path
from typing import Any, Dict, List, Sequence

import pytest

import hdi

REPO = Path(__file__).resolve().parents[3]

#: A short adaptive run (100 µs, statistics over the last 50 µs): a fraction of a
#: second, surface included.
SHORT: Dict[str, Any] = {
    "solver.policy": "adaptive",
    "solver.duration": 1e-4,
    "solver.settle_time": 5e-5,
}


def _find_cli() -> Path | None:
    if os.environ.get("HDI_BIN"):
        return Path(os.environ["HDI_BIN"])
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    candidate = target / "release" / "hdi"
    return candidate if candidate.exists() else None


class Cli:
    """The ``hdi`` binary."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def __call__(
        self, *args: Any, check: bool = True, cwd: Path | None = None
    ) -> subprocess.CompletedProcess[str]:
        r = subprocess.run(
            [str(self.path), *map(str, args)],
            capture_output=True,
            text=True,
            cwd=cwd,
            timeout=600,
        )
        if check and r.returncode != 0:
            raise AssertionError(f"hdi {' '.join(map(str, args))}: {r.returncode}\n{r.stderr}")
        return r

    @staticmethod
    def sets(mapping: Dict[str, Any]) -> List[str]:
        """``--set KEY=VALUE`` arguments with the values as hdi.Params converts them."""
        out: List[str] = []
        for arg in hdi._native.set_args(mapping):
            out += ["--set", arg]
        return out


@pytest.fixture(scope="session")
def cli() -> Cli:
    path = _find_cli()
    if path is None or not path.exists():
        message = (
            f"no hdi binary (HDI_BIN={os.environ.get('HDI_BIN')!r}): "
            "cargo build --release -p hdi-cli, or set HDI_BIN"
        )
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return Cli(path)


@pytest.fixture
def short() -> hdi.Params:
    return hdi.Params(SHORT)


def bits(values: Sequence[float] | Any) -> Any:
    """The bits of float64 values, for exact comparisons (-0.0 and NaNs included)."""
    import numpy as np

    return np.ascontiguousarray(values, dtype=np.float64).view(np.uint64)
