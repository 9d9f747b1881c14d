"""Shared fixtures: the source tree's bundled data and the command-line executable (ctest sets
MUSCO_SOURCE_DIR and MUSCO_EXE; python/CMakeLists.txt)."""

import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("MUSCO_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
EXE = os.environ.get("MUSCO_EXE", str(SOURCE / "build" / "musco"))


@pytest.fixture
def source():
    return SOURCE


@pytest.fixture
def exe():
    return EXE


def rajagopal18_setup():
    """The Moco-comparable preset (examples/rajagopal18_inverse.toml) as inverse() options."""
    import musco

    return musco.read_setup(SOURCE / "examples" / "rajagopal18_inverse.toml")


def without_duration(text):
    """A solution file's text without its solver_duration line (wall clock: differs per run)."""
    return "\n".join(l for l in text.splitlines() if not l.startswith("solver_duration="))
