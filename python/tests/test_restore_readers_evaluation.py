"""restore(), the CARMEN/bag readers, simulate(), the loaders, evaluate() and summarize()."""
import math

import numpy as np
import pytest

import polarscan
from conftest import DATA_DIR, MIT_PAIRS, shared_file


def occluded_wall(beams=181, person=(60, 66)):
    """A wall 3 m ahead with a 7-beam person 1 m in front of it (a size target of Eq. 13)."""
    bearings = -math.pi / 2 + np.arange(beams) * math.pi / (beams - 1)
    ranges = np.where(np.abs(bearings) < 1.2, 3.0 / np.cos(bearings), np.nan)
    ranges[person[0]:person[1] + 1] = 1.0 / np.cos(bearings[person[0]:person[1] + 1])
    return polarscan.Scan(ranges, -math.pi / 2, math.pi / 180)


def test_restore_puts_the_wall_back_behind_a_person():
    scan = occluded_wall()
    restored, diagnostics = polarscan.restore(scan, interpolation="cartesian")
    assert restored.beam_count == scan.beam_count
    assert (60, 66, "size") in diagnostics.targets
    assert diagnostics.restored[60:67].all() and not diagnostics.restored[:59].any()
    np.testing.assert_allclose(np.asarray(restored.points)[60:67, 0], 3.0, atol=0.01)
    assert diagnostics.runs[0][2] == "restored" and diagnostics.runs[0][3] == "cartesian"
    assert len(diagnostics.segments) >= 3 and diagnostics.note == ""


def test_restore_parameters_change_the_targets_and_are_checked():
    # The person's 7 beams are 3.9 % of 181: c1 = 0.05 no longer takes it as a target.
    _, d = polarscan.restore(occluded_wall(), min_target_fraction=0.05, max_target_fraction=0.1)
    assert all(t[2] != "size" for t in d.targets)
    with pytest.raises(ValueError, match=r"restoration.range_noise.*unit m; range >= 0"):
        polarscan.restore(occluded_wall(), range_noise=-1.0)
    with pytest.raises(ValueError, match="unknown keyword 'max_range'"):
        polarscan.restore(occluded_wall(), max_range=3.0)


def test_read_carmen_iterates_over_every_message():
    messages = list(polarscan.read_carmen(str(DATA_DIR / "mit-csail" / "mit-csail_extract.clf")))
    scans = [m for m in messages if m.scan is not None]
    assert len(scans) == 60
    assert all(m.type == "FLASER" and m.scan.beam_count == 361 for m in scans)
    assert scans[0].timestamp == pytest.approx(1134864758.14, abs=0.01)
    assert scans[0].line == 1 and len(scans[0].odom) == 3


def test_read_carmen_errors_name_the_file(tmp_path):
    bad = tmp_path / "bad.clf"
    bad.write_text("FLASER 3 1.0 2.0\n")
    with pytest.raises(ValueError, match="bad.clf:1"):
        list(polarscan.read_carmen(str(bad)))


def test_read_bag_iterates_over_the_laser_scans():
    if not hasattr(polarscan, "read_bag"):
        pytest.skip("this build has no ROS bag support")
    bag = shared_file("leg_tracker_people/demo_stationary_simple_environment.bag")
    reader = polarscan.read_bag(str(bag), "/scan")
    scans = list(reader)
    assert len(scans) == len(reader) > 0
    stamps = [stamp for stamp, _ in scans]
    assert stamps == sorted(stamps) and all(scan.valid_count > 0 for _, scan in scans)
    with pytest.raises(ValueError, match="/scan"):  # the message lists the bag's LaserScan topics
        polarscan.read_bag(str(bag), "/no_such_topic")


def test_simulate_is_deterministic_and_evaluate_scores_against_the_truth():
    a = polarscan.simulate(4, seed=7, sensor="utm30lx-181")
    b = polarscan.simulate(4, seed=7, sensor="utm30lx-181")
    assert [p.id for p in a] == [p.id for p in b]
    np.testing.assert_array_equal(a[1].current.points, b[1].current.points)
    assert a[0].reference.beam_count == 181 and len(a[0].truth) == 3
    results = polarscan.evaluate(a, methods=["psm", "psm+moved"])
    assert [r.method for r in results[:2]] == ["psm", "psm+moved"]
    psm_errors = [r.error for r in results if r.method == "psm"]
    assert np.median([e[0] for e in psm_errors]) < 0.1 and np.median([e[1] for e in psm_errors]) < math.radians(2)
    summary = polarscan.summarize(results)
    assert [s["method"] for s in summary] == ["psm", "psm+moved"]
    assert summary[0]["pairs"] == 4 and 0.0 <= summary[0]["ok@5cm/1deg"] <= 1.0


def test_loaders_read_the_bundled_data():
    pairs = polarscan.load_pairs(str(MIT_PAIRS))
    assert len(pairs) == 8 and pairs[0].id == "mit-csail_00001"
    assert pairs[0].truth[0] == pytest.approx(0.43568)
    relations = polarscan.load_relation_pairs(str(DATA_DIR / "mit-csail" / "mit-csail_extract.clf"),
                                              str(DATA_DIR / "mit-csail" / "mit-csail_extract.relations"))
    assert len(relations) == 31 and np.any(relations[0].guess != 0)
    keyframes = polarscan.load_keyframe_pairs(str(DATA_DIR / "radish-corrected" / "csail-corrected_extract.log.gz"))
    assert len(keyframes) == 19
    summary = polarscan.summarize(polarscan.evaluate(pairs, ["psm"], max_range=30.0))
    assert summary[0]["ok@10cm/2deg"] > 0.5
