"""Shared fixtures: the repository, the build tree's magsim binary (the CLI the module is compared
with) and a helper that runs it."""
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def repo():
    return REPO


@pytest.fixture(scope="session")
def cli():
    """The build tree's binary: $MAGSIM_CLI (set by CTest), else build/sim/magsim."""
    path = pathlib.Path(os.environ.get("MAGSIM_CLI", REPO / "build" / "sim" / "magsim"))
    if not path.is_file():
        pytest.fail(f"the magsim binary is needed as the comparator: {path} does not exist")
    return path


def run_cli(cli, *args, stdin=None, cwd=None):
    """(exit status, stdout, stderr) of the CLI."""
    p = subprocess.run([str(cli), *map(str, args)], input=stdin, capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def cli_error(cli, *args, stdin=None, cwd=None):
    """The CLI's message for bad input: it must exit 2 and print "magsim: error: TEXT"; returns TEXT."""
    status, out, err = run_cli(cli, *args, stdin=stdin, cwd=cwd)
    assert status == 2, (status, err)
    prefix = "magsim: error: "
    assert err.startswith(prefix), err
    return err[len(prefix):].rstrip("\n")


def read_csv(text):
    """(header, rows as lists of str) of a CSV text without quoted cells."""
    lines = text.splitlines()
    return lines[0].split(","), [line.split(",") for line in lines[1:]]
