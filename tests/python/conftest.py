"""Shared fixtures of the Python tests: the built module and the reference tables.

Run through CTest (ctest --preset release -L unit), which sets PYTHONPATH to the build's
python/ directory, or by hand:
    PYTHONPATH=build/release/python /usr/bin/python3 -m pytest -q tests/python
"""
import csv
import pathlib

import numpy as np
import pytest

try:
    import enskog  # noqa: F401
except ImportError as error:  # a clear message instead of an error in every file
    pytest.exit(f"cannot import enskog ({error}); set PYTHONPATH=build/release/python", returncode=4)

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
REFERENCE_DIR = SOURCE_DIR / "reference"


def read_reference(name):
    """A table of reference/ as {column: float64 array}, read with the csv module (not with
    enskog's own reader, which is under test)."""
    with open(REFERENCE_DIR / name, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], [r for r in rows[1:] if r]
    return {name: np.array([_number(r[k]) for r in body]) for k, name in enumerate(header)}


def _number(cell):
    try:
        return float(cell)
    except ValueError:  # "1.632(1)" in allen_tildesley_N256.csv
        return float("nan")


@pytest.fixture(scope="session")
def reference():
    return read_reference


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR
