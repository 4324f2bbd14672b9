"""Shared fixtures of the Python tests: the hzdhlip command-line tool (on PATH, or
$HZDHLIP_CLI) whose --json answers the bindings must reproduce, and the bundled robot."""
import json
import os
import shutil
import subprocess

import pytest

import hzdhlip

HERE = os.path.dirname(os.path.abspath(__file__))


@pytest.fixture(scope="session")
def cli():
    """Runs `hzdhlip ARGS --json` and returns the parsed object."""
    tool = os.environ.get("HZDHLIP_CLI") or shutil.which("hzdhlip")
    assert tool, "the hzdhlip tool is neither on PATH nor named by $HZDHLIP_CLI"

    def run(*args):
        out = subprocess.run([tool, *map(str, args), "--json"], check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    return run


@pytest.fixture(scope="session")
def robot():
    return hzdhlip.Robot()


@pytest.fixture(scope="session")
def library():
    return hzdhlip.load_gait_library(hzdhlip.data_dir() / "gaits" / "adam_library.yaml")


@pytest.fixture(scope="session")
def fixture_path():
    return lambda name: os.path.join(HERE, "fixtures", name)
