"""What calling hdi from Python costs: the adaptive baseline run (σ = 1 nm, λ* = 10,
0.8 ms simulated, the disk built included; a fraction of a second) timed from Python
and from Rust, and two runs on two Python threads against one run.

    cargo build --release --manifest-path crates/hdi-py/Cargo.toml --example rust_run
    python examples/python/overhead.py [--repeats 11]

Every comparison interleaves its two sides (A, B, A, B, …) so that a change of the
machine's load reaches both alike, and reports each side's best (the least
disturbed) and median:

1. In one interpreter: ``hdi._native.rust_wall_time(p)`` (the work of
   ``hdi.simulate`` timed inside Rust: the disk, the run, its report and JSON)
   against ``hdi.simulate(p)`` timed around the call in Python (the arrays, the dict
   of the summary, the GIL's release included); and the CPU time of the calling
   thread around each call (``time.thread_time``: the run stays on that thread),
   which waiting for a core does not inflate.
2. In fresh processes, after one warm-up run each: ``hdi.simulate(p)`` against
   ``hdi::run(&p)`` (``crates/hdi-py/examples/rust_run.rs``, timed with ``Instant``).
3. Threads, from Python: one run alone against two runs (seeds 1 and 2) on two
   ``threading.Thread`` s, the wall time until both finished, with the process's CPU
   time over the wall time of each (how many cores it kept busy: a GIL held by the
   runs would keep the two threads at the one run's figure); the same from Rust
   (``rust_run 2 1`` against ``rust_run 2 2``, the second line of each).

The load average (``os.getloadavg``) is printed before and after: on a shared machine
the wall times mean little without it.
"""

from __future__ import annotations

import argparse
import os
import resource
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Callable, Dict, List, Tuple

PYTHON_ONE = """
import time, hdi
p = hdi.Params({"solver.policy": "adaptive"})
hdi.simulate(p)
t = time.perf_counter(); run = hdi.simulate(p); wall = time.perf_counter() - t
print(wall, run.z1max)
"""


def children_cpu() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def rust_once(binary: Path, threads: int) -> Tuple[float, float]:
    """Wall time of the second of two runs (on ``threads`` threads) [s], and the CPU
    time of the whole process [s]."""
    cpu = children_cpu()
    out = subprocess.run(
        [str(binary), "2", str(threads)], capture_output=True, text=True, check=True
    ).stdout
    return float(out.splitlines()[-1].split()[0]), children_cpu() - cpu


def python_once() -> float:
    out = subprocess.run(
        [sys.executable, "-c", PYTHON_ONE], capture_output=True, text=True, check=True
    ).stdout
    return float(out.split()[0])


def interleaved(
    repeats: int, a: Callable[[], float], b: Callable[[], float]
) -> Tuple[List[float], List[float]]:
    xs, ys = [], []
    for _ in range(repeats):
        xs.append(a())
        ys.append(b())
    return xs, ys


def show(label: str, xs: List[float]) -> str:
    return f"{label:<34} best {min(xs):.4f} s  median {statistics.median(xs):.4f} s"


def main() -> None:
    repo = Path(__file__).resolve().parents[2]
    target = Path(os.environ.get("CARGO_TARGET_DIR", repo / "target"))
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeats", type=int, default=11)
    ap.add_argument("--rust", type=Path, default=target / "release" / "examples" / "rust_run")
    args = ap.parse_args()
    import hdi

    n = args.repeats
    print(f"hdi {hdi.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f}, {n} repeats")
    p = hdi.Params({"solver.policy": "adaptive"})
    q = p.replace({"surface.seed": 2})
    hdi.simulate(p)

    cpu: Dict[str, List[float]] = {"rust": [], "python": []}

    def in_rust() -> float:
        c = time.thread_time()
        wall = hdi._native.rust_wall_time(p)
        cpu["rust"].append(time.thread_time() - c)
        return wall

    def simulate() -> float:
        c, t = time.thread_time(), time.perf_counter()
        hdi.simulate(p)
        wall = time.perf_counter() - t
        cpu["python"].append(time.thread_time() - c)
        return wall

    rust, python = interleaved(n, in_rust, simulate)
    print("1. one interpreter")
    for what, xs, ys in [("wall", rust, python), ("CPU of the thread", cpu["rust"], cpu["python"])]:
        pairs = [b - a for a, b in zip(xs, ys)]
        print(f"  {what}:")
        print("    " + show("rust_wall_time (work in Rust)", xs))
        print("    " + show("hdi.simulate (around the call)", ys))
        print(f"    Python - Rust: best {100 * (min(ys) - min(xs)) / min(xs):+.2f} %, "
              f"median of the pairs {1e3 * statistics.median(pairs):+.2f} ms "
              f"({100 * statistics.median(pairs) / statistics.median(xs):+.2f} %)")

    rust, python = interleaved(n, lambda: rust_once(args.rust, 1)[0], python_once)
    print("2. fresh processes")
    print("  " + show("rust: hdi::run", rust))
    print("  " + show("python: hdi.simulate", python))
    print(f"  Python - Rust: best {100 * (min(python) - min(rust)) / min(rust):+.2f} %, "
          f"medians {100 * (statistics.median(python) - statistics.median(rust)) / statistics.median(rust):+.2f} %")

    def one() -> Tuple[float, float]:
        c, t = time.process_time(), time.perf_counter()
        hdi.simulate(p)
        return time.perf_counter() - t, time.process_time() - c

    def two() -> Tuple[float, float]:
        workers = [threading.Thread(target=hdi.simulate, args=(x,)) for x in (p, q)]
        c, t = time.process_time(), time.perf_counter()
        for w in workers:
            w.start()
        for w in workers:
            w.join()
        return time.perf_counter() - t, time.process_time() - c

    print("3. threads")
    for side, f1, f2 in [
        ("python", one, two),
        ("rust", lambda: rust_once(args.rust, 1), lambda: rust_once(args.rust, 2)),
    ]:
        ones, twos = [], []
        for _ in range(n):
            ones.append(f1())
            twos.append(f2())
        w1, w2 = [w for w, _ in ones], [w for w, _ in twos]
        print("  " + show(f"{side}: one run", w1))
        print("  " + show(f"{side}: two runs on two threads", w2))
        extra = ""
        if side == "python":
            busy1 = statistics.median([c / w for w, c in ones])
            busy2 = statistics.median([c / w for w, c in twos])
            extra = (f"; process CPU/wall: one run {busy1:.2f} cores, two threads "
                     f"{busy2:.2f} cores (medians)")
        print(f"  {side}: two / one: best {min(w2) / min(w1):.2f}, "
              f"medians {statistics.median(w2) / statistics.median(w1):.2f}{extra}")
    print(f"load average {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
