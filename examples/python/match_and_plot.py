#!/usr/bin/env python3
"""Matches two scans with polarscan and draws the reference and the aligned current scan, raw and restored.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/match_and_plot.py --out match.png

Left: the raw scans, matched by PSM. Right: both scans after the scan restoration of Lee, Lee & Lee (2013)
(restored points in red), matched again. Without --ref/--cur it uses a bundled MIT CSAIL pair.
"""
import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import polarscan  # noqa: E402

PAIRS = pathlib.Path(__file__).resolve().parents[2] / "data" / "mit-csail" / "pairs"


def aligned(points, pose):
    """Points of the current scan in the reference frame: R(theta) p + t."""
    x, y, theta = pose
    c, s = math.cos(theta), math.sin(theta)
    return np.column_stack((c * points[:, 0] - s * points[:, 1] + x, s * points[:, 0] + c * points[:, 1] + y))


def draw(ax, title, ref, cur, pose, restored=None):
    ax.plot(ref.points[:, 0], ref.points[:, 1], ".", ms=2, color="tab:blue", label="reference")
    ax.plot(*aligned(np.asarray(cur.points), pose).T, ".", ms=2, color="tab:orange", label="current, aligned")
    if restored is not None:
        mask = restored.astype(bool)
        ax.plot(ref.points[mask, 0], ref.points[mask, 1], ".", ms=4, color="tab:red", label="restored")
    ax.plot(0, 0, "k^", ms=6, label="reference sensor")
    ax.set_title(title, fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7, loc="lower left")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ref", default=str(PAIRS / "mit-csail_00008_ref.pcd"), help="reference scan (PCD)")
    parser.add_argument("--cur", default=str(PAIRS / "mit-csail_00008_cur.pcd"), help="current scan (PCD)")
    parser.add_argument("--guess", default="0,0,0", help="x,y,theta [m,m,rad] of cur in ref")
    parser.add_argument("--interpolation", default="linear", help="linear|nearest|polynomial|cartesian")
    parser.add_argument("--out", default="match_and_plot.png", help="PNG to write")
    args = parser.parse_args()

    ref, cur = polarscan.read_pcd(args.ref), polarscan.read_pcd(args.cur)
    guess = tuple(float(v) for v in args.guess.split(","))
    matcher = polarscan.PolarScanMatcher()
    raw = matcher.match(ref, cur, guess=guess)
    ref_restored, ref_diagnostics = polarscan.restore(ref, interpolation=args.interpolation)
    cur_restored, _ = polarscan.restore(cur, interpolation=args.interpolation)
    restored = matcher.match(ref_restored, cur_restored, guess=guess)

    fig, axes = plt.subplots(1, 2, figsize=(12, 6))
    for ax, name, result in ((axes[0], "raw", raw), (axes[1], "restored", restored)):
        x, y, theta = result.pose
        print(f"{name:8s} x {x:.4f} m  y {y:.4f} m  theta {theta:.5f} rad  converged {result.converged}"
              f"  iterations {result.iterations}  {result.match_us:.0f} us{'' if result.converged else '  ' + result.reason}")
    draw(axes[0], f"raw: x {raw.pose[0]:.3f} m, y {raw.pose[1]:.3f} m, theta {math.degrees(raw.pose[2]):.2f} deg",
         ref, cur, raw.pose)
    draw(axes[1], f"restored ({args.interpolation}): x {restored.pose[0]:.3f} m, y {restored.pose[1]:.3f} m, "
         f"theta {math.degrees(restored.pose[2]):.2f} deg", ref_restored, cur_restored, restored.pose,
         ref_diagnostics.restored)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")
    return 0 if raw.converged and restored.converged else 1


if __name__ == "__main__":
    raise SystemExit(main())
