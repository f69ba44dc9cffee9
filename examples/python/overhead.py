"""What calling hdi from Python costs: the adaptive baseline run (σ = 1 nm, λ* = 10,
0.8 ms simulated; about 0.3 s, most of it building the disk) timed from Python and
from Rust, and two Python threads against one.

    cargo build --release --manifest-path crates/hdi-py/Cargo.toml --example rust_run
    python examples/python/overhead.py [--repeats 7]

- Python: ``hdi.simulate(p)`` in a fresh interpreter, after one warm-up run, timed
  with ``time.perf_counter`` around the call (the summary's JSON, the trajectory's
  NumPy arrays and the GIL's release included).
- Rust: ``hdi::run(&p)`` in a fresh process (``crates/hdi-py/examples/rust_run.rs``),
  after one warm-up run, timed with ``Instant`` around the call.

The two alternate, one pair after another, and each side's median is reported. Then,
in one interpreter, alternately: ``hdi._native.rust_wall_time(p)`` (the same work in
Rust, timed there: the disk, the run, its report and JSON) against ``hdi.simulate(p)``,
which isolates what the binding adds from the noise between processes. Last, one run
alone against two runs on two threads (the wall time until both finished), from
Python and from Rust (``rust_run N 2``), medians again.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

PYTHON_ONE = """
import time, hdi
p = hdi.Params({"solver.policy": "adaptive"})
hdi.simulate(p)
t = time.perf_counter(); run = hdi.simulate(p); wall = time.perf_counter() - t
print(wall, run.summary["wall_time"], run.z1max)
"""


def rust_once(binary: Path) -> float:
    out = subprocess.run([str(binary), "2"], capture_output=True, text=True, check=True).stdout
    return float(out.splitlines()[-1].split()[0])


def python_once() -> tuple[float, float]:
    out = subprocess.run(
        [sys.executable, "-c", PYTHON_ONE], capture_output=True, text=True, check=True
    ).stdout
    wall, inner, _ = out.split()
    return float(wall), float(inner)


def in_process(repeats: int) -> tuple[list[float], list[float]]:
    import hdi

    p = hdi.Params({"solver.policy": "adaptive"})
    hdi.simulate(p)
    rust, python = [], []
    for _ in range(repeats):
        rust.append(hdi._native.rust_wall_time(p))
        t = time.perf_counter()
        hdi.simulate(p)
        python.append(time.perf_counter() - t)
    return rust, python


def rust_threads(binary: Path, repeats: int, n: int) -> list[float]:
    out = subprocess.run(
        [str(binary), str(repeats + 1), str(n)], capture_output=True, text=True, check=True
    ).stdout
    return [float(line.split()[0]) for line in out.splitlines()[1:]]


def threads(repeats: int) -> tuple[list[float], list[float]]:
    import hdi

    p = hdi.Params({"solver.policy": "adaptive"})
    q = p.replace({"surface.seed": 2})
    hdi.simulate(p)
    one, two = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        hdi.simulate(p)
        one.append(time.perf_counter() - t)
        workers = [threading.Thread(target=hdi.simulate, args=(x,)) for x in (p, q)]
        t = time.perf_counter()
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        two.append(time.perf_counter() - t)
    return one, two


def main() -> None:
    repo = Path(__file__).resolve().parents[2]
    target = Path(os.environ.get("CARGO_TARGET_DIR", repo / "target"))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--rust", type=Path, default=target / "release" / "examples" / "rust_run")
    args = ap.parse_args()
    import hdi

    print(f"hdi {hdi.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f}")
    rust, python, inner = [], [], []
    for _ in range(args.repeats):
        rust.append(rust_once(args.rust))
        w, i = python_once()
        python.append(w)
        inner.append(i)
    r, p = statistics.median(rust), statistics.median(python)
    print(f"rust   hdi::run        median {r:.4f} s  ({', '.join(f'{x:.3f}' for x in rust)})")
    print(f"python hdi.simulate    median {p:.4f} s  ({', '.join(f'{x:.3f}' for x in python)})")
    print(f"python overhead        {100 * (p - r) / r:+.1f} % of the Rust run")
    d = [w - i for w, i in zip(python, inner)]
    print(f"python wall - summary wall_time: median {1e3 * statistics.median(d):.1f} ms "
          "(after the run: its report, its JSON, the arrays, dropping the disk)")
    rr, pp = in_process(args.repeats)
    r, p = statistics.median(rr), statistics.median(pp)
    pairs = statistics.median([b - a for a, b in zip(rr, pp)])
    print(f"in one interpreter: rust_wall_time median {r:.4f} s, hdi.simulate median {p:.4f} s: "
          f"{100 * (p - r) / r:+.2f} %; per pair {1e3 * pairs:+.2f} ms")
    one, two = threads(args.repeats)
    o, t = statistics.median(one), statistics.median(two)
    print(f"python: one run alone          median {o:.4f} s")
    print(f"python: two runs, two threads  median {t:.4f} s  = {t / o:.2f} x one run")
    o, t = (statistics.median(rust_threads(args.rust, args.repeats, n)) for n in (1, 2))
    print(f"rust:   one run alone          median {o:.4f} s")
    print(f"rust:   two runs, two threads  median {t:.4f} s  = {t / o:.2f} x one run")
    print(f"load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
