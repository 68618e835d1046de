"""PolarScanMatcher, RobustMatcher and Matcher: the documented spellings, the CLI's results bit for bit on the
bundled MIT CSAIL pairs, parameters by keyword with errors naming unit and range, failures with a reason."""
import math

import numpy as np
import pytest

import polarscan
from conftest import MIT_PAIRS, mit_pair_ids

GUESSES = [(0.0, 0.0, 0.0), (0.4, 0.0, 0.01)]


def pair(pair_id):
    return (polarscan.read_pcd(str(MIT_PAIRS / f"{pair_id}_ref.pcd")),
            polarscan.read_pcd(str(MIT_PAIRS / f"{pair_id}_cur.pcd")))


def assert_same_as_cli(result, expected):
    assert tuple(result.pose) == (expected["x"], expected["y"], expected["theta"])  # bit for bit
    assert result.converged == expected["converged"]
    assert result.iterations == expected["iterations"]
    if not result.converged:
        assert result.reason == expected["reason"]


@pytest.mark.parametrize("pair_id", mit_pair_ids())
def test_psm_gives_the_cli_poses_bit_for_bit(pair_id, cli_json):
    ref, cur = pair(pair_id)
    matcher = polarscan.PolarScanMatcher()
    for guess in GUESSES:
        expected = cli_json("match", MIT_PAIRS / f"{pair_id}_ref.pcd", MIT_PAIRS / f"{pair_id}_cur.pcd",
                            "--guess", ",".join(map(repr, guess)))
        assert_same_as_cli(matcher.match(ref, cur, guess=guess), expected)


def test_keyword_parameters_are_the_cli_flags(cli_json):
    pair_id = mit_pair_ids()[2]
    ref, cur = pair(pair_id)
    params = dict(max_range=8.0, sensor="lms200-361", maximum_iterations=12, translation_jacobian="bearing",
                  repeat_orientation_search=True, motion_bound_translation=0.8)
    flags = ["--max-range", "8", "--sensor", "lms200-361", "--maximum-iterations", "12", "--translation-jacobian",
             "bearing", "--repeat-orientation-search", "true", "--motion-bound-translation", "0.8"]
    expected = cli_json("match", MIT_PAIRS / f"{pair_id}_ref.pcd", MIT_PAIRS / f"{pair_id}_cur.pcd", *flags)
    result = polarscan.PolarScanMatcher(**params).match(ref, cur)
    assert_same_as_cli(result, expected)
    assert result.pose[0] != polarscan.PolarScanMatcher().match(ref, cur).pose[0]  # the parameters changed it


@pytest.mark.parametrize("method", ["psm+moved", "psm+linear", "psm+cartesian+moved"])
def test_other_methods_give_the_cli_poses_bit_for_bit(method, cli_json):
    pair_id = mit_pair_ids()[0]
    ref, cur = pair(pair_id)
    expected = cli_json("match", MIT_PAIRS / f"{pair_id}_ref.pcd", MIT_PAIRS / f"{pair_id}_cur.pcd",
                        "--method", method)
    assert_same_as_cli(polarscan.Matcher(method).match(ref, cur), expected)


def test_result_fields():
    ref, cur = pair(mit_pair_ids()[0])
    matcher = polarscan.PolarScanMatcher(max_range=30.0)
    r = matcher.match(ref, cur, guess=(0, 0, 0))
    x, y, theta = r.pose
    assert r.converged and r.reason == ""
    assert abs(x - 0.43568) < 0.05 and abs(theta - 0.01778) < math.radians(1)
    cov = np.asarray(r.covariance)
    assert cov.shape == (3, 3) and np.isfinite(cov).all()
    np.testing.assert_allclose(cov, cov.T)
    assert np.all(np.linalg.eigvalsh(cov) > 0)
    assert r.iterations >= 1 and r.match_us > 0
    assert matcher.params["max_range"] == "30"
    assert matcher.method == "psm"


def test_a_failed_match_says_why():
    empty = polarscan.Scan(np.full(181, np.nan), -math.pi / 2, math.pi / 180)
    ref, _ = pair(mit_pair_ids()[0])
    r = polarscan.PolarScanMatcher().match(empty, ref, guess=(0.1, 0.2, 0.3))
    assert not r.converged and r.reason
    assert tuple(r.pose) == (0.1, 0.2, 0.3)
    with pytest.raises(ValueError, match="guess"):
        polarscan.PolarScanMatcher().match(ref, ref, guess=(0, 0))


def test_bad_keywords_name_unit_and_range():
    with pytest.raises(ValueError, match=r"psm.max_error.*unit m; range > 0"):
        polarscan.PolarScanMatcher(max_error=-1.0)
    with pytest.raises(ValueError, match=r"odd, 1 to 15"):
        polarscan.PolarScanMatcher(median_window=4)
    with pytest.raises(ValueError, match=r"unknown keyword 'max_rnage'.*max_range"):
        polarscan.PolarScanMatcher(max_rnage=3.0)
    with pytest.raises(ValueError, match="unknown keyword 'interpolation'"):
        polarscan.PolarScanMatcher(interpolation="linear")  # a restoration parameter: not PSM's
    with pytest.raises(ValueError, match="method"):
        polarscan.Matcher("psm+cubic")
    with pytest.raises(ValueError, match="handling"):
        polarscan.RobustMatcher("drop")
    with pytest.raises(ValueError, match=r"robust.max_rounds.*unit rounds; range 1 to 10"):
        polarscan.RobustMatcher(max_rounds=0)


def test_parameter_table_is_the_matchers_keywords():
    table = polarscan.parameters("psm")
    params = polarscan.PolarScanMatcher().params
    for p in table:
        assert p["name"] in polarscan.PolarScanMatcher.__doc__
        if p["default"]:
            assert params[p["name"]] == p["default"], p["name"]
    assert {p["section"] for p in polarscan.parameters()} == {"psm", "restoration", "robust"}
    assert next(p for p in table if p["name"] == "max_error")["unit"] == "m"


def test_docstrings_give_unit_default_and_range():
    doc = polarscan.PolarScanMatcher.__doc__
    assert "max_range: readings at or beyond this range are never used [m]; default 0; range > min_range" in doc
    assert "median_window: median filter width [beams]; default 5; range odd, 1 to 15" in doc
    assert "breakpoint_angle: ABD angle lambda, Eq. (9) [rad]; default 0.17453292519943295" in polarscan.restore.__doc__


def test_robust_matcher_finds_the_pose_in_a_crowded_hall():
    pairs = polarscan.simulate(6, seed=4, scenes="hall")
    robust = polarscan.RobustMatcher("restore", interpolation="linear")
    errors = []
    for p in pairs:
        r = robust.match(p.reference, p.current, guess=p.guess)
        errors.append(np.hypot(*(np.asarray(r.pose[:2]) - p.truth[:2])))
    assert robust.method == "psm+linear+moved"
    assert np.median(errors) < 0.05
