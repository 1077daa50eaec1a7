"""What the Python module's tests share: the build's tools (KIN_TOOLS), the golden inputs, and a
tool run whose output or error message the module's must equal."""
import os
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
INPUTS = os.path.join(HERE, "..", "golden", "inputs")
TOOLS = os.path.abspath(os.environ.get("KIN_TOOLS", os.path.join(HERE, "..", "..", "build", "tools")))


def data(name):
    return os.path.normpath(os.path.join(INPUTS, name))


def tool(*args, cwd=None):
    """stdout (bytes) of the kin tool args[0] run with the other arguments; fails the test if it fails."""
    r = subprocess.run([os.path.join(TOOLS, args[0]), *map(str, args[1:])], capture_output=True, cwd=cwd)
    assert r.returncode == 0, r.stderr.decode()
    return r.stdout


def tool_error(*args):
    """The message a failing kin tool prints, without its "kin-xxx: error: "."""
    r = subprocess.run([os.path.join(TOOLS, args[0]), *map(str, args[1:])], capture_output=True, text=True)
    assert r.returncode != 0
    line = [x for x in r.stderr.splitlines() if ": error: " in x][0]
    return line.split(": error: ", 1)[1]


def without_version_lines(text):
    return "".join(line for line in text.splitlines(keepends=True) if not line.startswith(("# tool=", "# version=",
                                                                                           "# inputs=")))


@pytest.fixture
def flow2d():
    return data("flow2d.xyz")


@pytest.fixture
def flow3d():
    return data("flow3d.dump")
