"""The module says which interpreter it was built for, and at import what this one lacks."""
import os
import subprocess
import sys

import smp


def test_it_names_the_interpreter_it_was_built_for():
    assert os.path.realpath(smp.built_for) == os.path.realpath(sys.executable)


def test_an_interpreter_without_numpy_is_told_which_one_to_use():
    # numpy made unimportable (None in sys.modules), as in a Python that lacks it.
    code = "import sys; sys.modules['numpy'] = None; import smp"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=dict(os.environ))
    assert done.returncode != 0
    assert "ImportError: smp needs numpy, which this Python (" in done.stderr
    assert "smp was built for " + smp.built_for in done.stderr
    assert "docs/python.md" in done.stderr
