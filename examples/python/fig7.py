"""The paper's Fig. 7 from Python: pad 1's bouncing height over the disk for the
nondimensional correlation lengths λ* = 80, 10 and 4 (the baseline, σ = 1 nm, seed 1,
the adaptive step policy), drawn with matplotlib.

    pip install ./crates/hdi-py matplotlib
    python examples/python/fig7.py                 # writes docs/fig7-python.png
    python examples/python/fig7.py --preset calibrated --out fig7-calibrated.png

The three runs go to two threads (the GIL is released while a run integrates), and
each is the run of ``hdi simulate --set surface.lambda_star=… --set
solver.policy=adaptive``, bit for bit. Without matplotlib the script prints the table
only.
"""

from __future__ import annotations

import argparse
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

import hdi

CASES = (80.0, 10.0, 4.0)
#: Colours of the regimes, in the order of hdi.REGIMES.
COLOURS = ("tab:blue", "tab:green", "tab:red", "tab:orange")


def main() -> None:
    here = Path(__file__).resolve().parent
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--preset", choices=("baseline", "calibrated"), default="baseline")
    ap.add_argument("--seed", type=int, default=1, help="seed of the random disk")
    ap.add_argument("--out", type=Path, default=here.parents[1] / "docs" / "fig7-python.png")
    args = ap.parse_args()

    base = hdi.baseline() if args.preset == "baseline" else hdi.calibrated()
    base.set({"solver.policy": "adaptive", "surface.seed": args.seed})
    params = [base.replace({"surface.lambda_star": lam}) for lam in CASES]
    with ThreadPoolExecutor(max_workers=2) as pool:
        runs = list(pool.map(hdi.simulate, params))

    h = base["lubricant.thickness"]
    print(f"{args.preset}, seed {args.seed}, film thickness h = {h * 1e9:g} nm")
    print(" λ*   z1max [nm]   max contact pressure [MPa]   pad 1 in contact [%]   run [s]")
    for lam, run in zip(CASES, runs):
        s = run.summary
        contact = s["pads"][0]["regime_fractions"]["contacting"]
        print(
            f"{lam:4g}   {s['z1max'] * 1e9:10.3f}   {s['max_contact_pressure'] * 1e-6:26.1f}"
            f"   {100 * contact:20.1f}   {s['wall_time']:7.2f}"
        )

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.collections import LineCollection
        from matplotlib.lines import Line2D
    except ImportError:
        print("matplotlib is not installed (pip install matplotlib): no figure drawn")
        return

    fig, axes = plt.subplots(len(CASES), 1, figsize=(9, 8), sharex=True)
    for ax, lam, run in zip(axes, CASES, runs):
        tr = run.trajectory
        settle = run.summary["window_start"]
        window = tr["t_s"] >= settle
        t = tr["t_s"][window] * 1e6  # µs
        gap = tr["gap1_m"][window] * 1e9  # nm
        regime = tr["regime1"][window].astype(int)
        # Pad 1's gap above the disk, coloured by its regime.
        points = np.column_stack([t, gap])
        segments = list(np.stack([points[:-1], points[1:]], axis=1))
        lines = LineCollection(segments, colors=[COLOURS[r] for r in regime[:-1]], linewidths=0.8)
        ax.add_collection(lines)
        ax.axhline(0.0, color="0.3", linewidth=0.6)
        ax.axhline(h * 1e9, color="0.3", linewidth=0.6, linestyle="--")
        z1 = run.summary["z1max"] * 1e9
        ax.plot(run.summary["z1max_time"] * 1e6, z1, "kv", markersize=5)
        ax.set_xlim(t[0], t[-1])
        lo, hi = min(gap.min(), -1.0), max(gap.max(), h * 1e9)
        ax.set_ylim(lo - 0.05 * (hi - lo), hi + 0.12 * (hi - lo))
        ax.set_ylabel("gap of pad 1 [nm]")
        ax.set_title(f"λ* = {lam:g}: z1max = {z1:.2f} nm", fontsize=10, loc="left")
    axes[-1].set_xlabel("time [µs]")
    handles = [Line2D([], [], color=c, label=r) for c, r in zip(COLOURS, hdi.REGIMES)]
    handles.append(Line2D([], [], color="0.3", linestyle="--", label="film surface (h)"))
    fig.legend(
        handles=handles, loc="upper left", bbox_to_anchor=(0.01, 0.965), ncol=5, fontsize=8, frameon=False
    )
    fig.suptitle(
        f"Fig. 7: pad 1 bouncing over the random disk ({args.preset}, σ = "
        f"{base['surface.rms'] * 1e9:g} nm, seed {args.seed}; hdi {hdi.__version__})",
        fontsize=10,
        x=0.01,
        y=0.99,
        ha="left",
    )
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
