"""The package: its version, its types, its ABI."""

from __future__ import annotations

from pathlib import Path

import hdi


def test_the_version_is_the_crates() -> None:
    disk = hdi.surface({"solver.duration": 1e-5, "solver.settle_time": 0.0})
    assert hdi.__version__ == disk.stats["version"]
    import importlib.metadata

    assert importlib.metadata.version("hdi") == hdi.__version__


def test_the_package_is_typed_and_abi3() -> None:
    root = Path(hdi.__file__).parent
    assert (root / "py.typed").exists()
    assert (root / "_native.pyi").exists()
    assert Path(hdi._native.__file__).name.endswith(".abi3.so")


def test_every_name_of_all_exists() -> None:
    for name in hdi.__all__:
        assert getattr(hdi, name) is not None, name
    assert hdi.REGIMES == ("flying", "diving", "contacting", "jumping")
