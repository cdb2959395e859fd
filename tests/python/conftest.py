"""Shared by the pytest suite (run under ctest: tests/CMakeLists.txt sets PYTHONPATH to the
built package, SKIDPAD_SOURCE_DIR and SKIDPAD_BINARY, the CLI the results are held against)."""

import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("SKIDPAD_SOURCE_DIR",
                            os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
BINARY = os.environ.get("SKIDPAD_BINARY", os.path.join(SOURCE_DIR, "build", "skidpad"))


def scenario(name):
    return os.path.join(SOURCE_DIR, "scenarios", name + ".toml")


def cli(*args, cwd):
    """The real skidpad binary: (exit status, stdout, stderr)."""
    p = subprocess.run([BINARY, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """A fresh working directory: nothing may appear in it unless asked for."""
    monkeypatch.chdir(tmp_path)
    return tmp_path
