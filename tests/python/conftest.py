"""What the Python module's tests share: the repository, the CLI they compare with, and a
runner of `smp` commands. Run from the build with ctest, or by hand:
PYTHONPATH=build/python python3 -m pytest tests/python
"""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Runs build/bin/smp (or $SMP_CLI) with the given arguments in the repository; returns the
    completed process (text output)."""
    binary = os.environ.get("SMP_CLI", str(ROOT / "build" / "bin" / "smp"))

    def run(*args, check=True, errors="strict"):
        done = subprocess.run([binary, *map(str, args)], cwd=ROOT, capture_output=True, text=True,
                              errors=errors)
        if check and done.returncode not in (0, 1):
            raise AssertionError(f"smp {' '.join(map(str, args))}: exit {done.returncode}\n"
                                 f"{done.stderr}")
        return done

    return run
