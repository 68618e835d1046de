"""Slam, odometry and slam_log: the CLI's trajectory and map on the bundled logs (its files byte for byte), the
same bit for bit from Slam.add scan by scan, keywords as the CLI's flags with its errors, the map as arrays."""
import numpy as np
import pytest

import polarscan
from conftest import DATA_DIR, shared_file

MIT_LOG = DATA_DIR / "mit-csail" / "mit-csail_FLASER.clf.gz"
MIT_EXTRACT = DATA_DIR / "mit-csail" / "mit-csail_extract.clf"
RADISH = DATA_DIR / "radish-corrected" / "csail-corrected_extract.log.gz"
TIMING = "6.67,13.33"  # the interlaced LMS200's, as scripts/slam-main-job.sh runs the MIT CSAIL log


@pytest.fixture(scope="module")
def cli_run(cli, tmp_path_factory):
    """Runs `polarscan COMMAND ARGS... --out DIR --quiet` and returns DIR."""
    def run(command, *args):
        out = tmp_path_factory.mktemp(command)
        done = cli(command, *args, "--out", out, "--quiet")
        assert done.returncode == 0, done.stderr
        return out

    return run


@pytest.fixture(scope="module")
def mit_slam():
    return polarscan.slam_log(str(MIT_LOG), scan_timing=TIMING)


def cli_error(cli, command, *args):
    """The message of `polarscan COMMAND ARGS...`, which must fail with exit status 2 (bad input)."""
    done = cli(command, *args)
    assert done.returncode == 2, done.stdout + done.stderr
    prefix = f"polarscan {command}: error: "
    assert done.stderr.startswith(prefix), done.stderr
    return done.stderr[len(prefix):].strip()


def assert_cli_files(run, out, with_map=True):
    """`run`'s trajectory and map are what `polarscan slam|odometry --out OUT` wrote, byte for byte."""
    # slam/src/trajectory.cpp's format: t x y theta and the scan index (the row, one per scan of the log)
    rows = ["%.6f\t%.9f\t%.9f\t%.9f\t%d" % (*row, i) for i, row in enumerate(run.trajectory)]
    assert rows == [line for line in (out / "trajectory.tsv").read_text().splitlines() if not line.startswith("#")]
    if not with_map:
        return
    grid = run.map()
    pgm = (out / "map.pgm").read_bytes()
    header = f"P5\n{grid.shape[1]} {grid.shape[0]}\n255\n".encode()
    assert pgm == header + grid.image.tobytes()
    yaml = (out / "map.yaml").read_text()
    assert f"resolution: {grid.resolution:.6f}\norigin: [{grid.origin[0]:.6f}, {grid.origin[1]:.6f}, 0.0]\n" in yaml


def test_slam_log_gives_the_cli_trajectory_and_map(mit_slam, cli_run):
    out = cli_run("slam", MIT_LOG, "--scan-timing", TIMING)
    assert mit_slam.trajectory.shape == (1988, 4)
    assert mit_slam.stats["closures_accepted"] == len(mit_slam.closures) > 10
    assert_cli_files(mit_slam, out)


def test_slam_add_scan_by_scan_is_slam_log_bit_for_bit(mit_slam):
    slam = polarscan.Slam(scan_timing=TIMING)
    for m in polarscan.read_carmen(str(MIT_LOG)):
        if m.type in ("FLASER", "ROBOTLASER1"):
            slam.add(m.scan, odometry=m.odom, stamp=m.timestamp)
    slam.finish()
    np.testing.assert_array_equal(slam.trajectory, mit_slam.trajectory)
    np.testing.assert_array_equal(slam.keyframes, mit_slam.keyframes)
    np.testing.assert_array_equal(slam.map().log_odds, mit_slam.map().log_odds)
    assert [(c.from_keyframe, c.to_keyframe) for c in slam.closures] == \
           [(c.from_keyframe, c.to_keyframe) for c in mit_slam.closures]


def test_odometry_and_keyframe_logs_give_the_cli_trajectories(cli_run):
    assert_cli_files(polarscan.odometry(str(MIT_EXTRACT)), cli_run("odometry", MIT_EXTRACT), with_map=False)
    # Every keyframe of the extract is stamped 1.13486e+09: scan order, as the CLI runs it, and a warning where
    # the CLI writes to stderr.
    with pytest.warns(RuntimeWarning, match="19 of 20 scans repeat.*scan order is used"):
        keyframes = polarscan.slam_log(str(RADISH), keyframes=True, reference_map=True)
    out = cli_run("slam", "--keyframes", RADISH, "--reference-map")
    assert_cli_files(keyframes, out)
    reference = keyframes.reference_map()
    pgm = (out / "reference_map.pgm").read_bytes()
    assert pgm == f"P5\n{reference.shape[1]} {reference.shape[0]}\n255\n".encode() + reference.image.tobytes()


def test_bags_give_the_cli_trajectory(cli_run):
    if not hasattr(polarscan, "read_bag"):
        pytest.skip("this build has no ROS bag support")
    bag = shared_file("leg_tracker_people/positive_2_extracted.bag")
    assert_cli_files(polarscan.slam_log(str(bag), topic="/training_scan"),
                     cli_run("slam", "--bag", bag, "--topic", "/training_scan"))


def test_keywords_are_the_cli_flags(cli_run):
    params = dict(matcher="psm+moved", keyframe_distance=0.5, keyframe_angle=15, odometry_noise=(0.01, 0.03, 2, 0.2),
                  no_odometry_fusion=True, refine_keyframes=3, wide_basin_vote=0.2, wide_basin_penalty=0.1,
                  map_resolution=0.1, search_radius=3.0, closure_search_sigma=0.2, max_candidates=2, max_range=20.0,
                  max_rounds=1)
    flags = ["--matcher", "psm+moved", "--keyframe-distance", "0.5", "--keyframe-angle", "15", "--odometry-noise",
             "0.01,0.03,2,0.2", "--no-odometry-fusion", "--refine-keyframes", "3", "--wide-basin-vote", "0.2",
             "--wide-basin-penalty", "0.1", "--map-resolution", "0.1", "--search-radius", "3",
             "--closure-search-sigma", "0.2", "--max-candidates", "2", "--max-range", "20", "--max-rounds", "1"]
    slam = polarscan.slam_log(str(MIT_EXTRACT), **params)
    assert_cli_files(slam, cli_run("slam", MIT_EXTRACT, *flags))
    assert slam.map().resolution == 0.1
    default = polarscan.slam_log(str(MIT_EXTRACT))
    assert slam.trajectory.shape == default.trajectory.shape
    assert not np.array_equal(slam.trajectory, default.trajectory)  # the parameters changed it
    # Without the wide basin: PSM from the motion prior, as `--no-wide-basin`.
    narrow = polarscan.odometry(str(MIT_EXTRACT), no_wide_basin=True)
    assert_cli_files(narrow, cli_run("odometry", MIT_EXTRACT, "--no-wide-basin"), with_map=False)
    assert narrow.stats["wide_basin"] == 0 < polarscan.odometry(str(MIT_EXTRACT)).stats["wide_basin"]


@pytest.mark.parametrize("keyword, value, flag, text", [
    ("keyframe_distance", -1, "--keyframe-distance", "-1"),         # out of range: SlamConfig names it
    ("odometry_noise", (1, 2), "--odometry-noise", "1,2"),          # not four numbers
    ("matcher", "icp", "--matcher", "icp"),                         # not a SLAM matcher
    ("scan_timing", "6.67,-1", "--scan-timing", "6.67,-1"),         # negative
    ("map_resolution", 0, "--map-resolution", "0"),                 # out of range: the grid names it
    ("wide_basin_vote", -0.1, "--wide-basin-vote", "-0.1"),         # out of range: WideBasinConfig names it
    ("wide_basin_penalty", "steep", "--wide-basin-penalty", "steep"),  # not a number
    ("closure_search_sigma", 0, "--closure-search-sigma", "0"),     # out of range: LoopClosureConfig names it
    ("max_range", "far", "--max-range", "far"),                     # the parameter table's
])
def test_bad_values_raise_the_cli_errors(cli, keyword, value, flag, text, tmp_path):
    with pytest.raises(ValueError) as error:
        polarscan.slam_log(str(MIT_EXTRACT), **{keyword: value})
    expected = cli_error(cli, "slam", MIT_EXTRACT, flag, text, "--out", tmp_path)
    assert str(error.value) == expected.replace(flag, "keyword " + keyword)


def test_unknown_keywords_are_named():
    with pytest.raises(ValueError, match="unknown keyword 'search_radius'.*keyframe_distance"):
        polarscan.odometry(str(MIT_EXTRACT), search_radius=3.0)  # `polarscan odometry` has no closure search
    with pytest.raises(ValueError, match="unknown keyword 'closure_search_sigma'"):
        polarscan.Slam(loop_closures=False, closure_search_sigma=0.5)
    with pytest.raises(ValueError, match="unknown keyword 'keyframe_distanse'"):
        polarscan.Slam(keyframe_distanse=0.3)


def test_inputs_are_checked(tmp_path):
    with pytest.raises(polarscan.FormatError, match="absent.clf"):
        polarscan.slam_log(str(tmp_path / "absent.clf"))
    with pytest.raises(ValueError, match="topic"):
        polarscan.slam_log(str(tmp_path / "scans.bag"))
    with pytest.raises(ValueError, match="not both"):
        polarscan.slam_log(str(RADISH), topic="/scan", keyframes=True)
    with pytest.raises(ValueError, match="keyword reference_map: scan 0 of .* has no reference pose"):
        polarscan.slam_log(str(MIT_EXTRACT), reference_map=True)
    with pytest.raises(ValueError, match="reference_map=True"):
        polarscan.odometry(str(MIT_EXTRACT)).reference_map()
    with pytest.raises(ValueError, match="keyword reference_map: only slam_log"):
        polarscan.Slam(reference_map=True)
    scan = next(m.scan for m in polarscan.read_carmen(str(MIT_EXTRACT)) if m.scan is not None)
    slam = polarscan.Slam()
    with pytest.raises(ValueError, match="odometry"):
        slam.add(scan, odometry=(1.0, 2.0))
    slam.add(scan, stamp=5.0)
    with pytest.raises(ValueError, match=r"stamp: 4 \[s\] must be finite and not before the previous scan.s \(5 s\)"):
        slam.add(scan, stamp=4.0)
    with pytest.raises(ValueError, match="stamp: needed with scan_timing"):
        polarscan.Slam(scan_timing=TIMING).add(scan)


def test_stamps_and_origin_default_and_the_grid_arrays_agree(mit_slam):
    scans = [m for m in polarscan.read_carmen(str(MIT_EXTRACT)) if m.scan is not None][:12]
    slam = polarscan.Slam(loop_closures=False)
    for m in scans:
        slam.add(m.scan)
    assert list(slam.trajectory[:, 0]) == list(range(12))   # no stamp: 1 s apart from 0
    assert tuple(slam.trajectory[0, 1:]) == (0.0, 0.0, 0.0)  # no odometry: the first scan at the origin
    assert slam.closures == [] and slam.stats["scans"] == 12

    grid = mit_slam.map()
    rows, columns = grid.shape
    assert grid.probability.shape == grid.log_odds.shape == grid.image.shape == (rows, columns)
    assert grid.extent == (grid.origin[0], grid.origin[0] + columns * grid.resolution,
                           grid.origin[1], grid.origin[1] + rows * grid.resolution)
    image = np.flipud(grid.image)  # the image is top row first, the arrays bottom row first
    probability = grid.probability
    assert np.all(np.isnan(probability) == (grid.log_odds == 0) | np.isnan(probability))
    assert np.all((image == 0) == (probability > 0.65))
    assert np.all((image == 254) == (probability < 0.196))
    unknown = np.isnan(probability)
    assert unknown.any() and np.all(image[unknown] == 205)
    # The trajectory runs through free cells: cell (x, y) is [y, x], origin its lower left corner.
    cells = ((mit_slam.trajectory[:, 1:3] - grid.origin) / grid.resolution).astype(int)
    assert np.mean(probability[cells[:, 1], cells[:, 0]] < 0.5) > 0.95
