#!/usr/bin/env python3
"""Runs SLAM on a laser log with polarscan and draws the occupancy grid with the trajectory over it.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/slam_and_plot.py --out slam.png

Without --log it maps the whole MIT CSAIL log bundled in data/ (1988 scans, a few seconds) with the main job's
settings (scripts/slam-main-job.sh: the interlaced SICK LMS200's returns deskewed). The map is grey (black
occupied, white free, mid grey unknown), the trajectory blue, the accepted loop closures red.
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import polarscan  # noqa: E402

LOG = pathlib.Path(__file__).resolve().parents[2] / "data" / "mit-csail" / "mit-csail_FLASER.clf.gz"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", default=str(LOG), help="CARMEN log (plain or .gz), or a ROS bag with --topic")
    parser.add_argument("--topic", help="sensor_msgs/LaserScan topic of a ROS bag")
    parser.add_argument("--scan-timing", default="6.67,13.33",
                        help="SWEEP,INTERLACE [ms] of the scanner, as polarscan slam --scan-timing (0,0: at once)")
    parser.add_argument("--out", default="slam_and_plot.png", help="PNG to write")
    args = parser.parse_args()

    slam = polarscan.slam_log(args.log, topic=args.topic, scan_timing=args.scan_timing)
    trajectory, keyframes, grid = slam.trajectory, slam.keyframes, slam.map()
    stats = slam.stats
    print(f"{stats['scans']} scans, {stats['keyframes']} keyframes, {len(slam.closures)} loop closures, "
          f"map {grid.shape[1]} x {grid.shape[0]} cells of {grid.resolution} m at ({grid.origin[0]:.2f}, "
          f"{grid.origin[1]:.2f}) m")

    left, right, bottom, top = grid.extent
    fig, ax = plt.subplots(figsize=(12, 12 * (top - bottom) / (right - left) + 0.6))
    ax.imshow(grid.image, cmap="gray", vmin=0, vmax=255, extent=grid.extent, interpolation="nearest")
    for c in slam.closures:
        ends = keyframes[[c.from_keyframe, c.to_keyframe]]
        ax.plot(ends[:, 1], ends[:, 2], color="tab:red", lw=0.6, alpha=0.7)
    ax.plot(trajectory[:, 1], trajectory[:, 2], color="tab:blue", lw=1.0, label="trajectory")
    ax.plot(*trajectory[0, 1:3], "go", ms=6, label="start")
    ax.plot([], [], color="tab:red", lw=0.6, label="loop closures")
    ax.set_title(f"{pathlib.Path(args.log).name}: polarscan SLAM, {stats['scans']} scans, "
                 f"{len(slam.closures)} loop closures", fontsize=10)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
