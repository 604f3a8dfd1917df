"""Fixtures of the Python tests. They run against the installed package (scripts/test.sh
installs it into a fresh venv), never against python/ in the source tree."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest

import mslv

REPO = Path(__file__).resolve().parents[2]
DATA = REPO / "data"
DEFAULT_MISSION = DATA / "missions" / "mslv_default.toml"
G0 = 9.80665


def _venv_tool(name: str) -> str:
    """A console script of the environment running the tests (bin/ beside sys.executable)."""
    here = Path(sys.executable).parent / name
    if here.exists():
        return str(here)
    found = shutil.which(name)
    if not found:
        pytest.fail(f"{name} is not installed next to {sys.executable} nor on PATH")
    return found


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def default_mission_path() -> Path:
    return DEFAULT_MISSION


@pytest.fixture()
def default_mission() -> "mslv.Mission":
    return mslv.load_mission(DEFAULT_MISSION)


@pytest.fixture(scope="session")
def default_result() -> "mslv.Result":
    return mslv.simulate(DEFAULT_MISSION)


@pytest.fixture(scope="session")
def mslv_cmd() -> str:
    return _venv_tool("mslv")


@pytest.fixture(scope="session")
def mslv_run_cmd() -> str:
    """The C++ mslv-run installed with the package."""
    return _venv_tool("mslv-run")


@pytest.fixture(scope="session")
def cpp_build_mslv_run() -> str:
    """mslv-run of the plain CMake build (scripts/test.sh sets MSLV_CPP_RUN). Required: the
    comparison with it is never dropped silently."""
    p = os.environ.get("MSLV_CPP_RUN")
    if not p or not os.path.exists(p):
        pytest.fail(f"MSLV_CPP_RUN must name the mslv-run of the CMake build (got {p!r}); scripts/test.sh sets it")
    return p
