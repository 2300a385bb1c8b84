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
from fossen_cli.errors import FossenError, VehicleFileError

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
SpeedOpt = Annotated[float | None, typer.Option(
    "--speed", help="trim airspeed (m/s; aircraft-6dof; default: the file's operating_point)")]
ClimbOpt = Annotated[float | None, typer.Option(
    "--climb", help="flight-path angle (deg, + climbing; aircraft-6dof)")]
TurnOpt = Annotated[float | None, typer.Option(
    "--turn-radius", help="coordinated-turn radius (m, + right turn; aircraft-6dof)")]
AltitudeOpt = Annotated[float | None, typer.Option(
    "--altitude", help="altitude (m; aircraft-6dof)")]


def _reports_errors(fn):
    """Turn FossenError into one line on stderr and its exit status."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except FossenError as exc:
            # a located error already starts with FILE:LINE; others get the tool's name
            typer.echo(str(exc) if isinstance(exc, VehicleFileError) else f"fossen: {exc}", err=True)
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
def modes(vehicle: VehicleArg, as_json: JsonOpt = False, out: OutOpt = None,
          speed: SpeedOpt = None, climb: ClimbOpt = None, turn_radius: TurnOpt = None,
          altitude: AltitudeOpt = None) -> None:
    """Modal analysis: per subsystem one row per mode (wn, zeta, periods, time constants).

    Nonlinear vehicles are linearized first (aircraft-6dof: about the trim the options ask for).
    """
    from fossen_cli.analysis.linearize import model_for_modes
    from fossen_cli.analysis.modes import modes as run_modes
    from fossen_cli.analysis.trim import trim_condition
    from fossen_cli.factory import load_model
    from fossen_cli.output.files import write_outputs
    from fossen_cli.output.modes import modes_csv, modes_json, modes_text, poles_png
    from fossen_cli.output.trim import modes_trim_json, modes_trim_text

    model = load_model(vehicle)
    linear, lin = model_for_modes(model, trim_condition(model, speed, climb, turn_radius, altitude))
    result = run_modes(linear)
    if out is not None:
        write_outputs(out, {"modes.csv": modes_csv(result), "poles.png": poles_png(result)})
    doc = modes_trim_json(modes_json(result), lin) if as_json else None
    _emit(as_json, doc, "" if as_json else modes_trim_text(modes_text(result), lin))


@app.command("trim")
@_reports_errors
def trim_cmd(vehicle: VehicleArg, speed: SpeedOpt = None, climb: ClimbOpt = None,
             turn_radius: TurnOpt = None, altitude: AltitudeOpt = None, as_json: JsonOpt = False,
             out: OutOpt = None) -> None:
    """Trim an aircraft-6dof vehicle: straight, climbing or coordinated-turn steady flight."""
    from fossen_cli.analysis.trim import trim, trim_condition
    from fossen_cli.factory import load_model
    from fossen_cli.output.files import write_outputs
    from fossen_cli.output.trim import trim_csv, trim_json, trim_text

    model = load_model(vehicle)
    result = trim(model, trim_condition(model, speed, climb, turn_radius, altitude))
    if out is not None:
        write_outputs(out, {"trim.csv": trim_csv(result)})
    _emit(as_json, trim_json(result) if as_json else None, "" if as_json else trim_text(result))


@app.command()
@_reports_errors
def linearize(vehicle: VehicleArg, speed: SpeedOpt = None, climb: ClimbOpt = None,
              turn_radius: TurnOpt = None, altitude: AltitudeOpt = None, as_json: JsonOpt = False,
              out: OutOpt = None) -> None:
    """Numerical linearization at the trim (aircraft-6dof) or the set point (satellite)."""
    from fossen_cli.analysis.linearize import linearize as run_linearize
    from fossen_cli.analysis.trim import trim_condition
    from fossen_cli.factory import load_model
    from fossen_cli.output.files import write_outputs
    from fossen_cli.output.trim import linearize_json, linearize_text, matrices_csv

    model = load_model(vehicle)
    lin = run_linearize(model, trim_condition(model, speed, climb, turn_radius, altitude))
    if out is not None:
        write_outputs(out, matrices_csv(lin))
    _emit(as_json, linearize_json(lin) if as_json else None, "" if as_json else linearize_text(lin))


@app.command()
@_reports_errors
def simulate(
    vehicle: VehicleArg,
    attitude: Annotated[tuple[float, float, float] | None, typer.Option(
        "--attitude", help="initial roll pitch yaw (deg; default: the file's simulation section)")] = None,
    rates: Annotated[tuple[float, float, float] | None, typer.Option(
        "--rates", help="initial body rates x y z (deg/s)")] = None,
    duration: Annotated[float | None, typer.Option("--duration", help="simulated time (s)")] = None,
    free: Annotated[bool, typer.Option("--free", help="torque-free motion (controller off)")] = False,
    as_json: JsonOpt = False,
    out: OutOpt = None,
) -> None:
    """Satellite attitude run: PD regulation to the set point (or torque-free with --free)."""
    from fossen_cli.factory import load_model
    from fossen_cli.maneuvers.attitude import attitude_run
    from fossen_cli.output.attitude import attitude_csv, attitude_json, attitude_png, attitude_text
    from fossen_cli.output.files import write_outputs
    from fossen_cli.units import rad

    run = attitude_run(load_model(vehicle), None if attitude is None else [rad(a) for a in attitude],
                       None if rates is None else [rad(r) for r in rates], duration, controlled=not free)
    if out is not None:
        write_outputs(out, {"attitude.csv": attitude_csv(run), "attitude.png": attitude_png(run)})
    _emit(as_json, attitude_json(run) if as_json else None, "" if as_json else attitude_text(run))


SpeedOpt = Annotated[float | None, typer.Option(
    "--speed", help="approach speed (m/s) replacing the file's, for kinds that take one")]


@app.command()
@_reports_errors
def nomoto(
    vehicle: VehicleArg,
    step: Annotated[float, typer.Option("--step", help="rudder step for the fit of nonlinear models (deg)")]
    = 5.0,
    duration: Annotated[float, typer.Option("--duration", help="fit window of the rudder step (s)")] = 200.0,
    speed: SpeedOpt = None,
    as_json: JsonOpt = False,
    out: OutOpt = None,
) -> None:
    """Nomoto K, T1, T2, T3 and T, course stability, pivot point; step-response fit of nonlinear ships."""
    from fossen_cli.analysis.nomoto import nomoto as run_nomoto
    from fossen_cli.factory import load_model
    from fossen_cli.output.files import write_outputs
    from fossen_cli.output.nomoto import nomoto_csv, nomoto_json, nomoto_png, nomoto_text

    result = run_nomoto(load_model(vehicle, speed=speed), step_deg=step, duration_s=duration)
    if out is not None:
        write_outputs(out, {"nomoto.csv": nomoto_csv(result), "nomoto_fit.png": nomoto_png(result)})
    _emit(as_json, nomoto_json(result), nomoto_text(result) if not as_json else "")


@app.command()
@_reports_errors
def bode(
    vehicle: VehicleArg,
    input_name: Annotated[str | None, typer.Option("--input", help="input name (default: per kind)")] = None,
    output_name: Annotated[str | None, typer.Option("--output", help="output name (default: per kind)")]
    = None,
    wmin: Annotated[float | None, typer.Option("--wmin", help="lowest frequency (rad/s)")] = None,
    wmax: Annotated[float | None, typer.Option("--wmax", help="highest frequency (rad/s)")] = None,
    speed: SpeedOpt = None,
    as_json: JsonOpt = False,
    out: OutOpt = None,
) -> None:
    """Bode plot (gain dB, phase deg) of the vehicle's linear model(s); Nomoto 1st and 2nd order together."""
    from fossen_cli.analysis.frequency import bode as run_bode
    from fossen_cli.factory import load_model
    from fossen_cli.output.bode import bode_csv, bode_json, bode_png, bode_text
    from fossen_cli.output.files import write_outputs

    result = run_bode(load_model(vehicle, speed=speed), input_name, output_name, wmin, wmax)
    if out is not None:
        write_outputs(out, {"bode.csv": bode_csv(result), "bode.png": bode_png(result)})
    _emit(as_json, bode_json(result), bode_text(result) if not as_json else "")


def main() -> None:
    """Console-script entry point."""
    app()


if __name__ == "__main__":
    main()
