"""`cmake --install` puts the module where Python finds it under the prefix, and it works from
there without the build tree."""
import os
import shutil
import subprocess
import sys


def test_the_installed_module_loads_from_the_prefix(root, tmp_path):
    prefix = tmp_path / "prefix"
    build = os.environ.get("SMP_BUILD_DIR", str(root / "build"))
    cmake = os.environ.get("SMP_CMAKE", "cmake")
    try:
        subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True,
                       capture_output=True)
        site = list(prefix.glob("lib*/python3.*/site-packages"))
        assert len(site) == 1, list(prefix.rglob("smp*.so"))
        assert list(site[0].glob("smp.cpython-*.so"))
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        env["PYTHONPATH"] = str(site[0])
        done = subprocess.run([sys.executable, "-c", "import smp; print(smp.__file__); "
                               "print(smp.describe('tare')['type'])"], cwd=tmp_path, env=env,
                              capture_output=True, text=True, check=True)
        where, described = done.stdout.splitlines()
        assert where.startswith(str(site[0]))
        assert described == "tare"
    finally:
        shutil.rmtree(prefix, ignore_errors=True)  # a few hundred MB with debug information
