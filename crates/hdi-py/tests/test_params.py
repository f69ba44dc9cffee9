"""hdi.Params: the command line's dotted keys, its values and its one-line errors."""

from __future__ import annotations

import copy
import pickle
import struct

import numpy as np
import pytest

import hdi


def test_baseline_and_calibrated_are_the_command_lines(cli) -> None:
    assert hdi.baseline() == hdi.Params()
    assert hdi.baseline().to_toml() == cli("params").stdout
    assert hdi.calibrated().to_toml() == cli("params", "--preset", "calibrated").stdout
    assert hdi.calibrated().changes() == {
        "slider.mass": 1e-7,
        "contact.damping_ratio": 0.05,
        "contact.friction": 0.1,
    }
    assert hdi.fitted().to_toml() == cli("params", "--preset", "fitted").stdout
    assert hdi.fitted()["contact.damping_mass"] == 3.86e-7
    assert hdi.no_tip().to_toml() == cli("params", "--preset", "no-tip").stdout
    assert hdi.no_tip()["contact.friction"] == 6.802538128647738e-2


def test_keys_are_those_of_hdi_params() -> None:
    keys = hdi.Params.keys()
    assert keys[0] == "slider.mass" and "surface.rms" in keys and "solver.policy" in keys
    p = hdi.baseline()
    assert list(p) == keys and len(p) == len(keys)
    assert list(p.to_dict()) == keys
    assert "surface.rms" in p and "slider.pads[2].y" in p
    assert "surface.rmz" not in p and "slider.pads[3].x" not in p
    doc = hdi.Params.describe("surface.rms")
    assert "[m]" in doc and "Baseline 1 nm" in doc


def test_values_read_and_write_back_to_the_same_bits() -> None:
    p = hdi.baseline()
    for key, value in [
        ("surface.rms", 1.5e-9),
        ("disk.velocity", 0.1 + 0.2),
        ("surface.dx", 2.000000000000001e-6),
        ("contact.friction", 5e-324),  # the smallest subnormal
    ]:
        p[key] = value
        got = p[key]
        assert type(got) is float
        assert struct.pack("<d", got) == struct.pack("<d", value), key
    # NumPy scalars and integers for float keys.
    p["contact.friction"] = np.float64(0.25)
    p["suspension.stiffness"] = 25
    p["lubricant.surface_energy"] = np.float32(0.5)
    assert p["contact.friction"] == 0.25
    assert p["suspension.stiffness"] == 25.0 and type(p["suspension.stiffness"]) is float
    assert p["lubricant.surface_energy"] == 0.5
    p["surface.seed"] = np.int64(7)
    assert p["surface.seed"] == 7 and type(p["surface.seed"]) is int
    # Enums by word, booleans, paths.
    p["solver.policy"] = "adaptive"
    p["surface.acf"] = "gaussian"
    p["solver.land_on_cells"] = False
    assert (p["solver.policy"], p["surface.acf"], p["solver.land_on_cells"]) == (
        "adaptive",
        "gaussian",
        False,
    )


def test_pads_by_index_and_whole() -> None:
    p = hdi.baseline()
    p["slider.pads[1].y"] = 0.45e-3
    assert p["slider.pads[1].y"] == 0.45e-3
    assert p["slider.pads"][1] == {"x": 0.25e-3, "y": 0.45e-3}
    pads = [{"x": -0.6e-3, "y": 0.0}, {"x": 0.3e-3, "y": 0.4e-3}, {"x": 0.3e-3, "y": -0.4e-3}]
    p["slider.pads"] = pads
    assert p["slider.pads"] == pads


def test_none_unsets_an_optional_key() -> None:
    p = hdi.baseline()
    assert p["slider.inertia_pitch"] is None
    p["slider.inertia_pitch"] = 1e-12
    assert p["slider.inertia_pitch"] == 1e-12
    p["slider.inertia_pitch"] = None
    assert p["slider.inertia_pitch"] is None and p == hdi.baseline()
    with pytest.raises(hdi.ConfigError, match="slider.mass.*not one"):
        p["slider.mass"] = None


def test_set_is_all_or_nothing() -> None:
    p = hdi.baseline()
    p.set({"surface.rms": 2e-9}, **{"disk.velocity": 20})
    assert (p["surface.rms"], p["disk.velocity"]) == (2e-9, 20.0)
    before = p.copy()
    with pytest.raises(hdi.ConfigError):
        p.set({"surface.rms": 3e-9, "slider.mass": -1.0})
    assert p == before
    # Keys that only fit together are given together.
    p.set({"solver.duration": 1e-4, "solver.settle_time": 5e-5})
    q = p.replace({"surface.seed": 9})
    assert q["surface.seed"] == 9 and p["surface.seed"] == 1


# (key, value) pairs the command line refuses, with the exception they raise here.
BAD = [
    ("slider.mas", 1.0, hdi.UnknownKeyError),
    ("nonsense", 1.0, hdi.UnknownKeyError),
    ("slider.pads[5].x", 0.0, hdi.UnknownKeyError),
    ("slider.pads[0].z", 0.0, hdi.UnknownKeyError),
    ("slider.mass", -1.0, hdi.ConfigError),
    ("slider.mass", "heavy", hdi.ConfigError),
    ("solver.policy", "fast", hdi.ConfigError),
    ("surface.rms", float("nan"), hdi.ConfigError),
    ("solver.settle_time", 1.0, hdi.ConfigError),
    ("contact.slider_poisson", 0.7, hdi.ConfigError),
    ("slider.pads[2].x", 0.25e-3, None),  # fine alone
]


@pytest.mark.parametrize("key,value,kind", BAD)
def test_errors_are_the_command_lines(cli, key, value, kind) -> None:
    arg = hdi._native.set_args({key: value})[0]
    r = cli("params", "--set", arg, check=False)
    if kind is None:
        assert r.returncode == 0
        hdi.baseline()[key] = value
        return
    assert r.returncode == 2
    prefix = f"error: --set {arg}: "
    assert r.stderr.startswith(prefix) and r.stderr.count("\n") == 1, r.stderr
    expected = r.stderr[len(prefix) :].rstrip("\n")
    p = hdi.baseline()
    with pytest.raises(kind) as e:
        p[key] = value
    assert str(e.value) == expected
    assert isinstance(e.value, ValueError)
    if kind is hdi.UnknownKeyError:
        assert isinstance(e.value, KeyError)
        with pytest.raises(KeyError) as g:
            p[key]
        assert str(g.value) == expected
    assert p == hdi.baseline()


def test_a_value_of_no_config_type_is_a_type_error() -> None:
    with pytest.raises(TypeError, match="surface.rms"):
        hdi.baseline()["surface.rms"] = object()
    with pytest.raises(hdi.ConfigError, match="range of a config integer"):
        hdi.baseline()["surface.seed"] = 2**64


def test_a_seed_past_what_toml_holds_is_kept() -> None:
    # Half of a study's run seeds are above 2^63 - 1, where TOML integers stop.
    p = hdi.baseline()
    p["surface.seed"] = 2**64 - 1
    p["surface.rms"] = 2e-9
    assert p["surface.seed"] == 2**64 - 1 and p.to_dict()["surface.seed"] == 2**64 - 1
    assert p.changes() == {"surface.rms": 2e-9, "surface.seed": 2**64 - 1}
    assert pickle.loads(pickle.dumps(p)) == p
    with pytest.raises(hdi.ConfigError, match="2\\^63"):
        p.to_toml()
    p["surface.seed"] = 3
    assert p.to_toml() == hdi.Params({"surface.rms": 2e-9, "surface.seed": 3}).to_toml()


def test_config_files_read_as_the_command_line_reads_them(tmp_path, cli) -> None:
    p = hdi.Params({"surface.rms": 1.5e-9, "solver.policy": "adaptive", "slider.pads[1].y": 4.5e-4})
    path = tmp_path / "run.toml"
    path.write_text(p.to_toml())
    assert hdi.Params.from_toml(path) == p
    assert cli("params", "--config", path).stdout == p.to_toml()
    # Over another base.
    short = tmp_path / "short.toml"
    short.write_text("[solver]\nduration = 1e-4\nsettle_time = 5e-5\n")
    q = hdi.Params.from_toml(short, base=hdi.calibrated())
    assert q["slider.mass"] == 1e-7 and q["solver.duration"] == 1e-4
    # A bad line: the command line's message, path and line included.
    bad = tmp_path / "bad.toml"
    bad.write_text("[slider]\nmass = 2e-6\n\n[solver]\nsettle = 0\n")
    r = cli("params", "--config", bad, check=False)
    assert r.returncode == 2
    with pytest.raises(hdi.UnknownKeyError) as e:
        hdi.Params.from_toml(bad)
    assert f"error: {e.value}\n" == r.stderr
    assert f"{bad}:5" in str(e.value)


def test_dicts_copies_and_pickles_round_trip() -> None:
    p = hdi.Params({"surface.rms": 1.5e-9, "slider.inertia_roll": 1e-12, "surface.kind": "sinusoidal"})
    d = p.to_dict()
    assert d["surface.rms"] == 1.5e-9 and d["slider.inertia_pitch"] is None
    assert hdi.Params(d) == p
    assert pickle.loads(pickle.dumps(p)) == p
    for q in (p.copy(), copy.copy(p), copy.deepcopy(p)):
        assert q == p
        q["surface.rms"] = 1e-9
        assert p["surface.rms"] == 1.5e-9
    assert eval(repr(p), {"hdi": hdi}) == p
    assert repr(hdi.baseline()) == "hdi.Params()"
