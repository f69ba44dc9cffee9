"""hdi.simulate: the run of `hdi simulate`, bit for bit, and runs over arrays."""

from __future__ import annotations

import copy
import csv
import json
import threading
import time

import numpy as np
import pytest

import hdi
from conftest import SHORT, bits


def read_csv(path):
    """trajectory.csv as columns of float64 (regimes as their index)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, rows = rows[0], rows[1:]
    columns = {}
    for k, name in enumerate(names):
        cells = [r[k] for r in rows]
        if name.startswith("regime"):
            columns[name] = np.array([hdi.REGIMES.index(c) for c in cells], dtype=np.float64)
        else:
            columns[name] = np.array([float(c) for c in cells], dtype=np.float64)
    return columns


def without_wall_time(summary):
    s = copy.deepcopy(summary)
    assert s.pop("wall_time") > 0
    return s


def test_a_run_is_the_command_lines_bit_for_bit(tmp_path, cli, short) -> None:
    run = hdi.simulate(short)
    out = tmp_path / "cli"
    cli("simulate", *cli.sets(SHORT), "--quiet", "--out", out)
    with open(out / "summary.json") as f:
        summary = json.load(f)
    assert bits(run.summary["z1max"]) == bits(summary["z1max"])
    assert run.z1max == summary["z1max"] and np.isfinite(run.z1max)
    assert without_wall_time(run.summary) == without_wall_time(summary)
    assert run.summary["version"] == hdi.__version__
    columns = read_csv(out / "trajectory.csv")
    assert list(run.trajectory) == list(columns)
    for name, values in columns.items():
        got = run.trajectory[name]
        assert got.dtype == np.float64 and got.ndim == 1 and got.flags.c_contiguous
        np.testing.assert_array_equal(bits(got), bits(values), err_msg=name)
    assert len(run.trajectory["t_s"]) == summary["samples"]
    # The regime changes: as many as the summary counts, in time order.
    ch = run.regime_changes
    assert len(ch["t_s"]) == summary["regime_changes"]
    assert np.all(np.diff(ch["t_s"]) >= 0) and set(np.unique(ch["pad"])) <= {1, 2, 3}
    assert run.params == short


def test_a_config_file_and_a_run_agree_with_the_command_line(tmp_path, cli) -> None:
    p = hdi.Params({**SHORT, "surface.lambda_star": 4, "surface.seed": 3})
    config = tmp_path / "run.toml"
    config.write_text(p.to_toml())
    cli("simulate", "--config", config, "--quiet", "--out", tmp_path / "out")
    with open(tmp_path / "out" / "summary.json") as f:
        summary = json.load(f)
    run = hdi.simulate(hdi.Params.from_toml(config))
    assert without_wall_time(run.summary) == without_wall_time(summary)


def test_a_run_over_its_own_disk_as_an_array_is_the_same_run(short) -> None:
    disk = hdi.surface(short)
    a = hdi.simulate(short)
    b = hdi.simulate(short, surface=disk.heights, dx=disk.dx, dy=disk.dy)
    c = hdi.simulate(short, surface=disk)
    for run in (b, c):
        assert bits(run.z1max) == bits(a.z1max)
        for name in a.trajectory:
            np.testing.assert_array_equal(bits(run.trajectory[name]), bits(a.trajectory[name]))
        s = without_wall_time(run.summary)
        # The record of a run over an array names its grid.
        s["params"]["surface"].update(nx=None, ny=None)
        assert s == without_wall_time(a.summary)
    nx, ny = a.summary["grid"]
    assert b.summary["params"]["surface"]["nx"] == nx == disk.heights.shape[1]
    # Any layout is taken as it is (copied once, in Rust, in logical order).
    fortran = np.asfortranarray(disk.heights)
    assert bits(hdi.simulate(short, surface=fortran).z1max) == bits(a.z1max)
    wide = np.repeat(disk.heights, 2, axis=1)[:, ::2]  # every other column: strides
    assert not wide.flags.c_contiguous and np.array_equal(wide, disk.heights)
    assert bits(hdi.simulate(short, surface=wide).z1max) == bits(a.z1max)
    # float32 is widened exactly: the run of the same values given as float64.
    single = disk.heights.astype(np.float32)
    assert bits(hdi.simulate(short, surface=single).z1max) == bits(
        hdi.simulate(short, surface=single.astype(np.float64)).z1max
    )
    # Other dtypes (and lists) go through NumPy's conversion first.
    ints = np.zeros((ny, nx), dtype=np.int64)
    assert hdi.simulate(short, surface=ints, dx=disk.dx, dy=disk.dy).z1max == hdi.simulate(
        short, surface=np.zeros((ny, nx)), dx=disk.dx, dy=disk.dy
    ).z1max


def test_a_numpy_sinusoid_is_the_built_in_sinusoid_to_round_off(short) -> None:
    p = short.replace({"surface.kind": "sinusoidal", "surface.amplitude": 2e-9})
    disk = hdi.surface(p)  # the built-in sinusoid sampled at the nodes of the run's grid
    ny, nx = disk.heights.shape
    x = np.arange(nx) * disk.dx
    wave = p["surface.amplitude"] * np.sin(2 * np.pi / p["surface.wavelength"] * x)
    heights = np.broadcast_to(wave, (ny, nx))  # not contiguous: copied once, in Rust
    # NumPy's sin and Rust's may round differently (each is within an ulp, and NumPy
    # may take a SIMD sin): allow a few ulp of the amplitude (one is 4e-25 m). Here, on
    # glibc, they are the same bits.
    np.testing.assert_allclose(heights, disk.heights, rtol=0, atol=1e-15 * 2e-9)
    ours = hdi.simulate(p, surface=heights, dx=disk.dx, dy=disk.dy)
    grid = hdi.simulate(p, surface=disk)
    # Heights one ulp apart at random nodes (np.nextafter either way) moved z1max by
    # at most 3e-13 of itself and these columns by 2e-12 of their largest value
    # (measured, three draws): the tolerances are some 300 times that, and a run over
    # other heights (an error of a wave's phase or amplitude) is far outside them.
    assert ours.z1max == pytest.approx(grid.z1max, rel=1e-10)
    for name in ("gap1_m", "z_m", "fz1_N"):
        scale = np.abs(grid.trajectory[name]).max()
        np.testing.assert_allclose(
            ours.trajectory[name], grid.trajectory[name], rtol=0, atol=1e-9 * scale, err_msg=name
        )
    # The analytic sinusoid (what a run of kind sinusoidal samples) differs from its
    # bicubic interpolation on 50 nodes a wave by some 1e-4 of the amplitude: the runs
    # differ by less (3.4e-6 of z1max measured).
    analytic = hdi.simulate(p)
    assert ours.z1max == pytest.approx(analytic.z1max, rel=1e-4)
    assert ours.z1max != analytic.z1max  # a grid run, not the analytic one


def test_bad_arrays_are_refused() -> None:
    p = hdi.Params(SHORT)
    with pytest.raises(hdi.ConfigError, match="2-D"):
        hdi.simulate(p, surface=np.zeros(16))
    heights = np.zeros((8, 8))
    heights[3, 5] = np.nan
    with pytest.raises(hdi.ConfigError, match="surface: .*(5, 3)|surface: .*NaN"):
        hdi.simulate(p, surface=heights)
    with pytest.raises(hdi.ConfigError, match="dx"):
        hdi.simulate(p, surface=np.zeros((8, 8)), dx=-1.0)
    with pytest.raises(TypeError):
        hdi.simulate(p, dx=1e-6)


def test_a_run_that_cannot_go_on_is_a_run_error() -> None:
    # One event in a 1 s window counts as chattering at the first landing.
    p = hdi.Params({**SHORT, "solver.chatter_max_events": 1, "solver.chatter_window": 1.0})
    with pytest.raises(hdi.RunError, match="chattering"):
        hdi.simulate(p)


def spin_rate(stop) -> float:
    """Iterations per second of a Python loop on this thread until ``stop()``."""
    spins = 0
    start = time.perf_counter()
    while not stop():
        spins += 1
    return spins / (time.perf_counter() - start)


def test_the_gil_is_released_while_a_run_integrates(short) -> None:
    p = short.replace({"solver.duration": 3e-4, "solver.settle_time": 1e-4})
    t_end = time.perf_counter() + 0.1
    alone = spin_rate(lambda: time.perf_counter() > t_end)
    done = threading.Event()
    t = threading.Thread(target=lambda: (hdi.simulate(p), done.set()))
    t.start()
    during = spin_rate(done.is_set)
    t.join()
    # With the GIL held by the run, this thread would spin only between the
    # interpreter's switches (a few % of the time).
    assert during > 0.3 * alone, (during, alone)
