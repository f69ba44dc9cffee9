"""hdi.study: the study of `hdi study`, whose folders the two resume."""

from __future__ import annotations

import json
import textwrap

import numpy as np
import pytest

import hdi
from conftest import bits

CONFIG = """
[design]
kind = "grid"
seed = 8
factor = "lambda_star"
levels = [4, 10, 40]
by = "rms"
by_levels = [1, 2]
replicates = 1

[solver]
policy = "adaptive"
duration = 2e-4
settle_time = 5e-5
"""


@pytest.fixture
def config(tmp_path):
    path = tmp_path / "grid.toml"
    path.write_text(textwrap.dedent(CONFIG))
    return path


def read_rows(path):
    """runs.csv without its wall_time column."""
    lines = path.read_text().splitlines()
    header = lines[0].split(",")
    keep = [i for i, h in enumerate(header) if h != "wall_time"]
    return [[row.split(",")[i] for i in keep] for row in lines]


def test_a_study_is_the_command_lines(tmp_path, cli, config) -> None:
    res = hdi.study(config, tmp_path / "py", threads=2)
    assert (res.run.design_runs, res.run.ran, res.run.ok, res.run.failed) == (6, 6, 6, 0)
    cli("study", "--config", config, "--out", tmp_path / "cli", "--threads", "2", "--quiet")
    for name in ("study.json", "regression.json", "regression.md", "grid.svg", "coefficients.svg"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    assert read_rows(tmp_path / "py" / "runs.csv") == read_rows(tmp_path / "cli" / "runs.csv")
    runs = res.runs
    assert len(res) == 6 and list(runs["index"]) == list(range(6))
    assert runs["index"].dtype == np.int64 and runs["seed"].dtype == np.uint64
    assert set(runs["status"]) == {"ok"} and runs["z1max"].dtype == np.float64
    np.testing.assert_array_equal(np.unique(runs["lambda_star"]), [4.0, 10.0, 40.0])
    np.testing.assert_array_equal(np.unique(runs["rms"]), [1e-9, 2e-9])
    # Each run is the run of hdi.simulate with its parameters.
    assert res.params["solver.duration"] == 2e-4
    for k in (0, 4):
        p = res.run_params(k)
        assert p["surface.seed"] == int(runs["seed"][k]) and p["surface.rms"] == runs["rms"][k]
        assert bits(hdi.simulate(p).z1max) == bits(runs["z1max"][k])
    assert res.regression is not None
    assert res.regression == json.loads((tmp_path / "cli" / "regression.json").read_text())
    assert res.manifest["design"]["kind"] == "grid"


def test_python_and_the_command_line_resume_each_others_studies(tmp_path, cli, config) -> None:
    out = tmp_path / "shared"
    first = hdi.study(config, out, shard="0/2")
    assert (first.run.shard_runs, first.run.ran) == (3, 3) and first.regression is None
    r = cli("study", "--config", config, "--out", out, "--quiet")
    assert "3 already done, 3 ran" in r.stderr
    again = hdi.study(config, out, shard=(1, 2))
    assert (again.run.skipped, again.run.ran) == (3, 0) and len(again) == 6
    assert again.regression is not None
    # And the other way round.
    out2 = tmp_path / "other"
    cli("study", "--config", config, "--out", out2, "--shard", "1/2", "--quiet")
    res = hdi.study(config, out2)
    assert (res.run.skipped, res.run.ran) == (3, 3)
    assert read_rows(out / "runs.csv") == read_rows(out2 / "runs.csv")


def test_a_preset_and_sets_are_the_command_lines(tmp_path, cli, config) -> None:
    sets = {"contact.friction": 0.2}
    res = hdi.study(config, tmp_path / "py", preset="calibrated", sets=sets, shard="0/3")
    cli("study", "--config", config, "--preset", "calibrated", *cli.sets(sets), "--shard", "0/3",
        "--out", tmp_path / "cli", "--quiet")
    assert (tmp_path / "py" / "study.json").read_bytes() == (tmp_path / "cli" / "study.json").read_bytes()
    assert read_rows(tmp_path / "py" / "runs.csv") == read_rows(tmp_path / "cli" / "runs.csv")
    assert res.manifest["base"]["slider"]["mass"] == 1e-7


def test_bad_input_is_refused_as_the_command_line_refuses_it(tmp_path, cli, config) -> None:
    hdi.study(config, tmp_path / "a", shard="0/6")
    with pytest.raises(hdi.ConfigError, match="holds another study.*slider.mass"):
        hdi.study(config, tmp_path / "a", shard="0/6", sets={"slider.mass": 2e-6})
    sets = {"surface.lambda_star": 4}
    with pytest.raises(hdi.ConfigError) as e:
        hdi.study(config, tmp_path / "b", sets=sets)
    arg = hdi._native.set_args(sets)[0]
    r = cli("study", "--config", config, "--set", arg, "--out", tmp_path / "c", check=False)
    assert r.returncode == 2 and r.stderr == f"error: --set {arg}: {e.value}\n"
    with pytest.raises(hdi.ConfigError, match="shard"):
        hdi.study(config, tmp_path / "b", shard="2/2")
    with pytest.raises(hdi.ConfigError, match="preset"):
        hdi.study(config, tmp_path / "b", preset="fast")
    with pytest.raises(hdi.StudyError):
        hdi.read_study(tmp_path / "nothing")


def test_a_design_level_the_model_refuses_is_bad_input_before_any_run(tmp_path, cli, config) -> None:
    # rms = 1e300 nm is far too rough for the model: refused up front, with the
    # command line's message, and no folder of failed runs is made.
    text = config.read_text().replace("by_levels = [1, 2]", "by_levels = [1, 1e300]")
    config.write_text(text)
    with pytest.raises(hdi.ConfigError, match="of the design: surface.rms") as e:
        hdi.study(config, tmp_path / "py")
    r = cli("study", "--config", config, "--out", tmp_path / "cli", "--quiet", check=False)
    assert r.returncode == 2 and r.stderr == f"error: {e.value}\n"
    assert not (tmp_path / "py").exists()
    with pytest.raises(hdi.ConfigError, match="threads is out of range"):
        hdi.study(config, tmp_path / "py", threads=0)
