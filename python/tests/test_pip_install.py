"""`pip install .` (pyproject.toml, setup.py) into a fresh venv with Debian's NumPy (--system-site-packages),
offline, reusing the build tree ctest runs in (POLARSCAN_BUILD_DIR): the module then imports outside the build
tree, from the venv's site-packages."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import MIT_PAIRS, SOURCE_DIR


def test_pip_install_into_a_fresh_venv(tmp_path):
    build_dir = os.environ.get("POLARSCAN_BUILD_DIR")
    if not build_dir:
        pytest.skip("POLARSCAN_BUILD_DIR is not set to the CMake build tree (ctest sets it)")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    python = str(venv / "bin" / "python")
    env = {name: value for name, value in os.environ.items() if name != "PYTHONPATH"}
    done = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index",
                           "--disable-pip-version-check", str(SOURCE_DIR)], capture_output=True, text=True,
                          env=dict(env, POLARSCAN_BUILD_DIR=build_dir), cwd=tmp_path, check=False)
    assert done.returncode == 0, done.stdout + done.stderr

    code = ("import sys, polarscan; scan = polarscan.read_pcd(sys.argv[1]); "
            "print(polarscan.__file__, polarscan.PolarScanMatcher().match(scan, scan).converged)")
    done = subprocess.run([python, "-c", code, str(MIT_PAIRS / "mit-csail_00001_ref.pcd")], capture_output=True,
                          text=True, env=env, cwd=tmp_path, check=False)
    assert done.returncode == 0, done.stderr
    path, converged = done.stdout.split()
    assert pathlib.Path(path).parent.name == "site-packages" and pathlib.Path(path).is_relative_to(venv), path
    assert converged == "True"
