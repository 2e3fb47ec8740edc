"""Shared helpers of the Python module's tests: paths, the invdrive binary, result comparison."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

SOURCE = os.environ.get("INVD_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("INVD_BINARY_DIR", os.path.join(SOURCE, "build"))
INVDRIVE = os.path.join(BINARY, "tools", "invdrive")
SMOKE = os.path.join(SOURCE, "scenarios", "suites", "smoke.yaml")
SKIP = 77  # CTest SKIP_RETURN_CODE

try:
    import invdrive  # noqa: F401  (on PYTHONPATH: build/python)
except ImportError as e:
    # Not built (pybind11 missing at configure time) is a skip; built but not importable is a
    # failure: the module is broken, or built for another interpreter than this one.
    package = os.path.join(BINARY, "python", "invdrive")
    built = [f for f in os.listdir(package)
             if f.startswith("_invdrive.")] if os.path.isdir(package) else []
    if built:
        print(f"FAIL: {built[0]} was built but does not import in {sys.executable} "
              f"(Python {sys.version.split()[0]}): {e}")
        sys.exit(1)
    print(f"SKIP: the invdrive module was not built ({e})")
    sys.exit(SKIP)


_dirs = []


def tmpdir(name):
    """A fresh folder, removed by finish() (kept when the test fails, to look at)."""
    _dirs.append(tempfile.mkdtemp(prefix=f"invd-{name}-", dir=os.environ.get("TMPDIR")))
    return _dirs[-1]


def finish(what="ok"):
    for d in _dirs:
        shutil.rmtree(d, ignore_errors=True)
    print(what)


def run(*args):
    """Runs the invdrive binary; returns its exit code."""
    return subprocess.run([INVDRIVE, *args], stdout=subprocess.DEVNULL).returncode


# Keys that differ between the same drive by two planners: names, provenance and wall times.
VOLATILE = {"timing", "planner", "provenance"}


def comparable(j):
    if isinstance(j, dict):
        return {k: comparable(v) for k, v in j.items() if k not in VOLATILE}
    if isinstance(j, list):
        return [comparable(v) for v in j]
    return j


def load(path):
    with open(path) as f:
        return json.load(f)


def check(cond, what):
    if not cond:
        print(f"FAIL: {what}")
        sys.exit(1)
