"""Shared by the OpenFOAM tests: the repository paths, check() that records failures, and the skip rule
(exit 77, which ctest reports as skipped, where OpenFOAM or gmsh is not installed)."""
import os
import shutil
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.abspath(os.path.join(here, "..", ".."))
tools = os.path.join(root, "foamTools")
sys.path.insert(0, os.path.join(tools, "python"))

SKIP = 77
failures = []


def require_tools(*names):
    missing = [n for n in names if shutil.which(n) is None]
    if missing:
        print(f"skipped: {', '.join(missing)} not installed (Debian packages openfoam, gmsh: setup/install-deps.sh)")
        sys.exit(SKIP)


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def finish(message):
    if failures:
        raise SystemExit(f"{len(failures)} check(s) failed")
    print(message)


def run(prefix, body, message):
    """body(tmp) in a fresh directory (kept when POROSPH_KEEP_TEST_DIRS is set), then the verdict."""
    tmp = tempfile.mkdtemp(prefix=prefix)
    try:
        body(tmp)
    finally:
        if not os.environ.get("POROSPH_KEEP_TEST_DIRS"):
            shutil.rmtree(tmp, ignore_errors=True)
    finish(message)
