"""Shared by the tests of the `stride` Python package: the checkout's folders and the built package.

ctest runs them with PYTHONPATH=<build>/python (tests/python/CMakeLists.txt); STRIDE_TEST_MODEL_VALUES
names the C++ helper that prints framework/model's results (model_values.cpp).
"""
import importlib.util
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONFIGS = ROOT / "configs"
ROBOT = ROOT / "robots" / "hrp2" / "hrp2.robot.xml"
URDF = ROOT / "robots" / "hrp2" / "hrp2.urdf"


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def model_values_program():
    program = os.environ.get("STRIDE_TEST_MODEL_VALUES")
    if not program:
        pytest.skip("STRIDE_TEST_MODEL_VALUES is not set (ctest sets it)")
    return program


def load_tool(path):
    """A tool script of the checkout (e.g. "plugins/walking/tools/landing_reach.py") as a module."""
    spec = importlib.util.spec_from_file_location(pathlib.Path(path).stem, ROOT / path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
