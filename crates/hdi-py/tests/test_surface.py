"""hdi.surface: the disk that `hdi surface` writes, bit for bit."""

from __future__ import annotations

import json

import numpy as np
import pytest

import hdi
from conftest import SHORT, bits


@pytest.mark.parametrize(
    "changes",
    [
        {},
        {"surface.lambda_star": 4, "surface.seed": 11, "surface.acf": "gaussian"},
        {"surface.kind": "sinusoidal", "surface.amplitude_y": 0.5e-9},
        {"surface.kind": "flat"},
    ],
    ids=["random", "random-gaussian", "sinusoidal", "flat"],
)
def test_the_surface_is_the_command_lines_bit_for_bit(tmp_path, cli, changes) -> None:
    settings = {**SHORT, **changes}
    disk = hdi.surface(hdi.Params(settings))
    cli("surface", *cli.sets(settings), "--out", tmp_path)
    npy = np.load(tmp_path / "surface.npy")
    assert disk.heights.dtype == np.float64 and disk.heights.flags.c_contiguous
    assert disk.heights.shape == npy.shape == (disk.stats["grid"]["ny"], disk.stats["grid"]["nx"])
    np.testing.assert_array_equal(bits(disk.heights), bits(npy))
    with open(tmp_path / "surface_stats.json") as f:
        assert disk.stats == json.load(f)
    heights, stats = disk  # a named tuple
    assert stats["kind"] == hdi.Params(settings)["surface.kind"]


def test_the_statistics_meet_their_targets() -> None:
    disk = hdi.surface(hdi.Params(SHORT))
    m, t = disk.stats["measured"], disk.stats["target"]
    assert m["rms"] == pytest.approx(t["rms"], rel=1e-9)
    assert np.std(disk.heights) == pytest.approx(m["rms"], rel=1e-9)
    assert (disk.dx, disk.dy) == (2e-6, 2e-6)
