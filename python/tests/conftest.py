"""Fixtures of the pytest suite (docs/python.md, "Tests"): the built
`teamtask` executable (TEAMTASK_EXE, set by CTest) and helpers that run it."""

import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def exe():
    path = os.environ.get("TEAMTASK_EXE")
    if not path:
        pytest.fail("TEAMTASK_EXE is not set (run the suite through ctest, docs/python.md)")
    return path


@pytest.fixture(scope="session")
def source_dir():
    return os.environ.get("TEAMTASK_SOURCE_DIR",
                          os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


@pytest.fixture
def cli(exe):
    """cli(*args) -> CompletedProcess of `teamtask args...` (text, not checked)."""
    def run(*args, **kwargs):
        return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, **kwargs)
    return run


def cli_error(completed):
    """The message of a CLI error: stderr without "teamtask: error: "."""
    assert completed.returncode == 2, (completed.returncode, completed.stderr)
    line = completed.stderr.strip()
    prefix = "teamtask: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]
