"""Fixtures of the module's tests (run by ctest python.pytest, docs/python.md "Tests").

Environment: PYTHONPATH=<build>/python; CFEBI_SOURCE_DIR the repository; CFEBI_RUN the cfebi-run
executable (the tests that compare with it are skipped without it); CFEBI_GREEN_REFERENCE the
C++ Green's-function printer tests/green_reference.cpp.
"""

import json
import os
import pathlib
import subprocess

import pytest

import cfebi

SOURCE = pathlib.Path(os.environ.get("CFEBI_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
HEMISPHERE = SOURCE / "examples" / "cases" / "hemisphere.json"


def cfebi_run():
    path = os.environ.get("CFEBI_RUN")
    if not path or not os.path.exists(path):
        pytest.skip("CFEBI_RUN (the cfebi-run executable) is not set")
    return path


@pytest.fixture(scope="session")
def hemisphere():
    """The hemisphere sample solved from Python (once for all tests)."""
    return cfebi.solve(HEMISPHERE)


@pytest.fixture(scope="session")
def hemisphere_results(tmp_path_factory):
    """results.json of cfebi-run on the same case."""
    out = tmp_path_factory.mktemp("cfebi-run")
    subprocess.run([cfebi_run(), str(HEMISPHERE), "-o", str(out)], check=True, capture_output=True)
    with open(out / "results.json", encoding="utf-8") as f:
        return json.load(f)
