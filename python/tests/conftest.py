"""Shared fixtures: the repository's data/, the built CLI (POLARSCAN_CLI, set by ctest) and a runner for it."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("POLARSCAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA_DIR = SOURCE_DIR / "data"
MIT_PAIRS = DATA_DIR / "mit-csail" / "pairs"


def shared_file(relative):
    """A file of ../shared/data (POLARSCAN_SHARED_DATA_DIR); skips the test where it is absent, or fails it with
    POLARSCAN_REQUIRE_SHARED_DATA=1."""
    shared = pathlib.Path(os.environ.get("POLARSCAN_SHARED_DATA_DIR", SOURCE_DIR.parent / "shared" / "data"))
    path = shared / relative
    if not path.is_file():
        if os.environ.get("POLARSCAN_REQUIRE_SHARED_DATA") == "1":
            pytest.fail(f"shared data absent: {path}")
        pytest.skip(f"shared data absent: {path}")
    return path


def mit_pair_ids():
    rows = (MIT_PAIRS / "truth.tsv").read_text().splitlines()[1:]
    return [row.split("\t")[0] for row in rows]


@pytest.fixture(scope="session")
def cli():
    """Runs `polarscan ARGS...`; returns the CompletedProcess (text)."""
    path = os.environ.get("POLARSCAN_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("POLARSCAN_CLI is not set to the built polarscan binary (ctest sets it)")

    def run(*args):
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True, check=False)

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """Runs `polarscan ARGS... --json` and parses its one JSON line."""
    def run(*args):
        done = cli(*args, "--json")
        assert done.returncode in (0, 1), done.stderr
        return json.loads(done.stdout)

    return run
