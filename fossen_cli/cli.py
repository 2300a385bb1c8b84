"""The ``fossen`` command line: parse options, call one library function, print.

No physics, file formats or plotting here. Errors the user can fix exit with 2, numerical
failures with 3, each as one line on stderr.
"""

from __future__ import annotations

import functools
from pathlib import Path
from typing import Annotated

import typer

from fossen_cli import __version__
from fossen_cli.errors import FossenError

app = typer.Typer(
    name="fossen",
    help="Vehicle dynamics analysis from YAML vehicle files (modes, trims, Nomoto, Bode, maneuvers).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

VehicleArg = Annotated[str, typer.Argument(
    help="vehicle file, or the name of a bundled vehicle (see `fossen vehicles`)")]
JsonOpt = Annotated[bool, typer.Option("--json", help="print one JSON document on stdout")]
OutOpt = Annotated[Path | None, typer.Option("--out", help="folder for CSV/PNG files")]


def _reports_errors(fn):
    """Turn FossenError into one line on stderr and its exit status."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except FossenError as exc:
            typer.echo(f"fossen: {exc}" if not str(exc).startswith(("/", ".")) else str(exc),
                       err=True)
            raise typer.Exit(exc.exit_code) from None

    return wrapper


def _emit(as_json: bool, doc, text: str) -> None:
    from fossen_cli.output.jsonout import dumps

    typer.echo(dumps(doc) if as_json else text)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"fossen {__version__}")
        raise typer.Exit()


@app.callback()
def _root(version: Annotated[bool, typer.Option("--version", callback=_version,
                                                is_eager=True, help="print the version")] = False):
    """fossen: every number it prints is the published one."""


@app.command()
@_reports_errors
def vehicles(as_json: JsonOpt = False) -> None:
    """List the bundled vehicles (file, name, kind, description, source)."""
    from fossen_cli.output.show import vehicles_text
    from fossen_cli.vehicles import bundled_vehicles, load_vehicle

    rows = []
    for path in bundled_vehicles():
        v = load_vehicle(path)
        rows.append({"file": path.name, "name": v.name, "kind": v.kind,
                     "description": v.description, "source": v.source})
    text = vehicles_text([{**r, "source": r["source"][:60] + ("…" if len(r["source"]) > 60
                                                               else "")} for r in rows])
    _emit(as_json, {"vehicles": rows}, text)


@app.command()
def validate(files: Annotated[list[str], typer.Argument(help="vehicle files to check")]) -> None:
    """Check vehicle files: print 'ok' or one line saying what is wrong (exit 2)."""
    from fossen_cli.factory import load_model

    bad = 0
    for name in files:
        try:
            model = load_model(name)
        except FossenError as exc:
            typer.echo(str(exc), err=True)
            bad += 1
            continue
        typer.echo(f"{name}: ok ({model.kind}, {len(model.states)} states, "
                   f"{len(model.inputs)} inputs)")
    if bad:
        raise typer.Exit(2)


@app.command()
@_reports_errors
def show(vehicle: VehicleArg, as_json: JsonOpt = False) -> None:
    """Print the model the factory built: states, inputs, condition, A and B per subsystem."""
    from fossen_cli.factory import load_model
    from fossen_cli.output.show import show_json, show_text

    model = load_model(vehicle)
    _emit(as_json, show_json(model) if as_json else None, show_text(model))


@app.command()
@_reports_errors
def modes(vehicle: VehicleArg, as_json: JsonOpt = False, out: OutOpt = None) -> None:
    """Modal analysis: per subsystem one row per mode (wn, zeta, periods, time constants)."""
    from fossen_cli.analysis.modes import modes as run_modes
    from fossen_cli.factory import load_model
    from fossen_cli.output.files import write_outputs
    from fossen_cli.output.modes import modes_csv, modes_json, modes_text, poles_png

    result = run_modes(load_model(vehicle))
    if out is not None:
        write_outputs(out, {"modes.csv": modes_csv(result), "poles.png": poles_png(result)})
    _emit(as_json, modes_json(result), modes_text(result) if not as_json else "")


RudderOpt = "rudder angle A (deg), absolute; + to starboard (heading increasing), - to port"
SpeedOpt = Annotated[float | None, typer.Option(
    "--speed", help="approach speed U (m/s); default: the vehicle file's nominal speed")]


@app.command()
@_reports_errors
def zigzag(
    vehicle: VehicleArg,
    rudder: Annotated[float, typer.Option(help=RudderOpt + "; first rudder side")] = 20.0,
    heading: Annotated[float, typer.Option(help="check heading B (deg), 0 < B <= 90")] = 20.0,
    duration: Annotated[float, typer.Option(help="simulated time after rudder execute (s)")] = 600.0,
    speed: SpeedOpt = None,
    as_json: JsonOpt = False,
    out: OutOpt = None,
) -> None:
    """A/B zigzag test: reversals, overshoots, initial turning time, period, speed loss."""
    from fossen_cli.maneuvers import run_zigzag
    from fossen_cli.output.files import write_outputs
    from fossen_cli.output.maneuvers import zigzag_csv, zigzag_json, zigzag_png, zigzag_text

    result = run_zigzag(vehicle, rudder, heading, duration, speed)
    if out is not None:
        write_outputs(out, {"zigzag.csv": zigzag_csv(result), "zigzag.png": zigzag_png(result)})
    _emit(as_json, zigzag_json(result), zigzag_text(result) if not as_json else "")


@app.command()
@_reports_errors
def turn(
    vehicle: VehicleArg,
    rudder: Annotated[float, typer.Option(help=RudderOpt)] = 35.0,
    duration: Annotated[float, typer.Option(help="simulated time after rudder execute (s)")] = 700.0,
    speed: SpeedOpt = None,
    as_json: JsonOpt = False,
    out: OutOpt = None,
) -> None:
    """Turning circle: advance, transfer, tactical and steady diameters, speed loss, drift angle."""
    from fossen_cli.maneuvers import run_turn
    from fossen_cli.output.files import write_outputs
    from fossen_cli.output.maneuvers import turn_csv, turn_json, turn_png, turn_text

    result = run_turn(vehicle, rudder, duration, speed)
    if out is not None:
        write_outputs(out, {"turn.csv": turn_csv(result), "turn.png": turn_png(result)})
    _emit(as_json, turn_json(result), turn_text(result) if not as_json else "")


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()
