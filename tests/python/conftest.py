"""Shared fixtures for the FMPy tests of heli.fmu (MIT X-Cell .60 helicopter).

The FMU is the packaged artefact target/fmu/heli.fmu (build it with
`cargo xtask package`). Set HELI_FMU to test another copy.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_FMU = REPO_ROOT / "target" / "fmu" / "heli.fmu"


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    """Path of the packaged FMU; fails (not skips) with instructions if it is missing."""
    path = Path(os.environ.get("HELI_FMU", DEFAULT_FMU)).resolve()
    if not path.is_file():
        pytest.fail(
            f"FMU not found at {path}. Build it first: `cd {REPO_ROOT} && cargo xtask package` "
            "(or point HELI_FMU at an existing heli.fmu).",
            pytrace=False,
        )
    return path


@pytest.fixture(scope="session")
def model_description(fmu_path):
    from fmpy import read_model_description

    return read_model_description(str(fmu_path))


@pytest.fixture(scope="session")
def unzipdir(fmu_path):
    """The FMU extracted once for the whole session (simulate_fmu accepts the directory)."""
    from fmpy import extract

    directory = tempfile.mkdtemp(prefix="heli_fmu_")
    extract(str(fmu_path), unzipdir=directory)
    yield directory
    shutil.rmtree(directory, ignore_errors=True)


@pytest.fixture(scope="session")
def value_references(model_description) -> dict[str, int]:
    return {v.name: v.valueReference for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def output_names(model_description) -> list[str]:
    return [v.name for v in model_description.modelVariables if v.causality == "output"]


@pytest.fixture(scope="session")
def simulate(unzipdir, model_description):
    """simulate_fmu bound to the session's extracted FMU, 50 Hz output by default."""
    from fmpy import simulate_fmu

    def run(**kwargs):
        kwargs.setdefault("output_interval", 0.02)
        return simulate_fmu(unzipdir, model_description=model_description, **kwargs)

    return run


# FMPy 0.3.32 formats FMU log messages through a native proxy that keeps ONE logger in a
# global: simulate_fmu(logger=f) points it at a ctypes thunk of f that dies when the call
# returns, and the next FMU that logs through FMPy's default callbacks (any FMU, any later
# test) calls the dead thunk and crashes the interpreter. After every test the proxy is
# pointed back at FMPy's own printer, through a thunk kept alive for the session.
_DEFAULT_LOGGER_CALLBACKS = []


@pytest.fixture(autouse=True)
def restore_fmpy_logger_proxy():
    yield
    from ctypes import byref

    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
    from fmpy.logging import addLoggerProxy

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(printLogMessage)
    _DEFAULT_LOGGER_CALLBACKS[:] = [callbacks]
    addLoggerProxy(byref(callbacks))
