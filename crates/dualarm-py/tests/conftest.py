"""Shared by the Python tests: the command-line binary they compare against,
and a reader for timeseries.csv."""

import math
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(os.environ.get("DUALARM_ROOT", pathlib.Path(__file__).resolve().parents[3]))


@pytest.fixture(scope="session")
def cli():
    """The `dualarm` binary (DUALARM_BIN, else target/debug/dualarm)."""
    path = pathlib.Path(os.environ.get("DUALARM_BIN", ROOT / "target" / "debug" / "dualarm"))
    assert path.exists(), f"no dualarm binary at {path} (set DUALARM_BIN or run cargo test first)"

    def run(*args, cwd=None):
        return subprocess.run([str(path), *map(str, args)], capture_output=True, text=True, cwd=cwd)

    return run


def read_csv(path):
    """timeseries.csv as (columns, dict of lists of floats): every value parsed
    exactly as printed (the shortest round-trip form, `inf` and `NaN` included)."""
    lines = pathlib.Path(path).read_text().splitlines()
    names = lines[0].split(",")
    cols = {n: [] for n in names}
    for line in lines[1:]:
        for n, v in zip(names, line.split(",")):
            cols[n].append(float(v))
    return names, cols


def same(a, b):
    """Equal floats, NaN equal to NaN."""
    return a == b or (math.isnan(a) and math.isnan(b))
