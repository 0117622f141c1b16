"""Shared paths: the tests run from the repository root (ctest sets it and
PYTHONPATH=build/python)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = ROOT / "build"
CONFIG = str(ROOT / "configs" / "paper.toml")


def _tool(var, name):
    return os.environ.get(var) or str(BUILD / name)


@pytest.fixture(scope="session")
def dtec_binary():
    return _tool("DTEC_BINARY", "dtec")


@pytest.fixture(scope="session")
def reference_binary():
    return _tool("DTEC_PYTHON_REFERENCE", "dtec-python-reference")


@pytest.fixture(scope="session")
def config():
    return CONFIG
