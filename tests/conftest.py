"""Shared test helpers: write vehicle files inside a test, run the CLI in-process."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from fossen_cli.cli import app


@pytest.fixture
def write_vehicle(tmp_path):
    """Write a YAML vehicle file into the test's folder and return its path."""

    def _write(text: str, name: str = "vehicle.yaml") -> Path:
        path = tmp_path / name
        path.write_text(textwrap.dedent(text).lstrip("\n"), encoding="utf-8")
        return path

    return _write


@pytest.fixture
def cli():
    """Run ``fossen ARGS`` in-process; returns the click Result (stdout, stderr, exit_code)."""
    runner = CliRunner()

    def _run(*args: str):
        return runner.invoke(app, [str(a) for a in args], catch_exceptions=False)

    return _run
