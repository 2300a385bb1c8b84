"""Maneuvers: scripted simulations of a model (zigzag, turning circle, steps, ...).

All of them integrate through :func:`fossen_cli.maneuvers.simulate.simulate`. The
``run_*`` functions are what the CLI calls: options in the units users type (deg, s,
m/s), checked, the model loaded, the maneuver run.
"""

from __future__ import annotations

__all__ = ["maneuver_model", "run_zigzag", "run_turn"]


def maneuver_model(vehicle: str, speed_mps: float | None, maneuver: str):
    """Load ``vehicle`` for ``maneuver``, at approach speed ``speed_mps`` (m/s) if given.

    Raises InputError for a bad speed or a kind that cannot maneuver.
    """
    from fossen_cli.factory import build_model
    from fossen_cli.maneuvers.history import check_positive
    from fossen_cli.maneuvers.ship import ship_interface
    from fossen_cli.vehicles import load_vehicle

    if speed_mps is not None:
        check_positive(speed_mps, "--speed", "m/s")
    v = load_vehicle(vehicle)
    model = build_model(v)
    ship_interface(model, maneuver)
    return model if speed_mps is None else build_model(v, speed=speed_mps)


def run_zigzag(vehicle: str, rudder_deg: float = 20.0, heading_deg: float = 20.0,
               duration_s: float = 600.0, speed_mps: float | None = None):
    """``fossen zigzag``: an A/B zigzag of a vehicle file (see :func:`maneuvers.zigzag.zigzag`)."""
    from fossen_cli.maneuvers.history import check_angle, check_positive
    from fossen_cli.maneuvers.zigzag import zigzag

    rudder = check_angle(rudder_deg, "--rudder", 0.0, 90.0, signed=True)
    heading = check_angle(heading_deg, "--heading", 0.0, 90.0, signed=False)
    check_positive(duration_s, "--duration", "s")
    return zigzag(maneuver_model(vehicle, speed_mps, "zigzag"), rudder, heading, duration_s)


def run_turn(vehicle: str, rudder_deg: float = 35.0, duration_s: float = 700.0,
             speed_mps: float | None = None):
    """``fossen turn``: a turning circle of a vehicle file (see :func:`maneuvers.turning.turning_circle`)."""
    from fossen_cli.maneuvers.history import check_angle, check_positive
    from fossen_cli.maneuvers.turning import turning_circle

    rudder = check_angle(rudder_deg, "--rudder", 0.0, 90.0, signed=True)
    check_positive(duration_s, "--duration", "s")
    return turning_circle(maneuver_model(vehicle, speed_mps, "turning circle"), rudder, duration_s)
