"""polarscan.Scan, read_pcd and write_pcd: NumPy in and out, the grid, the scan model's errors."""
import math

import numpy as np
import pytest

import polarscan
from conftest import MIT_PAIRS


def wall_ranges(beams=181, distance=2.0):
    bearings = -math.pi / 2 + np.arange(beams) * math.pi / (beams - 1)
    with np.errstate(divide="ignore"):
        ranges = distance / np.cos(bearings)
    ranges[np.abs(bearings) > 1.3] = np.nan  # no return beyond +-75 deg
    return ranges, bearings


def test_scan_from_ranges_keeps_grid_and_no_returns():
    ranges, bearings = wall_ranges()
    scan = polarscan.Scan(ranges, -math.pi / 2, math.pi / 180)
    assert scan.beam_count == len(scan) == 181
    assert scan.angle_min == -math.pi / 2 and scan.angle_increment == math.pi / 180
    assert scan.valid_count == int(np.isfinite(ranges).sum())
    np.testing.assert_allclose(scan.ranges, ranges.astype(np.float32), rtol=1e-6)
    pts = scan.points
    assert pts.shape == (181, 2) and pts.dtype == np.float32
    ok = np.isfinite(ranges)
    np.testing.assert_allclose(pts[ok, 0], 2.0, atol=1e-5)  # a wall at x = 2 m
    assert np.isnan(pts[~ok]).all()


def test_points_are_a_read_only_view_not_a_copy():
    scan = polarscan.Scan(wall_ranges()[0], -math.pi / 2, math.pi / 180)
    a, b = scan.points, scan.points
    assert np.shares_memory(a, b)
    with pytest.raises(ValueError):
        a[0, 0] = 1.0


def test_scan_from_points_infers_the_grid_and_reads_back():
    ranges, _ = wall_ranges()
    scan = polarscan.Scan(ranges, -math.pi / 2, math.pi / 180)
    again = polarscan.Scan.from_points(np.asarray(scan.points, dtype=np.float64))
    assert again.beam_count == 181
    assert again.angle_increment == pytest.approx(math.pi / 180, rel=1e-6)
    np.testing.assert_array_equal(again.points, scan.points)
    dropped = np.asarray(scan.points)[np.isfinite(ranges)]  # invalid beams dropped, as laser_geometry does
    gridded = polarscan.Scan.from_points(dropped, -math.pi / 2, math.pi / 180, beam_count=181)
    assert gridded.beam_count == 181 and gridded.valid_count == len(dropped)
    np.testing.assert_allclose(gridded.points, scan.points, atol=1e-5)  # NaN where the beams were dropped


def test_bad_arrays_are_value_errors():
    with pytest.raises(ValueError, match="1-D"):
        polarscan.Scan(np.zeros((3, 3)), 0.0, 0.1)
    with pytest.raises(ValueError, match=r"\(N, 2\)"):
        polarscan.Scan.from_points(np.zeros(5))
    with pytest.raises(ValueError, match="angle_increment"):
        polarscan.Scan(np.ones(10), 0.0, -0.1)


def test_read_pcd_and_write_pcd_round_trip(tmp_path):
    scan = polarscan.read_pcd(str(MIT_PAIRS / "mit-csail_00001_ref.pcd"))
    assert scan.beam_count == 361
    out = tmp_path / "scan.pcd"
    polarscan.write_pcd(str(out), scan, binary=True)
    again = polarscan.read_pcd(str(out))
    np.testing.assert_array_equal(again.points, scan.points)
    assert (again.angle_min, again.angle_increment) == (scan.angle_min, scan.angle_increment)


def test_read_pcd_errors_name_the_file(tmp_path):
    with pytest.raises(polarscan.FormatError, match="missing.pcd"):
        polarscan.read_pcd(str(tmp_path / "missing.pcd"))
    bad = tmp_path / "bad.pcd"
    bad.write_text("not a pcd\n")
    with pytest.raises(ValueError, match="bad.pcd"):
        polarscan.read_pcd(str(bad))


def test_read_pcds_iterates_over_a_directory_in_name_order(tmp_path):
    reader = polarscan.read_pcds(str(MIT_PAIRS))
    assert len(reader) == 16
    items = list(reader)
    names = [path.rsplit("/", 1)[1] for path, _ in items]
    assert names == sorted(names) and names[0] == "mit-csail_00001_cur.pcd"
    np.testing.assert_array_equal(items[1][1].points, polarscan.read_pcd(str(MIT_PAIRS / names[1])).points)
    with pytest.raises(polarscan.FormatError, match="no_such_dir"):
        polarscan.read_pcds(str(tmp_path / "no_such_dir"))
