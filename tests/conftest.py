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


@pytest.fixture
def symmetric_mariner_file(write_vehicle):
    """The bundled Mariner with its asymmetry terms (Y0, Y0u, Y0uu, N0, N0u, N0uu) removed,
    written into the test's folder: a hull that must be exactly port/starboard symmetric."""
    import re

    from fossen_cli.vehicles import bundled_dir

    text = (bundled_dir() / "mariner.yaml").read_text(encoding="utf-8")
    out = re.sub(r"^\s+[YN]0u*:.*\n", "", text, flags=re.M)
    assert out.count("\n") == text.count("\n") - 6
    return write_vehicle(out.replace("name: mariner", "name: mariner-symmetric"), "mariner_symmetric.yaml")
