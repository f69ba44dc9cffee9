"""Ctrl-C stops a long run (and a study) within a fraction of a second.

Each test starts a Python process that runs for many seconds, sends it SIGINT once
it is integrating, and measures how long it takes to raise KeyboardInterrupt.
"""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

import hdi

pytestmark = pytest.mark.skipif(sys.platform == "win32", reason="SIGINT to a child process")

#: How late the KeyboardInterrupt may come after the signal [s]: the run looks at
#: Python's signals every 50 ms (and stops at the end of that step), so 0.5 s is ten
#: periods, room for a loaded machine that deschedules the child; a run that did not
#: look would finish its seconds of work and miss it by far.
LATENCY = 0.5


def interrupt(code: str, after: float, cwd: Path, ready=lambda: True) -> tuple[float, str]:
    """Runs ``code`` in a new interpreter; once it prints ``go`` and ``ready()`` holds,
    waits ``after`` seconds and sends SIGINT. Returns the seconds until it printed
    ``interrupted <time>`` and its output."""
    proc = subprocess.Popen(
        [sys.executable, "-c", textwrap.dedent(code)],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        cwd=cwd,
    )
    assert proc.stdout is not None
    line = proc.stdout.readline()
    assert line.strip() == "go", line + proc.stdout.read()
    deadline = time.monotonic() + 120
    while not ready():
        assert proc.poll() is None and time.monotonic() < deadline, "never ready"
        time.sleep(0.02)
    time.sleep(after)
    sent = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 3, out
    stamp = [l for l in out.splitlines() if l.startswith("interrupted ")]
    assert stamp, out
    return float(stamp[0].split()[1]) - sent, out


def test_ctrl_c_stops_a_run(tmp_path) -> None:
    # The paper's fixed steps over the baseline's 0.8 ms: several seconds of run; a
    # slow disk (1 m/s) keeps its grid small, so that the run starts at once.
    latency, out = interrupt(
        """
        import sys, time, hdi
        p = hdi.Params({"disk.velocity": 1.0})
        print("go", flush=True)
        try:
            hdi.simulate(p)
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
            sys.exit(3)
        print("finished", flush=True)
        """,
        after=1.5,
        cwd=tmp_path,
    )
    assert latency < LATENCY, out


def test_ctrl_c_stops_a_study_and_it_resumes(tmp_path, cli) -> None:
    config = tmp_path / "study.toml"
    config.write_text(
        textwrap.dedent(
            """
            [design]
            kind = "grid"
            seed = 3
            factor = "lambda_star"
            levels = [4, 10, 80]
            replicates = 2

            [solver]
            duration = 1e-4
            settle_time = 5e-5
            """
        )
    )
    latency, out = interrupt(
        f"""
        import sys, time, hdi
        print("go", flush=True)
        try:
            hdi.study({str(config)!r}, "out", threads=1)
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
            sys.exit(3)
        print("finished", flush=True)
        """,
        after=0.3,
        cwd=tmp_path,
        ready=lambda: (tmp_path / "out" / "runs.csv").exists()
        and len((tmp_path / "out" / "runs.csv").read_text().splitlines()) >= 2,
    )
    assert latency < LATENCY, out
    done = hdi.read_study(tmp_path / "out")
    # Only finished runs are recorded: the one cut short runs again on resume.
    assert 0 < len(done) < 6 and set(done.runs["status"]) == {"ok"}, done.runs
    r = cli("study", "--config", config, "--out", tmp_path / "out", "--quiet")
    assert f"{len(done)} already done" in r.stderr
    assert len(hdi.read_study(tmp_path / "out")) == 6
