"""Threads run simulations in parallel and give what a serial loop gives."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np

import hdi
from conftest import SHORT, bits


def test_threads_give_the_serial_results() -> None:
    params = [hdi.Params({**SHORT, "surface.seed": s, "surface.lambda_star": l})
              for s, l in [(1, 10), (2, 4), (3, 80), (4, 10)]]
    serial = [hdi.simulate(p) for p in params]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(hdi.simulate, params))
    for a, b in zip(serial, threaded):
        assert bits(a.z1max) == bits(b.z1max)
        sa, sb = dict(a.summary), dict(b.summary)
        sa.pop("wall_time"), sb.pop("wall_time")
        assert sa == sb
        for name in a.trajectory:
            np.testing.assert_array_equal(bits(a.trajectory[name]), bits(b.trajectory[name]))
    # Different seeds, different disks: the runs are not all the same one.
    assert len({r.z1max for r in serial}) > 1


def test_surfaces_in_threads_are_the_serial_ones() -> None:
    params = [hdi.Params({**SHORT, "surface.seed": s}) for s in (5, 6)]
    serial = [hdi.surface(p).heights for p in params]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = [d.heights for d in pool.map(hdi.surface, params)]
    for a, b in zip(serial, threaded):
        np.testing.assert_array_equal(bits(a), bits(b))
