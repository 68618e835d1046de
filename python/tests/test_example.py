"""examples/python/match_and_plot.py runs and writes a PNG of the two matches."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_match_and_plot_writes_a_png(tmp_path):
    out = tmp_path / "match.png"
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python" / "match_and_plot.py"), "--out",
                           str(out)], capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"),
                          check=False)
    assert done.returncode == 0, done.stdout + done.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10000
    lines = done.stdout.splitlines()
    assert lines[0].startswith("raw ") and "converged True" in lines[0]
    assert lines[1].startswith("restored ") and "converged True" in lines[1]
