"""The examples in examples/python run and write their PNGs: match_and_plot.py (the two matches) and
slam_and_plot.py (the map of the whole MIT CSAIL log with the trajectory over it)."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def run_example(name, out):
    """Runs examples/python/NAME --out OUT (matplotlib's Agg backend); returns its stdout lines."""
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python" / name), "--out", str(out)],
                          capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"), check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return done.stdout.splitlines()


def test_match_and_plot_writes_a_png(tmp_path):
    out = tmp_path / "match.png"
    lines = run_example("match_and_plot.py", out)
    assert out.stat().st_size > 10000
    assert lines[0].startswith("raw ") and "converged True" in lines[0]
    assert lines[1].startswith("restored ") and "converged True" in lines[1]


def test_slam_and_plot_writes_a_png_of_the_map(tmp_path):
    out = tmp_path / "slam.png"
    lines = run_example("slam_and_plot.py", out)
    assert out.stat().st_size > 50000
    assert lines[0].startswith("1988 scans, ") and " loop closures, map " in lines[0], lines
